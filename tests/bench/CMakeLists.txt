find_package(benchmark REQUIRED)
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE skinwbc_model benchmark::benchmark)
target_compile_definitions(bench_dynamics PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")

add_executable(bench_flash bench_flash.cpp)
target_link_libraries(bench_flash PRIVATE skinwbc_firmware skinwbc_io benchmark::benchmark)

add_executable(bench_estimation bench_estimation.cpp)
target_link_libraries(bench_estimation PRIVATE skinwbc_estimation benchmark::benchmark)
target_compile_definitions(bench_estimation PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")

add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE skinwbc_control skinwbc_sim benchmark::benchmark)
target_compile_definitions(bench_control PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")

add_executable(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE skinwbc_runtime skinwbc_sim benchmark::benchmark)
target_compile_definitions(bench_runtime PRIVATE SKINWBC_HIL_DIR="${PROJECT_SOURCE_DIR}/tests/hil")

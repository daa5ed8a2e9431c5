find_package(benchmark REQUIRED)
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE skinwbc_model benchmark::benchmark)
target_compile_definitions(bench_dynamics PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")

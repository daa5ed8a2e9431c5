# The controller as a library: its objects from the configuration (tasks by the task factory),
# the estimator, the script, the cycle (ControlLoop), the snapshot and the DDS side, the read modes
# over the buses and the whole run (run_controller). Above control, estimation, rt and io;
# skinwbc-controller, the tests and the benchmarks link it.
find_package(Threads REQUIRED)
add_library(skinwbc_runtime STATIC src/controller.cpp src/model_binding.cpp src/task_factory.cpp src/read_mode.cpp src/dds_side.cpp src/runner.cpp)
set_target_properties(skinwbc_runtime PROPERTIES EXPORT_NAME runtime POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinwbc_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinwbc_runtime PUBLIC skinwbc_control skinwbc_estimation skinwbc_rt skinwbc_io PRIVATE Threads::Threads)
target_compile_options(skinwbc_runtime PRIVATE -Wall -Wextra -Werror -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)  # GCC 12 false positives in Eigen
install(TARGETS skinwbc_runtime EXPORT skinwbcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

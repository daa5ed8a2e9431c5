add_library(skinwbc_control STATIC src/tasks.cpp src/solvers.cpp src/simulator.cpp src/experiments.cpp src/force_control.cpp src/contact_force_law.cpp
            src/floating.cpp src/floating_tsid.cpp src/floating_tsid_torques.cpp src/floating_experiments.cpp)
set_target_properties(skinwbc_control PROPERTIES EXPORT_NAME control POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinwbc_control PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinwbc_control PUBLIC skinwbc_model skinwbc_common)  # common: the shared limits
target_compile_options(skinwbc_control PRIVATE -Wall -Wextra -Werror -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)  # GCC 12 false positives in Eigen
install(TARGETS skinwbc_control EXPORT skinwbcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_executable(skinwbc-table-5-3 apps/table53.cpp)
target_link_libraries(skinwbc-table-5-3 PRIVATE skinwbc_control skinwbc_cli)
install(TARGETS skinwbc-table-5-3)

add_executable(skinwbc-floating-tests apps/floating.cpp)
target_link_libraries(skinwbc-floating-tests PRIVATE skinwbc_control skinwbc_cli)
target_include_directories(skinwbc-floating-tests PRIVATE ${PROJECT_SOURCE_DIR}/host/sim/include)  # svg_plot.hpp
install(TARGETS skinwbc-floating-tests)

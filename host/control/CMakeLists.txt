add_library(skinwbc_control STATIC src/tasks.cpp src/solvers.cpp src/force_control.cpp src/contact_force_law.cpp src/floating.cpp src/floating_tsid.cpp
            src/floating_tsid_torques.cpp)
set_target_properties(skinwbc_control PROPERTIES EXPORT_NAME control POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinwbc_control PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinwbc_control PUBLIC skinwbc_model skinwbc_common)  # common: the shared limits
target_compile_options(skinwbc_control PRIVATE -Wall -Wextra -Werror -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)  # GCC 12 false positives in Eigen
install(TARGETS skinwbc_control EXPORT skinwbcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})


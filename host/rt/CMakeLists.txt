find_package(yaml-cpp REQUIRED)
add_library(skinwbc_rt STATIC src/periodic.cpp src/config.cpp)
set_target_properties(skinwbc_rt PROPERTIES EXPORT_NAME rt POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinwbc_rt PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinwbc_rt PRIVATE yaml-cpp)
target_compile_options(skinwbc_rt PRIVATE -Wall -Wextra -Werror)
install(TARGETS skinwbc_rt EXPORT skinwbcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

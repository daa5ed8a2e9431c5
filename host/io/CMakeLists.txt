add_library(skinwbc_io STATIC src/can_bus.cpp)
set_target_properties(skinwbc_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinwbc_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinwbc_io PUBLIC skinwbc_common skinwbc_msgs CycloneDDS::ddsc)
target_compile_options(skinwbc_io PRIVATE -Wall -Wextra)
install(TARGETS skinwbc_io EXPORT skinwbcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

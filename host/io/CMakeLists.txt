add_library(skinwbc_io INTERFACE)
set_target_properties(skinwbc_io PROPERTIES EXPORT_NAME io)
target_include_directories(skinwbc_io INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinwbc_io INTERFACE skinwbc_common skinwbc_msgs CycloneDDS::ddsc)
install(TARGETS skinwbc_io EXPORT skinwbcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

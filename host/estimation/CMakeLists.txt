add_library(skinwbc_estimation STATIC src/skin_geometry.cpp src/skin_files.cpp src/poke_dataset.cpp src/skin_calibration.cpp
                                      src/skin_contacts.cpp src/contact_wrench.cpp src/anchored_base.cpp)
set_target_properties(skinwbc_estimation PROPERTIES EXPORT_NAME estimation POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinwbc_estimation PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinwbc_estimation PUBLIC skinwbc_model skinwbc_common)  # common: the poke recorder decodes frames
target_compile_options(skinwbc_estimation PRIVATE -Wall -Wextra -Werror)
install(TARGETS skinwbc_estimation EXPORT skinwbcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_subdirectory(apps)

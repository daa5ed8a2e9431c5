# Board-independent firmware apps and the HAL interfaces they call. Depends on common/ only.
add_library(skinwbc_firmware INTERFACE)
target_include_directories(skinwbc_firmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(skinwbc_firmware INTERFACE skinwbc_common)

# Freestanding, header-only C++20: no heap, no exceptions, no RTTI, no OS.
add_library(skinwbc_common INTERFACE)
add_library(skinwbc::common ALIAS skinwbc_common)
target_include_directories(skinwbc_common INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(skinwbc_common INTERFACE cxx_std_20)
set_target_properties(skinwbc_common PROPERTIES EXPORT_NAME common)

# Compiles every header with the strict warnings, freestanding, on whatever target this build is for.
add_library(skinwbc_common_check OBJECT src/check.cpp)
target_link_libraries(skinwbc_common_check PRIVATE skinwbc_common)
target_compile_options(skinwbc_common_check PRIVATE -ffreestanding -fno-exceptions -fno-rtti)
skinwbc_strict(skinwbc_common_check)

if(NOT CMAKE_CROSSCOMPILING)
  install(TARGETS skinwbc_common EXPORT skinwbcTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()

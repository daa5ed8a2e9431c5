cmake_minimum_required(VERSION 3.25)
project(skinwbc VERSION 0.1.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SkinwbcWarnings)
include(GNUInstallDirs)
# The board apps, listed once: firmware/apps/<app>/<app>_app.hpp, and each platform's
# boards/<platform>/<app>_board.cpp recipe for its one board main.
set(SKINWBC_BOARD_APPS skin ft)

option(SKINWBC_TESTS "Build the tests" ON)
option(SKINWBC_FUZZ "Build the libFuzzer targets with clang (host builds)" ON)
option(SKINWBC_CROSS_CHECKS "Build the firmware cross builds from the host build and run their tests" ON)

add_subdirectory(common)
add_subdirectory(firmware)

if(CMAKE_CROSSCOMPILING)
  # Firmware builds (fw-arm, fw-qemu).
  option(SKINWBC_QEMU_TESTS "Build the on-target tests and run them under qemu-system-arm" OFF)
  if(SKINWBC_QEMU_TESTS)
    enable_testing()
  endif()
  add_subdirectory(boards)
  add_subdirectory(tests/firmware)
  return()
endif()

include(SkinwbcHostArch)  # -march for the host build (x86-64-v3 where it runs)
add_subdirectory(boards)
add_subdirectory(host)
if(SKINWBC_TESTS)
  include(CTest)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- install: find_package(skinwbc) / skinwbc::host -------------------------------------------------
include(CMakePackageConfigHelpers)
install(EXPORT skinwbcTargets NAMESPACE skinwbc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinwbc)
configure_package_config_file(cmake/skinwbcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/skinwbcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinwbc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/skinwbcConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/skinwbcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/skinwbcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinwbc)

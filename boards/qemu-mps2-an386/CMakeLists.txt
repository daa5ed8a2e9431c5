# QEMU mps2-an386: runs firmware pipelines and tests on the real Cortex-M4 instruction set.
add_library(board_qemu_mps2 STATIC startup.cpp platform.cpp)
target_include_directories(board_qemu_mps2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/firmware)
skinwbc_strict(board_qemu_mps2)
set(SKINWBC_QEMU_LD ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld CACHE INTERNAL "")

# skinwbc_qemu_executable(name sources...): an ELF for mps2-an386.
function(skinwbc_qemu_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE board_qemu_mps2 skinwbc_common)
  target_link_options(${name} PRIVATE -T${SKINWBC_QEMU_LD} --specs=nano.specs --specs=nosys.specs
                      -Wl,-Map=$<TARGET_FILE:${name}>.map -Wl,--undefined=kVectors)
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${SKINWBC_QEMU_LD})
  skinwbc_strict(${name})
endfunction()

# STM32L443 (Cortex-M4F), as iCub's MTB4 and strain2: the skin board, the F/T board and their
# bootloaders (layout.hpp has the flash map).
function(skinwbc_stm32_executable name ld)
  add_executable(${name} startup.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE skinwbc_firmware)
  target_link_options(${name} PRIVATE -L${CMAKE_CURRENT_SOURCE_DIR} -T${ld} --specs=nano.specs --specs=nosys.specs
                      -Wl,-Map=$<TARGET_FILE:${name}>.map -Wl,--undefined=kVectors)
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS "${ld};${CMAKE_CURRENT_SOURCE_DIR}/sections.ld")
  skinwbc_strict(${name})
  add_custom_command(TARGET ${name} POST_BUILD
                     COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>
                     COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> $<TARGET_FILE_DIR:${name}>/${name}.bin)
endfunction()

foreach(app ${SKINWBC_BOARD_APPS})
  skinwbc_stm32_executable(${app}_board_stm32l4 ${CMAKE_CURRENT_SOURCE_DIR}/stm32l443.ld ${app}_board.cpp)
  skinwbc_stm32_executable(${app}_boot_stm32l4 ${CMAKE_CURRENT_SOURCE_DIR}/boot.ld boot_board.cpp)
endforeach()
target_compile_definitions(ft_boot_stm32l4 PRIVATE SKINWBC_BOOT_FT)

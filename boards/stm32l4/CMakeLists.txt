# STM32L443 (Cortex-M4F), as iCub's MTB4 and strain2: the skin board and the F/T board.
set(ld ${CMAKE_CURRENT_SOURCE_DIR}/stm32l443.ld)
foreach(app skin ft)
  add_executable(${app}_board_stm32l4 startup.cpp ${app}_board.cpp)
  target_include_directories(${app}_board_stm32l4 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${app}_board_stm32l4 PRIVATE skinwbc_firmware)
  target_link_options(${app}_board_stm32l4 PRIVATE -T${ld} --specs=nano.specs --specs=nosys.specs
                      -Wl,-Map=$<TARGET_FILE:${app}_board_stm32l4>.map -Wl,--undefined=kVectors)
  set_target_properties(${app}_board_stm32l4 PROPERTIES SUFFIX .elf LINK_DEPENDS ${ld})
  skinwbc_strict(${app}_board_stm32l4)
  add_custom_command(TARGET ${app}_board_stm32l4 POST_BUILD
                     COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${app}_board_stm32l4>
                     COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${app}_board_stm32l4> $<TARGET_FILE_DIR:${app}_board_stm32l4>/${app}_board_stm32l4.bin)
endforeach()

# One folder per board or target; each implements the HAL.
if(CMAKE_CROSSCOMPILING)
  add_subdirectory(qemu-mps2-an386)
  add_subdirectory(stm32l4)
else()
  add_subdirectory(posix)
endif()

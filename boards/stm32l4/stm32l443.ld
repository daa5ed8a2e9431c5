/* STM32L443 (Cortex-M4F), 256 KiB flash, 64 KiB SRAM. An app runs from the execution region the
   bootloader copies it to (layout.hpp); the apps are held to 32 KiB flash and 8 KiB RAM
   (docs/benchmarks.md). RAM starts after the boot-request word at 0x20000000. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08005000, LENGTH = 76K
  NVPAGE (r)  : ORIGIN = 0x0803F800, LENGTH = 2K
  RAM   (rwx) : ORIGIN = 0x20000008, LENGTH = 8K - 8
}
INCLUDE sections.ld

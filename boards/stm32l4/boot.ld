/* The STM32L443 bootloader: the first 16 KiB of flash (layout.hpp). RAM starts after the
   boot-request word at 0x20000000. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 16K
  NVPAGE (r)  : ORIGIN = 0x0803F800, LENGTH = 2K
  RAM   (rwx) : ORIGIN = 0x20000008, LENGTH = 8K - 8
}
INCLUDE sections.ld

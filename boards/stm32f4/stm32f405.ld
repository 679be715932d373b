/* STM32F405: 1 MiB flash at 0x08000000 (aliased at 0 when booting from flash),
 * 128 KiB SRAM at 0x20000000 (the 64 KiB CCM at 0x10000000 is not used). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 128K
}
REGION_ALIAS("CODE", FLASH);
REGION_ALIAS("DATA", RAM);
REGION_ALIAS("DATA_LOAD", FLASH);
__stack_size = 8K;
ENTRY(Reset_Handler)
INCLUDE sections.ld

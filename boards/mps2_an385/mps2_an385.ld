/* MPS2 AN385: ZBT SSRAM1 4 MiB at 0 (code, the boot memory: the vector table
 * is read at address 0), ZBT SSRAM2/3 4 MiB at 0x20000000 (data and stack). */
MEMORY
{
  SSRAM1 (rwx)  : ORIGIN = 0x00000000, LENGTH = 4M
  SSRAM23 (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
REGION_ALIAS("CODE", SSRAM1);
REGION_ALIAS("DATA", SSRAM23);
REGION_ALIAS("DATA_LOAD", SSRAM1);
__stack_size = 8K;
ENTRY(Reset_Handler)
INCLUDE sections.ld

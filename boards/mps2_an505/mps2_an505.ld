/* MPS2+ AN505, Secure aliases: ZBT SSRAM1 4 MiB at 0x10000000 (code; the
 * Secure vector table is read at 0x10000000), ZBT SSRAM2 2 MiB at 0x38000000
 * (data and stack). The Non-secure aliases are these addresses with bit 28
 * clear. */
MEMORY
{
  SSRAM1 (rwx) : ORIGIN = 0x10000000, LENGTH = 4M
  SSRAM2 (rwx) : ORIGIN = 0x38000000, LENGTH = 2M
}
REGION_ALIAS("CODE", SSRAM1);
REGION_ALIAS("DATA", SSRAM2);
REGION_ALIAS("DATA_LOAD", SSRAM1);
__stack_size = 8K;
ENTRY(Reset_Handler)
INCLUDE sections.ld

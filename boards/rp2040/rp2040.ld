/* RP2040, RAM-only image: code, data, bss and stack all in SRAM. The bootrom
 * accepts RAM-only UF2 blocks in 0x20000000 ... 0x20042000 (SRAM0-3 striped,
 * 256 KiB, then SRAM4 and SRAM5, 4 KiB each); the stack tops out at the end. */
MEMORY
{
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 264K
}
REGION_ALIAS("CODE", RAM);
REGION_ALIAS("DATA", RAM);
REGION_ALIAS("DATA_LOAD", RAM);
__stack_size = 8K;
ENTRY(adrc_rp2040_entry)
INCLUDE sections.ld

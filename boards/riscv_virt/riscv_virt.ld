/* QEMU RISC-V virt: RAM from 0x80000000 (128 MiB by default; 16 MiB used).
 * A RAM image: code, data (loaded in place) and the stack share it. */
MEMORY
{
  RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 16M
}
REGION_ALIAS("CODE", RAM);
REGION_ALIAS("DATA", RAM);
REGION_ALIAS("DATA_LOAD", RAM);
__stack_size = 8K;
ENTRY(_start)
INCLUDE sections.ld

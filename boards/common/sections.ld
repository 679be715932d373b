/* Output sections shared by every board. A board's linker script defines the
 * MEMORY regions, the aliases CODE (where code and constants live), DATA
 * (where .data, .bss and the stack live) and DATA_LOAD (where the initial
 * values of .data are stored), __stack_size, ENTRY(), and INCLUDEs this file.
 * An image that runs from flash has DATA_LOAD = CODE; an image loaded straight
 * into RAM (rp2040) has .data loaded in place and the copy is skipped.
 */
SECTIONS
{
  .text :
  {
    KEEP(*(.entry))          /* rp2040: the bootrom enters the image's first byte */
    . = ALIGN(256);          /* VTOR needs the table aligned (ARMv6-M: 256 B) */
    __vector_table = .;
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    *(.srodata .srodata.*)   /* RISC-V: small constants */
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > CODE

  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > CODE

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    *(.sdata .sdata.*)       /* RISC-V: small data */
    . = ALIGN(4);
    __data_end = .;
  } > DATA AT> DATA_LOAD
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.*)
    *(.sbss .sbss.*)         /* RISC-V: small zero-initialised data */
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > DATA
  PROVIDE(end = __bss_end);  /* heap start for newlib's sbrk, if linked */
  PROVIDE(__heap_start = __bss_end);  /* picolibc's sbrk: an empty heap */
  PROVIDE(__heap_end = __bss_end);

  /* Reserves the stack so that the link fails when it does not fit. */
  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    . = . + __stack_size;
  } > DATA
  __stack_top = ORIGIN(DATA) + LENGTH(DATA);
}

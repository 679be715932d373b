// The first bytes of the RP2040 RAM image. The bootrom enters a RAM-only UF2
// by a watchdog reset that jumps to the lowest address written (0x20000000),
// with no vector table set up; a debugger enters the ELF's entry point, which
// is this same code. It points VTOR at the image's vector table (256-byte
// aligned by sections.ld), loads the initial stack pointer from it and jumps
// to its reset vector, as a hardware reset would.
extern "C" [[gnu::naked, gnu::section(".entry"), gnu::used]] void adrc_rp2040_entry() noexcept {
  asm volatile(
      "ldr r0, =__vector_table\n\t"
      "ldr r1, =0xE000ED08\n\t"  // SCB VTOR
      "str r0, [r1]\n\t"
      "ldmia r0!, {r1, r2}\n\t"
      "msr msp, r1\n\t"
      "bx r2\n\t"
      ".ltorg");
}

# nRF51822 micro:bit (Cortex-M0): QEMU stand-in for the Cortex-M0+ build.
adrc_add_board(microbit
  SOURCES board.cpp vectors.cpp
  LINKER_SCRIPT nrf51.ld
  QEMU_MACHINE microbit)

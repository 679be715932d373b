# STM32F405 (Cortex-M4F): images run from flash; tests on QEMU netduinoplus2.
adrc_add_board(stm32f4
  SOURCES board.cpp vectors.cpp
  LINKER_SCRIPT stm32f405.ld
  QEMU_MACHINE netduinoplus2)

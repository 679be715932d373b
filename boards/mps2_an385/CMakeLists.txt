# Arm MPS2 AN385 (Cortex-M3): the QEMU board of the m3 build (mps2-an385).
adrc_add_board(mps2_an385
  SOURCES board.cpp vectors.cpp
  LINKER_SCRIPT mps2_an385.ld
  QEMU_MACHINE mps2-an385)

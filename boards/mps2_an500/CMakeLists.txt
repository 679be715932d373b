# Arm MPS2 AN500 (Cortex-M7): the QEMU board of the m7 build (mps2-an500).
adrc_add_board(mps2_an500
  SOURCES board.cpp vectors.cpp
  LINKER_SCRIPT mps2_an500.ld
  QEMU_MACHINE mps2-an500)

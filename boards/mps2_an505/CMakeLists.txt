# Arm MPS2+ AN505 (Cortex-M33, Secure state): the QEMU board of the m33 build
# (mps2-an505).
adrc_add_board(mps2_an505
  SOURCES board.cpp vectors.cpp
  LINKER_SCRIPT mps2_an505.ld
  QEMU_MACHINE mps2-an505)

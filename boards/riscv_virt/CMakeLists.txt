# QEMU RISC-V virt (one RV32 hart, machine mode): the QEMU board of the rv32
# build. `-bios none`: no OpenSBI, QEMU enters the image at 0x80000000.
adrc_add_board(riscv_virt
  SOURCES board.cpp
  LINKER_SCRIPT riscv_virt.ld
  QEMU_MACHINE virt
  QEMU_ARGS -bios none)

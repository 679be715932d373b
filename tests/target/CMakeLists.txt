# Target tests under QEMU.

# Shared board support: start-up, semihosting, SysTick, and the CMake
# functions that build firmware and QEMU tests (firmware.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/firmware.cmake)

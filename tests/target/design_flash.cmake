# The flash a compile-time design saves: runs the two images of
# design_flash_target_test.cpp (designed at run time / from constexpr sets)
# under QEMU, requires both to pass with the same command bits, and prints
# their sizes (text + data of `size`, what goes to flash) and the difference.
#
#   cmake -DQEMU=<qemu> -DMACHINE=<machine> [-DMACHINE_ARGS=<a>|<b>...] -DSIZE=<size> -DNM=<nm>
#         -DCORE=<core> -DRUN_TIME_ELF=<image> -DCONSTEXPR_ELF=<image> -P design_flash.cmake
cmake_minimum_required(VERSION 3.22)
foreach(var QEMU MACHINE SIZE NM CORE RUN_TIME_ELF CONSTEXPR_ELF)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "design_flash.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" machine_args "${MACHINE_ARGS}")

function(run_image elf out_u)
  execute_process(
    COMMAND "${QEMU}" -M "${MACHINE}" ${machine_args} -nographic -monitor none -serial null
            -semihosting-config enable=on,target=native -icount shift=0,sleep=off -kernel "${elf}"
    OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "u=(0x[0-9a-fA-F]+)")
    message(FATAL_ERROR "design_flash: ${elf} exited with '${rc}':\n${out}")
  endif()
  set(${out_u} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

function(flash_bytes elf out_bytes)
  execute_process(COMMAND "${SIZE}" "${elf}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  # Berkeley format: a header line, then "text data bss dec hex filename".
  if(NOT rc EQUAL 0 OR NOT out MATCHES "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)")
    message(FATAL_ERROR "design_flash: ${SIZE} ${elf} failed:\n${out}")
  endif()
  math(EXPR bytes "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
  set(${out_bytes} ${bytes} PARENT_SCOPE)
endfunction()

run_image("${RUN_TIME_ELF}" u_run_time)
run_image("${CONSTEXPR_ELF}" u_constexpr)
if(NOT u_run_time STREQUAL u_constexpr)
  message(FATAL_ERROR "design_flash: the images differ: u=${u_run_time} (run-time design), u=${u_constexpr} (constexpr sets)")
endif()
flash_bytes("${RUN_TIME_ELF}" run_time)
flash_bytes("${CONSTEXPR_ELF}" constexpr_sets)
math(EXPR saved "${run_time} - ${constexpr_sets}")
# The double routines of libgcc the run-time design links (none on a core
# with a double FPU, e.g. the M7, apart from conversions).
execute_process(COMMAND "${NM}" "${RUN_TIME_ELF}" OUTPUT_VARIABLE symbols)
string(REGEX MATCHALL "[ \t][TtWw] (__aeabi_d[a-z0-9]*|__[a-z]*df[a-z0-9]*)\n" soft_double "${symbols}")
list(LENGTH soft_double soft_double_count)
message("DESIGN_FLASH core=${CORE} ctrl=adrc1_float run_time_design=${run_time} constexpr_sets=${constexpr_sets} "
        "saved=${saved} bytes (text + data; u=${u_run_time} from both; the run-time design links "
        "${soft_double_count} double routines of libgcc)")
if(NOT saved GREATER 0)
  message(FATAL_ERROR "design_flash: the constexpr sets saved no flash (${saved} bytes)")
endif()

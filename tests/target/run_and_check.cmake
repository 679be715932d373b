# Runs an image under QEMU, keeps its output, then (optionally) checks the
# output with a host program.
#
#   cmake -DQEMU=<qemu-system-arm|riscv32> -DMACHINE=<machine> [-DMACHINE_ARGS=<a>|<b>...]
#         -DELF=<image> -DOUT=<file> [-DCHECKER=<host program> -DSUMMARY=<file> [-DCHECKER_MODE=<m>]]
#         -P run_and_check.cmake
#
# Fails when the image does not exit with 0 (its own checks) or the checker
# fails (`CHECKER OUT SUMMARY [CHECKER_MODE]`). Same QEMU options as adrc_add_qemu_test():
# -icount shift=0 (one instruction per nanosecond), sleep=off (reproducible).
cmake_minimum_required(VERSION 3.22)
foreach(var QEMU MACHINE ELF OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_and_check.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" machine_args "${MACHINE_ARGS}")
execute_process(
  COMMAND "${QEMU}" -M "${MACHINE}" ${machine_args} -nographic -monitor none -serial null
          -semihosting-config enable=on,target=native -icount shift=0,sleep=off -kernel "${ELF}"
  OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc)  # semihosting text is on stderr
file(WRITE "${OUT}" "${out}")
string(REGEX MATCHALL "(^|\n)(LOAD|TIMING|FAIL|RELAY|closed_loop_target_test|gain_scheduling_target_test|relay_tuner_target_test)[^\n]*" summary "${out}")
string(REPLACE ";" "" summary "${summary}")
message("${summary}\n(full output: ${OUT})")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${ELF} exited with '${rc}' (0 expected)")
endif()
if(DEFINED CHECKER)
  execute_process(COMMAND "${CHECKER}" "${OUT}" "${SUMMARY}" ${CHECKER_MODE} RESULT_VARIABLE check_rc)
  if(NOT check_rc EQUAL 0)
    message(FATAL_ERROR "${CHECKER} failed ('${check_rc}')")
  endif()
endif()

# Runs a benchmark image under QEMU and keeps its output.
#
#   cmake -DQEMU=<qemu-system-arm|riscv32> -DMACHINE=<machine>[|<arg>...] -DELF=<image>
#         -DCORE=<m4f|m0plus|m3|m7|m33|rv32> -DOUT=<file> -P run_qemu.cmake
#
# MACHINE: `-M`'s value, then any further QEMU arguments, '|'-separated
# (virt|-bios|none). -icount shift=0: one instruction per nanosecond of
# virtual time, so that SysTick counts instructions; sleep=off: reproducible.
# Passes when the image exits 0 and printed one well-formed BENCH line for
# each of the 8 step paths (12 on the m7: the double ones as well) and the
# fast-rate row (h_us=100: the order-2 Q15 ADRC's fraction path) and one op=apply line per
# float and Q15 controller; writes
# QEMU's version and the image's output to OUT. No timing is asserted.
cmake_minimum_required(VERSION 3.22)
foreach(var QEMU MACHINE ELF CORE OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_qemu.cmake: -D${var}=... is required")
  endif()
endforeach()

execute_process(COMMAND "${QEMU}" --version OUTPUT_VARIABLE version)
string(REGEX MATCH "^[^\n]*" version "${version}")
string(REPLACE "|" ";" machine "${MACHINE}")
execute_process(
  COMMAND "${QEMU}" -M ${machine} -nographic -monitor none -serial null
          -semihosting-config enable=on,target=native -icount shift=0,sleep=off -kernel "${ELF}"
  OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc TIMEOUT 600)  # semihosting text is on stderr
file(WRITE "${OUT}" "${version}\n${out}")
message("${out}")

set(line_regex "BENCH core=${CORE} ctrl=(adrc1|adrc2|pidf1|pidf2) arith=(float|double|q15) insn_per_step=[0-9]+(\\.[0-9]+)? state_bytes=[0-9]+ code_bytes=[0-9]+ stack_bytes=[0-9]+")
string(REPLACE "\n" ";" lines "${out}")
set(found "")
foreach(line IN LISTS lines)
  if(line MATCHES "^${line_regex}$")
    list(APPEND found "${CMAKE_MATCH_1}/${CMAKE_MATCH_2}")
  endif()
endforeach()
list(REMOVE_DUPLICATES found)
list(LENGTH found n)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run_qemu: ${ELF} exited with '${rc}' (0 expected)")
endif()
if(CORE STREQUAL "m7")
  set(expected 12)
else()
  set(expected 8)
endif()
if(NOT n EQUAL expected)
  message(FATAL_ERROR "run_qemu: ${n} of ${expected} BENCH lines (${found})")
endif()
set(fast_regex "BENCH core=${CORE} ctrl=adrc2 arith=q15 h_us=100 insn_per_step=[0-9]+(\\.[0-9]+)? state_bytes=[0-9]+ code_bytes=[0-9]+ stack_bytes=[0-9]+")
if(NOT out MATCHES "(^|\n)${fast_regex}\n")
  message(FATAL_ERROR "run_qemu: no fast-rate BENCH line (ctrl=adrc2 arith=q15 h_us=100)")
endif()
set(apply_regex "BENCH core=${CORE} ctrl=(adrc1|adrc2|pidf1|pidf2) arith=(float|q15) op=apply insn_per_call=[0-9]+(\\.[0-9]+)?")
set(found_apply "")
foreach(line IN LISTS lines)
  if(line MATCHES "^${apply_regex}$")
    list(APPEND found_apply "${CMAKE_MATCH_1}/${CMAKE_MATCH_2}")
  endif()
endforeach()
list(REMOVE_DUPLICATES found_apply)
list(LENGTH found_apply n_apply)
if(NOT n_apply EQUAL 8)
  message(FATAL_ERROR "run_qemu: ${n_apply} of 8 op=apply BENCH lines (${found_apply})")
endif()
math(EXPR with_extra "${expected} + 1 + 8")
message("run_qemu: ${with_extra} BENCH lines from ${CORE}, kept in ${OUT}")

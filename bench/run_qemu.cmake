# Runs a benchmark image under QEMU and keeps its output.
#
#   cmake -DQEMU=<qemu-system-arm|riscv32> -DMACHINE=<machine>[|<arg>...] -DELF=<image>
#         -DCORE=<m4f|m0plus|m3|m7|m33|rv32> -DOUT=<file> -P run_qemu.cmake
#
# MACHINE: `-M`'s value, then any further QEMU arguments, '|'-separated
# (virt|-bios|none). -icount shift=0: one instruction per nanosecond of
# virtual time, so that SysTick counts instructions; sleep=off: reproducible.
# Passes when the image exits 0 and printed one well-formed BENCH line for
# each step path: the float controllers (and double on the m7), every Q15
# controller in both forms (form=runtime, form=constexpr) and the fast-rate
# row (h_us=100: the order-2 Q15 ADRC of the extended precision), the
# reference row (form=reference), and one op=apply line per float and Q15
# controller (path=portable after opt= in every line of an image built with
# ADRC_PORTABLE_FLOAT_PATH=1); writes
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

if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run_qemu: ${ELF} exited with '${rc}' (0 expected)")
endif()
# Every step path and apply() once: key "ctrl/arith/form" (the h_us=100 row as ctrl "adrc2@100").
set(num "[0-9]+(\\.[0-9]+)?")
set(step_regex "BENCH core=${CORE} ctrl=([a-z0-9_]+) arith=(float|double|q15)( h_us=100)?( form=(runtime|constexpr|reference))? opt=(O2|Os|O[0-3z])( path=portable)? insn_per_step=${num} state_bytes=[0-9]+ code_bytes=[0-9]+ stack_bytes=[0-9]+")
set(apply_regex "BENCH core=${CORE} ctrl=(adrc1|adrc2|pidf1|pidf2) arith=(float|q15) opt=(O2|Os|O[0-3z])( path=portable)? op=apply insn_per_call=${num}")
string(REPLACE "\n" ";" lines "${out}")
set(found "")
set(found_apply "")
foreach(line IN LISTS lines)
  if(line MATCHES "^${step_regex}$")
    set(ctrl "${CMAKE_MATCH_1}")
    if(CMAKE_MATCH_3)
      set(ctrl "${ctrl}@100")
    endif()
    list(APPEND found "${ctrl}/${CMAKE_MATCH_2}/${CMAKE_MATCH_5}")
  elseif(line MATCHES "^${apply_regex}$")
    list(APPEND found_apply "${CMAKE_MATCH_1}/${CMAKE_MATCH_2}")
  endif()
endforeach()
list(REMOVE_DUPLICATES found)
list(REMOVE_DUPLICATES found_apply)
set(expected "")
foreach(ctrl adrc1 adrc2 pidf1 pidf2)
  list(APPEND expected ${ctrl}/float/)
  if(CORE STREQUAL "m7")
    list(APPEND expected ${ctrl}/double/)
  endif()
endforeach()
foreach(ctrl adrc1 adrc2 pidf1 pidf2 exact1 exact2 adrc2@100)
  list(APPEND expected ${ctrl}/q15/runtime ${ctrl}/q15/constexpr)
endforeach()
list(APPEND expected arm_pid_q15/q15/reference)
list(APPEND expected dadrc1/float/ dadrc2/float/ dadrc1/q15/runtime dadrc2/q15/runtime)  # the delay-aware ADRC
foreach(key IN LISTS expected)
  if(NOT key IN_LIST found)
    message(FATAL_ERROR "run_qemu: no BENCH line ${key} from ${CORE} (found: ${found})")
  endif()
endforeach()
list(LENGTH found n)
list(LENGTH expected n_expected)
if(NOT n EQUAL n_expected)
  message(FATAL_ERROR "run_qemu: ${n} step lines, ${n_expected} expected (${found})")
endif()
list(LENGTH found_apply n_apply)
if(NOT n_apply EQUAL 8)
  message(FATAL_ERROR "run_qemu: ${n_apply} of 8 op=apply BENCH lines (${found_apply})")
endif()
math(EXPR with_extra "${n} + ${n_apply}")
message("run_qemu: ${with_extra} BENCH lines from ${CORE}, kept in ${OUT}")

# Code and stack size of the benchmark's step paths, from a linked image.
#
#   cmake -DMODE=<generate|check> -DNM=<nm> -DOBJDUMP=<objdump> -DELF=<image>
#         -DSU=<file.su>[|<file.su>...] -DSTEPS=<name>[|<name>...]
#         -DOUT=<step_footprint.cpp> [-DDISASM_DIR=<dir>] -P step_footprint.cmake
#
# For each step path <name> (function adrc_bench_step_<name>): follows every
# direct call and branch into another function (objdump -d), recursively, and
#   code_bytes  = sum of the symbol sizes (nm -S) of all functions reached;
#   stack_bytes = deepest stack along the calls: a function's own frame from
#                 the -fstack-usage files (.su) where it has one, else from
#                 its disassembly (push, vpush and sub sp; RISC-V addi sp,
#                 sp, -n; all counted: an
#                 upper bound for library routines such as libgcc's), plus
#                 the deepest of its callees.
# generate: writes OUT (the table kStepFootprints) and, with DISASM_DIR,
# <name>.s with the disassembly of each path. check: fails unless OUT holds
# exactly what this image gives (the final image links the same objects).

cmake_minimum_required(VERSION 3.22)

foreach(var MODE NM OBJDUMP ELF SU STEPS OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "step_footprint.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" su_files "${SU}")
string(REPLACE "|" ";" steps "${STEPS}")

# ---- Symbol sizes -------------------------------------------------------------
execute_process(COMMAND "${NM}" -S --defined-only "${ELF}" OUTPUT_VARIABLE nm_out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "step_footprint: ${NM} -S ${ELF} failed")
endif()
string(REPLACE "\n" ";" nm_lines "${nm_out}")
foreach(line IN LISTS nm_lines)
  if(line MATCHES "^([0-9a-f]+) ([0-9a-f]+) [TtWw] ([^ ]+)$")
    set(sym_addr_${CMAKE_MATCH_3} "${CMAKE_MATCH_1}")
    math(EXPR size "0x${CMAKE_MATCH_2}")
    set(sym_size_${CMAKE_MATCH_3} "${size}")
  endif()
endforeach()

# ---- Own frames from the .su files: "file:line:col:name<TAB>bytes<TAB>kind" ----
foreach(su IN LISTS su_files)
  if(NOT EXISTS "${su}")
    message(FATAL_ERROR "step_footprint: no stack-usage file ${su}")
  endif()
  file(STRINGS "${su}" su_lines)
  foreach(line IN LISTS su_lines)
    # The name alone, or (riscv64-unknown-elf-gcc) a signature "float name(void*, ...)".
    if(line MATCHES "^[^:]*:[0-9]+:[0-9]+:([A-Za-z_][A-Za-z0-9_]*)\t([0-9]+)\t")
      set(su_frame_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
    elseif(line MATCHES "^[^:]*:[0-9]+:[0-9]+:[^\t(]* ([A-Za-z_][A-Za-z0-9_]*)\\([^\t]*\t([0-9]+)\t")
      set(su_frame_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
    endif()
  endforeach()
endforeach()

# Disassembles one function; sets <fn>_callees, <fn>_frame, <fn>_frame_from, <fn>_text.
function(analyse fn)
  if(NOT DEFINED sym_size_${fn})
    message(FATAL_ERROR "step_footprint: no function symbol '${fn}' with a size in ${ELF}")
  endif()
  execute_process(COMMAND "${OBJDUMP}" -d --no-show-raw-insn "--disassemble=${fn}" "${ELF}"
    OUTPUT_VARIABLE dis RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step_footprint: ${OBJDUMP} --disassemble=${fn} failed")
  endif()
  string(REGEX REPLACE "^.*\n([0-9a-f]+ <${fn}>:)" "\\1" dis "${dis}")
  string(REPLACE ";" "," dis_list "${dis}")
  string(REPLACE "\n" ";" dis_list "${dis_list}")
  set(callees "")
  set(pushed 0)
  foreach(line IN LISTS dis_list)
    string(REGEX REPLACE "[@;].*$" "" code "${line}")  # drop objdump's comments
    if(code MATCHES "\t(b|bl|blx|b\\.n|b\\.w|beq|bne|bcs|bcc|bmi|bpl|bvs|bvc|bhi|bls|bge|blt|bgt|ble)(\\.n|\\.w)?\t[0-9a-f]+ <([^>+]+)")
      # objdump names a branch target after the nearest symbol: inside fn
      # that can be an absolute one (__stack_size) instead of fn itself.
      # Callees are function symbols with a size.
      if(NOT CMAKE_MATCH_3 STREQUAL fn AND DEFINED sym_size_${CMAKE_MATCH_3})
        list(APPEND callees "${CMAKE_MATCH_3}")
      endif()
    elseif(code MATCHES "\t(j|jal|beq|bne|blt|bge|bltu|bgeu|beqz|bnez|blez|bgez|bltz|bgtz|bgt|ble|bgtu|bleu)\t([a-z0-9]+,)*[0-9a-f]+ <([^>+]+)")
      # RISC-V: jal / j (calls and tail calls) and the conditional branches.
      if(NOT CMAKE_MATCH_3 STREQUAL fn AND DEFINED sym_size_${CMAKE_MATCH_3})
        list(APPEND callees "${CMAKE_MATCH_3}")
      endif()
    endif()
    if(code MATCHES "\t(push|stmdb)(\\.w)?\t(sp!, )?\\{([^}]*)\\}")
      string(REPLACE "," ";" regs "${CMAKE_MATCH_4}")
      list(LENGTH regs n)
      math(EXPR pushed "${pushed} + 4 * ${n}")
    elseif(code MATCHES "\tvpush\t\\{([ds])([0-9]+)(-[ds]([0-9]+))?\\}")
      set(first "${CMAKE_MATCH_2}")
      set(last "${CMAKE_MATCH_2}")
      if(CMAKE_MATCH_4)
        set(last "${CMAKE_MATCH_4}")
      endif()
      set(width 4)
      if(CMAKE_MATCH_1 STREQUAL "d")
        set(width 8)
      endif()
      math(EXPR pushed "${pushed} + ${width} * (${last} - ${first} + 1)")
    elseif(code MATCHES "\tsub(w|\\.w)?\tsp, (sp, )?#([0-9]+)")
      math(EXPR pushed "${pushed} + ${CMAKE_MATCH_3}")
    elseif(code MATCHES "\tadd(i)?\tsp,sp,-([0-9]+)")  # RISC-V (objdump writes addi as add)
      math(EXPR pushed "${pushed} + ${CMAKE_MATCH_2}")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES callees)
  if(DEFINED su_frame_${fn})
    set(${fn}_frame "${su_frame_${fn}}" PARENT_SCOPE)
    set(${fn}_frame_from ".su" PARENT_SCOPE)
  else()
    set(${fn}_frame "${pushed}" PARENT_SCOPE)
    set(${fn}_frame_from "disassembly" PARENT_SCOPE)
  endif()
  set(${fn}_callees "${callees}" PARENT_SCOPE)
  set(${fn}_text "${dis}" PARENT_SCOPE)
endfunction()

# Deepest stack from fn down: sets depth_<fn>.
function(depth fn)
  set(deepest 0)
  foreach(callee IN LISTS ${fn}_callees)
    if(NOT DEFINED depth_${callee})
      set(depth_${callee} 0)  # a cycle counts once
      depth(${callee})
    endif()
    if(depth_${callee} GREATER deepest)
      set(deepest ${depth_${callee}})
    endif()
  endforeach()
  math(EXPR d "${${fn}_frame} + ${deepest}")
  set(depth_${fn} "${d}" PARENT_SCOPE)
endfunction()

set(table "")
foreach(step IN LISTS steps)
  set(root "adrc_bench_step_${step}")
  set(todo "${root}")
  set(reached "")
  while(todo)
    list(POP_FRONT todo fn)
    if(fn IN_LIST reached)
      continue()
    endif()
    list(APPEND reached "${fn}")
    if(NOT DEFINED ${fn}_frame)
      analyse(${fn})
    endif()
    list(APPEND todo ${${fn}_callees})
  endwhile()
  # Aliases (one routine under several names) count once: by address.
  set(addresses "")
  set(code 0)
  set(listing "")
  foreach(fn IN LISTS reached)
    if(NOT sym_addr_${fn} IN_LIST addresses)
      list(APPEND addresses "${sym_addr_${fn}}")
      math(EXPR code "${code} + ${sym_size_${fn}}")
    endif()
    string(APPEND listing "@ ${fn}: ${sym_size_${fn}} bytes, frame ${${fn}_frame} bytes (${${fn}_frame_from})\n")
  endforeach()
  unset(depth_${root})
  depth(${root})
  set(stack "${depth_${root}}")
  message(STATUS "step path ${step}: code ${code} bytes, stack ${stack} bytes (${reached})")
  string(APPEND table "    {\"${step}\", ${code}, ${stack}},\n")
  if(DEFINED DISASM_DIR AND MODE STREQUAL "generate")
    set(text "@ step path ${step} in ${ELF}\n@ code ${code} bytes, stack ${stack} bytes\n${listing}")
    foreach(fn IN LISTS reached)
      string(APPEND text "\n${${fn}_text}")
    endforeach()
    file(MAKE_DIRECTORY "${DISASM_DIR}")
    file(WRITE "${DISASM_DIR}/${step}.s" "${text}")
  endif()
endforeach()

set(content "// Generated by bench/firmware/step_footprint.cmake from ${ELF}: do not edit.
#include \"step_footprint.hpp\"

namespace adrc::bench {

const StepFootprint kStepFootprints[kStepPaths] = {
${table}};

}  // namespace adrc::bench
")

if(MODE STREQUAL "generate")
  file(WRITE "${OUT}.tmp" "${content}")
  file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
  file(REMOVE "${OUT}.tmp")
elseif(MODE STREQUAL "check")
  file(READ "${OUT}" generated)
  string(REGEX REPLACE "^[^\n]*\n" "" generated "${generated}")
  string(REGEX REPLACE "^[^\n]*\n" "" content "${content}")
  if(NOT generated STREQUAL content)
    message(FATAL_ERROR "step_footprint: ${ELF} has other step-path sizes than ${OUT} says")
  endif()
else()
  message(FATAL_ERROR "step_footprint: MODE must be generate or check")
endif()

#!/usr/bin/env bash
# Reliability checks beyond the workflow presets (docs/reliability.md), run by
# scripts/test.sh after them: the libFuzzer targets (preset fuzz, each from
# its committed seed corpus for a bounded time), clang-tidy and cppcheck on
# include/, src/ and boards/. Exits non-zero on any finding, crash or build
# failure. Needs clang, clang-tidy, cppcheck, libclang-rt-14-dev and the
# arm-none-eabi toolchain (scripts/deps.sh installs them).
# Usage: bash scripts/extra-checks.sh            (from anywhere)
#   ADRC_FUZZ_SECONDS=<s>  time per fuzz target (default 60)
#   ADRC_JOBS=<n>          parallel jobs (default 2: two fuzzers at a time)
#   ADRC_SKIP_FUZZ=1       static analysis only
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds=${ADRC_FUZZ_SECONDS:-60}
jobs=${ADRC_JOBS:-2}
logs=build/extra-checks
mkdir -p "$logs"
start=$(date +%s)
status=0
summary=()
failed() {
  summary+=("FAILED: $*")
  status=1
}

# ---- 1. Fuzzing -------------------------------------------------------------
targets=()
if [ "${ADRC_SKIP_FUZZ:-0}" = 1 ]; then
  summary+=("fuzz: skipped (ADRC_SKIP_FUZZ=1)")
elif echo "=== fuzz: configure and build (preset fuzz) ===" && cmake --preset fuzz >"$logs/fuzz-configure.log" 2>&1; then
  read -r -a targets <<<"$(tr ';' ' ' <build/fuzz/tests/fuzz/fuzz_targets.txt)"
  if ! cmake --build build/fuzz -j"$jobs" --target "${targets[@]}" >"$logs/fuzz-build.log" 2>&1; then
    tail -40 "$logs/fuzz-build.log"
    failed "fuzz build ($logs/fuzz-build.log)"
    targets=()
  fi
else
  tail -20 "$logs/fuzz-configure.log"
  failed "fuzz configure ($logs/fuzz-configure.log)"
fi

# One target: the committed seeds (read only) plus a work corpus in
# build/fuzz that keeps what this run found; crashes, leaks and timeouts
# (10 s per input) land in build/fuzz/artifacts/.
run_fuzzer() {
  local t=$1
  local work=build/fuzz/corpus/$t seeds=tests/fuzz/corpus/$t
  mkdir -p "$work" "$seeds" build/fuzz/artifacts
  local extra=()
  if [ -f "tests/fuzz/$t.dict" ]; then extra+=("-dict=tests/fuzz/$t.dict"); fi
  local rc=0
  build/fuzz/tests/fuzz/"$t" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix=build/fuzz/artifacts/"$t"- "${extra[@]}" \
    "$work" "$seeds" >"$logs/$t.log" 2>&1 || rc=$?
  echo "$rc" >"$logs/$t.rc"
}

if [ ${#targets[@]} -gt 0 ]; then
  echo "=== fuzz: ${#targets[@]} targets, ${fuzz_seconds} s each, $jobs at a time ==="
  pids=()
  names=()
  for t in "${targets[@]}"; do
    run_fuzzer "$t" &
    pids+=($!)
    names+=("$t")
    if [ ${#pids[@]} -ge "$jobs" ]; then
      wait "${pids[0]}" || true
      pids=("${pids[@]:1}")
    fi
  done
  wait || true
  for t in "${names[@]}"; do
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$logs/$t.log" | tail -1)
    rc=$(cat "$logs/$t.rc" 2>/dev/null || echo missing)
    if [ "$rc" != 0 ] || [ -z "$runs" ] ||
       grep -qE "^(==[0-9]+== ?ERROR|SUMMARY: |.*fuzz check failed|.*runtime error)" "$logs/$t.log"; then
      grep -E "ERROR|SUMMARY|fuzz check failed|runtime error|Test unit written" "$logs/$t.log" | head -5
      failed "fuzz $t: exit status $rc ($logs/$t.log)"
    else
      summary+=("fuzz $t: $runs executions in ${fuzz_seconds} s, no finding")
    fi
  done
fi

# ---- 2. Compile databases for the static analysis ---------------------------
# The public headers through one translation unit each (tests/core's
# header_check), and the board support as the two cross builds compile it.
echo "=== static analysis: compile databases ==="
db_ok=1
cmake -S . -B build/rel-host -DCMAKE_BUILD_TYPE=Debug -DADRC_BUILD_SIM=OFF >"$logs/rel-host.log" 2>&1 || db_ok=0
cmake --preset m4f -B build/rel-m4f >"$logs/rel-m4f.log" 2>&1 || db_ok=0
cmake --preset m0plus -B build/rel-m0plus >"$logs/rel-m0plus.log" 2>&1 || db_ok=0
if [ $db_ok -eq 0 ]; then failed "configure for the compile databases ($logs/rel-*.log)"; fi

host_files=(build/rel-host/tests/core/header_check/*.cpp)
# src/ is compiled into the host build when it has sources.
while IFS= read -r f; do host_files+=("$f"); done < <(find src -name '*.cpp' 2>/dev/null | sort)

# Files of a compile database under a directory.
db_files() {  # <build dir> <path fragment>
  python3 - "$1" "$2" <<'EOF'
import json, sys
seen = set()
for e in json.load(open(sys.argv[1] + "/compile_commands.json")):
    if sys.argv[2] in e["file"] and e["file"] not in seen:
        seen.add(e["file"])
        print(e["file"])
EOF
}
# arm-none-eabi-g++'s own include directories, which clang-tidy does not know.
arm_includes() {  # <cpu flags>
  # shellcheck disable=SC2086  # the flags are meant to split
  echo | arm-none-eabi-g++ $1 -xc++ -E -v - 2>&1 |
    sed -n '/#include <...> search starts here:/,/End of search list./p' | grep -v search |
    sed 's/^ */--extra-arg=-isystem/'
}

# ---- 3. clang-tidy ------------------------------------------------------------
# .clang-tidy holds the checks and, for each one left out, the reason. The
# board support turns off a few more here, for bare-metal code only:
#   bugprone-reserved-identifier, cert-dcl37-c, cert-dcl51-cpp: the linker
#     script's symbols (__data_start, __stack_top) and the ARM EABI's
#     (__aeabi_atexit, __dso_handle) have reserved names by definition;
#   cppcoreguidelines-pro-type-reinterpret-cast, performance-no-int-to-ptr:
#     memory-mapped registers are integers turned into pointers;
#   cppcoreguidelines-pro-bounds-pointer-arithmetic,
#   cppcoreguidelines-pro-bounds-array-to-pointer-decay,
#   cppcoreguidelines-avoid-c-arrays: start-up code walks the linker's
#     section arrays, vector tables are C arrays placed by the linker;
#   cppcoreguidelines-avoid-non-const-global-variables: state shared with
#     interrupt handlers is global by nature;
#   bugprone-dynamic-static-initializers: reports `extern char __stack_top;`,
#     a declaration that is never initialised here.
boards_off="-bugprone-reserved-identifier,-cert-dcl37-c,-cert-dcl51-cpp,-cppcoreguidelines-pro-type-reinterpret-cast"
boards_off+=",-performance-no-int-to-ptr,-cppcoreguidelines-pro-bounds-pointer-arithmetic"
boards_off+=",-cppcoreguidelines-pro-bounds-array-to-pointer-decay,-cppcoreguidelines-avoid-c-arrays"
boards_off+=",-cppcoreguidelines-avoid-non-const-global-variables,-bugprone-dynamic-static-initializers"
tidy_log="$logs/clang-tidy.log"
: >"$tidy_log"
if [ $db_ok -eq 1 ]; then
  echo "=== clang-tidy: ${#host_files[@]} header and source units, boards/ for both cores ==="
  printf '%s\n' "${host_files[@]}" |
    xargs -P "$jobs" -n 1 clang-tidy --quiet -p build/rel-host >>"$tidy_log" 2>&1 || true
  m4f_inc=$(arm_includes "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb" | tr '\n' ' ')
  m0_inc=$(arm_includes "-mcpu=cortex-m0plus -mfloat-abi=soft -mthumb" | tr '\n' ' ')
  # shellcheck disable=SC2086  # the include arguments are meant to split
  db_files build/rel-m4f /boards/ | xargs -P "$jobs" -n 1 clang-tidy --quiet -p build/rel-m4f \
    --checks="$boards_off" --extra-arg-before=--target=arm-none-eabi $m4f_inc >>"$tidy_log" 2>&1 || true
  # shellcheck disable=SC2086
  db_files build/rel-m0plus /boards/ | xargs -P "$jobs" -n 1 clang-tidy --quiet -p build/rel-m0plus \
    --checks="$boards_off" --extra-arg-before=--target=arm-none-eabi $m0_inc >>"$tidy_log" 2>&1 || true
  findings=$(grep -E "(warning|error):" "$tidy_log" | sort -u || true)
  if [ -n "$findings" ]; then
    echo "$findings"
    failed "clang-tidy: $(echo "$findings" | wc -l) findings ($tidy_log)"
  else
    summary+=("clang-tidy: no findings")
  fi
fi

# ---- 4. cppcheck --------------------------------------------------------------
# Suppressed, with the reason:
#   missingIncludeSystem: cppcheck need not read the standard headers;
#   useStlAlgorithm: <algorithm> is not constexpr in C++17, and the design
#     functions must be (static_assert-able configurations);
#   comparePointers in boards/common/startup.cpp: the start-up loops compare
#     pointers to the linker's section start and end symbols, which are one
#     object to the linker (the standard idiom; no other way to walk them);
#   shiftTooManyBitsSigned and shiftNegativeLHS in include/adrc/fixed_point.hpp:
#     a right shift of a negative int32 or int64 is arithmetic on GCC and Clang, the supported
#     compilers, which the fixed-point code relies on and documents.
# (--file-filter and the suppressions match paths relative to the repository.)
cppcheck_log="$logs/cppcheck.log"
: >"$cppcheck_log"
if [ $db_ok -eq 1 ]; then
  echo "=== cppcheck: the same units ==="
  cc_args=("--enable=warning,style,performance,portability" --std=c++17 --inline-suppr --quiet
           --error-exitcode=1 --suppress=missingIncludeSystem --suppress=useStlAlgorithm
           "--suppress=comparePointers:boards/common/startup.cpp"
           "--suppress=shiftTooManyBitsSigned:include/adrc/fixed_point.hpp"
           "--suppress=shiftNegativeLHS:include/adrc/fixed_point.hpp"
           "--template={file}:{line}:{column}: {severity}: {message} [{id}]")
  cc_status=0
  cppcheck "${cc_args[@]}" --project=build/rel-host/compile_commands.json --file-filter='build/rel-host/tests/core/header_check/*' \
    >>"$cppcheck_log" 2>&1 || cc_status=1
  if [ -d src ] && [ -n "$(find src -name '*.cpp' 2>/dev/null)" ]; then
    cppcheck "${cc_args[@]}" --project=build/rel-host/compile_commands.json --file-filter='src/*' \
      >>"$cppcheck_log" 2>&1 || cc_status=1
  fi
  for core in m4f m0plus; do
    cppcheck "${cc_args[@]}" --project=build/rel-$core/compile_commands.json --file-filter='boards/*' \
      >>"$cppcheck_log" 2>&1 || cc_status=1
  done
  if [ $cc_status -ne 0 ] || grep -qE ": (error|warning|style|performance|portability):" "$cppcheck_log"; then
    cat "$cppcheck_log"
    failed "cppcheck ($cppcheck_log)"
  else
    summary+=("cppcheck: no findings")
  fi
fi

echo "=== extra checks: summary ($(($(date +%s) - start)) s) ==="
printf '%s\n' "${summary[@]}"
exit $status

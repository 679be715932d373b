#!/usr/bin/env bash
# Runs the figure pipeline into a scratch directory and checks that every
# data file and every figure (PNG and SVG) is there and well-formed.
# Usage: check_paper_figures.sh <paper_figures.sh> <build-dir> <out-dir>
set -euo pipefail
script=$1 build_dir=$2 out=$3
if ! /usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null; then
  echo "SKIP: /usr/bin/python3 has no matplotlib/numpy"
  exit 77
fi
rm -rf "$out"
bash "$script" "$build_dir" --out "$out" --no-build > "$out.log"
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }
for f in summary.txt metrics.csv bode_o1.csv bode_o2.csv gang_o1.csv gang_o2.csv arith_o1.csv arith_o2.csv; do
  check "data/$f" "[ -s '$out/data/$f' ]"
done
figures="o1_K_sweep o1_T_sweep o2_K_sweep o2_T_sweep o1_T_sweep_scripts o2_K_sweep_scripts o2_T_sweep_scripts
         o1_bode o2_bode o1_gang_of_seven o2_gang_of_seven o1_arithmetic o2_arithmetic"
for name in $figures; do
  png=$out/figures/$name.png svg=$out/figures/$name.svg
  check "$name.png is a PNG" "[ -s '$png' ] && [ \"\$(head -c 8 '$png' | od -An -tx1 | tr -d ' \n')\" = 89504e470d0a1a0a ]"
  check "$name.svg is an SVG" "[ -s '$svg' ] && grep -q '<svg' '$svg'"
  check "$name.png listed in the output" "grep -q '$png' '$out.log'"
done
for sweep in o1_K o1_T o2_K o2_T; do
  check "table $sweep printed" "grep -q '^$sweep: order' '$out.log'"
done
check "unstable loops marked in the o2 T table" "grep -q 'unstable (+13.4)' '$out.log'"
[ $fail = 0 ] && echo "paper figure pipeline: all $(echo $figures | wc -w) figures and data files present"
exit $fail

#!/usr/bin/env bash
# Fuzzes each target of tests/fuzz with libFuzzer (not part of CI): builds the `fuzz` preset
# (clang, ASan, UBSan), assembles the seed corpora (scripts/fuzz-corpus.sh), then runs every
# target until FUZZ_RUNS executions (default 1000000) or FUZZ_SECONDS seconds (default 60),
# whichever comes first. New inputs go to build/fuzz/corpus-work/<target>/, crashes, leaks and
# timeouts to build/fuzz/findings/<target>/. Prints one line per target: executions, time,
# crashes and coverage. Exits non-zero when any target found something.
# Usage: fuzz.sh [TARGET...]   (targets: bondgraph_reader expr_parser scene_reader stl_reader
#                               ipc_decoder; default all)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
runs=${FUZZ_RUNS:-1000000}
seconds=${FUZZ_SECONDS:-60}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(bondgraph_reader expr_parser scene_reader stl_reader ipc_decoder)
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
build=$root/build/fuzz
bash scripts/fuzz-corpus.sh "$build/corpus-seed" "$build/tests/fuzz/fuzz_ipc_seeds"

status=0
summary=()
for target in "${targets[@]}"; do
  work=$build/corpus-work/$target
  findings=$build/findings/$target
  log=$build/fuzz-$target.log
  rm -rf "$findings"
  mkdir -p "$work" "$findings"
  start=$(date +%s)
  rc=0
  # -max_len 65536: large seeds (the Robotino's STL parts) are cut, which keeps runs fast;
  # -timeout 30 s per input and -rss_limit_mb 2048: a hang or unbounded memory is a finding
  "$build/tests/fuzz/fuzz_$target" -runs="$runs" -max_total_time="$seconds" -max_len=65536 \
    -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/" \
    "$work" "$build/corpus-seed/$target" >"$log" 2>&1 || rc=$?
  took=$(($(date +%s) - start))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 || true)
  # slow-unit-* files are reports of inputs slower than 10 s (a loaded machine), not findings
  found=$(find "$findings" -type f ! -name "slow-unit-*" | wc -l)
  line="$target: ${execs:-?} executions in $took s, $found findings, $cov (exit $rc)"
  echo "fuzz.sh: $line"
  summary+=("$line")
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    echo "fuzz.sh: $target found a problem; see $log and $findings" >&2
    status=1
  fi
done
printf 'fuzz.sh: %s\n' "${summary[@]}"
exit $status

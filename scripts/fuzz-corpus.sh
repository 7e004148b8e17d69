#!/usr/bin/env bash
# Assembles the seed corpora of the fuzz targets (tests/fuzz) into OUT/<target>/: the model
# files and test fixtures of each format, the checked-in seeds and regression inputs of
# tests/fuzz/corpus/<target>/, and for the ipc decoder the messages fuzz_ipc_seeds encodes.
# The one list of where seeds come from; the ctest regression runs and scripts/fuzz.sh use it.
# Usage: fuzz-corpus.sh OUT FUZZ_IPC_SEEDS_BINARY
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: fuzz-corpus.sh OUT FUZZ_IPC_SEEDS_BINARY" >&2
  exit 2
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$1
seeds_tool=$2
rm -rf "$out"
mkdir -p "$out"

# add TARGET FIND-ARGS...: copies the matching files under the root, named by their path
add() {
  local target=$1
  shift
  mkdir -p "$out/$target"
  local paths=()
  while [ $# -gt 0 ] && [ "$1" != '(' ]; do
    [ -e "$root/$1" ] && paths+=("$1")
    shift
  done
  [ ${#paths[@]} -gt 0 ] || return 0
  (cd "$root" && find "${paths[@]}" "$@" -type f -print0) | while IFS= read -r -d '' file; do
    cp "$root/$file" "$out/$target/${file//\//__}"
  done
}

add bondgraph_reader models tests/bondgraph/data tests/apps/data tests/fuzz/corpus/bondgraph_reader \
  \( -name '*.bgm' -o -name '*.bgc' -o -path 'tests/fuzz/*' \)
add expr_parser tests/fuzz/corpus/expr_parser \( -true \)
add scene_reader models tests/scene/data tests/render/data tests/apps/data tests/fuzz/corpus/scene_reader \
  \( -name '*.xml' -o -path 'tests/fuzz/*' \)
add stl_reader models tests/scene/data tests/render/data tests/apps/data tests/fuzz/corpus/stl_reader \
  \( -name '*.stl' -o -path 'tests/fuzz/*' \)
add ipc_decoder tests/fuzz/corpus/ipc_decoder \( -true \)
"$seeds_tool" "$out/ipc_decoder" >/dev/null

for dir in "$out"/*/; do
  count=$(find "$dir" -type f | wc -l)
  if [ "$count" -eq 0 ]; then
    echo "fuzz-corpus.sh: no seeds for $(basename "$dir")" >&2
    exit 1
  fi
  echo "fuzz-corpus.sh: $(basename "$dir"): $count seeds"
done

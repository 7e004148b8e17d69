#!/usr/bin/env bash
# The Robotino's equation counts in the docs agree with `bondsim-cli info`.
# usage: robotino_docs_test.sh <bondsim-cli> <source dir> [<docs root>]
# The models are read from <source dir>; README.md, docs/robotino.md and models/robotino/README.md
# from <docs root> (the source dir by default). Exits 1 naming the file and the count that is wrong.
set -u
cli=$1
src=$2
root=${3:-$2}
status=0
fail() {
  echo "robotino_docs_test: $*" >&2
  status=1
}

# "equations: 18 differential + 102 algebraic equations" and the like from bondsim-cli info
counts() {
  local info
  info=$("$cli" info "$1") || { echo "robotino_docs_test: bondsim-cli info $1 failed" >&2; exit 1; }
  ida=$(sed -n 's/^equations: \([0-9]*\) differential + \([0-9]*\) algebraic.*/\1 \2/p' <<<"$info")
  flat=$(sed -n 's/^before elimination: \([0-9]*\) differential + \([0-9]*\) algebraic.*/\1 \2/p' <<<"$info")
  explicit=$(sed -n 's/^output-only: \([0-9]*\) explicit.*/\1/p' <<<"$info")
  quadratures=$(sed -n 's/^output-only: .*(\([0-9]*\) of them quadratures).*/\1/p' <<<"$info")
  if [[ -z $ida || -z $flat || -z $explicit || -z $quadratures ]]; then
    echo "robotino_docs_test: cannot read the counts of bondsim-cli info $1" >&2
    exit 1
  fi
}
counts "$src/models/robotino/robotino_reference.bgm"
read -r ref_n ref_m <<<"$ida"
read -r ref_fn ref_fm <<<"$flat"
counts "$src/models/robotino/robotino.bgm"
read -r n m <<<"$ida"
read -r fn fm <<<"$flat"
echo "bondsim-cli info: $n + $m (flat $fn + $fm), $explicit explicit, $quadratures quadratures;" \
  "reference $ref_n + $ref_m (flat $ref_fn + $ref_fm)"

readme=$root/README.md
robotino=$root/docs/robotino.md
models=$root/models/robotino/README.md
for f in "$readme" "$robotino" "$models"; do
  [[ -r $f ]] || fail "cannot read $f"
done
# the text of a file on one line, runs of blanks squeezed (sentences wrap)
flat_text() { tr '\n' ' ' <"$1" | tr -s ' '; }
need() {  # need <file> <text>
  flat_text "$1" | grep -qF -- "$2" || fail "$1: does not say '$2' (bondsim-cli info)"
}
need "$readme" "# $n differential + $m algebraic equations"
need "$robotino" "$fn + $fm flat"
need "$robotino" "IDA solves $n + $m"
need "$robotino" "$explicit explicit equations, $quadratures quadratures"
need "$models" "| $fn differential + $fm algebraic | $n differential + $m algebraic"
need "$models" "| $ref_fn differential + $ref_fm algebraic | $ref_n differential + $ref_m algebraic |"
need "$models" "$explicit explicit equations, $quadratures quadratures"
need "$models" "IDA solves $n states and $m algebraic unknowns"
need "$models" "**The $fn states.**"

# and no other count: every "X differential + Y algebraic" is one of the program's (or the
# paper's 28 + 206, quoted as the paper's), every "K explicit equations" the program's
allowed=" $n+$m $fn+$fm $ref_n+$ref_m $ref_fn+$ref_fm 28+206 "
for f in "$readme" "$robotino" "$models"; do
  while read -r x y; do
    [[ $allowed == *" $x+$y "* ]] || fail "$f: '$x differential + $y algebraic' is no count of bondsim-cli info"
  done < <(flat_text "$f" | grep -o '[0-9]* differential + [0-9]* algebraic' | sed 's/ differential + / /; s/ algebraic//')
  while read -r k; do
    [[ $k == "$explicit" ]] || fail "$f: '$k explicit equations', bondsim-cli info says $explicit"
  done < <(flat_text "$f" | grep -o '[0-9]* explicit equations' | sed 's/ explicit equations//')
done
exit $status

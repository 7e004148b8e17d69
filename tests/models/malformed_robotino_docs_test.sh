#!/usr/bin/env bash
# robotino_docs_test.sh refuses docs with a stale count and names the file and the count.
# usage: malformed_robotino_docs_test.sh <robotino_docs_test.sh> <bondsim-cli> <source dir>
set -u
check=$1
cli=$2
src=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkdir -p "$dir/docs" "$dir/models/robotino"
cp "$src/README.md" "$dir/README.orig.md"
cp "$src/docs/robotino.md" "$dir/docs/robotino.md"
cp "$src/models/robotino/README.md" "$dir/models/robotino/README.md"
# a stale count in the README: "102 algebraic" becomes "1102 algebraic"
sed 's/ differential + \([0-9]*\) algebraic equations (index/ differential + 1\1 algebraic equations (index/' \
  "$dir/README.orig.md" >"$dir/README.md"
if cmp -s "$dir/README.md" "$dir/README.orig.md"; then
  echo "malformed_robotino_docs_test: the README's count line was not found" >&2
  exit 1
fi
err=$(bash "$check" "$cli" "$src" "$dir" 2>&1 >/dev/null)
code=$?
if [[ $code -ne 1 ]]; then
  echo "malformed_robotino_docs_test: expected exit 1, got $code" >&2
  exit 1
fi
if ! grep -q "$dir/README.md: does not say '# .* differential + .* algebraic equations'" <<<"$err" ||
  ! grep -q "$dir/README.md: '.* differential + 1.* algebraic' is no count of bondsim-cli info" <<<"$err"; then
  echo "malformed_robotino_docs_test: the error does not name the file and the count:" >&2
  echo "$err" >&2
  exit 1
fi
echo "refused as expected: $err"

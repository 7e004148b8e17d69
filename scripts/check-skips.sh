#!/usr/bin/env bash
# Reads a ctest log and fails when a test was skipped (or did not run) that
# tests/allowed-skips.txt does not list with its reason.
#   scripts/check-skips.sh CTEST_LOG [ALLOWED_FILE]
set -euo pipefail
log=$1
allowed=${2:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/allowed-skips.txt}
# ctest's summary lists them as "  123 - name (Skipped)" or "(Not Run)" / "(Disabled)"
mapfile -t skipped < <(sed -nE 's/^[[:space:]]*[0-9]+ - (.+) \((Skipped|Not Run|Disabled)\)[[:space:]]*$/\1/p' "$log")
bad=()
for name in "${skipped[@]}"; do
  # a listed name needs a reason after it
  if ! grep -qE "^$(printf '%s' "$name" | sed 's/[][\.*^$/]/\\&/g')[[:space:]]+[^[:space:]]" "$allowed"; then
    bad+=("$name")
  fi
done
echo "check-skips: ${#skipped[@]} skipped, ${#bad[@]} not listed in $allowed"
if ((${#bad[@]} > 0)); then
  printf 'check-skips: skipped without a listed reason: %s\n' "${bad[@]}" >&2
  exit 1
fi

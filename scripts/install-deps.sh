#!/usr/bin/env bash
# Installs the Debian packages listed in scripts/packages.txt that are missing.
#   bash scripts/install-deps.sh          everything: what builds, runs and tests the programs
#   bash scripts/install-deps.sh --demo   only what builds and runs them (no line marked [test])
# Idempotent: a second run with everything present touches nothing.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
demo=0
case "${1:-}" in
  "") ;;
  --demo) demo=1 ;;
  *)
    echo "install-deps.sh: unknown option '$1' (usage: bash scripts/install-deps.sh [--demo])" >&2
    exit 2
    ;;
esac
# one package per line, optionally followed by [test]
mapfile -t wanted < <(awk -v demo="$demo" '
  /^[[:space:]]*(#|$)/ { next }
  { if (demo == 1 && $2 == "[test]") next; print $1 }' "$here/packages.txt")

missing=()
for pkg in "${wanted[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#wanted[@]} packages present"
else
  echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  # --force-unsafe-io: dpkg does not fsync every unpacked file (several minutes on a fresh
  # machine's ~800 packages); a crash mid-install means reinstalling, as with any interrupted one
  $sudo apt-get install -y -q --no-install-recommends \
    -o Dpkg::Options::=--force-unsafe-io "${missing[@]}"
fi

# the locale tests switch LC_NUMERIC to a decimal comma: generate de_DE.UTF-8 once
if ((demo == 0)) && ! locale -a 2>/dev/null | grep -qix 'de_DE\.utf-\?8'; then
  echo "install-deps: generating the de_DE.UTF-8 locale"
  if grep -qE '^#? *de_DE\.UTF-8 UTF-8' /etc/locale.gen; then
    $sudo sed -i -E 's/^# *(de_DE\.UTF-8 UTF-8)/\1/' /etc/locale.gen
  else
    echo 'de_DE.UTF-8 UTF-8' | $sudo tee -a /etc/locale.gen >/dev/null
  fi
  $sudo locale-gen
fi

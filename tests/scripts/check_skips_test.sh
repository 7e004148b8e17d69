#!/usr/bin/env bash
# scripts/check-skips.sh on ctest logs made up for the purpose: it fails on a skipped
# test unless the allowed list names it with a reason, and it names the test it refuses.
set -euo pipefail
check=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "check_skips_test: $*" >&2; exit 1; }

cat >"$dir/log" <<'LOG'
100% tests passed, 0 tests failed out of 2
The following tests did not run:
	 12 - LocaleTest.CommaLocale (Skipped)
	 40 - Render.Sphere/1 (Skipped)
LOG
printf '# comment\nLocaleTest.CommaLocale  needs de_DE\n' >"$dir/some"
printf 'LocaleTest.CommaLocale  needs de_DE\nRender.Sphere/1 no GPU here\n' >"$dir/all"
printf 'LocaleTest.CommaLocale\nRender.Sphere/1\n' >"$dir/noreason"
printf '100%% tests passed, 0 tests failed out of 2\n' >"$dir/clean"
: >"$dir/empty"

bash "$check" "$dir/clean" "$dir/empty" >"$dir/out" 2>&1 || fail "a clean log failed: $(cat "$dir/out")"
grep -q "0 skipped" "$dir/out" || fail "clean: $(cat "$dir/out")"
if bash "$check" "$dir/log" "$dir/some" >"$dir/out" 2>&1; then fail "an unlisted skip passed"; fi
grep -q "skipped without a listed reason: Render.Sphere/1" "$dir/out" || fail "$(cat "$dir/out")"
if grep -q "reason: LocaleTest" "$dir/out"; then fail "a listed skip was refused"; fi
if bash "$check" "$dir/log" "$dir/noreason" >"$dir/out" 2>&1; then fail "a skip without reason passed"; fi
bash "$check" "$dir/log" "$dir/all" >"$dir/out" 2>&1 || fail "listed skips failed: $(cat "$dir/out")"
grep -q "2 skipped, 0 not listed" "$dir/out" || fail "$(cat "$dir/out")"
echo "check_skips_test: ok"

#!/usr/bin/env bash
# Installs what is missing, builds the `ci` preset and runs every test; the
# GUI, render and e2e tests run on a private X server started by xvfb-run.
# Prints the time of each phase. Exits non-zero on any failure, and when ctest
# skipped a test that tests/allowed-skips.txt does not list with its reason.
set -euo pipefail
start=$(date +%s)
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

bash scripts/install-deps.sh
installed=$(date +%s)
echo "test.sh: set-up took $((installed - start)) s"

export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
# paths relative to the checkout, so that clones in other folders share the cache
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-5G}
cmake --preset ci
cmake --build --preset ci
built=$(date +%s)
echo "test.sh: build took $((built - installed)) s"

status=0
log=$root/build/ci/ctest-output.log
xvfb-run -a -s "-screen 0 1920x1080x24" \
  env QT_XCB_GL_INTEGRATION=xcb_glx QT_QPA_PLATFORM=xcb \
  ctest --preset ci 2>&1 | tee "$log" || status=$?
bash scripts/check-skips.sh "$log" || status=1

end=$(date +%s)
echo "test.sh: total time $((end - start)) s (set-up $((installed - start)) s," \
  "build $((built - installed)) s, tests $((end - built)) s)"
exit $status

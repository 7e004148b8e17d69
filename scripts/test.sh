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

# every test that opens a channel must remove it: compare the user's channels in /dev/shm
channels() { find /dev/shm -maxdepth 1 -name "bondsim.$(id -u).*" -printf '%f\n' 2>/dev/null | sort; }
channels_before=$(channels)

status=0
log=$root/build/ci/ctest-output.log
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
  env QT_XCB_GL_INTEGRATION=xcb_glx QT_QPA_PLATFORM=xcb \
  ctest --preset ci 2>&1 | tee "$log" || status=$?
bash scripts/check-skips.sh "$log" || status=1

left=$(comm -13 <(echo "$channels_before") <(channels) | sed '/^$/d')
if [ -n "$left" ]; then
  echo "test.sh: the suite left these channels in /dev/shm (a test did not remove them):"
  echo "$left" | sed 's/^/  /'
  status=1
fi

end=$(date +%s)
echo "test.sh: total time $((end - start)) s (set-up $((installed - start)) s," \
  "build $((built - installed)) s, tests $((end - built)) s)"
exit $status

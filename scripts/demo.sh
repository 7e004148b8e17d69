#!/usr/bin/env bash
# The BondSim demo: the FESTO Robotino follows the three-petal rose of the paper
# (`--model robotino`, the default; the video follows the robot and colours its path by the
# tracking error), or the three-joint arm of models/arm3 draws
# its quintic move (`--model arm3`).
# Installs what is missing, builds the two programs it runs (the `release`
# preset, through ccache), prints the time of each phase, starts the viewer with
# the Robotino project and the pipe open, then runs the Robotino bond-graph model
# connected to it.
#   - With a display: the viewer window is live and the run follows the wall clock.
#   - Without one: the viewer renders under xvfb-run, the run goes as fast as the
#     viewer answers, and the outputs land in the folder printed at the end
#     (default demo-output/): NAME.mp4, NAME.csv and a plot NAME_*.png.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
name=robotino
while [[ $# -gt 0 ]]; do
  case "$1" in
    --model)
      name=${2:-}
      shift 2 || { echo "demo.sh: --model needs a name (robotino or arm3)" >&2; exit 2; }
      ;;
    --help | -h)
      echo "usage: bash scripts/demo.sh [--model robotino|arm3]"
      exit 0
      ;;
    *)
      echo "demo.sh: unknown option '$1' (usage: bash scripts/demo.sh [--model robotino|arm3])" >&2
      exit 2
      ;;
  esac
done
case "$name" in
  robotino | arm3) ;;
  *)
    echo "demo.sh: no demo model '$name' (there are robotino and arm3)" >&2
    exit 2
    ;;
esac
out=${BONDSIM_DEMO_OUT:-$root/demo-output}
t_end=${BONDSIM_DEMO_T_END:-50}

# cpu=CPU seconds (user + system) of the finished child processes so far, from bash's `times`
# (run in this shell: a subshell would count only its own children)
child_cpu() {
  local f
  f=$(mktemp)
  times >"$f"
  cpu=$(awk 'NR == 2 { s = 0; for (i = 1; i <= 2; i++) { split($i, p, /[ms]/); s += p[1] * 60 + p[2] } printf "%.0f", s }' "$f")
  rm -f "$f"
}
start=$(date +%s)
bash scripts/install-deps.sh --demo
installed=$(date +%s)
echo "demo.sh: set-up took $((installed - start)) s"
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
# paths relative to the checkout, so that clones in other folders share the cache
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-5G}
cmake --preset release
# only the two programs the demo runs; scripts/test.sh builds everything
child_cpu
cpu_before=$cpu
cmake --build --preset release --target bondsim-cli bondsim3d
built=$(date +%s)
child_cpu
# on a shared machine the wall time says little: the CPU time and the load say how loaded it was
echo "demo.sh: build took $((built - installed)) s (CPU $((cpu - cpu_before)) s on $(nproc) cores," \
  "load average $(cut -d' ' -f1-3 /proc/loadavg))"
# the phase times, printed however the demo ends
trap 'end=$(date +%s); echo "demo.sh: total time $((end - start)) s (set-up $((installed - start)) s, build $((built - installed)) s, demo $((end - built)) s)"' EXIT

viewer=$root/build/release/apps/bondsim3d/bondsim3d
cli=$root/build/release/apps/bondsim-cli/bondsim-cli
channel="demo-$$"
mkdir -p "$out"
if [[ $name == robotino ]]; then
  project=$root/models/robotino/Projects/Robotino.xml
  model=$root/models/robotino/robotino.bgm
  run_args=(run "$model" --t-end "$t_end" --output-interval 0.02 --max-step 0.02 --rtol 1e-6
    --atol 1e-6 --suppress-alg --connect "$channel" --fps 20 --out "$out/robotino.csv"
    --plot "$out/robotino_path.png" --plot-xy Xref:Yref,Xc:Yc --plot-size 900x900)
  # the follow camera, low and close enough to see the wheels and rollers turn; the trace is
  # coloured by the tracking error |e| (the ipc block's trace colour channel) with a colour bar
  record_args=(--size 1280x720 --camera follow:Robotino/center --follow-distance 1.2
    --follow-elevation 6 --time-stamp --trace Robotino/center)
else
  project=$root/models/arm3/Projects/Arm3.xml
  model=$root/models/arm3/arm3.bgm
  run_args=(run "$model" --connect "$channel" --fps 20 --out "$out/arm3.csv"
    --plot "$out/arm3_tracking.png" --plot-size 1000x500
    --plot-xy time_s:tip_err,time_s:Tracking.e1,time_s:Tracking.e2,time_s:Tracking.e3)
  record_args=(--size 960x720 --time-stamp --trace Arm3/tool)
fi

if [[ -n "${DISPLAY:-}" ]]; then
  echo "demo: live, in real time; close the viewer window when you are done"
  "$viewer" "$project" --open-pipe "$channel" &
  viewer_pid=$!
  "$cli" "${run_args[@]}" --pace realtime --connect-timeout 30
  wait "$viewer_pid" || true
else
  echo "demo: no display; rendering under xvfb-run, as fast as the viewer answers"
  xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" env QT_XCB_GL_INTEGRATION=xcb_glx \
    "$viewer" --serve "$channel" --sessions 1 --record "$out/$name.mp4" --fps 20 \
    "${record_args[@]}" "$project" &
  viewer_pid=$!
  status=0
  "$cli" "${run_args[@]}" --pace fast --connect-timeout 60 || status=$?
  wait "$viewer_pid" || status=$?
  ls -l "$out"
  echo "demo: outputs in $out"
  exit $status
fi

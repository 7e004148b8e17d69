#!/usr/bin/env bash
# Takes the pictures of docs/modeller.md from the modeller itself (and, for the connected run,
# a headless viewer). Run it with a display, e.g. through cmake/run-with-display.sh, or as
# `cmake --build build/ci --target modeller-images`.
# usage: scripts/modeller-images.sh <build dir> [<output dir, default docs/images>]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
out=${2:-$root/docs/images}
mkdir -p "$out"
cd "$root"
bondsim=$build/apps/bondsim/bondsim
bondsim3d=$build/apps/bondsim3d/bondsim3d
shot() {  # shot <picture> <bondsim arguments...>
  local picture=$1
  shift
  echo "modeller-images: $picture"
  QT_QPA_PLATFORM=offscreen "$bondsim" "$@" --screenshot "$out/$picture"
}
shot modeller_top_level.png models/examples/hierarchical_vector.bgm
shot modeller_component_document.png models/examples/hierarchical_vector.bgm --open Forces --build
shot modeller_live_plot.png models/examples/rlc.bgm --build --run
shot modeller_robotino_top_level.png models/robotino/robotino.bgm --build
shot modeller_robotino_chassis.png models/robotino/robotino.bgm --open Chassis --build
shot modeller_robotino_dynamics.png models/robotino/robotino.bgm --open Chassis.Dynamics --build
shot modeller_robotino_wheel.png models/robotino/robotino.bgm --open Wheel1 --build
shot modeller_causal_strokes.png models/examples/rlc.bgm --build
shot modeller_power_flow.png models/examples/dc_motor.bgm --build --run --power-flow --size 1600x1000
shot modeller_live_parameters.png models/examples/dc_motor.bgm --build --live U --live b_L \
  --change 1:U=6 --change 1.5:b_L=0.005 --run --plot outputs --size 1600x1000
shot modeller_robotino_path.png models/robotino/robotino.bgm --build --run \
  --plot-xy Xc:Yc,Xref:Yref --plot "outputs x-y" --size 1600x1000
shot modeller_robotino_outputs.png models/robotino/robotino.bgm --build --run --plot outputs \
  --size 1600x1000
shot modeller_run_dialog.png tests/apps/data/connected_circle.bgm --dialog run-viewer
# the connected run: a headless viewer serves one session on a pipe of its own
pipe=shot$$
"$bondsim3d" --serve "$pipe" --sessions 1 --size 320x240 models/robotino/Projects/Robotino.xml &
viewer=$!
trap 'kill "$viewer" 2>/dev/null || true' EXIT
shot modeller_robotino_connected.png models/robotino/robotino.bgm --build --run --connect "$pipe" \
  --fps 20 --pace fast --plot Viewer --size 1600x1000
wait "$viewer" || true
# the probe feedback: the centre probe against the model's Xc, in realtime (one frame of delay)
"$bondsim3d" --serve "$pipe" --sessions 1 --size 320x240 models/robotino/Projects/Robotino.xml &
viewer=$!
shot modeller_probe_feedback.png models/robotino/robotino.bgm --build --run --connect "$pipe" \
  --fps 20 --pace realtime --plot "Probe feedback" --size 1600x1000
wait "$viewer" || true
trap - EXIT

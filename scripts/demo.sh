#!/bin/sh
# The demo: installs what Hamilton needs, builds the program, makes the `small` synthetic session
# (8 cameras, 240 Hz, 2 s, a walking humanoid with ~40 markers), runs the whole pipeline on it
# (calibrate, reconstruct, solve, report) and prints its accuracy against the exact truth and its
# speed; then the same session calibrated from a wand take and an L-frame instead of the board;
# then, when ../shared/data is there, Plug-in Gait on a real Vicon recording.
# Usage: sh scripts/demo.sh [SEED] [OUT_DIR]
set -eu
cd "$(dirname "$0")/.."
SEED="${1:-2}"
OUT="${2:-demo-session}"
H=./build/app/hamilton
sh scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target hamilton
rm -rf "$OUT" "$OUT-wand" "$OUT-pig"
$H synth --preset small --seed "$SEED" --out "$OUT"
$H run "$OUT"
echo
$H evaluate "$OUT"

echo
echo "== the same stage calibrated from a wand take and an L-frame"
$H synth --preset small --seed "$SEED" --calibration wand --out "$OUT-wand"
$H run "$OUT-wand"
echo
$H evaluate "$OUT-wand" | sed -n '/^calibration/,/^reconstruction/p' | sed '$d'

PIG=../shared/data/c3d/btk-pig
if [ -f "$PIG/PiG_Calibration-FlatFoot-Full.c3d" ]; then
  echo
  echo "== Plug-in Gait on a real Vicon Nexus recording ($PIG)"
  mkdir -p "$OUT-pig"
  printf '[subject]\nMarkerDiameter = 16.0\nFlatFoot = true\nHeadFlat = true\n' > "$OUT-pig/subject.toml"
  $H calibrate-subject "$PIG/PiG_Calibration-FlatFoot-Full.c3d" --model cgm1 \
    --subject "$OUT-pig/subject.toml" --out "$OUT-pig/skeleton.toml" |
    sed -n '/^computed from the static trial/,/^ignored/p'
  $H solve "$PIG/PiG_Motion-FlatFoot-Full.c3d" --skeleton "$OUT-pig/skeleton.toml" \
    --out "$OUT-pig" --method direct
fi
echo
echo "report: $OUT/results/report/index.html (open it in a browser)"

#!/bin/sh
# The demo: installs what Hamilton needs, builds the program, makes the `small` synthetic session
# (8 cameras, 240 Hz, 2 s, a walking humanoid with ~40 markers), runs the whole pipeline on it
# (calibrate, reconstruct, solve) and prints its accuracy against the exact truth and its speed.
# Usage: sh scripts/demo.sh [SEED] [OUT_DIR]
set -eu
cd "$(dirname "$0")/.."
SEED="${1:-2}"
OUT="${2:-demo-session}"
sh scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target hamilton
rm -rf "$OUT"
./build/app/hamilton synth --preset small --seed "$SEED" --out "$OUT"
./build/app/hamilton run "$OUT"
echo
./build/app/hamilton evaluate "$OUT"

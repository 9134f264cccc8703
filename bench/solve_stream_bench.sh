#!/usr/bin/env bash
# Bounded memory of `hamilton solve` (docs/streaming.md) on takes of 1, 10 and 60 minutes without
# reconstructing an hour: one minute of `small`'s rig (8 cameras x 45 markers x 240 Hz, `hamilton
# synth --long --duration 60`) is calibrated and reconstructed once, and its results/markers.trc
# repeated N times (bench/trc_repeat.py) into the session's only trajectories file. Prints the
# peak resident memory (getrusage ru_maxrss of the child), the wall and the CPU time of each solve
# (measured as in bench/stream_bench.sh). With PEER_HAMILTON (a build that solves the whole take in
# memory), its solve of the same file on the takes up to PEER_MAX_MINUTES, and whether the bytes
# of joints.csv and motion.bvh are the same.
#
#   bench/solve_stream_bench.sh [MINUTES...]        default: 1 10 60
#   HAMILTON=build/app/hamilton WORK=/tmp/solve_stream_bench PEER_HAMILTON= PEER_MAX_MINUTES=10
set -euo pipefail

HAMILTON=${HAMILTON:-build/app/hamilton}
WORK=${WORK:-/tmp/hamilton_solve_stream_bench}
PEER_HAMILTON=${PEER_HAMILTON:-}
PEER_MAX_MINUTES=${PEER_MAX_MINUTES:-10}
HERE=$(cd "$(dirname "$0")" && pwd)
MINUTES=("$@")
[ ${#MINUTES[@]} -eq 0 ] && MINUTES=(1 10 60)

# measure LABEL COMMAND...: runs COMMAND, prints LABEL, wall and CPU seconds, the child's peak RSS.
measure() { python3 "$(dirname "$0")/measure_child.py" "$@"; }

mkdir -p "$WORK"
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
source_dir="$WORK/source"
rm -rf "$source_dir"
"$HAMILTON" synth --preset small --long --duration 60 --out "$source_dir" > /dev/null
"$HAMILTON" calibrate "$source_dir" > /dev/null
"$HAMILTON" calibrate-subject "$source_dir" > /dev/null
"$HAMILTON" reconstruct "$source_dir" --threads 1 > /dev/null
for minutes in "${MINUTES[@]}"; do
  dir="$WORK/take_${minutes}min"
  rm -rf "$dir"
  mkdir -p "$dir/results"
  cp "$source_dir/skeleton.toml" "$dir/"
  python3 "$HERE/trc_repeat.py" "$source_dir/results/markers.trc" "$minutes" \
    "$dir/results/markers.trc"
  echo "  markers.trc $(du -h "$dir/results/markers.trc" | cut -f1)"
  measure "solve ${minutes} min (chunks)" "$HAMILTON" solve "$dir"
  if [ -n "$PEER_HAMILTON" ] && [ "$minutes" -le "$PEER_MAX_MINUTES" ]; then
    for f in joints.csv motion.bvh; do mv "$dir/results/$f" "$dir/results/$f.stream"; done
    measure "solve ${minutes} min (peer: whole take)" "$PEER_HAMILTON" solve "$dir"
    for f in joints.csv motion.bvh; do
      cmp -s "$dir/results/$f" "$dir/results/$f.stream" &&
        echo "  $f: the same bytes as the peer's" || echo "  $f: DIFFERS from the peer's"
    done
  fi
  [ "${KEEP:-0}" = 1 ] || rm -rf "$dir"
done
[ "${KEEP:-0}" = 1 ] || rm -rf "$source_dir"

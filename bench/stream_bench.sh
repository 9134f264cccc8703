#!/usr/bin/env bash
# Bounded memory of long takes (docs/streaming.md): synthesises `small`-rig takes of 1, 10 and 60
# minutes (8 cameras x 45 markers x 240 Hz) with `hamilton synth --long`, runs `hamilton
# reconstruct` on each (window by window: 60 s windows, 2 s overlaps), then `hamilton solve` (a
# chunk of frames at a time), and prints the peak resident memory (getrusage ru_maxrss of the
# child), the wall time and the CPU time (user + system of the child: on a shared machine the one
# that shows whether time is linear in length) of every step.
# Peers: the whole-take reconstruction (`--window` longer than the take) on the takes up to
# PEER_MAX_MINUTES; with PEER_HAMILTON (a build that solves the whole take in memory, e.g. one of
# a commit before the streaming solve), its `solve` on the same markers, and whether its
# joints.csv and motion.bvh are byte for byte those of the streaming solve.
#
#   bench/stream_bench.sh [MINUTES...]        default: 1 10 60
#   HAMILTON=build/app/hamilton WORK=/tmp/stream_bench THREADS=1 PEER_MAX_MINUTES=10
#   PEER_HAMILTON=/path/to/old/hamilton PEER_SOLVE_MAX_MINUTES=10
#
# The takes are several GB of CSV (about 3 GB for 60 min): each is deleted once measured
# (KEEP=1 keeps them). The calibration and the subject are estimated once, on the 1-minute
# session (hamilton calibrate, hamilton calibrate-subject), and copied to the longer ones: every
# session has the same seed, so the same calibration and static takes.
set -euo pipefail

HAMILTON=${HAMILTON:-build/app/hamilton}
WORK=${WORK:-/tmp/hamilton_stream_bench}
THREADS=${THREADS:-1}
PEER_MAX_MINUTES=${PEER_MAX_MINUTES:-10}
PEER_HAMILTON=${PEER_HAMILTON:-}
PEER_SOLVE_MAX_MINUTES=${PEER_SOLVE_MAX_MINUTES:-10}
MINUTES=("$@")
[ ${#MINUTES[@]} -eq 0 ] && MINUTES=(1 10 60)

# measure LABEL COMMAND...: runs COMMAND, prints LABEL, wall and CPU seconds, the child's peak RSS.
measure() { python3 "$(dirname "$0")/measure_child.py" "$@"; }

mkdir -p "$WORK"
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); threads $THREADS"
calibrated=""
for minutes in "${MINUTES[@]}"; do
  dir="$WORK/take_${minutes}min"
  rm -rf "$dir"
  measure "synth --long ${minutes} min" \
    "$HAMILTON" synth --preset small --long --duration $((minutes * 60)) --out "$dir"
  if [ -z "$calibrated" ]; then
    measure "calibrate (once)" "$HAMILTON" calibrate "$dir"
    measure "calibrate-subject (once)" "$HAMILTON" calibrate-subject "$dir"
    calibrated="$WORK/calibrated"
    mkdir -p "$calibrated"
    cp "$dir/rig.toml" "$dir/skeleton.toml" "$calibrated/"
  else
    cp "$calibrated/rig.toml" "$calibrated/skeleton.toml" "$dir/"
  fi
  echo "  capture: $(du -sh "$dir/capture" | cut -f1) of CSV, $(grep -m1 '^frames' "$dir/session.toml")"
  measure "reconstruct ${minutes} min (windows)" \
    "$HAMILTON" reconstruct "$dir" --threads "$THREADS"
  echo "  markers.c3d $(du -h "$dir/results/markers.c3d" | cut -f1)," \
       "markers.trc $(du -h "$dir/results/markers.trc" | cut -f1)"
  measure "solve ${minutes} min (chunks)" "$HAMILTON" solve "$dir"
  echo "  joints.csv $(du -h "$dir/results/joints.csv" | cut -f1)," \
       "motion.bvh $(du -h "$dir/results/motion.bvh" | cut -f1)"
  if [ -n "$PEER_HAMILTON" ] && [ "$minutes" -le "$PEER_SOLVE_MAX_MINUTES" ]; then
    for f in joints.csv motion.bvh; do mv "$dir/results/$f" "$dir/results/$f.stream"; done
    measure "solve ${minutes} min (peer: whole take)" "$PEER_HAMILTON" solve "$dir"
    for f in joints.csv motion.bvh; do
      if cmp -s "$dir/results/$f" "$dir/results/$f.stream"; then
        echo "  $f: the same bytes as the peer's"
      else
        echo "  $f: DIFFERS from the peer's"
      fi
    done
  fi
  if [ "$minutes" -le "$PEER_MAX_MINUTES" ]; then
    measure "reconstruct ${minutes} min (whole take)" \
      "$HAMILTON" reconstruct "$dir" --threads "$THREADS" --window 1e6 --overlap 0
  fi
  [ "${KEEP:-0}" = 1 ] || rm -rf "$dir"
done

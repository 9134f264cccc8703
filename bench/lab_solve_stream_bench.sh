#!/usr/bin/env bash
# Bounded memory of the lab-file solve, `hamilton solve TRIAL --skeleton ... --out DIR`
# (docs/streaming.md): Vicon's Plug-in Gait walk of ../shared/data (3.15 s, 100 Hz) is converted
# to TRC and repeated to takes of 1, 10 and 60 minutes (bench/trc_repeat.py, frames renumbered),
# the subject calibrated once from the static trial (cgm1), and each take solved (direct and ik
# by default). Prints the peak resident memory (getrusage ru_maxrss of the child), the wall and the
# CPU time of each solve (bench/measure_child.py). With PEER_HAMILTON (a build that reads the trial
# whole, e.g. main before the streaming lab-file solve), its solve of the same take up to
# PEER_MAX_MINUTES, and whether angles.csv and solved.c3d are byte for byte the same.
#
#   bench/lab_solve_stream_bench.sh [MINUTES...]        default: 1 10 60
#   HAMILTON=build/app/hamilton WORK=/tmp/lab_solve_bench METHODS="direct ik" IK_MAX_MINUTES=60
#   PEER_HAMILTON= PEER_MAX_MINUTES=10 DATA=../shared/data
set -euo pipefail

HAMILTON=${HAMILTON:-build/app/hamilton}
WORK=${WORK:-/tmp/hamilton_lab_solve_bench}
METHODS=${METHODS:-direct ik}
IK_MAX_MINUTES=${IK_MAX_MINUTES:-60}
PEER_HAMILTON=${PEER_HAMILTON:-}
PEER_MAX_MINUTES=${PEER_MAX_MINUTES:-10}
HERE=$(cd "$(dirname "$0")" && pwd)
DATA=${DATA:-$HERE/../../shared/data}
MINUTES=("$@")
[ ${#MINUTES[@]} -eq 0 ] && MINUTES=(1 10 60)

measure() { python3 "$HERE/measure_child.py" "$@"; }

mkdir -p "$WORK"
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
pig="$DATA/c3d/btk-pig"
printf '[subject]\nMarkerDiameter = 16\nFlatFoot = true\n' > "$WORK/subject.toml"
"$HAMILTON" calibrate-subject "$pig/PiG_Calibration-FlatFoot-Full.c3d" --model cgm1 \
  --subject "$WORK/subject.toml" --out "$WORK/skeleton.toml" > /dev/null
"$HAMILTON" convert "$pig/PiG_Motion-FlatFoot-Full.c3d" "$WORK/walk.trc" > /dev/null
frames=$(tail -n +6 "$WORK/walk.trc" | grep -c '[^[:space:]]')  # rows after the 5 header lines
for minutes in "${MINUTES[@]}"; do
  take="$WORK/walk_${minutes}min.trc"
  count=$(python3 -c "print(max(1, round($minutes * 60 * 100 / $frames)))")
  python3 "$HERE/trc_repeat.py" "$WORK/walk.trc" "$count" "$take"
  echo "walk x $count: $((count * frames)) frames, $(du -h "$take" | cut -f1)"
  for method in $METHODS; do
    if [ "$method" = ik ] && [ "$minutes" -gt "$IK_MAX_MINUTES" ]; then continue; fi
    out="$WORK/out_${minutes}_${method}"
    rm -rf "$out" "$out.peer"
    measure "solve ${minutes} min ${method} (chunks)" "$HAMILTON" solve "$take" \
      --skeleton "$WORK/skeleton.toml" --out "$out" --method "$method"
    if [ -n "$PEER_HAMILTON" ] && [ "$minutes" -le "$PEER_MAX_MINUTES" ]; then
      measure "solve ${minutes} min ${method} (peer: whole)" "$PEER_HAMILTON" solve "$take" \
        --skeleton "$WORK/skeleton.toml" --out "$out.peer" --method "$method"
      for f in angles.csv solved.c3d; do
        cmp -s "$out/$f" "$out.peer/$f" &&
          echo "  $f: the same bytes as the peer's" || echo "  $f: DIFFERS from the peer's"
      done
    fi
    [ "${KEEP:-0}" = 1 ] || rm -rf "$out" "$out.peer"
  done
  [ "${KEEP:-0}" = 1 ] || rm -f "$take"
done

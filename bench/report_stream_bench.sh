#!/usr/bin/env bash
# The report of long takes in bounded memory (docs/report.md, "Long takes"; issue 12): runs
# `hamilton report` on session folders that `hamilton run --no-report` has already processed
# (e.g. the 1- and 10-minute takes of `hamilton synth --preset small --long`, docs/streaming.md),
# and prints for each the peak resident memory (getrusage ru_maxrss of the child), the wall and CPU
# time and the page's size. With PEER_HAMILTON (e.g. a build before the streaming report), its
# report of the same folder is measured too, right after, and the pages' sizes compared.
#
#   bench/report_stream_bench.sh SESSION_DIR...
#   HAMILTON=build/app/hamilton PEER_HAMILTON=/path/to/old/hamilton
#   PEER_WEB=/path/to/old/report_web (the old build's report.js and report.css)
#
# Make the takes once (a few minutes of CPU for 10 minutes), e.g.:
#   hamilton synth --preset small --long --duration 600 --out take_10min
#   hamilton run take_10min --no-report
set -euo pipefail

HAMILTON=${HAMILTON:-build/app/hamilton}
PEER_HAMILTON=${PEER_HAMILTON:-}
PEER_WEB=${PEER_WEB:-}
measure() { python3 "$(dirname "$0")/measure_child.py" "$@"; }
page_mb() { stat -c %s "$1/results/report/index.html" | awk '{printf "%.1f", $1 / 1e6}'; }

echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for dir in "$@"; do
  frames=$(grep -m1 '^frames' "$dir/session.toml" || true)
  echo "$dir ($frames)"
  measure "  report" "$HAMILTON" report "$dir"
  echo "    page $(page_mb "$dir") MB"
  if [ -n "$PEER_HAMILTON" ]; then
    if [ -n "$PEER_WEB" ]; then
      HAMILTON_REPORT_WEB=$PEER_WEB measure "  report (peer)" "$PEER_HAMILTON" report "$dir"
    else
      measure "  report (peer)" "$PEER_HAMILTON" report "$dir"
    fi
    echo "    page $(page_mb "$dir") MB (peer)"
  fi
done

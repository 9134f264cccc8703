#!/bin/sh
# Builds Hamilton and runs the whole test suite; ends with ctest's summary.
set -eu
cd "$(dirname "$0")/.."
sh scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 600

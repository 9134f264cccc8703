#!/bin/sh
# Builds the libFuzzer targets (clang, ASan + UBSan, hamilton_core instrumented) and runs each one
# for SECONDS on seeds from the real files in ../shared/data. The README's fuzzing recipe; ctest runs
# it (test `fuzz_recipe`) so that it cannot rot.
#   sh scripts/fuzz.sh [SECONDS] [BUILD_DIR]      (defaults: 5, build-fuzz)
# Exit 0: every target built and ran without a finding; 77: clang or ../shared/data is absent
# (ctest reports a skip); anything else: a build failure or a finding (libFuzzer's crash-* file is
# left in the run folder and named in the output).
set -eu
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
SECONDS_EACH="${1:-5}"
BUILD="${2:-$ROOT/build-fuzz}"
DATA="$ROOT/../shared/data"
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz.sh: skipped: clang++ is not installed (scripts/install-deps.sh installs it)"; exit 77
fi
if [ ! -d "$DATA" ]; then
  echo "fuzz.sh: skipped: $DATA is absent (the seeds are the real files there)"; exit 77
fi
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DHAMILTON_BUILD_FUZZ=ON -DHAMILTON_BUILD_TESTS=OFF -DHAMILTON_BUILD_BENCH=OFF >/dev/null
cmake --build "$BUILD" -j "$(nproc)" --target c3d_fuzz trc_fuzz bvh_fuzz toml_fuzz png_fuzz

# Seeds: the real files of each format under 1 MB (libFuzzer reads the seed folder; new inputs go
# to a scratch corpus folder, never into ../shared/data).
RUN="$BUILD/fuzz-run"
rm -rf "$RUN" && mkdir -p "$RUN"
seed() {  # seed NAME PATTERN...
  name="$1"; shift
  mkdir -p "$RUN/$name-seeds" "$RUN/$name-corpus"
  for pattern in "$@"; do
    find "$DATA" -name "$pattern" -size -1024k -type f | while read -r f; do
      ln -sf "$f" "$RUN/$name-seeds/$(echo "$f" | sed 's#[/ ]#_#g')"
    done
  done
}
seed c3d '*.c3d'
seed trc '*.trc'
seed bvh '*.bvh'
seed toml '*.toml'
# PNG: no PNG among the real files; two small committed seeds (a mode byte, then the file).
mkdir -p "$RUN/png-seeds" "$RUN/png-corpus"
cp "$ROOT"/tests/data/png/*.bin "$RUN/png-seeds/"
for name in c3d trc bvh toml png; do
  echo "fuzz.sh: ${name}_fuzz for ${SECONDS_EACH} s on $(ls "$RUN/$name-seeds" | wc -l) seeds"
  (cd "$RUN" && "$BUILD/fuzz/${name}_fuzz" -max_total_time="$SECONDS_EACH" -rss_limit_mb=4096 \
     -print_final_stats=1 "$RUN/$name-corpus" "$RUN/$name-seeds" > "$RUN/$name.log" 2>&1) || {
    echo "fuzz.sh: ${name}_fuzz found a problem:"; tail -n 40 "$RUN/$name.log"; exit 1; }
  grep -E "^stat::number_of_executed_units" "$RUN/$name.log" | sed "s/^stat::number_of_executed_units:/fuzz.sh: ${name}_fuzz runs:/"
done
echo "fuzz.sh: every fuzz target ran ${SECONDS_EACH} s without a finding"

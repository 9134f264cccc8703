#!/bin/sh
# Installs the Debian 12 packages Hamilton builds and tests with. Run as root (or with sudo available).
set -eu
PACKAGES="ca-certificates cmake ninja-build g++ make pkg-config ccache
  libeigen3-dev libopencv-dev libopencv-contrib-dev libceres-dev libapriltag-dev libflann-dev
  clang libclang-rt-14-dev slurm-wlm munge
  libgtest-dev libbenchmark-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  libdeflate-dev libavformat-dev libavcodec-dev libavutil-dev libspng-dev
  nodejs chromium fonts-dejavu-core"
# libdeflate and FFmpeg's libraries decode capture frames (core/io/grey_png.h, grey_video.h);
# libspng only for bench/decode_bench's comparison row.
# nodejs and npm build the HTML report's JavaScript (npm ci in report/web, from the build);
# chromium runs the report's browser test headless. A Node.js from elsewhere that brings its own
# npm is kept: Debian's npm is added only when there is no npm at all.
command -v npm >/dev/null 2>&1 || PACKAGES="$PACKAGES npm"
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "Installing:$missing"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null

#!/usr/bin/env bash
# Installs every Debian package dfslam needs (all modules, present and planned), then configures
# and builds in Release. Idempotent: packages already installed are skipped, and the build is
# incremental, so a second run with nothing changed takes seconds.
#
#   scripts/setup.sh [BUILD_DIR] [CMAKE_BUILD_TYPE] [extra cmake args...]
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-"$here/build"}
build_type=${2:-Release}
shift $(( $# > 2 ? 2 : $# )) || true

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev            # small fixed-size math
  libopencv-dev            # images, remap, features (BRISK), video
  libtorch-dev             # the depth network (src/net)
  libembree-dev            # ray casting for the synthetic generator (src/synth)
  libtinyobjloader-dev     # OBJ/MTL furniture models (src/synth/furniture_catalog.h)
  libminizip-dev           # reads Sweet Home 3D's .sh3f zip catalogues (src/synth/zip_archive.h)
  sweethome3d-furniture    # ~800 textured furniture models (CC-0 / CC-BY data, used when installed)
  python3-matplotlib       # scripts/plot_training.py: the learning curve of long trainings
  libsuitesparse-dev       # sparse Cholesky for the back end (src/graph)
  libceres-dev             # independent reference solver in the back end's tests
  libyaml-cpp-dev          # configuration and calibration files
  libcli11-dev             # command line
  libspdlog-dev            # logging
  nlohmann-json3-dev       # --json output
  libcpp-httplib-dev       # `dfslam view`: the viewer's HTTP server (src/viz)
  chromium                 # headless browser test of the report page (tests/viz, playwright-core)
  libgtest-dev libgmock-dev
  libbenchmark-dev
  clang libclang-rt-14-dev # libFuzzer targets and sanitizers
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# three.js for the report page (src/viz), pinned by web/package-lock.json, installed into the build
# tree. Without npm the report is still written, with a notice that the 3-D view is unavailable.
if ! command -v npm >/dev/null 2>&1; then
  echo "setup: installing npm (Debian) for the report's three.js"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  { "${sudo_cmd[@]}" apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends npm; } ||
    echo "setup: warning: npm could not be installed; reports will have no 3-D view"
fi
web_dir="$build_dir/web"
if command -v npm >/dev/null 2>&1; then
  if ! cmp -s "$here/web/package-lock.json" "$web_dir/package-lock.json" ||
     [ ! -f "$web_dir/node_modules/three/build/three.min.js" ]; then
    mkdir -p "$web_dir"
    cp "$here/web/package.json" "$here/web/package-lock.json" "$web_dir/"
    (cd "$web_dir" && npm ci --no-audit --no-fund) ||
      echo "setup: warning: npm ci failed in $web_dir; reports will have no 3-D view"
  fi
else
  echo "setup: warning: npm not found; reports will have no 3-D view"
fi

if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "$@"
fi
cmake --build "$build_dir" --parallel "${DFSLAM_JOBS:-$(nproc)}"

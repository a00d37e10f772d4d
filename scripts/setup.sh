#!/usr/bin/env bash
# Installs the Debian 12 packages slipstream builds with, and the npm packages of web/ (uPlot,
# bundled into each race report; the readers the tests use). With --with-browser also Chromium,
# for the report's browser test. Idempotent: it runs `apt-get update` at most once, installs only
# the packages that are missing and reinstalls web/node_modules only when web/package-lock.json
# changed, so a second run on a set-up machine does nothing and needs no network.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make git
  clang-format          # tests/format_test.sh
  libcli11-dev          # command line
  libfmt-dev            # formatting of tables and messages
  nlohmann-json3-dev    # --json output
  libpugixml-dev        # Lanelet2 OSM maps
  libgeographiclib-dev  # lat/lon -> UTM for Lanelet2 maps
  libnanoflann-dev      # k-d tree for cold Frenet projection
  libeigen3-dev         # sparse solve of the smoothing spline
  libyaml-cpp-dev       # scenario and vehicle files
  libembree-dev         # LiDAR ray casting
  libgtest-dev libgmock-dev
  libbenchmark-dev      # `slipstream bench`
  libzstd-dev liblz4-dev zlib1g-dev pkg-config  # MCAP chunk compression and CRC-32
  libsqlite3-dev sqlite3            # `slipstream sweep` results (the CLI for its test)
  libopenmpi-dev openmpi-bin        # `mpirun -np K slipstream sweep`
  python3 python3-dev pybind11-dev python3-numpy  # python/: `import slipstream`
  libfastrtps-dev libfastcdr-dev    # dds/: `race --ros2` (Fast-DDS 2.9)
  cyclonedds-dev cyclonedds-tools   # tests/dds: an independent DDS (Cyclone, idlc) as the peer
)
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)  # web/: uPlot for the report, the log and report tests
fi
if [ "${1:-}" = "--with-browser" ]; then
  packages+=(chromium)  # headless, for web/test/report_test.mjs
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
else
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# web/node_modules, exactly as web/package-lock.json pins it.
stamp=web/node_modules/.slipstream-package-lock.json
if cmp -s web/package-lock.json "$stamp"; then
  echo "setup: web/node_modules up to date"
else
  echo "setup: npm ci --prefix web"
  npm ci --prefix web --no-audit --no-fund --loglevel=error
  cp web/package-lock.json "$stamp"
fi

#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs every test: the README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --with-browser
cmake -S . -B build
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2

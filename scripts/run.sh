#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the main job: the paper's experiments
# with the built-in robot; the report is written to out/ (out/index.html, out/report.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target orbitank_cli
./build/apps/orbitank run --out out "$@"

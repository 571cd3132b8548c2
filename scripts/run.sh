#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the main job: the paper's experiments
# with the built-in robot, and a reduced version of the built-in campaigns robustness_mc and
# tank_mc (out/campaigns/*; the full ones: build/apps/orbitank campaign robustness_mc); the
# report is written to out/ (out/index.html, out/report.md, linking the campaign pages).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target orbitank_cli
# Reduced campaigns first (the report links their pages): 8 and 2 x 4 runs, one worst run
# kept per metric, each started over. 8 runs cannot demonstrate robustness_mc's requirement
# (99 % success at 90 % confidence takes 230 runs without a failure): its exit code 2 says so
# ("NOT MET" in its summary) and does not stop the job; any other failure does.
./build/apps/orbitank campaign robustness_mc --runs 8 --worst 1 --restart -q \
  -o out/campaigns/robustness_mc || [[ $? == 2 ]]
./build/apps/orbitank campaign tank_mc --runs 2 --worst 1 --restart -q -o out/campaigns/tank_mc
./build/apps/orbitank run --out out "$@"

#!/usr/bin/env bash
# ctest driver of the replay page test: runs every built-in scenario into a temporary report,
# then drives headless Chromium over its replay pages (replay_pages_test.mjs).
#   run_replay_test.sh ORBITANK_CLI SOURCE_DIR BUNDLE_DIR HAVE_WEB_TARGET [SHOT_DIR]
# Exits 77 (ctest: skipped) where node, chromium or the npm packages are missing (and so the
# bundle could not be built); a missing bundle where CMake set up its target is a failure.
set -euo pipefail
cli=$1 src=$2 bundle=$3 have_web=$4 shots=${5:-}
skip() { echo "SKIPPED: $*"; exit 77; }
command -v node >/dev/null || skip "node not found (bash scripts/install_deps.sh installs it)"
chromium=${CHROMIUM:-$(command -v chromium || true)}
[[ -x $chromium ]] || skip "chromium not found (bash scripts/install_deps.sh installs it)"
[[ -f $src/web/node_modules/puppeteer-core/package.json ]] ||
  skip "web/node_modules missing (bash scripts/install_deps.sh runs npm ci)"
if [[ ! -f $bundle/orbitank_replay.js ]]; then
  [[ $have_web == ON ]] && { echo "FAILED: the replay bundle target exists but $bundle is empty"; exit 1; }
  skip "replay bundle not built ($bundle): configure again after installing the npm packages"
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rc=0
ORBITANK_REPLAY_ASSETS=$bundle "$cli" run --quiet --no-plots -o "$tmp/out" >"$tmp/run.log" 2>&1 || rc=$?
if ((rc != 0 && rc != 2)); then  # 2: a threshold missed, the pages are written all the same
  cat "$tmp/run.log"
  echo "orbitank run failed ($rc)"
  exit 1
fi
[[ -z $shots ]] || mkdir -p "$shots"
ORBITANK_WEB_DIR=$src/web node "$src/tests/replay/replay_pages_test.mjs" "$tmp/out" "$chromium" $shots

#!/usr/bin/env bash
# ctest driver of the replay page test: runs every built-in scenario into a temporary report,
# then drives headless Chromium over its replay pages (replay_pages_test.mjs); then the same for
# a robot without visual geometry.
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
  if [[ $have_web == ON ]]; then
    echo "FAILED: the replay bundle target exists but $bundle is empty"
    exit 1
  fi
  skip "replay bundle not built ($bundle): configure again after installing the npm packages"
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rc=0
export ORBITANK_REPLAY_ASSETS=$bundle
"$cli" run --quiet --no-plots -o "$tmp/out" >"$tmp/run.log" 2>&1 || rc=$?
if ((rc != 0 && rc != 2)); then  # 2: a threshold missed, the pages are written all the same
  cat "$tmp/run.log"
  echo "orbitank run failed ($rc)"
  exit 1
fi
[[ -z $shots ]] || mkdir -p "$shots"
export ORBITANK_WEB_DIR=$src/web
node "$src/tests/replay/replay_pages_test.mjs" "$tmp/out" "$chromium" $shots

# One run logged at every control tick: the replay page interpolates between its samples, and
# the CSV has rows in between to check that against (the default 100 Hz log has none).
"$cli" run point_to_point/impedance --quiet --no-plots --full-log -o "$tmp/full" \
  >"$tmp/full.log" 2>&1 || { cat "$tmp/full.log"; echo "orbitank run --full-log failed"; exit 1; }
ORBITANK_EXPECT_INTERPOLATION=1 node "$src/tests/replay/replay_pages_test.mjs" "$tmp/full" \
  "$chromium"

# The built-in robot without its visual geometry, one link with a mesh (which a file:// page
# cannot load): every link must be drawn as capsules, the TCP still in place.
mkdir -p "$tmp/bare"
mesh='<visual><geometry><mesh filename="link_7.stl"/></geometry></visual>'
sed '/<visual>/,/<\/visual>/d' "$src/models/caesar_like.urdf" |
  sed "s|<link name=\"iiwa_link_7\">|&$mesh|" >"$tmp/bare/bare.urdf"
cp "$src/models/caesar_like.yaml" "$tmp/bare/"
printf 'name: bare_robot\nduration: 1.0\ntrajectory:\n  kind: hold\nmodel:\n  urdf: bare.urdf\n  yaml: caesar_like.yaml\n' \
  >"$tmp/bare/bare.yaml"
if ! "$cli" run --quiet --no-plots -o "$tmp/bare_out" "$tmp/bare/bare.yaml" \
  >"$tmp/bare.log" 2>&1; then
  cat "$tmp/bare.log"
  echo "orbitank run of the bare robot failed"
  exit 1
fi
ORBITANK_EXPECT_FALLBACK=1 node "$src/tests/replay/replay_pages_test.mjs" "$tmp/bare_out" \
  "$chromium"

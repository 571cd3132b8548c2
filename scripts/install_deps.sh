#!/usr/bin/env bash
# Installs orbitank's build and run dependencies from Debian 12 packages (needs root), and the
# replay page's npm packages (web/package-lock.json) into web/node_modules.
set -euo pipefail
cd "$(dirname "$0")/.."
pkgs=(build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev liburdfdom-dev libcli11-dev
      libgtest-dev libbenchmark-dev libmujoco-dev libqhull-dev gnuplot-nox pngquant chromium
      python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
      libopenmpi-dev openmpi-bin)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# node and npm: any installed ones will do (e.g. a nodejs package that bundles npm).
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# The replay page's packages (three, urdf-loader, uplot, esbuild, puppeteer-core), exactly as
# locked; puppeteer drives Debian's chromium, so it downloads no browser of its own.
if ! cmp -s web/package-lock.json web/node_modules/.orbitank-installed-lock 2>/dev/null; then
  echo "installing the npm packages of web/"
  (cd web && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error &&
     cp package-lock.json node_modules/.orbitank-installed-lock)
fi

#!/usr/bin/env bash
# Installs orbitank's build and run dependencies from Debian 12 packages (needs root).
set -euo pipefail
pkgs=(build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev liburdfdom-dev libcli11-dev
      libgtest-dev libbenchmark-dev libmujoco-dev libqhull-dev gnuplot-nox)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

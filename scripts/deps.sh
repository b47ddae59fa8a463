#!/usr/bin/env bash
# Installs the Debian 12 packages isect needs, only those that are missing (run as root).
set -euo pipefail
pkgs=(cmake ninja-build g++ pkg-config libglm-dev libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev catch2
      libopenimageio-dev openimageio-tools libtbb-dev libembree-dev libbenchmark-dev clang libclang-rt-14-dev
      fonts-dejavu-core libcli11-dev libfmt-dev libtomlplusplus-dev nlohmann-json3-dev libtinyobjloader-dev
      gnuplot-nox parallel python3 libcmark-gfm-dev libcmark-gfm-extensions-dev chromium)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "isect: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

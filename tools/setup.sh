#!/usr/bin/env bash
# Installs what ifem needs (Debian packages, only those missing), then
# configures and builds ifem in build/ (Release). Safe to run again: it only
# does what is not yet done.
set -euo pipefail
cd "$(dirname "$0")/.."

# libopenblas0-serial replaces Debian's reference BLAS (the alternative
# libblas.so.3): MUMPS's multifrontal factorization lives on BLAS-3 and is
# ~10x faster with it (FSI1 with the implicit coupling). Serial, because the
# ranks already use the cores.
# python3-matplotlib and python3-vtk9: the plots and pictures of tools/.
packages=(build-essential cmake libdeal.ii-dev libeigen3-dev numdiff
          openmpi-bin ccache python3 libopenblas0-serial
          python3-matplotlib python3-vtk9)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" \
    || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 \
  || { cat build.log; exit 1; }
cmake --build build -j "$jobs" >> build.log 2>&1 \
  || { tail -n 60 build.log; exit 1; }
echo "setup: build/ifem is ready (build log in build.log)"

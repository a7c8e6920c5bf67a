#!/usr/bin/env bash
# Installs the Debian 12 packages saphari builds and tests with, only those missing.
# Runs as root or through sudo; does nothing when everything is already installed.
# Usage: scripts/install-deps.sh [--fuzz]      (--fuzz: also clang and its libFuzzer runtime, for scripts/fuzz.sh)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format
  libcli11-dev libfmt-dev libmimalloc-dev libtomlplusplus-dev libeigen3-dev nlohmann-json3-dev
  swi-prolog-core swi-prolog-core-packages
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  man-db groff-base
)
if [ "${1:-}" = "--fuzz" ]; then packages+=(clang libclang-rt-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs what the fuzz targets need beyond scripts/setup.sh: clang-14 and
# its compiler-rt (libFuzzer, ASan, UBSan), from Debian 12 packages. Only
# the `fuzz` preset uses them; the main build and the `asan` preset use g++.
# Idempotent, like setup.sh.
set -euo pipefail

packages=(clang-14 libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-fuzz: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup-fuzz: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the tools bench/compare_tools.sh compares pathcast with (Debian 12
# packages; not needed to build or test pathcast, so not in scripts/setup.sh).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends povray blender python3

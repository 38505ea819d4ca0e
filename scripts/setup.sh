#!/usr/bin/env bash
# Installs what building and running pathcast need, from Debian 12 packages
# (docs/architecture.md#dependencies). Idempotent: packages already present
# are left alone, and apt is only called when something is missing.
# What only the tests need (Slurm, munge, clang-format) comes from
# scripts/setup-tests.sh, which runs this script first.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libembree-dev libtbb-dev
  libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev libdeflate-dev
  libglm-dev libyaml-cpp-dev libassimp-dev libfreetype-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev help2man
  ffmpeg fonts-dejavu-core glmark2-data
)

exec bash "$(dirname "$0")/install-packages.sh" setup "${packages[@]}"

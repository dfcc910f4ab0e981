#!/usr/bin/env bash
# Installs the Debian 12 packages skillscope builds with (run as root, or with sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends \
  build-essential cmake ninja-build pkg-config git ca-certificates \
  libprotobuf-dev protobuf-compiler \
  zlib1g-dev libisal-dev isal gzip \
  libeigen3-dev libcli11-dev nlohmann-json3-dev \
  libsqlite3-dev libxxhash-dev libbox2d-dev libasio-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  qt6-base-dev qt6-svg-dev qt6-charts-dev libqt6opengl6-dev libgl-dev fonts-dejavu-core \
  clang-14 clang-format libfuzzer-14-dev libclang-rt-14-dev ccache \
  chromium help2man
# Only to retrain the observed-skill model (scripts/train-skill-model.py, run with
# /usr/bin/python3): `install-deps.sh --train`. The build and CI do not need it.
if [ "${1:-}" = "--train" ]; then
  $SUDO apt-get install -y -q --no-install-recommends python3-sklearn
fi

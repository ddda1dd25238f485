#!/usr/bin/env bash
# Installs sidestep's build dependencies from Debian 12 packages. Idempotent: when every
# package is already installed it does nothing (no apt-get update, no network).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libbox2d-dev libeigen3-dev libosmesa6-dev catch2 libcli11-dev
  libyaml-cpp-dev nlohmann-json3-dev libpng-dev libbenchmark-dev
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

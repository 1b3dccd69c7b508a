#!/usr/bin/env bash
# Installs the Debian packages domain-infer builds with (the list in DESIGN.md).
# Idempotent: packages already installed are skipped, and nothing is fetched when all are present.
set -euo pipefail

packages=(
  g++ cmake ninja-build make pkg-config clang libclang-rt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev liburdfdom-dev libconsole-bridge-dev liborocos-kdl-dev libfcl-dev libompl-dev libtorch-dev
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libtbb-dev libcairo2-dev libfontconfig-dev
  librapidcheck-dev libopenmpi-dev openmpi-bin chromium fonts-dejavu-core
  pybind11-dev python3-dev python3-numpy python3-pytest
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

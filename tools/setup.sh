#!/usr/bin/env bash
# Installs what cfq needs from Debian's packages, when it is missing. Idempotent and quick when all is in place.
set -euo pipefail

packages=(build-essential cmake pkg-config libbox2d-dev libeigen3-dev libyaml-cpp-dev catch2 libcli11-dev
          nlohmann-json3-dev libbenchmark-dev python3 python3-matplotlib time libstb-dev
          pybind11-dev python3-dev python3-numpy python3-pytest libopenmpi-dev openmpi-bin
          chromium ffmpeg)

# The tests against the real Gymnasium and Stable-Baselines3 run where their sources are beside the clone
# (../shared/ext, tests/CMakeLists.txt): SB3 needs torch, cloudpickle and pandas then, and only then.
root="$(cd "$(dirname "$0")/.." && pwd)"
compgen -G "$root/../shared/ext/stable-baselines3-*.tar.gz" >/dev/null \
  && packages+=(python3-torch python3-cloudpickle python3-pandas)

# The fuzzing toolchain, only when asked (tools/dev/fuzz.sh; CI asks): CFQ_FUZZ=1 bash tools/setup.sh
[ "${CFQ_FUZZ:-0}" = 1 ] && packages+=(clang-14 libfuzzer-14-dev libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "cfq setup: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

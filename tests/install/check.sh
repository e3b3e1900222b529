#!/usr/bin/env bash
# check.sh BUILD_DIR SOURCE_DIR: installs cfq from BUILD_DIR into a temporary prefix, builds a consumer project with
# find_package(cfq) against it, and runs it on the shipped house.
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$source/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" > /dev/null
cmake --build "$work/consumer" > /dev/null
"$work/consumer/consumer" "$source/scenarios/house/base.yaml"

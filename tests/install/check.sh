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
# The MPI component, when this build has it: found, linked, and run as one rank.
if [ -e "$work/prefix/lib/cmake/cfq/cfqMpiTargets.cmake" ] || ls "$work"/prefix/lib*/cmake/cfq/cfqMpiTargets.cmake > /dev/null 2>&1; then
  [ -x "$work/consumer/consumer_mpi" ] || { echo "cfq::mpi is installed but the consumer did not find it"; exit 1; }
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "$work/consumer/consumer_mpi"
else
  [ ! -e "$work/prefix/include/cfq/experiment/distributed.hpp" ] || { echo "distributed.hpp installed without cfq::mpi"; exit 1; }
fi
# The Python package, where cmake --install put it for Debian's python3 (when the module was built).
if [ -n "${CFQ_PYTHON_INSTALL_DIR:-}" ]; then
  PYTHONPATH="$work/prefix/$CFQ_PYTHON_INSTALL_DIR" /usr/bin/python3 -c "
import cfq
env = cfq.make_env('$source/scenarios/house/base.yaml')
obs, info = env.reset(seed=0)
import pathlib, cfq.registration
assert (cfq.registration.scenarios_dir() / 'house.yaml').is_file(), cfq.registration.scenarios_dir()
assert str(cfq.registration.scenarios_dir()).startswith('$work/prefix/'), cfq.registration.scenarios_dir()
print('installed python module: cfq.make_env ok, observation', obs.shape, '; scenarios in the prefix')"
fi

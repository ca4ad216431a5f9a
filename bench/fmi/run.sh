#!/usr/bin/env bash
# FMU benchmark: the impact pendulum exported with `bondsim export fmu` and driven by
# FMPy at 1 ms steps, against `bondsim run` (fmu_vs_cli.py says what is timed).
#   bench/fmi/run.sh [--reps N]        (needs build/python: .ci/install-python)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD:-$root/build/release}
reps=5
[ "${1:-}" = "--reps" ] && reps=$2
cmake --build "$build" -j "${BONDSIM_JOBS:-2}" --target bondsim bondsim_fmu >&2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "# bondsim FMU benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m)"
"$root/build/python/bin/python" "$root/bench/fmi/fmu_vs_cli.py" "$build/bondsim/cli/bondsim" "$work" "$reps"

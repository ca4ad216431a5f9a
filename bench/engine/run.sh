#!/usr/bin/env bash
# Engine benchmark: builds the optimised tree (build/release unless BUILD is given) and
# runs bondsim-engine-bench; the tables it prints are the ones in docs/solver.md.
#   bench/engine/run.sh [extra bondsim-engine-bench options, e.g. --reps 11]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD:-$root/build/release}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "${BONDSIM_JOBS:-2}" --target bondsim-engine-bench bondsim >/dev/null
echo "# bondsim engine benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m)"
"$build/bench/engine/bondsim-engine-bench" "$@"
# The whole program on the bouncing mass, CSV included (1501 rows):
csv=$(mktemp --suffix=.csv)
echo
echo "## bondsim run (CLI, CSV written) on tests/engine/models/bouncing_mass.bgm"
"$build/bondsim/cli/bondsim" run "$root/tests/engine/models/bouncing_mass.bgm" --out "$csv" --stats | grep -E "wall|steps"
rm -f "$csv"

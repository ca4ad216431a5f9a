#!/usr/bin/env bash
# Multibody benchmark: builds the optimised tree (build/release unless BUILD is given),
# runs bondsim-multibody-bench (medians of in-process runs next to a baseline), then the
# whole `bondsim run` program with its CSV on both models (median of REPS runs).
#   bench/multibody/run.sh [--reps N]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD:-$root/build/release}
reps=7
if [ "${1:-}" = "--reps" ]; then reps=$2; fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "${BONDSIM_JOBS:-2}" --target bondsim-multibody-bench bondsim >/dev/null
echo "# bondsim multibody benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m), load $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bench/multibody/bondsim-multibody-bench" --reps "$reps"
echo
echo "## bondsim run (the program: load, analyse, integrate, CSV written), median of $reps"
csv=$(mktemp --suffix=.csv)
trap 'rm -f "$csv"' EXIT
for model in abb_irb1600 impact_pendulum; do
  walls=()
  for ((i = 0; i < reps; i++)); do
    start=$(date +%s.%N)
    "$build/bondsim/cli/bondsim" run "$root/models/$model" --out "$csv" --stats >"$csv.stats" 2>/dev/null
    end=$(date +%s.%N)
    walls+=("$(echo "$end - $start" | bc -l)")
  done
  median=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}')
  printf '%s: median %.4f s for the whole process (%s rows)\n' "$model" "$median" "$(($(wc -l <"$csv") - 1))"
  grep -E "^(unknowns|steps|events|wall)" "$csv.stats" | sed 's/^/    /' || true
done
rm -f "$csv.stats"

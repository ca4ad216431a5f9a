#!/usr/bin/env bash
# The showcase (the IRB 1600 pushing a box, models/abb_irb1600_push.bgm) as whole
# processes, medians of REPS rounds interleaved (a change in the machine's load hits
# every row).  0.8 s of simulated time, the model's rows (every 0.977 ms).
#   bench/contact/showcase.sh [BUILD_DIR] [--reps N]   (BUILD_DIR default build/release)
# Rows:
#   dynamics alone        bondsim run models/abb_irb1600_push --without-contacts: the same
#                         equations with no visualizer, no exchange, no contact force
#                         (the baseline)
#   co-simulation         --with-visual scripts/abb_irb1600_push.scn --klu-pivots every:
#                         the three pairs queried at each of the 801 exchanges and at
#                         every event
#   main job's run        the same with the 80 frames .ci/main-job contact renders
# Target (issue: the showcase main job <= 15 s wall); the main job adds its plot and MP4.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$root/bench/whole_commands.sh"
bench_args "$@"
bench_build bondsim bondsim-visual
bondsim=$build/bondsim/cli/bondsim
export BONDSIM_VISUAL=$build/visual/cli/bondsim-visual
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

names=("dynamics alone" "co-simulation" "main job's run")
declare -A times
now() { date +%s.%N; }
timed() {  # timed INDEX COMMAND...: runs it, adds its wall time to row INDEX
  local i=$1 start end
  shift
  start=$(now)
  "$@" >"$work/out.txt" 2>"$work/err.txt" || { echo "bench: failed: $*" >&2; cat "$work/err.txt" >&2; exit 1; }
  end=$(now)
  times[$i]+="$(echo "$end - $start" | bc -l) "
}

model=$root/models/abb_irb1600_push
script=$root/scripts/abb_irb1600_push.scn
for ((r = 1; r <= reps; r++)); do
  echo "round $r/$reps" >&2
  timed 0 "$bondsim" run "$model" --without-contacts --out "$work/alone.csv"
  timed 1 "$bondsim" run "$model" --with-visual "$script" --klu-pivots every --out "$work/cosim.csv"
  rm -rf "$work/frames"
  timed 2 "$bondsim" run "$model" --with-visual "$script" --klu-pivots every --out "$work/job.csv" \
    --frames "$work/frames" --fps 100 --visual-option=--azimuth=15 --visual-option=--elevation=35 \
    --visual-option=--distance=3400 --visual-option=--target=350,950,150
done
[ "$(tail -n 1 "$work/cosim.csv" | cut -d, -f1)" = "0.8" ] || { echo "bench: the co-simulation did not reach 0.8 s" >&2; exit 1; }
[ "$(ls "$work/frames" | wc -l)" -eq 80 ] || { echo "bench: the main job's run did not leave 80 frames" >&2; exit 1; }

median() { printf '%s\n' $1 | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
spread() { printf '%s\n' $1 | sort -g | awk 'NR==1{lo=$1} {hi=$1} END {printf "%.3f..%.3f", lo, hi}'; }
alone=$(median "${times[0]}")
echo "# bondsim showcase benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# 0.8 s simulated; median of $reps rounds, wall time of the whole command; ratio against the dynamics alone"
printf '%-22s %9s %14s %9s\n' "configuration" "median_s" "min..max_s" "ratio"
for i in 0 1 2; do
  m=$(median "${times[$i]}")
  printf '%-22s %9.3f %14s %9.2f\n' "${names[$i]}" "$m" "$(spread "${times[$i]}")" "$(echo "$m / $alone" | bc -l)"
done
echo "# target: the showcase main job <= 15 s (its run is the last row)"

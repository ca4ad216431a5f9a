#!/usr/bin/env bash
# The contact pendulum's co-simulation against the plane model alone: whole processes,
# as a user runs them, medians of REPS rounds interleaved (a change in the machine's load
# hits every row).  1 s of simulated time, rows and exchanges every 1 ms.
#   bench/contact/pendulum_cosim.sh [BUILD_DIR] [--reps N]   (BUILD_DIR default build/release)
# Rows:
#   plane model alone     bondsim run models/impact_pendulum --set contact_offset=0.01084:
#                         the PlaneContact on the rim point, no IPC (the baseline)
#   geometry contact      bondsim run models/impact_pendulum_contact --with-visual
#                         scripts/impact_pendulum_v1_contact.scn: the contact pair Tip
#                         queried at each of the 1001 exchanges and at every event
#   falling box           bondsim run models/examples/falling_box --with-visual ...: the
#                         manifold of up to four points, an exchange every 0.05 ms
#   falling box, corners  tests/cosim/models/falling_box_corners.bgm alone (its baseline)
# Target (docs/contact.md): the contact pendulum's 1 s co-simulation <= 0.5 s wall.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$root/bench/whole_commands.sh"
bench_args "$@"
bench_build bondsim bondsim-visual
bondsim=$build/bondsim/cli/bondsim
export BONDSIM_VISUAL=$build/visual/cli/bondsim-visual
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

names=("plane model alone" "geometry contact" "falling box" "falling box, corners")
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

for ((r = 1; r <= reps; r++)); do
  echo "round $r/$reps" >&2
  timed 0 "$bondsim" run "$root/models/impact_pendulum" --set contact_offset=0.01084 --out "$work/plane.csv"
  timed 1 "$bondsim" run "$root/models/impact_pendulum_contact" --with-visual \
    "$root/scripts/impact_pendulum_v1_contact.scn" --out "$work/contact.csv"
  timed 2 "$bondsim" run "$root/models/examples/falling_box" --with-visual \
    "$root/models/examples/falling_box.scn" --out "$work/box.csv"
  timed 3 "$bondsim" run "$root/tests/cosim/models/falling_box_corners.bgm" --out "$work/corners.csv"
done
[ "$(wc -l <"$work/contact.csv")" -eq 1002 ] || { echo "bench: the contact run is not 1001 rows" >&2; exit 1; }

median() { printf '%s\n' $1 | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
spread() { printf '%s\n' $1 | sort -g | awk 'NR==1{lo=$1} {hi=$1} END {printf "%.3f..%.3f", lo, hi}'; }
plane=$(median "${times[0]}")
corners=$(median "${times[3]}")
echo "# bondsim contact co-simulation benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# 1 s simulated; median of $reps rounds, wall time of the whole command; ratio against its model alone"
printf '%-22s %9s %14s %9s\n' "configuration" "median_s" "min..max_s" "ratio"
for i in 0 1 2 3; do
  m=$(median "${times[$i]}")
  base=$plane
  [ "$i" -ge 2 ] && base=$corners
  printf '%-22s %9.3f %14s %9.2f\n' "${names[$i]}" "$m" "$(spread "${times[$i]}")" "$(echo "$m / $base" | bc -l)"
done
echo "# target: the contact pendulum's 1 s co-simulation (geometry contact) <= 0.5 s"

#!/usr/bin/env bash
# Co-simulation benchmark: whole processes, as a user runs them, on the IRB 1600 (25 s,
# an exchange every 1 ms: 25,001 exchanges), medians of REPS rounds.  The rounds
# interleave the configurations, so a change in the machine's load hits all of them.
#   bench/cosim/run.sh [BUILD_DIR] [--reps N]        (BUILD_DIR default build/release)
# Rows:
#   dynamics alone           bondsim run models/abb_irb1600 (no IPC): the baseline
#   lock-step, running serve bondsim run --visual PIPE against a `serve` started before
#   lock-step, --with-visual bondsim run --with-visual SCRIPT (starts the visualizer,
#                            which loads the scene's meshes, and waits for its exit)
#   streaming, --with-visual the same with --exchange streaming
#   main job                 .ci/main-job irb1600 --no-setup: the run with 625 frames at
#                            640x480, both plots and the MP4
# Targets (README, "Benchmarks"): lock-step run <= 2 s, main job <= 15 s.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$root/bench/whole_commands.sh"
bench_args "$@"
bench_build bondsim bondsim-visual
bondsim=$build/bondsim/cli/bondsim
visual=$build/visual/cli/bondsim-visual
model=$root/models/abb_irb1600
script=$root/scripts/abb_irb1600_12.scn
work=$(mktemp -d)
serve_pid=
cleanup() {
  [ -n "$serve_pid" ] && kill "$serve_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

names=("dynamics alone" "lock-step, running serve" "lock-step, --with-visual" "streaming, --with-visual" "main job")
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
  timed 0 "$bondsim" run "$model" --out "$work/alone.csv"
  pipe=bench-cosim-$$-$r
  "$visual" serve "$script" --pipe "$pipe" >"$work/serve.out" 2>"$work/serve.err" &
  serve_pid=$!
  for _ in $(seq 200); do grep -q '^ready' "$work/serve.out" 2>/dev/null && break; sleep 0.05; done
  timed 1 "$bondsim" run "$model" --visual "$pipe" --out "$work/lock.csv"
  wait "$serve_pid" || { echo "bench: serve failed" >&2; cat "$work/serve.err" >&2; exit 1; }
  serve_pid=
  timed 2 "$bondsim" run "$model" --with-visual "$script" --out "$work/with.csv"
  timed 3 "$bondsim" run "$model" --with-visual "$script" --exchange streaming --out "$work/stream.csv"
  BONDSIM_BUILD_DIR=$build BONDSIM_OUT=$work/out timed 4 "$root/.ci/main-job" irb1600 --no-setup
done
cmp -s "$work/lock.csv" "$work/stream.csv" || { echo "bench: streaming rows differ from lock-step" >&2; exit 1; }
[ "$(find "$work/out/irb1600/frames" -name 'frame_*.png' | wc -l)" -eq 625 ] || { echo "bench: not 625 frames" >&2; exit 1; }

median() { printf '%s\n' $1 | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
spread() { printf '%s\n' $1 | sort -g | awk 'NR==1{lo=$1} {hi=$1} END {printf "%.3f..%.3f", lo, hi}'; }
base=$(median "${times[0]}")
echo "# bondsim co-simulation benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# IRB 1600, 25 s, 25,001 exchanges (1 ms); median of $reps rounds, wall time of the whole command"
printf '%-26s %9s %14s %9s\n' "configuration" "median_s" "min..max_s" "x_alone"
for i in 0 1 2 3 4; do
  m=$(median "${times[$i]}")
  printf '%-26s %9.3f %14s %9.2f\n' "${names[$i]}" "$m" "$(spread "${times[$i]}")" "$(echo "$m / $base" | bc -l)"
done
echo "# targets: lock-step run <= 2 s; main job (625 frames at 640x480, plots, MP4) <= 15 s"

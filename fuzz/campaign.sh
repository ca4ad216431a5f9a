#!/usr/bin/env bash
# One fuzzing campaign: HARNESS (protocol, model_language, scene_script, trajectory_csv,
# mesh_soup) for RUNS executions (default 1000000), at nice 19, from the seeds of the
# shipped files into the corpus build/fuzz/corpus/HARNESS (kept between campaigns).
# Needs the harnesses built (.ci/fuzz-smoke builds them).  Prints libFuzzer's final
# statistics and the wall time; a crash, leak or hang leaves its input in build/fuzz/.
#   fuzz/campaign.sh HARNESS [RUNS]
#
# -max_len is each harness's own cap on what it reads (longer inputs are skipped or cut,
# so mutating past it is wasted).  malloc_context_size=0: ASan still finds every
# error, but records no stack per allocation, which cost a quarter of an execution of
# the model harness; run a found input alone (default options) for the full report.
# -timeout=60: at nice 19 on a shared machine an input's wall time is many times its
# own (docs/fuzzing.md).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
h=${1:?usage: fuzz/campaign.sh HARNESS [RUNS]}
runs=${2:-1000000}
case "$h" in
  model_language) max_len=16384 ;;              # kMaxBytes of fuzz_model_language.cpp
  scene_script)   max_len=8192 ;;               # kMaxBytes of fuzz_scene_script.cpp
  trajectory_csv) max_len=65536 ;;              # the size check of fuzz_trajectory_csv.cpp
  mesh_soup)      max_len=$((84 + 50 * 400)) ;; # header, count and kMaxTriangles records
  protocol)       max_len=0 ;;                  # no cap: libFuzzer's default
  *) echo "unknown harness $h" >&2; exit 2 ;;
esac
seeds="$root/build/fuzz/seeds"
[ -d "$seeds/$h" ] || python3 "$root/fuzz/make_seeds.py" "$seeds"
corpus="$root/build/fuzz/corpus/$h"
mkdir -p "$corpus"
len=()
[ "$max_len" -gt 0 ] && len=(-max_len="$max_len")
log="$root/build/fuzz/campaign-$h.log"
start=$(date +%s)
status=0
ASAN_OPTIONS=malloc_context_size=0 nice -n 19 "$root/build/fuzz/fuzz/fuzz_$h" -runs="$runs" -timeout=60 \
  "${len[@]}" -print_final_stats=1 -artifact_prefix="$root/build/fuzz/fuzz_$h-" "$corpus" "$seeds/$h" \
  >"$log" 2>&1 || status=$?
grep -E "^(#[0-9]+[[:space:]]+(INITED|DONE)|stat::|SUMMARY|==[0-9]+==ERROR|Test unit written)" "$log" || true
echo "fuzz_$h: status $status, $(( $(date +%s) - start )) s wall, corpus $(ls "$corpus" | wc -l) files," \
     "load average at the end $(cut -d' ' -f1-3 /proc/loadavg); the whole output: $log"
exit "$status"

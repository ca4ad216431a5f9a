#!/usr/bin/env bash
# One fuzzing campaign: HARNESS (protocol, model_language, scene_script, trajectory_csv,
# mesh_soup) for RUNS executions (default 1000000) or SECONDS (default: no limit),
# whichever comes first, at nice 19, from the seeds of the shipped files into the
# corpus build/fuzz/corpus/HARNESS (kept between campaigns).
# Needs the harnesses built (.ci/fuzz-smoke builds them).  Prints libFuzzer's final
# statistics and the wall time; a crash, leak or hang leaves its input in build/fuzz/.
#   fuzz/campaign.sh HARNESS [RUNS [SECONDS]]
#
# -max_len: fuzz/max_len.sh.  malloc_context_size=0: ASan still finds every
# error, but records no stack per allocation, which cost a quarter of an execution of
# the model harness; run a found input alone (default options) for the full report.
# -timeout=60: at nice 19 on a shared machine an input's wall time is many times its
# own (docs/fuzzing.md).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
h=${1:?usage: fuzz/campaign.sh HARNESS [RUNS [SECONDS]]}
runs=${2:-1000000}
seconds=${3:-0}
. "$root/fuzz/max_len.sh"
max_len=$(fuzz_max_len "$h")
seeds="$root/build/fuzz/seeds"
[ -d "$seeds/$h" ] || python3 "$root/fuzz/make_seeds.py" "$seeds"
corpus="$root/build/fuzz/corpus/$h"
mkdir -p "$corpus"
log="$root/build/fuzz/campaign-$h.log"
start=$(date +%s)
status=0
ASAN_OPTIONS=malloc_context_size=0 nice -n 19 "$root/build/fuzz/fuzz/fuzz_$h" -runs="$runs" -max_total_time="$seconds" -timeout=60 \
  $max_len -print_final_stats=1 -artifact_prefix="$root/build/fuzz/fuzz_$h-" "$corpus" "$seeds/$h" \
  >"$log" 2>&1 || status=$?
grep -E "^(#[0-9]+[[:space:]]+(INITED|DONE)|stat::|SUMMARY|==[0-9]+==ERROR|Test unit written)" "$log" || true
echo "fuzz_$h: status $status, $(( $(date +%s) - start )) s wall, corpus $(ls "$corpus" | wc -l) files," \
     "load average at the end $(cut -d' ' -f1-3 /proc/loadavg); the whole output: $log"
exit "$status"

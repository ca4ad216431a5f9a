#!/usr/bin/env bash
# The contact query benchmark: time per pair of geometry::query_contacts (what
# SceneContacts runs per Contact and exchange) for primitive pairs and for the IRB 1600
# CAD meshes against a box, each beside bare FCL distance on the same poses (thread CPU
# time, medians over the rounds).  The CAD part needs ../shared/meshes/abb_irb1600_6_12/
# beside the source tree (else skipped).
#   bench/contact/run.sh [BUILD_DIR] [contact_bench options: --rounds N --reps N --meshes DIR --only TEXT]
# BUILD_DIR defaults to build/release (an optimised build: .ci/build release).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build/release}
[ $# -gt 0 ] && shift
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target contact_bench >&2
exec "$build/bench/contact/contact_bench" "$@"

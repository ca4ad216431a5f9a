#!/usr/bin/env bash
# The IPC latency benchmark: bondsim_ipc's lock-step exchange against bare read()/write()
# on FIFOs and TCP loopback, on different cores and on one core, 100,000 exchanges each,
# plus TCP without TCP_NODELAY and a reply in two writes.  Takes about a minute.
#   bench/ipc/run.sh [BUILD_DIR] [ipc_latency options, e.g. --exchanges 20000]
# BUILD_DIR defaults to build/release (an optimised build: .ci/build release).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build/release}
[ $# -gt 0 ] && shift
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target ipc_latency >&2
exec "$build/bench/ipc/ipc_latency" "$@"   # defaults: --exchanges 100000 --rounds 5 --nagle-exchanges 100

#!/usr/bin/env bash
# The soak test of `bondsim-visual serve --persist` (bench/soak/soak.cpp): 2000 sessions
# per transport by default (4000 in all), every 10th client SIGKILLed mid-run, garbage
# clients between; under 10 s on two loaded cores (docs/cosimulation.md, Soak).
#   bench/soak/run.sh [BUILD_DIR] [serve_soak options, e.g. --sessions 200]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build/release}
[ $# -gt 0 ] && shift
cmake --build "$build" --target serve_soak bondsim-visual >&2
exec "$build/bench/soak/serve_soak" --visual "$build/visual/cli/bondsim-visual" \
  --script "$root/scripts/abb_irb1600_12.scn" "$@"

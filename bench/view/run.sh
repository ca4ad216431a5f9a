#!/usr/bin/env bash
# Browser viewer benchmark (docs/viewer.md): whole processes on the IRB 1600 main job's
# co-simulation (25 s, 625 frames at 640x480, the main job's camera), medians of REPS
# interleaved rounds:
#   without a browser      bondsim-visual serve SCRIPT --pipe P --frames ... and
#                          bondsim run MODEL --visual P  (the baseline)
#   with a browser         the same with serve --view 0 and a headless Chromium page
#                          attached before the run starts
# (each timed from the run's start to the end of both processes),
# and, from the attached pages: bytes per pose update (WebSocket payload), pose updates
# per second, and the delay from a STATE's arrival in the visualizer to the browser's
# drawing of its pose (median, 90th percentile).
# Targets: ratio <= 1.05, delay median <= 50 ms.
#   bench/view/run.sh [BUILD_DIR] [--reps N]        (BUILD_DIR default build/release)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$root/bench/whole_commands.sh"
bench_args "$@"
bench_build bondsim bondsim-visual view_test_npm
BONDSIM_EXE=$build/bondsim/cli/bondsim \
BONDSIM_VISUAL_EXE=$build/visual/cli/bondsim-visual \
BONDSIM_SOURCE_DIR=$root \
BONDSIM_PLAYWRIGHT_CORE=$build/tests/view/npm/node_modules/playwright-core \
  exec node "$root/bench/view/bench_view.mjs" "$reps"

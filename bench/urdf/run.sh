#!/usr/bin/env bash
# URDF import benchmark: builds bondsim (build/release unless BUILD is given) and runs
# bench_urdf.py with build/python (.ci/install-python makes it):
#   - the UR5 (6-DOF, example-robot-data) imported, 10 s passive under gravity with its
#     damping from a bent pose: the whole `bondsim run` (wall and CPU), next to Pinocchio's
#     ABA integrated by scipy (DOP853) at the same tolerances on the same motion, and
#     bondsim on the same arm in joint space (joint_space_model.py, 12 unknowns);
#   - the import of a 7-DOF arm with meshes (xarm7, 8 STL parts).
# Medians of REPS runs.   bench/urdf/run.sh [--reps N]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD:-$root/build/release}
reps=5
if [ "${1:-}" = "--reps" ]; then reps=$2; fi
"$root/.ci/install-python" >/dev/null
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "${BONDSIM_JOBS:-2}" --target bondsim >/dev/null
echo "# bondsim URDF benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m), load $(cut -d' ' -f1-3 /proc/loadavg)"
exec "$root/build/python/bin/python" "$root/bench/urdf/bench_urdf.py" --bondsim "$build/bondsim/cli/bondsim" \
  --work "$build/bench/urdf" --lib "$root/models/lib" --reps "$reps"

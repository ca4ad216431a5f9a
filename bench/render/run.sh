#!/usr/bin/env bash
# The renderer benchmark, reproducibly (docs/rendering.md explains the numbers):
#   bench/render/run.sh            # REPEATS=5 by default
# 1. builds bench_render in build/bench-render (Release);
# 2. runs it on scripts/abb_irb1600_12.scn along Eq. 3 (625 frames, 640x480): render
#    only / render+PNG, with and without 4x MSAA, plus ablations; it exports the same
#    scene, poses and camera for VTK;
# 3. installs pip's vtk into a venv under build/ (once; never in CI) and runs VTK's
#    off-screen OSMesa renderer on the exported scene, in the same run, as the baseline;
# 4. prints the side-by-side table, then the llvmpipe-thread and malloc-tuning variants
#    (separate processes, interleaved: variants.py).
# Set SKIP_VTK=1 to run without the baseline (no network needed).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BONDSIM_BENCH_BUILD:-$root/build/bench-render}
repeats=${REPEATS:-5}
work=$build/bench-render-run
mkdir -p "$work"

echo "== build ($build) ==" >&2
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBONDSIM_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j "${BONDSIM_JOBS:-2}" --target bench_render >&2
bench=$build/bench/render/bench_render

echo "== bondsim renderer ==" >&2
"$bench" --repeats "$repeats" --export "$work/export" --out-dir "$work/frames" --json "$work/bondsim.json"

rm -f "$work/vtk.json"
if [[ "${SKIP_VTK:-0}" != 1 ]]; then
  venv=$build/vtk-venv
  if [[ ! -x "$venv/bin/python" ]] || ! "$venv/bin/python" -c "import vtk" 2>/dev/null; then
    echo "== installing pip vtk into $venv ==" >&2
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "vtk>=9.7,<9.8"
  fi
  echo "== VTK baseline ==" >&2
  VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow \
    "$venv/bin/python" "$root/bench/render/vtk_baseline.py" "$work/export" --repeats "$repeats" \
    --png-dir "$work/vtk-frames" --json "$work/vtk.json"
fi

python3 "$root/bench/render/compare.py" "$work/bondsim.json" "$work/vtk.json"

echo
echo "== process-wide settings: llvmpipe threads, glibc malloc tuning (interleaved runs, medians, frames/s) =="
python3 "$root/bench/render/variants.py" "$bench" "$repeats" "$work/frames"

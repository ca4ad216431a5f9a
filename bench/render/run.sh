#!/usr/bin/env bash
# The renderer benchmark, reproducibly (docs/rendering.md explains the numbers):
#   bench/render/run.sh            # REPEATS=5 by default
# 1. builds bench_render in build/bench-render (Release);
# 2. exports the scene (scripts/abb_irb1600_12.scn, Eq. 3, 625 frames, 640x480), its
#    poses and camera for VTK, and installs pip's vtk into a venv under build/ (once;
#    never in CI);
# 3. runs REPEATS rounds, each one repetition of bench_render's modes (render only /
#    render+PNG, with 4x MSAA, post-process AA (fxaa) and no AA, ablations) and then one of VTK's off-screen
#    OSMesa renderer on the same scene (vtk_baseline.py), the baseline;
# 4. prints the medians side by side (compare.py), then the llvmpipe-thread and
#    malloc-tuning variants (separate processes, interleaved: variants.py).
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

# On a shared machine the load drifts; bondsim and VTK run in alternating rounds (one
# repetition each per round), so a change in load hits both alike.
venv=$build/vtk-venv
if [[ "${SKIP_VTK:-0}" != 1 ]]; then
  if [[ ! -x "$venv/bin/python" ]] || ! "$venv/bin/python" -c "import vtk" 2>/dev/null; then
    echo "== installing pip vtk into $venv ==" >&2
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "vtk>=9.7,<9.8"
  fi
fi
# The scene, the 625 frames' poses and the camera for VTK (no mode is timed here).
"$bench" --export "$work/export" --out-dir "$work/frames" --modes "(export only)" >/dev/null
ours=() theirs=()
for round in $(seq 1 "$repeats"); do
  echo "== round $round/$repeats: bondsim ==" >&2
  "$bench" --repeats 1 --out-dir "$work/frames" --json "$work/bondsim_$round.json" 2>/dev/null \
    | { [[ $round == 1 ]] && cat || tail -n +4; }
  ours+=("$work/bondsim_$round.json")
  if [[ "${SKIP_VTK:-0}" != 1 ]]; then
    echo "== round $round/$repeats: VTK ==" >&2
    VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow \
      "$venv/bin/python" "$root/bench/render/vtk_baseline.py" "$work/export" --repeats 1 \
      --png-dir "$work/vtk-frames" --json "$work/vtk_$round.json" 2>/dev/null \
      | { [[ $round == 1 ]] && cat || tail -n +3; }
    theirs+=("$work/vtk_$round.json")
  fi
done

python3 "$root/bench/render/compare.py" --ours "${ours[@]}" ${theirs[@]+--vtk "${theirs[@]}"}

echo
echo "== process-wide settings: llvmpipe threads, glibc malloc tuning (interleaved runs, medians, frames/s) =="
python3 "$root/bench/render/variants.py" "$bench" "$repeats" "$work/frames"

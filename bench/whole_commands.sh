# Sourced by the benchmarks that time whole commands (bench/*/run.sh and the like):
# their arguments, [BUILD_DIR] [--reps N], and the build of the programs they time.
#   source "$root/bench/whole_commands.sh"
#   bench_args "$@"                      # sets build (default build/release) and reps (5)
#   bench_build bondsim bondsim-visual   # configures BUILD_DIR if needed, builds the targets
bench_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

bench_args() {
  build=$bench_root/build/release
  reps=5
  while [ $# -gt 0 ]; do
    case "$1" in
      --reps) reps=$2; shift 2 ;;
      *) build=$1; shift ;;
    esac
  done
}

bench_build() {
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$bench_root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  cmake --build "$build" -j "${BONDSIM_JOBS:-2}" --target "$@" >&2
}

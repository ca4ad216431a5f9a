# Sourced by .ci/fuzz-smoke and fuzz/campaign.sh: fuzz_max_len HARNESS prints the
# -max_len option for it, each harness's own cap on what it reads (a longer input is
# skipped or cut there, so mutating past it is wasted), or nothing where there is none.
fuzz_max_len() {
  case "$1" in
    model_language) echo "-max_len=16384" ;;              # kMaxBytes of fuzz_model_language.cpp
    scene_script)   echo "-max_len=8192" ;;               # kMaxBytes of fuzz_scene_script.cpp
    trajectory_csv) echo "-max_len=65536" ;;              # the size check of fuzz_trajectory_csv.cpp
    mesh_soup)      echo "-max_len=$((84 + 50 * 400))" ;; # header, count and kMaxTriangles records
    protocol)       ;;                                     # no cap: libFuzzer's default
    *) echo "fuzz_max_len: unknown harness $1" >&2; return 2 ;;
  esac
}

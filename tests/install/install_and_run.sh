#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and runs the installed programs from
# there alone: a cwd inside the temporary folder, an environment holding only PATH
# (system folders) and HOME (and, in a sanitized build, LSAN_OPTIONS), nothing copied
# from the source or build tree.
#   install_and_run.sh CMAKE CPACK BUILD_DIR SOURCE_DIR SANITIZED(0|1) install|deb
# install: `cmake --install BUILD_DIR --prefix TMP/prefix`.  deb: the .deb `cpack -G DEB`
# makes, unpacked with dpkg-deb into TMP/root (its prefix is /usr, so TMP/root/usr);
# exit status 77 (skipped) without dpkg-shlibdeps.
# Checks:
#   - the files land in the GNUInstallDirs places; (deb) every package the .deb depends
#     on is one this machine has installed;
#   - (unsanitized builds) neither program holds the source or build folder's path, so
#     no search can fall back to a tree compiled in (sanitizers record source file names);
#   - the IRB 1600 co-simulation from the installed model and script: 625 frames and
#     25001 CSV rows (1 ms over [0, 25] s) of 25 columns, Point1 within 2e-4 mm of the
#     dynamics' tip in every row (1.78e-4 mm is measured: the integration error);
#   - a model and a script in a folder of their own (no models/ above them) find the
#     installed model library and parts.
set -euo pipefail
cmake=$1 cpack=$2 build=$3 source=$4 sanitized=$5 how=$6
fail() { echo "install test: error: $*" >&2; exit 1; }
if [ "$how" = deb ] && ! command -v dpkg-shlibdeps >/dev/null; then
  echo "install test: dpkg-shlibdeps (dpkg-dev) is not installed: no .deb"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bondsim-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

case "$how" in
  install)
    prefix=$tmp/prefix
    "$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 ||
      { cat "$tmp/install.log"; fail "cmake --install failed"; }
    ;;
  deb)
    prefix=$tmp/root/usr
    (cd "$tmp" && "$cpack" --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/package" >"$tmp/cpack.log" 2>&1) ||
      { cat "$tmp/cpack.log"; fail "cpack -G DEB failed"; }
    deb=$(find "$tmp/package" -maxdepth 1 -name 'bondsim_*.deb')
    [ -n "$deb" ] || fail "cpack made no bondsim_*.deb"
    dpkg-deb -x "$deb" "$tmp/root"
    depends=$(dpkg-deb -f "$deb" Depends)
    case "$depends" in *libsundials-ida*) ;; *) fail "Depends: $depends lacks SUNDIALS IDA" ;; esac
    for pkg in $(tr ',' '\n' <<<"$depends" | sed 's/(.*)//; s/|.*//' | tr -d ' '); do
      dpkg-query -W -f '${Status}\n' "$pkg" 2>/dev/null | grep -q 'install ok installed' ||
        fail "the .deb depends on $pkg, which this machine has not installed"
    done
    ;;
  *) fail "usage: install_and_run.sh CMAKE CPACK BUILD_DIR SOURCE_DIR SANITIZED install|deb" ;;
esac
data=$prefix/share/bondsim
for f in bin/bondsim bin/bondsim-visual share/bondsim/models/lib/multibody.bgm share/bondsim/models/parts/Pendulum.stl \
         share/bondsim/models/abb_irb1600.bgm share/bondsim/scripts/abb_irb1600_12.scn share/doc/bondsim/README.md \
         share/doc/bondsim/docs/cosimulation.md; do
  [ -e "$prefix/$f" ] || fail "$prefix/$f was not installed"
done

if [ "$sanitized" != 1 ]; then
  for exe in bondsim bondsim-visual; do
    strip -o "$tmp/$exe.stripped" "$prefix/bin/$exe"
    for tree in "$source" "$build"; do
      if grep -qaF "$tree" "$tmp/$exe.stripped"; then fail "$exe holds the path $tree"; fi
    done
  done
fi

mkdir -p "$tmp/work/own"
for up in "$tmp/work/own" "$tmp/work" "$tmp" "$(dirname "$tmp")" /; do
  [ ! -d "$up/models" ] || fail "$up/models exists: the walk-up search would find it"
done
cd "$tmp/work"
keep=()  # a sanitized build's leak suppressions (libOSMesa's, tests/render/lsan.supp)
if [ "$sanitized" = 1 ] && [ -n "${LSAN_OPTIONS:-}" ]; then keep=("LSAN_OPTIONS=$LSAN_OPTIONS"); fi
run() { env -i PATH=/usr/local/bin:/usr/bin:/bin HOME="$tmp/work" "${keep[@]}" "$@"; }

run "$prefix/bin/bondsim" run "$data/models/abb_irb1600.bgm" --with-visual "$data/scripts/abb_irb1600_12.scn" \
  --frames frames --fps 25 --out results.csv >run.log 2>&1 || { cat run.log; fail "the co-simulation failed"; }
frames=$(find frames -maxdepth 1 -name 'frame_*.png' | wc -l)
[ "$frames" -eq 625 ] || fail "frames/ holds $frames frames, expected 625"
[ -f frames/frame_00000.png ] && [ -f frames/frame_00624.png ] || fail "frames/ lacks frame_00000.png or frame_00624.png"
head -1 results.csv | grep -q '^t_s,.*,tip_x_mm,tip_y_mm,tip_z_mm,.*,Point1_x_mm,Point1_y_mm,Point1_z_mm$' ||
  fail "results.csv header: $(head -1 results.csv)"
awk -F, '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  NF != 25 { print "row " NR " has " NF " columns, expected 25"; bad = 1; exit }
  {
    dt = $1 - (NR - 2) / 1000
    if (dt > 1e-9 || dt < -1e-9) { print "row " NR " at t = " $1 ", expected " (NR - 2) / 1000; bad = 1; exit }
    split("x y z", axis, " ")
    for (k = 1; k <= 3; ++k) {
      d = $(col["Point1_" axis[k] "_mm"]) - $(col["tip_" axis[k] "_mm"])
      if (d < 0) d = -d
      if (d > worst) worst = d
    }
    ++rows
  }
  END {
    if (bad) exit 1
    if (rows != 25001) { print rows " rows, expected 25001"; exit 1 }
    if (worst > 2e-4) { print "Point1 is " worst " mm from the tip, expected at most 2e-4 mm"; exit 1 }
  }' results.csv || fail "results.csv: see above"

cat >own/outside.bgm <<'MODEL'
// A rod hanging from a pin, measured from the installed Pendulum part.
import multibody;
model outside {
  parameter V = mesh_volume("Pendulum");
  Base pivot;
  RigidBody rod(m = 7800 * V, J = eye(3), g = [0; 0; -9.81], rho_a = [0; 0; 0.5]);
  RevoluteJoint pin(axis = [0; 1; 0]);
  Se free_pin(e = 0);
  Free tip;
  bond pivot.pt -> pin.a_t;
  bond pivot.pr -> pin.a_r;
  bond pin.b_t -> rod.a_t;
  bond pin.b_r -> rod.a_r;
  bond free_pin -> pin.drive;
  bond rod.b_t -> tip.pt;
  bond rod.b_r -> tip.pr;
  output m_kg = 7800 * V;
  run (t_end = 0.1, output_interval = 0.01);
}
MODEL
run "$prefix/bin/bondsim" check own/outside.bgm >check.log 2>&1 || { cat check.log; fail "bondsim check of a model outside the prefix failed"; }
cat >own/outside.scn <<'SCRIPT'
Robot Outside (euler 0 0 0)
  Joint 1 revolute z
Part Pendulum;
Set Outside#1 add Pendulum;
Render Outside#1 color 0 0.6 0.6;
SCRIPT
run "$prefix/bin/bondsim-visual" check own/outside.scn >visual.log 2>&1 || { cat visual.log; fail "bondsim-visual check of a script outside the prefix failed"; }
grep -qF "Pendulum: 316 triangles, scale 1, $data/models/parts/Pendulum.stl" visual.log ||
  { cat visual.log; fail "the script's part did not come from $data/models/parts"; }
echo "install test ($how): $prefix: 625 frames, 25001 rows, the installed library and parts found from outside"

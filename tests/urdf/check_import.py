"""Imports a URDF with `bondsim import urdf` and checks the model and the scene against
Pinocchio (pin_reference.py):
  fk       every moving body's frame origin (the model's LINK_x_m outputs at t = 0, one
           bondsim run per pose) and every scene probe (`bondsim-visual probe --poses`,
           one call for all poses) at random poses: 1e-9 m;
  passive  the joint motion under gravity with the URDF's damping from a non-trivial pose
           and non-zero rates over 0.5 s: 1e-6 rad (or m);
  effort   the same with constant joint efforts tau<i>;
  efforts  the motion under efforts from a CSV (--efforts, linear between rows) with
           the reference interpolating the same rows: 1e-6 rad (or m) over 0.5 s;
  drive    a kinematic drive from a CSV of joint positions (--drive, a natural cubic
           spline): the model's joint efforts against Pinocchio's RNEA on scipy's natural
           spline through the same rows (plus damping and friction), within 1e-6 of the
           peak effort;
  meshes   each visual mesh part the import wrote (parts/*.stl) against the link's
           collision mesh (an STL, read here) where the two share their origin: their
           bounding boxes within 2 mm (different meshes of one link; 0.54 mm on the UR5,
           whose visual meshes are COLLADA files in Z-up axes);
  mass     the bodies' masses, centres of mass and inertias (`bondsim info --json`)
           against Pinocchio's (which merges fixed links as the importer does), and the
           total mass against the URDF's links.
Exit status 0 when every check passes; each check prints its largest error.
"""
import argparse
import csv
import json
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pin_reference import Reference  # noqa: E402


def run(cmd, **kw):
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=600, **kw)
    if r.returncode != 0:
        raise SystemExit(f"FAILED: {' '.join(map(str, cmd))}\n{r.stdout}\n{r.stderr}")
    return r.stdout


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return {h: data[:, k] for k, h in enumerate(header)}


FLOATING = ["x", "y", "z", "roll", "pitch", "yaw"]


def settings(ref, q, v, tau, base=None):
    out = []
    if base is not None:
        out += sum((["--set", f"floating_{c}_0={float(x)!r}"] for c, x in zip(FLOATING, base)), [])
    for k, j in enumerate(ref.independent):
        i = j["index"]
        out += ["--set", f"q{i}_0={float(q[k])!r}", "--set", f"v{i}_0={float(v[k])!r}", "--set", f"tau{i}={float(tau[k])!r}"]
    return out


def random_pose(ref, rng):
    q = []
    for j in ref.independent:
        if j["type"] == "prismatic":
            lo, hi = j["limit"]["lower"], j["limit"]["upper"]
            q.append(rng.uniform(lo, hi) if hi > lo else rng.uniform(-0.2, 0.2))
        else:
            q.append(rng.uniform(-np.pi, np.pi))
    return np.array(q)


def random_base(ref, rng):
    """A free base's x, y, z (m) and roll, pitch, yaw (rad; pitch away from +-90 deg)."""
    if ref.floating is None:
        return None
    return np.concatenate([rng.uniform(-0.5, 0.5, 3), rng.uniform(-np.pi, np.pi, 1), rng.uniform(-1.4, 1.4, 1),
                           rng.uniform(-np.pi, np.pi, 1)])


def script_units(ref, q, base=None):
    """The scene's pose: a free base's six values, then the independent joints (the mimic
    joints follow their leaders in the scene), in degrees or mm."""
    head = [] if base is None else [1000 * base[0], 1000 * base[1], 1000 * base[2]] + list(np.degrees(base[[5, 4, 3]]))
    return head + [1000 * x if j["type"] == "prismatic" else np.degrees(x) for x, j in zip(q, ref.independent)]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bondsim", required=True)
    p.add_argument("--visual", required=True)
    p.add_argument("--urdf", help="a URDF file")
    p.add_argument("--example-robot-data", metavar="REL",
                   help="a URDF of the example-robot-data package installed beside Pinocchio, e.g. "
                        "robots/ur_description/urdf/ur5_robot.urdf (its package:// URIs resolved with --package)")
    p.add_argument("--work", required=True)
    p.add_argument("--package", action="append", default=[])
    p.add_argument("--checks", default="fk,passive,effort,efforts,drive,mass")
    p.add_argument("--poses", type=int, default=100)
    p.add_argument("--body-poses", type=int, default=10)
    p.add_argument("--t-end", type=float, default=0.5)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    checks = set(a.checks.split(","))
    if a.example_robot_data:
        erd = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share" / "example-robot-data"
        a.urdf = str(erd / a.example_robot_data)
        a.package.append(f"example-robot-data={erd}")
    if not a.urdf:
        p.error("give --urdf FILE or --example-robot-data REL")
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    imp = ["import", "urdf", a.urdf, "--out", work]
    for pk in a.package:
        imp += ["--package", pk]
    print(run([a.bondsim] + imp).strip())
    model = next(work.glob("*.bgm"))
    scene = model.with_suffix(".scn")
    info = json.loads(run([a.bondsim, "info", model, "--json"]))
    ref = Reference(a.urdf, info["joints"])
    rng = np.random.default_rng(a.seed)
    failed = []

    def report(name, err, bound, unit):
        ok = err <= bound
        print(f"{name}: max error {err:.3e} {unit} (bound {bound:.0e}) {'ok' if ok else 'FAILED'}")
        if not ok:
            failed.append(name)

    bodies = [b["name"] for b in info["rigid_bodies"] if b["joint"] > 0]
    if ref.floating is not None:
        bodies.append(next(b["name"] for b in info["rigid_bodies"] if b["joint"] == 0 and b["mass_kg"] > 0))
    if "fk" in checks:
        # The bodies: the model's initial pose, one run per pose (each a whole start-up of
        # bondsim, so fewer poses than for the probes).
        err = 0.0
        for _ in range(a.body_poses):
            q = random_pose(ref, rng)
            base = random_base(ref, rng)
            out = work / "pose.csv"
            run([a.bondsim, "run", model, "--t-end", "0.001", "--output-interval", "0.001", "--out", out]
                + settings(ref, q, np.zeros(ref.n), np.zeros(ref.n), base))
            rows = read_csv(out)
            want = ref.frame_origins(q, bodies, base)
            for b in bodies:
                got = np.array([rows[f"{b}_{c}_m"][0] for c in "xyz"])
                err = max(err, np.abs(got - want[b]).max())
        report(f"fk bodies ({len(bodies)} bodies, {a.body_poses} poses)", err, 1e-9, "m")
        # The probes: one per leaf link, at the link frame's origin; every pose in one call.
        poses = [(random_pose(ref, rng), random_base(ref, rng)) for _ in range(a.poses)]
        pose_file = work / "poses.txt"
        pose_file.write_text("".join(",".join(repr(float(x)) for x in script_units(ref, q, b)) + "\n" for q, b in poses))
        lines = [l.split() for l in run([a.visual, "probe", scene, "--poses", pose_file]).split("\n") if l.strip()]
        per_pose = len(lines) // a.poses
        assert per_pose * a.poses == len(lines) and per_pose > 0, "one line per probe and pose"
        err = 0.0
        for k, (q, b) in enumerate(poses):
            probes = lines[k * per_pose:(k + 1) * per_pose]
            want = ref.frame_origins(q, [pr[0] for pr in probes], b)
            for name, x, y, z in probes:
                got = np.array([float(x), float(y), float(z)]) / 1000.0
                err = max(err, np.abs(got - want[name]).max())
        report(f"fk probes ({len(probes)} probes, {a.poses} poses)", err, 1e-9, "m")

    def motion(tag, tau):
        q0 = random_pose(ref, rng) * 0.5
        v0 = rng.uniform(-0.5, 0.5, ref.n)
        base = random_base(ref, rng)
        out = work / f"{tag}.csv"
        run([a.bondsim, "run", model, "--t-end", str(a.t_end), "--output-interval", "0.01", "--rtol", "1e-11",
             "--atol", "1e-11", "--out", out] + settings(ref, q0, v0, tau, base))
        rows = read_csv(out)
        t = rows["t_s"]
        err = 0.0
        if base is None:
            q_ref, _ = ref.simulate(q0, v0, tau, t)
        else:
            q_ref, p_ref = ref.simulate_floating(q0, v0, base, tau, t)
            for k, c in enumerate("xyz"):
                err = max(err, np.abs(rows[f"floating_{c}_m"] - p_ref[:, k]).max())
        for k, j in enumerate(ref.independent):
            col = f"q{j['index']}_m" if j["type"] == "prismatic" else f"q{j['index']}_rad"
            err = max(err, np.abs(rows[col] - q_ref[:, k]).max())
        spread = np.abs(q_ref - q_ref[0]).max()
        report(f"{tag} ({a.t_end} s, joints moved up to {spread:.3g})", err, 1e-6, "rad or m")

    if "passive" in checks:
        motion("passive", np.zeros(ref.n))
    if "effort" in checks:
        tau = np.array([rng.uniform(-0.5, 0.5) * max(1.0, j.get("limit", {}).get("effort", 1.0) * 0.05)
                        for j in ref.independent])
        motion("effort", tau)

    def csv_columns(path, columns):
        with open(path, "w") as f:
            f.write(",".join(columns) + "\n")
            for row in zip(*[columns_data[c] for c in columns]):
                f.write(",".join(repr(float(x)) for x in row) + "\n")

    if "efforts" in checks:
        # Efforts of a few N m (N) changing within the run, one row per 5 ms.
        t_rows = np.arange(0.0, a.t_end + 1e-9, 0.005)
        columns_data = {"t_s": t_rows}
        names = ["t_s"]
        amp = rng.uniform(0.2, 1.0, ref.n)
        freq = rng.uniform(5.0, 15.0, ref.n)
        for k, j in enumerate(ref.independent):
            col = f"tau{j['index']}_N" if j["type"] == "prismatic" else f"tau{j['index']}_Nm"
            columns_data[col] = amp[k] * np.sin(freq[k] * t_rows)
            names.append(col)
        sub = work / "efforts"
        csv_columns(work / "efforts_in.csv", names)
        run([a.bondsim] + imp[:3] + ["--out", sub, "--efforts", work / "efforts_in.csv"] + imp[5:])
        m = next(sub.glob("*.bgm"))
        q0 = random_pose(ref, rng) * 0.5
        out = work / "efforts.csv"
        run([a.bondsim, "run", m, "--t-end", str(a.t_end), "--output-interval", "0.01", "--rtol", "1e-11",
             "--atol", "1e-11", "--out", out] + settings(ref, q0, np.zeros(ref.n), np.zeros(ref.n)))
        rows = read_csv(out)
        table = np.array([columns_data[c] for c in names[1:]])
        q_ref, _ = ref.simulate(q0, np.zeros(ref.n), np.zeros(ref.n), rows["t_s"],
                                tau_of_t=lambda t: np.array([np.interp(t, t_rows, r) for r in table]), breaks=t_rows)
        err = 0.0
        for k, j in enumerate(ref.independent):
            col = f"q{j['index']}_m" if j["type"] == "prismatic" else f"q{j['index']}_rad"
            err = max(err, np.abs(rows[col] - q_ref[:, k]).max())
        report(f"efforts from a CSV ({a.t_end} s)", err, 1e-6, "rad or m")

    if "drive" in checks:
        # Positions around a random pose, one row per 2 ms; the spline's second derivative
        # is what the drive imposes.
        from scipy.interpolate import CubicSpline
        t_rows = np.arange(0.0, a.t_end + 1e-9, 0.002)
        centre = random_pose(ref, rng) * 0.5
        amp = rng.uniform(0.2, 0.6, ref.n)
        freq = rng.uniform(2.0, 8.0, ref.n)
        columns_data = {"t_s": t_rows}
        names = ["t_s"]
        splines = []
        for k, j in enumerate(ref.independent):
            scale = 0.1 if j["type"] == "prismatic" else 1.0
            col = f"q{j['index']}_m" if j["type"] == "prismatic" else f"q{j['index']}_rad"
            columns_data[col] = centre[k] + scale * amp[k] * np.sin(freq[k] * t_rows + k)
            names.append(col)
            splines.append(CubicSpline(t_rows, columns_data[col], bc_type="natural"))
        sub = work / "drive"
        csv_columns(work / "drive_in.csv", names)
        run([a.bondsim] + imp[:3] + ["--out", sub, "--drive", work / "drive_in.csv"] + imp[5:])
        m = next(sub.glob("*.bgm"))
        out = work / "drive.csv"
        # The efforts are algebraic unknowns: with them in the error test (--error-test all)
        # they are 3.6e-8 of their peak from the reference on tilted_chain; left out, the
        # integrator lets them err by 2.3e-6 at the same tolerances.
        run([a.bondsim, "run", m, "--t-end", str(a.t_end), "--output-interval", "0.01", "--rtol", "1e-10",
             "--atol", "1e-10", "--error-test", "all", "--out", out])
        rows = read_csv(out)
        t = rows["t_s"]
        tau_ref = np.array([ref.rnea([s(x) for s in splines], [s(x, 1) for s in splines],
                                     [s(x, 2) for s in splines]) for x in t])
        err = 0.0
        for k, j in enumerate(ref.independent):
            col = f"tau{j['index']}_N" if j["type"] == "prismatic" else f"tau{j['index']}_Nm"
            err = max(err, np.abs(rows[col] - tau_ref[:, k]).max() / np.abs(tau_ref[:, k]).max())
        report(f"drive: efforts vs RNEA, relative to each joint's peak ({a.t_end} s)", err, 1e-6, "")

    if "meshes" in checks:
        import xml.etree.ElementTree as ET

        def stl_points(path):
            data = Path(path).read_bytes()
            if data[:5] == b"solid" and b"facet" in data[:400]:
                return np.array([[float(x) for x in l.split()[1:4]] for l in data.decode().splitlines()
                                 if l.strip().startswith("vertex")])
            count = int(np.frombuffer(data[80:84], dtype="<u4")[0])
            rec = np.frombuffer(data[84:84 + 50 * count],
                                dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
            return rec["v"].reshape(-1, 3).astype(float)

        def resolve(uri):
            for pk in a.package:
                name, folder = pk.split("=", 1)
                if uri.startswith(f"package://{name}/"):
                    return Path(folder) / uri[len(f"package://{name}/"):]
            return Path(a.urdf).parent / uri

        def mesh_of(shape):
            m = shape.find("geometry/mesh") if shape is not None else None
            o = shape.find("origin") if shape is not None else None
            origin = (o.get("xyz", "0 0 0"), o.get("rpy", "0 0 0")) if o is not None else ("0 0 0", "0 0 0")
            return (m.get("filename"), m.get("scale", "1 1 1"), origin) if m is not None else None

        err, compared = 0.0, 0
        for link in ET.parse(a.urdf).getroot().iter("link"):
            v, c = mesh_of(link.find("visual")), mesh_of(link.find("collision"))
            part = work / "parts" / f"{model.stem}_{link.get('name')}.stl"
            if not (v and c and part.exists() and c[0].lower().endswith(".stl") and v[2] == c[2]
                    and c[1] == "1 1 1" and len(link.findall("visual")) == 1):
                continue
            got, want = stl_points(part), stl_points(resolve(c[0]))
            err = max(err, np.abs(got.min(0) - want.min(0)).max(), np.abs(got.max(0) - want.max(0)).max())
            compared += 1
        assert compared > 0, "no link has both a visual mesh and an STL collision mesh at one origin"
        report(f"visual mesh parts vs collision meshes ({compared} links, bounding boxes)", err, 2e-3, "m")

    if "mass" in checks:
        # Pinocchio's inertia of each joint: the links it moves, merged through fixed joints,
        # in the joint's (= the child link's) frame; the model's bodies use the same frame.
        err_m = err_c = err_i = 0.0
        for b in info["rigid_bodies"]:
            if b["joint"] == 0:
                continue
            j = next(j for j in ref.all if j["index"] == b["joint"])
            I = ref.model.inertias[ref.model.getJointId(j["name"])]
            err_m = max(err_m, abs(b["mass_kg"] - I.mass) / I.mass)
            err_c = max(err_c, np.abs(np.array(b["com_m"]) - I.lever).max())
            err_i = max(err_i, np.abs(np.array(b["inertia_kgm2"]) - I.inertia).max() / np.abs(I.inertia).max())
        total = sum(b["mass_kg"] for b in info["rigid_bodies"])
        urdf_total = sum(float(m.get("value")) for m in __import__("xml.etree.ElementTree", fromlist=["x"]).parse(
            a.urdf).getroot().iter("mass"))
        report("body masses (relative)", err_m, 1e-14, "")
        report("body centres of mass", err_c, 1e-14, "m")
        report("body inertias (relative to the largest entry)", err_i, 1e-13, "")
        report("total mass (relative)", abs(total - urdf_total) / urdf_total, 1e-14, "")

    if failed:
        print("FAILED:", ", ".join(failed))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

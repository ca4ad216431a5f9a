"""The URDF benchmark (bench/urdf/run.sh): bondsim on an imported 6-DOF arm against
Pinocchio + scipy on the same motion in the same run, and the import time of a 7-DOF arm
with meshes.  Beside the imported model (the multibody library's bodies and joints),
bondsim also runs the same arm in joint space (joint_space_model.py: 12 unknowns), to
show what the formulation costs.  Medians of --reps runs; wall time (time.perf_counter)
and, for bondsim, the child's CPU time (resource.getrusage)."""
import argparse
import json
import resource
import shutil
import statistics
import subprocess
import sys
import sysconfig
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "urdf"))
from check_import import read_csv  # noqa: E402
from joint_space_model import model_text as joint_space_text  # noqa: E402

ERD = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share" / "example-robot-data"
POSE = [0.3, -1.0, 1.2, -0.5, 0.8, 0.2]  # rad, a bent UR5
T_END, OUTPUT = 10.0, 0.01
TOLERANCES = [(1e-10, 1e-10), (1e-6, 1e-8)]  # (rtol, atol): the models' default, and a looser one


def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        raise SystemExit(f"failed: {' '.join(map(str, cmd))}\n{r.stderr}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), r.stdout


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bondsim", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--lib", required=True)
    p.add_argument("--reps", type=int, default=5)
    a = p.parse_args()
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    package = f"example-robot-data={ERD}"

    # 1. The 6-DOF arm: bondsim, the whole program.
    ur5 = ERD / "robots/ur_description/urdf/ur5_robot.urdf"
    timed([a.bondsim, "import", "urdf", ur5, "--out", work / "ur5", "--package", package])
    model = work / "ur5" / "ur5.bgm"
    info = json.loads(timed([a.bondsim, "info", model, "--lib", a.lib, "--json"])[2])
    sets = []
    for k, q in enumerate(POSE):
        sets += ["--set", f"q{k + 1}_0={q}"]
    out = work / "ur5.csv"
    pm = pin.buildModelFromUrdf(str(ur5))
    data = pm.createData()
    joints = sorted(info["joints"], key=lambda j: j["index"])
    rows_v = [pm.joints[pm.getJointId(j["name"])].idx_v for j in joints]
    damping = np.array([j["damping"] for j in joints])
    n = len(joints)
    calls = [0]
    # The same arm in joint space, its joints numbered as the import numbers them.
    assert [pm.names[k + 1] for k in range(n)] == [j["name"] for j in joints], "joint order differs"
    js_model = work / "ur5_joint_space.bgm"
    js_model.write_text(joint_space_text(pm, "ur5"))
    js_sets = sets + [f"--set=damping{k + 1}={d}" for k, d in enumerate(damping)]

    def f(_t, x):
        calls[0] += 1
        q = np.zeros(pm.nq)
        v = np.zeros(pm.nv)
        q[rows_v], v[rows_v] = x[:n], x[n:]
        tau = np.zeros(pm.nv)
        tau[rows_v] = -damping * x[n:]
        acc = pin.aba(pm, data, q, v, tau)
        return np.concatenate([x[n:], acc[rows_v]])

    results = []
    for rtol, atol in TOLERANCES:
        cmd = [a.bondsim, "run", model, "--lib", a.lib, "--t-end", T_END, "--output-interval", OUTPUT,
               "--rtol", rtol, "--atol", atol, "--out", out, "--stats"] + sets
        runs = [timed(cmd) for _ in range(a.reps)]
        wall = statistics.median(r[0] for r in runs)
        cpu = statistics.median(r[1] for r in runs)
        steps = next((l.strip() for l in runs[0][2].splitlines() if l.strip().startswith("steps")), "")
        rows = read_csv(out)
        js_cmd = [a.bondsim, "run", js_model, "--t-end", T_END, "--output-interval", OUTPUT,
                  "--rtol", rtol, "--atol", atol, "--out", work / "ur5_joint_space.csv", "--stats"] + js_sets
        js_runs = [timed(js_cmd) for _ in range(a.reps)]
        js_wall = statistics.median(r[0] for r in js_runs)
        js_cpu = statistics.median(r[1] for r in js_runs)
        js_steps = next((l.strip() for l in js_runs[0][2].splitlines() if l.strip().startswith("steps")), "")
        js_rows = read_csv(work / "ur5_joint_space.csv")
        # Pinocchio + scipy on the same motion: ABA with the URDF's damping, DOP853.
        ref_walls = []
        for _ in range(a.reps):
            calls[0] = 0
            start = time.perf_counter()
            sol = solve_ivp(f, (0.0, T_END), np.concatenate([POSE, np.zeros(n)]), method="DOP853",
                            t_eval=rows["t_s"], rtol=rtol, atol=atol)
            ref_walls.append(time.perf_counter() - start)
        assert sol.success, sol.message
        first = max(np.abs(rows[f"q{k + 1}_rad"][:101] - sol.y[k][:101]).max() for k in range(n))
        js_first = max(np.abs(js_rows[f"q{k + 1}_rad"][:101] - sol.y[k][:101]).max() for k in range(n))
        results.append((rtol, atol, wall, cpu, steps, statistics.median(ref_walls), calls[0], first,
                        np.abs(sol.y[n:]).max(), (js_wall, js_cpu, js_steps, js_first)))

    # 3. The import of a 7-DOF arm with meshes.
    xarm = ERD / "robots/xarm_description/urdf/xarm7.urdf"
    imports = []
    for k in range(a.reps):
        target = work / f"xarm7_{k}"
        imports.append(timed([a.bondsim, "import", "urdf", xarm, "--out", target, "--package", package]))
    parts = len(list((work / "xarm7_0" / "parts").glob("*.stl")))

    print(f"\n## UR5, {T_END:g} s passive from q = {POSE} rad, outputs every {OUTPUT} s, median of {a.reps}")
    print("| rtol, atol | bondsim run wall s (whole program) | CPU s | real-time factor wall (CPU) | "
          "Pinocchio ABA + scipy DOP853 wall s | its real-time factor | bondsim / Pinocchio wall | "
          "max q difference, first 1 s |")
    print("|---|---|---|---|---|---|---|---|")
    for rtol, atol, wall, cpu, steps, ref_wall, calls, first, speed, js in results:
        print(f"| {rtol:g}, {atol:g} | {wall:.3f} | {cpu:.3f} | {T_END / wall:.0f} ({T_END / cpu:.0f}) | "
              f"{ref_wall:.3f} ({calls} ABA calls) | {T_END / ref_wall:.0f} | {wall / ref_wall:.2f} | {first:.1e} rad |")
        print(f"|   bondsim {steps} | | | | | | | joint rates up to {speed:.0f} rad/s |")
        js_wall, js_cpu, js_steps, js_first = js
        print(f"|   joint space: | {js_wall:.3f} | {js_cpu:.3f} | {T_END / js_wall:.0f} ({T_END / js_cpu:.0f}) | | | "
              f"{js_wall / ref_wall:.2f} | {js_first:.1e} rad |")
        print(f"|   joint space {js_steps} | | | | | | | |")
    print(f"\n## import of xarm7 (7 joints, {parts} STL parts), median of {a.reps}")
    print(f"wall {statistics.median(r[0] for r in imports):.3f} s, CPU {statistics.median(r[1] for r in imports):.3f} s")


if __name__ == "__main__":
    main()

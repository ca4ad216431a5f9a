"""Helpers of the FMU tests: export a model with `bondsim export fmu`, run it with
`bondsim run`, read the CSV, and compare an FMPy result with it column by column."""

import csv
import os
import subprocess
import sys

import numpy as np


def run(cmd):
    """Runs a command; its output on failure, and the process."""
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}\n{p.stdout}{p.stderr}")
    return p


def export(bondsim, model, fmu):
    run([bondsim, "export", "fmu", model, "--out", fmu])
    return fmu


def validate(fmu):
    from fmpy.validation import validate_fmu
    problems = validate_fmu(fmu)
    if problems:
        sys.exit(f"FAIL: fmpy validate {fmu}:\n" + "\n".join(problems))
    print(f"fmpy validate {os.path.basename(fmu)}: no problems")


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


def cli_run(bondsim, model, out, *args):
    run([bondsim, "run", model, "--out", out, *args])
    return read_csv(out)


def compare(result, reference, columns, rel, what):
    """Every column at every row within rel times the column's peak |value| in the
    reference; prints the worst of each and fails if one is over."""
    t_fmu, t_ref = result["time"], reference["t_s"]
    if len(t_fmu) != len(t_ref) or np.max(np.abs(t_fmu - t_ref)) > 1e-9:
        sys.exit(f"FAIL: {what}: {len(t_fmu)} FMU rows against {len(t_ref)} CLI rows, or other times")
    worst = 0.0
    failed = []
    for c in columns:
        peak = np.max(np.abs(reference[c]))
        err = np.max(np.abs(result[c] - reference[c]))
        scaled = err / peak if peak > 0 else err
        worst = max(worst, scaled)
        line = f"  {c}: max |FMU - CLI| = {err:.3g} (peak {peak:.3g}, {scaled:.3g} of it)"
        print(line)
        if not scaled <= rel:
            failed.append(line)
    if failed:
        sys.exit(f"FAIL: {what}: over {rel} of the peak:\n" + "\n".join(failed))
    print(f"{what}: {len(columns)} outputs at {len(t_ref)} rows within {worst:.3g} of their peaks (bound {rel})")

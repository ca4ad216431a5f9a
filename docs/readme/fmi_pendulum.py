"""The README's FMI example: the impact pendulum exported as an FMU, run twice in FMPy
(with the model's friction and with mu = 0, a parameter set before initialisation), the
tip and the contact force written to one CSV and drawn by `bondsim plot`.

usage: build/python/bin/python docs/readme/fmi_pendulum.py BONDSIM OUT_DIR"""

import csv
import os
import subprocess
import sys

from fmpy import simulate_fmu

bondsim, out = sys.argv[1:3]
os.makedirs(out, exist_ok=True)
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
fmu = os.path.join(out, "impact_pendulum.fmu")
subprocess.run([bondsim, "export", "fmu", os.path.join(root, "models", "impact_pendulum"), "--out", fmu], check=True)

friction = simulate_fmu(fmu, stop_time=1.0, output_interval=1e-3)
frictionless = simulate_fmu(fmu, stop_time=1.0, output_interval=1e-3, start_values={"mu": 0.0})

table = os.path.join(out, "fmi_pendulum.csv")
with open(table, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["t_s", "tip_y_mm", "frictionless_tip_y_mm", "normal_force_N", "frictionless_normal_force_N"])
    for a, b in zip(friction, frictionless):
        w.writerow([repr(float(a["time"])), repr(float(a["tip_y_mm"])), repr(float(b["tip_y_mm"])),
                    repr(float(a["normal_force_N"])), repr(float(b["normal_force_N"]))])
subprocess.run([bondsim, "plot", table, "tip_y_mm,frictionless_tip_y_mm",
                "normal_force_N,frictionless_normal_force_N", "--out", os.path.join(out, "fmi-pendulum.png"),
                "--title", "impact pendulum FMU in FMPy: mu = 0.3 and mu = 0"], check=True)

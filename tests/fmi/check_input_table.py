"""An input driven by FMPy from a table equals the same input written into the model:
msd_driven.fmu with its input F_N set from a table of steps (at 0.25, 0.8, 1.4 s)
against `bondsim run msd_scheduled.bgm`, whose force is those steps as if() events.

usage: check_input_table.py BONDSIM MODELS_DIR WORKDIR"""

import os
import sys

import numpy as np
from fmpy import simulate_fmu

import fmu_check

# The FMU restarts at the communication point where the input changes; the model with
# the schedule locates the same instant by root finding (to ~1e-14 s) and restarts
# there: the two integrate the same piecewise-smooth solution with the model's rtol of
# 1e-10.  Measured: 6.3e-9 of the peak (FMPy's interpolated table moves the input by an
# ulp at some steps, each a restart of the FMU); the bound is the 1e-7.
REL = 1e-7

bondsim, models, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
fmu = fmu_check.export(bondsim, os.path.join(models, "msd_driven.bgm"), os.path.join(work, "msd_driven.fmu"))
fmu_check.validate(fmu)
# Repeated times are steps: FMPy applies the value after the step from that time on.
table = np.array([(0.0, 0.0), (0.25, 0.0), (0.25, 3.0), (0.8, 3.0), (0.8, -1.5), (1.4, -1.5), (1.4, 0.5),
                  (2.0, 0.5)], dtype=[("time", np.float64), ("F_N", np.float64)])
result = simulate_fmu(fmu, stop_time=2.0, output_interval=1e-3, input=table, output=["x_m", "v_mps", "F_N"])
reference = fmu_check.cli_run(bondsim, os.path.join(models, "msd_scheduled.bgm"), os.path.join(work, "msd_scheduled.csv"))
# The input really moved the mass: the force the FMU held over the step ending at each
# row (FMPy sets it at the step's start), and a response of the size 3 N / k = 6 cm.
start = np.maximum(result["time"] - 1e-3, 0.0)
expect_F = np.where(start < 0.25 - 1e-9, 0.0, np.where(start < 0.8 - 1e-9, 3.0, np.where(start < 1.4 - 1e-9, -1.5, 0.5)))
# (FMPy interpolates the table linearly between its rows: 3 comes out as 3 + 4e-16 at
# some times.)
if not np.max(np.abs(result["F_N"] - expect_F)) <= 1e-12:
    sys.exit("FAIL: the FMU's input F_N does not follow the table")
if not np.max(np.abs(reference["x_m"])) > 0.05:
    sys.exit("FAIL: the scheduled force moved the mass less than 5 cm")
fmu_check.compare(result, reference, ["x_m", "v_mps"], REL, "msd_driven (input from a table) against msd_scheduled")

"""An exported model simulated by FMPy at 1 ms communication steps equals `bondsim run`
of the same model at 1 ms rows, at every row and output, within 1e-7 of each output's
peak; the FMU passes `fmpy validate`.

usage: check_against_run.py BONDSIM MODEL WORKDIR [T_END]"""

import os
import sys

from fmpy import simulate_fmu, read_model_description

import fmu_check

# Both integrate the model with its own tolerances through the same engine; the FMU
# stops nowhere but at events (IDA's steps run past communication points, which are
# read from the step's interpolant as the CLI's rows are), so the two agree to rounding
# except where the initial step's scale differs.  1e-7 of the peak is the bound.
REL = 1e-7

bondsim, model, work = sys.argv[1:4]
t_end = float(sys.argv[4]) if len(sys.argv) > 4 else None
os.makedirs(work, exist_ok=True)
name = os.path.splitext(os.path.basename(model))[0]
fmu = fmu_check.export(bondsim, model, os.path.join(work, name + ".fmu"))
fmu_check.validate(fmu)

md = read_model_description(fmu)
outputs = [v.name for v in md.modelVariables if v.causality == "output"]
stop = t_end if t_end is not None else float(md.defaultExperiment.stopTime)
result = simulate_fmu(fmu, stop_time=stop, output_interval=1e-3, output=outputs)
args = ["--output-interval", "0.001"] + (["--t-end", str(t_end)] if t_end is not None else [])
reference = fmu_check.cli_run(bondsim, model, os.path.join(work, name + ".csv"), *args)
fmu_check.compare(result, reference, outputs, REL, f"{name}: FMPy against bondsim run")

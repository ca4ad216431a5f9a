"""Several instances of one FMU in one process, with different parameters, each equal
to `bondsim run --set` of its parameter; fmi2Reset starts an instance afresh (a new
parameter value taken); fmi2GetFMUstate / fmi2SetFMUstate go back to a saved time.

usage: check_instances.py BONDSIM MODEL WORKDIR"""

import os
import shutil
import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

import fmu_check

# As check_against_run.py: the same engine and tolerances on both sides.
REL = 1e-7

bondsim, model, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
fmu = fmu_check.export(bondsim, model, os.path.join(work, "instances.fmu"))
unzipped = extract(fmu)
md = read_model_description(unzipped)
vr = {v.name: v.valueReference for v in md.modelVariables}
outputs = [v.name for v in md.modelVariables if v.causality == "output"]
stop, dt = 2.0, 1e-3
n = int(round(stop / dt))


def new_instance(name):
    return FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                     instanceName=name)


def initialise(f, k):
    f.setupExperiment(tolerance=float(md.defaultExperiment.tolerance), startTime=0.0, stopTime=stop)
    f.setReal([vr["k"]], [k])
    f.enterInitializationMode()
    f.exitInitializationMode()


def sample(f):
    return [0.0] + f.getReal([vr[c] for c in outputs])


def as_result(rows):
    a = np.array(rows)
    r = {"time": a[:, 0]}
    for i, c in enumerate(outputs):
        r[c] = a[:, i + 1]
    return r


def reference(k):
    return fmu_check.cli_run(bondsim, model, os.path.join(work, f"k{k}.csv"), "--output-interval", str(dt),
                             "--t-end", str(stop), "--set", f"k={k}")


a, b = new_instance("a"), new_instance("b")
a.instantiate()
b.instantiate()
initialise(a, 50.0)
initialise(b, 80.0)
rows_a, rows_b = [sample(a)], [sample(b)]
saved, rows_b_after = None, []
for i in range(n):  # the two instances step in turn
    t = i * dt
    a.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
    b.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
    rows_a.append(sample(a))
    rows_b.append(sample(b))
    rows_a[-1][0] = rows_b[-1][0] = (i + 1) * dt
    if i + 1 == n // 2:
        saved = b.getFMUstate()
fmu_check.compare(as_result(rows_a), reference(50.0), outputs, REL, "instance a (k = 50)")
fmu_check.compare(as_result(rows_b), reference(80.0), outputs, REL, "instance b (k = 80), stepped beside a")
if not np.max(np.abs(np.array(rows_a)[:, 1] - np.array(rows_b)[:, 1])) > 1e-3:
    sys.exit("FAIL: the two instances' outputs do not differ: they share their parameters")

# Back to the middle of b's run: the second half again.  The state is restored with a
# restart there (a new BDF start), so the repeat differs from the first pass by the
# integration error only: measured 6.1e-10 of the peak; bound 1e-7 as above.
b.setFMUstate(saved)
b.freeFMUstate(saved)
again = [sample(b)]
again[0][0] = (n // 2) * dt
for i in range(n // 2, n):
    b.doStep(currentCommunicationPoint=i * dt, communicationStepSize=dt)
    again.append(sample(b))
    again[-1][0] = (i + 1) * dt
first_half = as_result(rows_b[n // 2:])
repeat = as_result(again)
for c in outputs:
    peak = np.max(np.abs(first_half[c]))
    err = np.max(np.abs(repeat[c] - first_half[c]))
    print(f"  b after fmi2SetFMUstate, {c}: max difference {err:.3g} ({err / peak:.3g} of the peak)")
    if not err <= REL * peak:
        sys.exit(f"FAIL: the run from the restored state differs by {err} in {c}")

# fmi2Reset: a starts again from the beginning and takes a new parameter value.
a.reset()
initialise(a, 120.0)
rows = [sample(a)]
for i in range(n):
    a.doStep(currentCommunicationPoint=i * dt, communicationStepSize=dt)
    rows.append(sample(a))
    rows[-1][0] = (i + 1) * dt
fmu_check.compare(as_result(rows), reference(120.0), outputs, REL, "instance a after fmi2Reset (k = 120)")
for f in (a, b):
    f.terminate()
    f.freeInstance()
shutil.rmtree(unzipped, ignore_errors=True)
print("PASS")

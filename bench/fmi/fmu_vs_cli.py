"""The impact pendulum (models/impact_pendulum, 1 s, 20 events) driven by FMPy at 1 ms
communication steps against `bondsim run` with 1 ms rows, medians of REPS rounds that
interleave the two.  The FMU's own time is what its functions take (instantiate: parse
and elaborate; initialisation: analyse, compile, consistent start; every fmi2DoStep and
the fmi2GetReal of all outputs after it, called through ctypes directly), timed around
each call; FMPy's own loop and wrappers are left out.  The CLI's is the whole process (load, analysis, run, CSV) and the integration
alone (`--stats` wall time).  Target: the FMU's own time <= 2x the CLI's.

usage: fmu_vs_cli.py BONDSIM FMU_WORKDIR [REPS]"""

import os
import statistics
import subprocess
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2Real, fmi2True, fmi2ValueReference

bondsim, work = sys.argv[1:3]
reps = int(sys.argv[3]) if len(sys.argv) > 3 else 5
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
model = os.path.join(root, "models", "impact_pendulum")
os.makedirs(work, exist_ok=True)
fmu = os.path.join(work, "impact_pendulum.fmu")
subprocess.run([bondsim, "export", "fmu", model, "--out", fmu], check=True, capture_output=True)
unzipped = extract(fmu)
md = read_model_description(unzipped)
outputs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
dt, stop = 1e-3, float(md.defaultExperiment.stopTime)
n = int(round(stop / dt))


def run_cli():
    start = time.perf_counter()
    p = subprocess.run([bondsim, "run", model, "--out", os.path.join(work, "cli.csv"), "--output-interval", "0.001",
                        "--stats"], check=True, capture_output=True, text=True)
    total = time.perf_counter() - start
    wall = [float(l.split(":")[1].split()[0]) for l in p.stdout.splitlines() if l.startswith("wall time")]
    return total, wall[0]


def run_fmu():
    f = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="bench")
    t0 = time.perf_counter()
    f.instantiate()
    f.setupExperiment(tolerance=float(md.defaultExperiment.tolerance), startTime=0.0, stopTime=stop)
    f.enterInitializationMode()
    f.exitInitializationMode()
    f.getReal(outputs)
    setup = time.perf_counter() - t0
    # The library's own functions through ctypes with arrays made once: FMPy's Python
    # wrappers (argument conversion, status checks) are the importer's cost, not the FMU's.
    do_step, get_real = f.dll.fmi2DoStep, f.dll.fmi2GetReal
    vrs = (fmi2ValueReference * len(outputs))(*outputs)
    values = (fmi2Real * len(outputs))()
    steps = 0.0
    for i in range(n):
        s = time.perf_counter()
        status = do_step(f.component, i * dt, dt, fmi2True)
        status |= get_real(f.component, vrs, len(outputs), values)
        steps += time.perf_counter() - s
        if status != 0:
            sys.exit(f"bench: fmi2DoStep or fmi2GetReal failed at t = {i * dt}")
    f.terminate()
    f.freeInstance()
    return setup + steps, steps


cli_total, cli_run, fmu_total, fmu_steps = [], [], [], []
for r in range(reps):
    a, b = run_cli()
    cli_total.append(a)
    cli_run.append(b)
    c, d = run_fmu()
    fmu_total.append(c)
    fmu_steps.append(d)
    print(f"round {r + 1}/{reps}: CLI {a:.3f} s (integration {b:.3f} s), FMU {c:.3f} s (steps {d:.3f} s)",
          file=sys.stderr)
m = statistics.median
print(f"# impact pendulum, {n} steps of 1 ms, medians of {reps}")
print("| | CLI (bondsim run) | FMU in FMPy | FMU / CLI |")
print("|---|---|---|---|")
print(f"| whole: process / FMU functions | {m(cli_total):.3f} s | {m(fmu_total):.3f} s | {m(fmu_total) / m(cli_total):.2f} |")
print(f"| integration: --stats wall / fmi2DoStep+fmi2GetReal | {m(cli_run):.3f} s | {m(fmu_steps):.3f} s | "
      f"{m(fmu_steps) / m(cli_run):.2f} |")

"""Every error is fmi2Error with a message through the logger, never a crash: a
parameter value the model rejects (the message `bondsim run --set` prints for it: the
model's FILE:LINE:COL for a model error, the engine's text for a failed initialisation),
a parameter set after initialisation, a value that is not a number, a communication
point that is not the FMU's time; after fmi2Reset the instance runs again.

usage: check_errors.py BONDSIM MODEL WORKDIR PARAMETER VALUE"""

import os
import re
import shutil
import subprocess
import sys

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, calloc, free
from fmpy.logging import addLoggerProxy
from ctypes import byref

import fmu_check

bondsim, model, work, parameter, value = sys.argv[1:6]
os.makedirs(work, exist_ok=True)
fmu = fmu_check.export(bondsim, model, os.path.join(work, "errors.fmu"))
unzipped = extract(fmu)
md = read_model_description(unzipped)
vr = {v.name: v.valueReference for v in md.modelVariables}

messages = []


def logger(env, instance, status, category, message):
    messages.append((status, category.decode(), message.decode()))


callbacks = fmi2CallbackFunctions()
callbacks.logger = fmi2CallbackLoggerTYPE(logger)
callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
addLoggerProxy(byref(callbacks))


def instance(name):
    f = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    f.instantiate(callbacks=callbacks)
    f.setupExperiment(startTime=0.0, stopTime=1.0)
    return f


def expect_error(what, call, pattern):
    messages.clear()
    try:
        call()
    except FMICallException as e:
        if e.status != 3:
            sys.exit(f"FAIL: {what}: status {e.status}, expected fmi2Error (3)")
    else:
        sys.exit(f"FAIL: {what}: no error")
    text = "\n".join(m for s, c, m in messages if s == 3)
    if not re.search(pattern, text):
        sys.exit(f"FAIL: {what}: logged {messages!r}, expected a message matching {pattern!r}")
    print(f"{what}: fmi2Error, logged: {text.splitlines()[0]}")


# The message `bondsim run --set` gives for the same value: a model error's FILE:LINE:COL
# (with the FMU's copy of the model file in place of the original), else the engine's
# text (an initialisation failure, naming equations of that copy), without the CLI's row
# count.
cli = subprocess.run([bondsim, "run", model, "--out", os.path.join(work, "bad.csv"), "--set", f"{parameter}={value}"],
                     capture_output=True, text=True)
if cli.returncode == 0:
    sys.exit(f"FAIL: bondsim run --set {parameter}={value} succeeded, expected the model to reject it")
first = cli.stderr.strip().splitlines()[0]
located = re.match(r"(.*?):(\d+):(\d+): error: (.*)", first)
if located:
    name = os.path.basename(located.group(1))
    pattern = (r"/resources/model/" + re.escape(name) + ":" + located.group(2) + ":" + located.group(3) +
               ": error: " + re.escape(located.group(4)))
else:
    text = re.sub(r"^bondsim: error: ", "", first)
    text = re.sub(r"; \d+ rows written to .*$", "", text)
    # The equations it names are located in the FMU's copy of the model file.
    pieces, at = [], 0
    for m in re.finditer(r"(\S*/)?([^/\s]+\.bgm):(\d+):(\d+)", text):
        pieces.append(re.escape(text[at:m.start()]))
        pieces.append(r"\S*/resources/model/" + re.escape(f"{m.group(2)}:{m.group(3)}:{m.group(4)}"))
        at = m.end()
    pieces.append(re.escape(text[at:]))
    pattern = "".join(pieces)
print(f"bondsim run --set {parameter}={value}: {first}")

f = instance("bad_parameter")
f.setReal([vr[parameter]], [float(value)])
f.enterInitializationMode()
expect_error(f"{parameter} = {value}", f.exitInitializationMode, pattern)
expect_error("fmi2DoStep after the failure", lambda: f.doStep(0.0, 0.001), "after a failure")
f.reset()  # the instance is usable again
f.setupExperiment(startTime=0.0, stopTime=1.0)
f.enterInitializationMode()
f.exitInitializationMode()
f.doStep(0.0, 0.001)
expect_error("a parameter after initialisation", lambda: f.setReal([vr[parameter]], [1.0]),
             f"parameter {re.escape(parameter)} after initialisation")
expect_error("NaN for a parameter", lambda: f.setReal([vr[parameter]], [float("nan")]), "expected a finite number")
expect_error("a communication point not the FMU's time", lambda: f.doStep(0.5, 0.001),
             r"found communication point 0.5 s, expected the FMU's time 0.001 s")
expect_error("an output set", lambda: f.setReal([0], [1.0]), "found a value for output")
expect_error("a value reference out of range", lambda: f.getReal([len(md.modelVariables) + 5]),
             "found value reference")
f.terminate()
f.freeInstance()
shutil.rmtree(unzipped, ignore_errors=True)
print("PASS")

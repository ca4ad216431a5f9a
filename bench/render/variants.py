#!/usr/bin/env python3
"""Process-wide settings of the renderer, compared fairly on a shared machine: llvmpipe's
rasteriser threads (LP_NUM_THREADS, read once per process) and glibc's malloc tuning
can only change between processes, so each variant is a separate bench_render run, and
the variants are interleaved (A B C A B C ...) so that a change in the machine's load
hits all of them alike.  Prints the median frames/s per variant and mode.
usage: variants.py BENCH_RENDER REPEATS OUT_DIR"""

import json
import os
import statistics
import subprocess
import sys
import tempfile

VARIANTS = [
    ("LP_NUM_THREADS=0 (rasterise on the calling thread)", {"LP_NUM_THREADS": "0"}, []),
    ("LP_NUM_THREADS=1", {"LP_NUM_THREADS": "1"}, []),
    ("LP_NUM_THREADS=2 (llvmpipe's default here: one per core)", {"LP_NUM_THREADS": "2"}, []),
    ("LP_NUM_THREADS=0, malloc tuning off", {"LP_NUM_THREADS": "0"}, ["--no-malloc-tuning"]),
    ("LP_NUM_THREADS=2, malloc tuning off", {"LP_NUM_THREADS": "2"}, ["--no-malloc-tuning"]),
]
MODES = ["render, no AA", "render+PNG, no AA", "render, fxaa", "render+PNG, fxaa", "render, 4x AA",
         "render+PNG, 4x AA"]


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.splitlines()[-1])
    bench, repeats, out_dir = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    rates = {(v[0], m): [] for v in VARIANTS for m in MODES}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(repeats):
            for name, env, flags in VARIANTS:
                result = os.path.join(tmp, "r.json")
                subprocess.run([bench, "--repeats", "1", "--out-dir", out_dir, "--json", result,
                                "--modes", ";".join(MODES)] + flags,
                               env={**os.environ, **env}, check=True, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
                with open(result) as f:
                    for row in json.load(f)["results"]:
                        rates[(name, row["mode"])].append(row["fps_median"])
            print(f"  variants: round {r + 1}/{repeats} done", file=sys.stderr, flush=True)
    print(f"{'variant':58s} " + " ".join(f"{m:>18s}" for m in MODES))
    for name, _, _ in VARIANTS:
        print(f"{name:58s} " + " ".join(f"{statistics.median(rates[(name, m)]):18.1f}" for m in MODES))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Prints bench_render's and vtk_baseline.py's results side by side: per mode, the median
over all rounds and the ratio bondsim / VTK (run.sh calls this).
usage: compare.py --ours A.json [B.json ...] [--vtk X.json [Y.json ...]]"""

import argparse
import json
import statistics


def collect(paths):
    rates, meta = {}, None
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        meta = meta or data
        for r in data["results"]:
            rates.setdefault(r["mode"], []).extend(r["fps_all"])
    return rates, meta


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ours", nargs="+", required=True)
    parser.add_argument("--vtk", nargs="*", default=[])
    args = parser.parse_args()
    ours, meta = collect(args.ours)
    theirs, vtk_meta = collect(args.vtk) if args.vtk else ({}, None)
    rounds = len(args.ours)
    print(f"\n{meta['frames']} frames {meta['width']}x{meta['height']}, {meta['triangles']} triangles, "
          f"{meta['gl']}" + (f"; VTK {vtk_meta['version']}" if vtk_meta else "") +
          f"; medians of {rounds} interleaved rounds, frames/s")
    print(f"{'mode':34s} {'bondsim':>9s} {'VTK':>9s} {'ratio':>7s}")
    for mode, rates in ours.items():
        mine = statistics.median(rates)
        vtk = statistics.median(theirs[mode]) if mode in theirs else None
        ratio = f"{mine / vtk:6.2f}x" if vtk else "      -"
        vtk_text = f"{vtk:9.1f}" if vtk else "        -"
        print(f"{mode:34s} {mine:9.1f} {vtk_text} {ratio}")


if __name__ == "__main__":
    main()

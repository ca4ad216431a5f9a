#!/usr/bin/env python3
"""Prints bench_render's and vtk_baseline.py's results side by side: medians and the
ratio bondsim / VTK for each mode both ran (run.sh calls this)."""

import json
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: compare.py BONDSIM.json VTK.json")
    with open(sys.argv[1]) as f:
        ours = json.load(f)
    try:
        with open(sys.argv[2]) as f:
            theirs = {r["mode"]: r["fps_median"] for r in json.load(f)["results"]}
    except FileNotFoundError:
        theirs = {}
    print(f"\n{ours['frames']} frames {ours['width']}x{ours['height']}, {ours['triangles']} triangles, "
          f"{ours['gl']}; medians, frames/s")
    print(f"{'mode':34s} {'bondsim':>9s} {'VTK':>9s} {'ratio':>7s}")
    for r in ours["results"]:
        vtk = theirs.get(r["mode"])
        ratio = f"{r['fps_median'] / vtk:6.2f}x" if vtk else "      -"
        vtk_text = f"{vtk:9.1f}" if vtk else "        -"
        print(f"{r['mode']:34s} {r['fps_median']:9.1f} {vtk_text} {ratio}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""VTK baseline for bench_render: renders the scene bench_render exported (--export DIR)
with VTK's off-screen OSMesa window, the same STL meshes, per-frame body matrices,
camera and image size, and prints frames/s, render-only and render+PNG, with and
without multisampling.  Run by run.sh inside a venv that has pip's `vtk`.

Render-only includes reading the pixels back into memory (vtkRenderWindow.
GetRGBACharPixelData), as bondsim's render-only mode does (the frame is an Image in
memory); render+PNG writes each frame with vtkPNGWriter at its default settings."""

import argparse
import json
import os
import statistics
import struct
import sys
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkOSOpenGLRenderWindow")
import vtk  # noqa: E402  (the window class must be chosen before import)


def load(export_dir):
    with open(os.path.join(export_dir, "scene.json")) as f:
        scene = json.load(f)
    n_bodies = len(scene["bodies"])
    with open(os.path.join(export_dir, "poses.f64"), "rb") as f:
        raw = f.read()
    count = scene["frames"] * n_bodies * 16
    if len(raw) != count * 8:
        sys.exit(f"vtk_baseline: poses.f64 has {len(raw)} bytes, expected {count * 8}")
    values = struct.unpack(f"<{count}d", raw)
    poses = [[values[(k * n_bodies + b) * 16:(k * n_bodies + b + 1) * 16] for b in range(n_bodies)]
             for k in range(scene["frames"])]
    return scene, poses


def make_window(scene, export_dir, samples):
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(samples)
    window.SetSize(scene["width"], scene["height"])
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(*scene["background"])
    window.AddRenderer(renderer)
    actors = []
    for body in scene["bodies"]:
        reader = vtk.vtkSTLReader()
        reader.SetFileName(os.path.join(export_dir, body["stl"]))
        normals = vtk.vtkPolyDataNormals()  # smooth shading like bondsim's per-vertex normals
        normals.SetInputConnection(reader.GetOutputPort())
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputConnection(normals.GetOutputPort())
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*body["color"])
        if scene.get("cull_back_faces", True):
            actor.GetProperty().BackfaceCullingOn()
        renderer.AddActor(actor)
        actors.append(actor)
    cam = scene["camera"]
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*cam["eye"])
    camera.SetFocalPoint(*cam["target"])
    camera.SetViewUp(*cam["up"])
    camera.SetViewAngle(cam["fov_y_deg"])
    camera.SetClippingRange(cam["near_mm"], cam["far_mm"])
    renderer.ResetCameraClippingRangeOff() if hasattr(renderer, "ResetCameraClippingRangeOff") else None
    return window, renderer, actors


def set_pose(actors, frame):
    for actor, m in zip(actors, frame):
        matrix = vtk.vtkMatrix4x4()
        matrix.DeepCopy(m)
        actor.SetUserMatrix(matrix)


def run(scene, poses, export_dir, samples, png_dir):
    window, renderer, actors = make_window(scene, export_dir, samples)
    cam = scene["camera"]
    for frame in poses[:5]:  # warm-up: shader compilation, buffer upload
        set_pose(actors, frame)
        renderer.GetActiveCamera().SetClippingRange(cam["near_mm"], cam["far_mm"])
        window.Render()
    w, h = scene["width"], scene["height"]
    grabber = writer = None
    if png_dir:
        os.makedirs(png_dir, exist_ok=True)
        grabber = vtk.vtkWindowToImageFilter()
        grabber.SetInput(window)
        grabber.ReadFrontBufferOff()
        writer = vtk.vtkPNGWriter()
        writer.SetInputConnection(grabber.GetOutputPort())
    start = time.perf_counter()
    for k, frame in enumerate(poses):
        set_pose(actors, frame)
        renderer.GetActiveCamera().SetClippingRange(cam["near_mm"], cam["far_mm"])
        window.Render()
        if writer:
            grabber.Modified()
            writer.SetFileName(os.path.join(png_dir, f"vtk_{k:05d}.png"))
            writer.Write()
        else:
            window.GetRGBACharPixelData(0, 0, w - 1, h - 1, 0)
    return len(poses) / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("export_dir")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--png-dir", default="vtk-frames")
    parser.add_argument("--json", help="write results here")
    parser.add_argument("--only", default="", help="run only modes whose name contains this")
    args = parser.parse_args()
    scene, poses = load(args.export_dir)
    probe_window, _, _ = make_window(scene, args.export_dir, 0)
    probe_window.Render()
    print(f"VTK {vtk.vtkVersion.GetVTKVersion()}, {probe_window.GetClassName()}, "
          f"{len(poses)} frames {scene['width']}x{scene['height']}, {args.repeats} repeats")
    modes = [("render, 4x AA", 4, None), ("render, no AA", 0, None),
             ("render+PNG, 4x AA", 4, args.png_dir), ("render+PNG, no AA", 0, args.png_dir)]
    results = []
    print(f"{'mode':32s} {'frames/s':>12s} {'ms/frame':>12s}")
    for name, samples, png in modes:
        if args.only and args.only not in name:
            continue
        rates = []
        for r in range(args.repeats):
            rates.append(run(scene, poses, args.export_dir, samples, png))
            print(f"  {name}: repeat {r + 1}/{args.repeats} {rates[-1]:.1f} frames/s", file=sys.stderr)
        rate = statistics.median(rates)
        print(f"{name:32s} {rate:12.1f} {1e3 / rate:12.2f}", flush=True)
        results.append({"mode": name, "fps_median": rate, "fps_all": rates})
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"renderer": "vtk", "version": vtk.vtkVersion.GetVTKVersion(), "results": results}, f, indent=2)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Seed corpora for the fuzz harnesses, from the files the project ships.

    fuzz/make_seeds.py OUT     ->  OUT/protocol, OUT/model_language, OUT/scene_script,
                                   OUT/trajectory_csv, OUT/mesh_soup

protocol: every example frame of docs/protocol.md section 4 (hex), alone (first byte 0:
one frame) and the version-1 and version-2 sessions they make (first byte 1 and 0x3f:
a stream fed in chunks of 1 and 32 bytes).  model_language: every .bgm under models/
and tests/.  scene_script: scripts/*.scn.  trajectory_csv: the example of
docs/rendering.md and a CSV with the dynamics' header (joint byte first: 6 revolute
joints, 1 prismatic).  mesh_soup: models/parts/*.stl (binary STL).
"""
import pathlib
import re
import sys

root = pathlib.Path(__file__).resolve().parent.parent
out = pathlib.Path(sys.argv[1])


def write(kind, name, data):
    d = out / kind
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data)


# docs/protocol.md: "**NAME** ..." then a ``` block of hex pairs (comments after them).
doc = (root / "docs/protocol.md").read_text()
frames = []
examples = doc[doc.index("## 4."):doc.index("## 5.")]
for m in re.finditer(r"```\n(.*?)```", examples, re.S):
    name = re.findall(r"\*\*(\w+)\*\*", examples[: m.start()])[-1]
    data = bytearray()
    for line in m.group(1).splitlines():
        for tok in line.split():
            if re.fullmatch(r"[0-9a-f]{2}", tok):
                data.append(int(tok, 16))
            else:
                break
    if len(data) >= 28 and data[:4] == b"BSIM":
        frames.append((name, bytes(data)))
assert len(frames) >= 10, f"found only {len(frames)} example frames in docs/protocol.md"
for i, (name, data) in enumerate(frames):
    write("protocol", f"frame_{i:02d}_{name}", b"\x00" + data)
by_name = {}
for name, data in frames:
    by_name.setdefault(name, []).append(data)
v1 = by_name["HELLO"][0] + by_name["WELCOME"][0] + by_name["STATE"][0] + by_name["PROBE"][0] + by_name["BYE"][0]
v2 = by_name["HELLO"][1] + by_name["WELCOME"][1] + by_name["STATE"][0] + by_name["PROBE"][1]
for chunk_byte in (0x01, 0x3F):
    write("protocol", f"session_v1_{chunk_byte:02x}", bytes([chunk_byte]) + v1)
    write("protocol", f"session_v2_{chunk_byte:02x}", bytes([chunk_byte]) + v2)

for p in sorted(list(root.glob("models/**/*.bgm")) + list(root.glob("tests/**/*.bgm"))):
    write("model_language", p.relative_to(root).as_posix().replace("/", "_"), p.read_bytes())

for p in sorted(root.glob("scripts/*.scn")):
    write("scene_script", p.name, p.read_bytes())

render = (root / "docs/rendering.md").read_text()
example = render[render.index("t_s,q1_rad"):]
example = example[: example.index("```")]
write("trajectory_csv", "rendering_md", bytes([6]) + example.encode())
rows = ["t_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,tip_x_mm"]
for k in range(5):
    t = k * 0.001
    rows.append(",".join([f"{t:g}"] + [f"{0.1 * j * t:.9g}" for j in range(1, 7)] + ["815"]))
write("trajectory_csv", "six_revolute", bytes([6]) + ("\n".join(rows) + "\n").encode())
write("trajectory_csv", "one_prismatic", bytes([1 | 8]) + b"# a comment\nt_s,q1_mm\n0,0\n0.5,12.5\n0.5,13\n1,20\n")

for p in sorted(root.glob("models/parts/*.stl")):
    write("mesh_soup", p.name, p.read_bytes())

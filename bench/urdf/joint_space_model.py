"""A joint-space model of a URDF arm for the benchmark (bench/urdf/run.sh): the same robot
as `bondsim import urdf` writes, in 2n unknowns (the joint positions q<i> and rates v<i>)
instead of the multibody library's bodies and joints (156 unknowns for the UR5).  It is
written from Pinocchio's reading of the URDF (joint placements, axes, inertias), so
bondsim integrates the same motion as the reference, and shows what the engine does
with a smaller formulation of it.

The equations are the recursive Newton-Euler ones in the base frame, implicit in the
accelerations der(v<i>): for joint i with parent p, frame rotation R_i, origin p_i,
axis z_i (base frame),
    w_i  = w_p + z_i v_i,   al_i = al_p + z_i der(v_i) + (w_p x z_i) v_i
    a_i  = a_p + al_p x (p_i - p_p) + w_p x (w_p x (p_i - p_p))       (joint origin)
    ac_i = a_i + al_i x c_i + w_i x (w_i x c_i)                      (COM, c_i = R_i lever)
    f_i  = m_i (ac_i - g) + sum over children k of f_k
    n_i  = I_i al_i + w_i x I_i w_i + c_i x m_i (ac_i - g) + sum (n_k + (p_k - p_i) x f_k)
    z_i . n_i = tau<i> - damping<i> v<i>
Every quantity but q, v and der(v) is a signal, which the analysis substitutes.
Revolute joints only (Pinocchio's RX, RY, RZ and unaligned revolute).

    joint_space_model.py URDF OUT.bgm"""
import sys

import numpy as np
import pinocchio as pin


def vec(v):
    return "[" + "; ".join(repr(float(x)) for x in v) + "]"


def mat(m):
    return "[" + "; ".join(", ".join(repr(float(x)) for x in row) for row in m) + "]"


def rotation(joint, q):
    """The joint's rotation as an expression of the angle q, and its unit axis."""
    name = joint.shortname()
    fixed = {"JointModelRX": ("rotx", [1.0, 0, 0]), "JointModelRY": ("roty", [0, 1.0, 0]),
             "JointModelRZ": ("rotz", [0, 0, 1.0])}
    if name in fixed:
        f, axis = fixed[name]
        return f"{f}({q})", np.array(axis)
    if name == "JointModelRevoluteUnaligned":
        k = np.array(joint.extract().axis, dtype=float)
        kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        # Rodrigues: I + sin(q) K + (1 - cos(q)) K^2
        return f"(eye(3) + sin({q}) * {mat(kx)} + (1 - cos({q})) * {mat(kx @ kx)})", k
    raise SystemExit(f"joint_space_model.py: joint type {name} is not handled (revolute only)")


def model_text(pm, name):
    n = pm.njoints - 1
    out = [f"// A joint-space Newton-Euler model of {name}, written by bench/urdf/joint_space_model.py",
           f"model {name}_joint_space {{", "  parameter g = [0; 0; -9.81];   // m/s^2, base frame"]
    for i in range(1, n + 1):
        out += [f"  // {i}: {pm.names[i]}",
                f"  parameter q{i}_0 = 0;", f"  parameter v{i}_0 = 0;",
                f"  parameter tau{i} = 0;", f"  parameter damping{i} = 0;",
                f"  state q{i} = q{i}_0 \"rad\";", f"  state v{i} = v{i}_0 \"rad/s\";",
                f"  equation der(q{i}) = v{i};"]
    for i in range(1, n + 1):
        rot, axis = rotation(pm.joints[i], f"q{i}")
        place, parent, inertia = pm.jointPlacements[i], pm.parents[i], pm.inertias[i]
        r_parent = "eye(3)" if parent == 0 else f"R{parent}"
        p_parent = "[0; 0; 0]" if parent == 0 else f"p{parent}"
        out += [f"  signal R{i} = {r_parent} * {mat(place.rotation)} * {rot};",
                f"  signal p{i} = {p_parent} + {r_parent} * {vec(place.translation)};",
                f"  signal z{i} = R{i} * {vec(axis)};"]
        if parent == 0:
            out += [f"  signal w{i} = z{i} * v{i};", f"  signal al{i} = z{i} * der(v{i});",
                    f"  signal a{i} = [0; 0; 0];"]
        else:
            d = f"(p{i} - p{parent})"
            out += [f"  signal w{i} = w{parent} + z{i} * v{i};",
                    f"  signal al{i} = al{parent} + z{i} * der(v{i}) + cross(w{parent}, z{i}) * v{i};",
                    f"  signal a{i} = a{parent} + cross(al{parent}, {d}) + cross(w{parent}, cross(w{parent}, {d}));"]
        out += [f"  signal c{i} = R{i} * {vec(inertia.lever)};",
                f"  signal ac{i} = a{i} + cross(al{i}, c{i}) + cross(w{i}, cross(w{i}, c{i}));",
                f"  signal I{i} = R{i} * {mat(inertia.inertia)} * R{i}';",
                f"  signal fm{i} = {float(inertia.mass)!r} * (ac{i} - g);"]
    for i in range(n, 0, -1):
        children = [k for k in range(1, n + 1) if pm.parents[k] == i]
        force = f"fm{i}" + "".join(f" + f{k}" for k in children)
        moment = f"I{i} * al{i} + cross(w{i}, I{i} * w{i}) + cross(c{i}, fm{i})" + "".join(
            f" + n{k} + cross(p{k} - p{i}, f{k})" for k in children)
        out += [f"  signal f{i} = {force};", f"  signal n{i} = {moment};",
                f"  equation dot(z{i}, n{i}) = tau{i} - damping{i} * v{i};"]
    for i in range(1, n + 1):
        out += [f"  output q{i}_rad = q{i};", f"  output v{i}_radps = v{i};"]
    out += ["}"]
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__.rsplit("\n\n", 1)[-1])
    pm = pin.buildModelFromUrdf(sys.argv[1])
    with open(sys.argv[2], "w") as f:
        f.write(model_text(pm, pm.name))


if __name__ == "__main__":
    main()

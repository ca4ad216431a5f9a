"""Pinocchio references for imported URDF models: forward kinematics of link frames and
the joint motion under gravity, damping, Coulomb friction (regularised as the generated
model does) and constant efforts, integrated with scipy at rtol = atol = 1e-12.

Mimic joints: Pinocchio reads the URDF with every movable joint independent (mimic=False);
the reference then restricts the motion to q_full = G q + offset (G: one column per
independent joint, the multipliers in the mimic rows), so M_r = G' M G and the
generalised forces are G' (tau_full - nle): an independent route from the bond-graph
transformer the model uses.
"""
import numpy as np
import pinocchio as pin
from scipy.integrate import solve_ivp


class Reference:
    def __init__(self, urdf, joints, friction_speed=1e-3):
        """joints: `bondsim info --json`'s joint list (index, name, type, mimic_of, ...)."""
        self.model = pin.buildModelFromUrdf(str(urdf))
        self.data = self.model.createData()
        self.friction_speed = friction_speed
        self.floating = next((j for j in joints if j["type"] == "floating"), None)
        joints = [j for j in joints if j["type"] != "floating"]
        self.independent = sorted((j for j in joints if "mimic_of" not in j), key=lambda j: j["index"])
        self.all = sorted(joints, key=lambda j: j["index"])
        n, m = len(self.independent), len(self.all)
        column = {j["index"]: k for k, j in enumerate(self.independent)}
        self.G = np.zeros((m, n))
        self.offset = np.zeros(m)
        for r, j in enumerate(self.all):
            if "mimic_of" in j:
                self.G[r, column[j["mimic_of"]]] = j["multiplier"]
                self.offset[r] = j["offset"]
            else:
                self.G[r, column[j["index"]]] = 1.0
        self.damping = np.array([j["damping"] for j in self.all])
        self.friction = np.array([j["friction"] for j in self.all])
        self.ids = [self.model.getJointId(j["name"]) for j in self.all]
        for j, jid in zip(self.all, self.ids):
            assert jid < self.model.njoints, f"Pinocchio has no joint {j['name']}"
        self.n = n

    def full(self, q):
        return self.G @ np.asarray(q) + self.offset

    def configuration(self, q, base=None):
        """Pinocchio's q (continuous joints take cos, sin; a free base x, y, z and the
        quaternion of roll, pitch, yaw: R = Rz Ry Rx)."""
        qf = self.full(q)
        qp = pin.neutral(self.model)
        if self.floating is not None:
            fj = self.model.joints[self.model.getJointId(self.floating["name"])]
            x, y, z, roll, pitch, yaw = base
            R = pin.rpy.rpyToMatrix(roll, pitch, yaw)
            qp[fj.idx_q:fj.idx_q + 3] = [x, y, z]
            qp[fj.idx_q + 3:fj.idx_q + 7] = pin.Quaternion(R).coeffs()
        for angle, jid in zip(qf, self.ids):
            jm = self.model.joints[jid]
            if jm.nq == 2:
                qp[jm.idx_q], qp[jm.idx_q + 1] = np.cos(angle), np.sin(angle)
            else:
                qp[jm.idx_q] = angle
        return qp

    def velocity_rows(self):
        return [self.model.joints[jid].idx_v for jid in self.ids]

    def frame_origin(self, q, link):
        pin.framesForwardKinematics(self.model, self.data, self.configuration(q))
        return self.data.oMf[self.model.getFrameId(link)].translation.copy()

    def frame_origins(self, q, links, base=None):
        pin.framesForwardKinematics(self.model, self.data, self.configuration(q, base))
        return {l: self.data.oMf[self.model.getFrameId(l)].translation.copy() for l in links}

    def acceleration(self, q, v, tau):
        qp = self.configuration(q)
        rows = self.velocity_rows()
        vf = np.zeros(self.model.nv)
        vfull = self.G @ v
        vf[rows] = vfull
        M = pin.crba(self.model, self.data, qp)
        M = np.triu(M) + np.triu(M, 1).T
        h = pin.nle(self.model, self.data, qp, vf)
        Mj = M[np.ix_(rows, rows)]
        friction = -self.damping * vfull - self.friction * vfull / np.sqrt(vfull**2 + self.friction_speed**2)
        rhs = self.G.T @ (friction - h[rows]) + tau
        return np.linalg.solve(self.G.T @ Mj @ self.G, rhs)

    def simulate(self, q0, v0, tau, times, method="DOP853", tau_of_t=None, breaks=()):
        """tau: constant efforts; tau_of_t(t): more efforts as a function of time, smooth
        between the instants `breaks` (integrated one piece at a time, so that the
        adaptive steps never straddle a kink)."""
        n = self.n
        tau = np.asarray(tau, dtype=float)
        times = np.asarray(times, dtype=float)

        def f(t, x):
            total = tau if tau_of_t is None else tau + tau_of_t(t)
            return np.concatenate([x[n:], self.acceleration(x[:n], x[n:], total)])

        edges = [times[0]] + [b for b in breaks if times[0] < b < times[-1]] + [times[-1]]
        x = np.concatenate([q0, v0])
        q_out, v_out = [], []
        for k, (t0, t1) in enumerate(zip(edges[:-1], edges[1:])):
            last = k == len(edges) - 2
            inside = times[(times >= t0) & ((times <= t1) if last else (times < t1))]
            t_eval = inside if len(inside) and inside[-1] == t1 else np.append(inside, t1)
            sol = solve_ivp(f, (t0, t1), x, method=method, t_eval=t_eval, rtol=1e-12, atol=1e-12)
            assert sol.success, sol.message
            q_out.append(sol.y[:n, :len(inside)].T)
            v_out.append(sol.y[n:, :len(inside)].T)
            x = sol.y[:, -1]
        return np.concatenate(q_out), np.concatenate(v_out)

    def simulate_floating(self, q0, v0, base0, tau, times):
        """The free base and the joints (no mimic joints) in Pinocchio's own coordinates:
        d/dt (p, quat) from the base's local velocity, ABA for the accelerations.
        Returns the joints' positions and the base frame's position at the times."""
        assert self.G.shape[0] == self.n, "mimic joints on a free base are not referenced"
        m = self.model
        fj = m.joints[m.getJointId(self.floating["name"])]
        rows_q = [m.joints[jid].idx_q for jid in self.ids]
        rows_v = self.velocity_rows()
        assert all(m.joints[jid].nq == 1 for jid in self.ids)
        qp0 = self.configuration(q0, base0)

        def f(_t, y):
            qp, v = y[:m.nq], y[m.nq:]
            quat = qp[fj.idx_q + 3:fj.idx_q + 7] / np.linalg.norm(qp[fj.idx_q + 3:fj.idx_q + 7])
            R = pin.Quaternion(quat).toRotationMatrix()
            lin, ang = v[fj.idx_v:fj.idx_v + 3], v[fj.idx_v + 3:fj.idx_v + 6]
            x, y_, z, w = quat
            # quat' = quat * (0, ang) / 2, in (x, y, z, w) order.
            dquat = 0.5 * np.array([w * ang[0] + y_ * ang[2] - z * ang[1], w * ang[1] + z * ang[0] - x * ang[2],
                                    w * ang[2] + x * ang[1] - y_ * ang[0], -x * ang[0] - y_ * ang[1] - z * ang[2]])
            dq = np.zeros(m.nq)
            dq[fj.idx_q:fj.idx_q + 3] = R @ lin
            dq[fj.idx_q + 3:fj.idx_q + 7] = dquat
            dq[rows_q] = v[rows_v]
            tf = np.zeros(m.nv)
            vj = v[rows_v]
            tf[rows_v] = tau - self.damping * vj - self.friction * vj / np.sqrt(vj**2 + self.friction_speed**2)
            qn = qp.copy()
            qn[fj.idx_q + 3:fj.idx_q + 7] = quat
            return np.concatenate([dq, pin.aba(m, self.data, qn, v, tf)])

        v_init = np.zeros(m.nv)
        v_init[rows_v] = v0
        sol = solve_ivp(f, (times[0], times[-1]), np.concatenate([qp0, v_init]), method="DOP853", t_eval=times,
                        rtol=1e-12, atol=1e-12)
        assert sol.success, sol.message
        return sol.y[rows_q].T, sol.y[fj.idx_q:fj.idx_q + 3].T

    def rnea(self, q, v, a):
        """Joint efforts of the independent joints for a prescribed motion (mimics follow),
        with what the joints' damping and friction take."""
        qp = self.configuration(q)
        rows = self.velocity_rows()
        vf = np.zeros(self.model.nv)
        af = np.zeros(self.model.nv)
        vf[rows] = self.G @ v
        af[rows] = self.G @ a
        tau = pin.rnea(self.model, self.data, qp, vf, af)
        vfull = self.G @ v
        friction = self.damping * vfull + self.friction * vfull / np.sqrt(vfull**2 + self.friction_speed**2)
        return self.G.T @ (tau[rows] + friction)

"""Checks of the raft mapping to YADE (the rafts paper), used by the test suite.

    yade -n -x yade_scripts/raft_checks.py pair      # bridge force vs gap, rupture, re-forming
    yade -n -x yade_scripts/raft_checks.py relax     # one sphere relaxing to the shear flow

Each prints one line ``AGGLO_RAFT_CHECK <json>``.  The material and the
engines are those of raft2d.py (same parameters, same time-unit rescale).
"""

import json
import math
import os
import sys

# under `yade -x` __file__ is /usr/bin/yade; the script is sys.argv[0]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__ if __file__.endswith(".py") else sys.argv[0])))

import raft2d  # noqa: E402
from raft2d import DEFAULTS  # noqa: E402
from yade import Matrix3, O, utils  # noqa: E402
from yade.wrapper import (  # noqa: E402
    Bo1_Sphere_Aabb,
    ForceResetter,
    Ig2_Sphere_Sphere_ScGeom,
    InsertionSortCollider,
    InteractionLoop,
    Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys,
    Law2_ScGeom_ViscElCapPhys_Basic,
    LinearDragEngine,
    NewtonIntegrator,
    ViscElCapMat,
)

R1, R2 = 1.0 / 2.05, 1.05 / 2.05


def _setup(box: float, rho: float, gdot: float = 0.0, dt: float = DEFAULTS["dt"]) -> int:
    ts = DEFAULTS["time_scale"]
    O.reset()
    mat = O.materials.append(raft2d.material(DEFAULTS["kn"], rho * ts * ts))
    O.periodic = True
    O.cell.setBox(box, box, 5.0)
    O.engines = raft2d.engines(DEFAULTS["mu"] * ts, [])
    O.cell.homoDeform = 1
    O.cell.velGrad = Matrix3(0, gdot / ts, 0, 0, 0, 0, 0, 0, 0)
    O.dt = dt * ts
    return mat


def pair() -> dict:
    """Force on sphere 1 (R1) from sphere 2 (R2) along a sequence of gaps (both held)."""
    mat = _setup(20.0, DEFAULTS["rho"])
    a = O.bodies.append(utils.sphere((5, 5, 2.5), R1, material=mat))
    b = O.bodies.append(utils.sphere((5 + R1 + R2 + 0.05, 5, 2.5), R2, material=mat))
    for body in O.bodies:
        body.state.blockedDOFs = "xyzXYZ"
    rows = []
    # approach without touching, touch, separate through s*, come back without touching, touch again
    for gap in (0.05, -1e-4, 0.01, 0.05, 0.09, 0.099, 0.105, 0.05, -1e-4, 0.05):
        O.bodies[b].state.pos = (5 + R1 + R2 + gap, 5, 2.5)
        O.run(2, True)
        rows.append({"gap": gap, "fx": O.forces.f(a)[0]})
    return {"F0": 2 * math.pi * math.sqrt(R1 * R2), "kn": DEFAULTS["kn"], "rows": rows}


def relax(dt: float) -> dict:
    """One small sphere launched across the gradient boundary of the sheared cell.

    It starts at rest in the lab frame; YADE adds the flow velocity gdot y
    when the cell's velocity gradient is first applied, and vy0 is added here.
    """
    box, gdot, vy0 = 10.0, 0.5, 2.0
    rho = DEFAULTS["rho"]
    ts = DEFAULTS["time_scale"]
    mat = _setup(box, rho, gdot, dt)
    m = rho * 4.0 / 3.0 * math.pi * R1**3
    tau = m / (3.0 * math.pi * DEFAULTS["mu"] * R1)
    y0 = box - 0.5 * vy0 * tau
    b = O.bodies.append(utils.sphere((5, y0, 2.5), R1, material=mat))
    O.bodies[b].state.blockedDOFs = "zXYZ"
    O.engines[3].ids = [b]
    O.bodies[b].state.vel = (0, vy0 / ts, 0)  # rescaled units
    rows = []
    every = max(1, int(round(0.25 * tau / dt)))
    for _k in range(int(round(15 * tau / dt)) // every):
        O.run(every, True)
        s = O.bodies[b].state
        rows.append({"t": O.time / ts, "y": s.pos[1], "vx": s.vel[0] * ts, "vy": s.vel[1] * ts})
    return {"tau": tau, "gdot": gdot, "y0": y0, "vy0": vy0, "box": box, "dt": dt, "rows": rows}


if __name__ == "__main__":
    which = sys.argv[1] if len(sys.argv) > 1 else "pair"
    result = pair() if which == "pair" else relax(float(sys.argv[2]) if len(sys.argv) > 2 else DEFAULTS["dt"])
    print("AGGLO_RAFT_CHECK " + json.dumps(result))

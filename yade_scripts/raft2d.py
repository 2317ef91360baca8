"""2D wet granular raft in a linear shear flow (the rafts paper) on YADE's built-in engines.

Headless::

    yade -n -x yade_scripts/raft2d.py gdot=1 strain_skip=100 strain_sample=100 samples=20 out=run1

From the YADE console (or any Python that imports yade)::

    import sys; sys.path.insert(0, "yade_scripts"); from raft2d import run
    run(gdot=1.0, strain_skip=20, strain_sample=20, samples=5, out="run1")

Model (units of the seed: D = sigma = mu = 1, T0 = mu D / sigma), mapped to
YADE as measured in ../shared/notes/yade-facts.md and docs/scenes/raft.md:

- periodic cell, simple shear ``velGrad = gdot e_x e_y`` (Lees-Edwards),
  bodies blocked out of the plane (``blockedDOFs='zXYZ'``), sphere masses
  ``4/3 pi rho R^3`` (the seed's);
- drag of half-immersed spheres ``3 pi mu R (v - gdot y e_x)``:
  ``LinearDragEngine`` (relative to the cell's linear flow, prefactor
  ``6 pi nu R``, so ``nu = mu/2``), explicit: needs ``dt < 2 m/(3 pi mu R)``;
- capillary force ``2 pi sigma sqrt(Ri Rj)`` from contact until the gap
  exceeds ``s* = 0.1 D``: ``ViscElCapMat`` with ``CapillarType='Soulie'``,
  ``Vb = 124.8``, ``theta = -113.445``, ``gamma = 21.96``, which gives a force
  within 0.1 % of the constant one for gaps 0.01-0.099 D and ruptures at
  ``sCrit = 0.1 D`` (only s* = 0.1 D and sigma = 1 have such a mapping);
- repulsion: linear ``k_n delta`` (YADE has no sqrt-overlap law);
  ``k_n = 7000`` gives the soft core's overlap under the capillary force;
  the law switches the capillary force off while spheres overlap, so a
  bridged pair chatters around contact (documented deviation);
- time unit rescaled by ``time_scale`` (default 100: mu, rho, dt, gdot scaled
  so that forces and trajectories are the same) to avoid the collider runs
  that YADE forces when the cell changes fast in absolute units.

Writes to ``out``: ``frames.csv`` (step id type x y radius: positions as YADE
holds them, never wrapped), ``pairs.csv`` (step id1 id2 of every bridge:
created at contact, not yet ruptured), ``box.csv`` (step L shift: the cell's Lees-Edwards offset) and
``run.json`` (parameters, steps, wall time, steps per second); ids count
from 1 in the order of the initial state.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time

# under `yade -x` __file__ is /usr/bin/yade; the script is sys.argv[0]
_SELF = __file__ if __file__.endswith(".py") else sys.argv[0]
HERE = os.path.dirname(os.path.abspath(_SELF))

DEFAULTS = {
    "gdot": 1.0,
    "n": 1304,
    "area_fraction": 0.16,
    "ratio": 1.05,
    "sstar": 0.1,
    "sigma": 1.0,
    "mu": 1.0,
    "rho": 1.0,
    "dt": 1.0e-3,
    "kn": 7000.0,
    "strain_skip": 100.0,
    "strain_sample": 100.0,
    "samples": 20,
    "seed": 1,
    "initial": "",
    "out": ".",
    "time_scale": 100.0,
}


def _check(params: dict) -> None:
    if not params["gdot"] > 0:
        raise ValueError(f"gdot = {params['gdot']!r} is not allowed: the shear rate must be > 0 (units 1/T0)")
    if abs(params["sstar"] - 0.1) > 1e-12:
        raise ValueError(
            f"sstar = {params['sstar']!r} is not allowed in YADE: the Soulie mapping to a constant force "
            "exists for s* = 0.1 D only (use the LIGGGHTS engine for other values)"
        )
    if abs(params["sigma"] - 1.0) > 1e-12:
        raise ValueError(f"sigma = {params['sigma']!r} is not allowed: the raft units set sigma = 1")
    for key in ("mu", "rho", "dt", "kn", "time_scale", "strain_sample"):
        if not params[key] > 0:
            raise ValueError(f"{key} = {params[key]!r} is not allowed: it must be > 0")
    if int(params["samples"]) < 1:
        raise ValueError(f"samples = {params['samples']!r} is not allowed: at least 1")
    tau = (
        params["rho"]
        * 4.0
        / 3.0
        * math.pi
        * (0.5 / (1 + params["ratio"])) ** 2
        / (3.0 * math.pi * params["mu"])
    )
    if params["dt"] >= 2.0 * tau:
        raise ValueError(
            f"dt = {params['dt']!r} is not allowed: the explicit drag of LinearDragEngine needs dt < 2 m/(3 pi mu R)"
            f" = {2 * tau:.3g} T0 for the small spheres at rho = {params['rho']}"
        )


def _initial_state(params: dict):
    """Positions and radii: from params['initial'] (CSV of agglo.generators.raft) or made by agglo.generators.raft."""
    if params["initial"]:
        # agglo.generators.raft.write_initial_csv: "# box L", then id,type,radius,x,y
        rows = []
        with open(params["initial"]) as handle:
            box = float(handle.readline().split()[2])
            header = handle.readline().strip().split(",")
            for line in handle:
                rows.append(dict(zip(header, line.strip().split(","))))
        return [
            (int(r["id"]), int(r["type"]), float(r["radius"]), float(r["x"]), float(r["y"])) for r in rows
        ], box
    sys.path.insert(0, os.path.join(HERE, "..", "analysis"))
    from agglo.generators import raft  # noqa: E402

    st = raft.initial_state(
        int(params["n"]), float(params["area_fraction"]), float(params["ratio"]), int(params["seed"])
    )
    return list(zip(st["id"], st["type"], st["radius"], st["x"], st["y"])), float(st.attrs["box"])


def _write_csv(path: str, header: str, rows) -> None:
    tmp = path + ".tmp"
    with open(tmp, "w") as handle:
        handle.write(header + "\n")
        for r in rows:
            handle.write(",".join(repr(v) if isinstance(v, float) else str(v) for v in r) + "\n")
    os.replace(tmp, path)


def material(kn: float, density: float):
    """The raft mapping's ViscElCapMat (linear repulsion kn, Soulie bridge with a constant force to s* = 0.1 D).

    kn is doubled in the material: YADE combines the two particles' values in series.
    """
    from yade.wrapper import ViscElCapMat

    return ViscElCapMat(
        kn=2.0 * kn,
        ks=0.0,
        cn=0.0,
        cs=0.0,
        frictionAngle=0.0,
        density=density,
        Capillar=True,
        CapillarType="Soulie",
        Vb=124.8,
        gamma=21.96,
        theta=-113.445,
    )


def engines(mu: float, ids: list) -> list:
    """Collider (range 1.2: bridges outlive contact), the capillary law, the drag of the bodies ids
    (LinearDragEngine, relative to the cell's flow, nu = mu/2 for 3 pi mu R) and the integrator."""
    from yade.wrapper import (
        Bo1_Sphere_Aabb,
        ForceResetter,
        Ig2_Sphere_Sphere_ScGeom,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys,
        Law2_ScGeom_ViscElCapPhys_Basic,
        LinearDragEngine,
        NewtonIntegrator,
    )

    return [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=1.2)], verletDist=0.1),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=1.2)],
            [Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys()],
            [Law2_ScGeom_ViscElCapPhys_Basic()],
        ),
        LinearDragEngine(nu=0.5 * mu, ids=ids),
        NewtonIntegrator(damping=0.0),
    ]


def run(**kwargs) -> dict:
    """Run the raft scene in YADE and write its samples; keyword parameters as in ``DEFAULTS``.

    Returns
    -------
    dict
        The parameters, steps, wall time and steps per second (also in run.json).
    """
    from yade import O, utils
    from yade.wrapper import (
        Bo1_Sphere_Aabb,
        ForceResetter,
        Ig2_Sphere_Sphere_ScGeom,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys,
        Law2_ScGeom_ViscElCapPhys_Basic,
        LinearDragEngine,
        NewtonIntegrator,
        PyRunner,
        ViscElCapMat,
    )
    from yade import Matrix3

    unknown = set(kwargs) - set(DEFAULTS)
    if unknown:
        raise ValueError(f"unknown parameter(s) {sorted(unknown)}; known: {sorted(DEFAULTS)}")
    p = {**DEFAULTS, **kwargs}
    for key, value in DEFAULTS.items():
        if isinstance(value, float):
            p[key] = float(p[key])
        elif isinstance(value, int):
            p[key] = int(p[key])
    _check(p)
    out = str(p["out"])
    os.makedirs(out, exist_ok=True)
    ts = p["time_scale"]
    mu, rho, dt, gdot = p["mu"] * ts, p["rho"] * ts * ts, p["dt"] * ts, p["gdot"] / ts
    particles, box = _initial_state(p)

    O.reset()
    mat = O.materials.append(material(p["kn"], rho))
    O.periodic = True
    O.cell.setBox(box, box, 5.0)
    ids = []
    for _pid, _ptype, r, x, y in particles:
        b = utils.sphere((x, y, 2.5), r, material=mat)
        b.state.blockedDOFs = "zXYZ"
        ids.append(O.bodies.append(b))
    order = {bid: k for k, bid in enumerate(ids)}
    pid_of = [pp[0] for pp in particles]
    ptype_of = [pp[1] for pp in particles]
    rad_of = [pp[2] for pp in particles]
    # the rule of agglo.scenes.raft.sampling_steps: samples + 1 samples at window
    # offsets 0, every, ..., samples * every; the skip a multiple of every
    steps_per_strain = 1.0 / (p["gdot"] * p["dt"])
    every = max(1, int(round(p["strain_sample"] * steps_per_strain / int(p["samples"]))))
    nskip = every * int(round(p["strain_skip"] * steps_per_strain / every))
    nsample = every * int(p["samples"])
    frames, pairs, boxes = [], [], []

    def sample() -> None:
        step = O.iter - nskip
        shift = O.cell.hSize[0, 1]
        boxes.append((int(step), box, float(shift)))
        for bid in ids:
            pos = O.bodies[bid].state.pos
            k = order[bid]
            frames.append((int(step), pid_of[k], ptype_of[k], float(pos[0]), float(pos[1]), rad_of[k]))
        for i in O.interactions:
            # a bridge exists from the first contact until rupture deletes the
            # interaction; while the spheres overlap the law keeps it but
            # switches its force off (liqBridgeActive False)
            if i.isReal and getattr(i.phys, "liqBridgeCreated", False):
                pairs.append((int(step), pid_of[order[i.id1]], pid_of[order[i.id2]]))

    O.engines = engines(mu, ids)
    O.cell.homoDeform = 1
    O.cell.flipFlippable = True
    O.cell.velGrad = Matrix3(0, gdot, 0, 0, 0, 0, 0, 0, 0)
    O.dt = dt
    start = time.time()
    # progress: machine lines for the driver (agglo.liggghts.Progress reads them), else one line
    total = nskip + nsample
    import builtins

    sys.path.insert(0, os.path.dirname(os.path.abspath(_SELF)))  # yade_scripts/agglo_progress.py
    from agglo_progress import Progress

    builtins._agglo_progress = Progress(total, f"raft gdot={p['gdot']:g}/T0", O.iter)
    O.engines = O.engines + [PyRunner(iterPeriod=max(1, total // 200), command="_agglo_progress(O.iter)")]
    O.run(nskip, True)
    O.engines = O.engines + [PyRunner(iterPeriod=every, initRun=True, command="_agglo_sample()")]
    builtins._agglo_sample = sample
    O.run(nsample, True)
    builtins._agglo_progress(O.iter)
    sample()  # the end of the window, as LIGGGHTS' dumps
    wall = time.time() - start
    steps = nskip + nsample
    _write_csv(os.path.join(out, "frames.csv"), "step,id,type,x,y,radius", frames)
    _write_csv(os.path.join(out, "pairs.csv"), "step,id1,id2", pairs)
    _write_csv(os.path.join(out, "box.csv"), "step,L,shift", boxes)
    info = {
        "parameters": p,
        "steps": steps,
        "wall_seconds": wall,
        "steps_per_second": steps / wall if wall else 0.0,
    }
    tmp = os.path.join(out, "run.json.tmp")
    with open(tmp, "w") as handle:
        json.dump(info, handle, indent=2, sort_keys=True)
    os.replace(tmp, os.path.join(out, "run.json"))
    print(f"AGGLO_RAFT_YADE steps={steps} wall={wall:.1f} steps_per_second={info['steps_per_second']:.0f}")
    return info


def _main(argv) -> None:
    kwargs = {}
    for word in argv:
        if "=" not in word:
            raise SystemExit(f"argument {word!r}: use key=value (keys: {', '.join(sorted(DEFAULTS))})")
        key, value = word.split("=", 1)
        kwargs[key] = value
    run(**kwargs)


if __name__ == "__main__":
    _main(sys.argv[1:])

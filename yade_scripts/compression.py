"""Compression of a bonded agglomerate between two plates (the BPM paper) on YADE's built-in engines.

Headless::

    yade -n -x yade_scripts/compression.py particles=agg_particles.csv bonds=agg_bonds.csv out=run1

From the YADE console::

    import sys; sys.path.insert(0, "yade_scripts"); from compression import run
    run(particles="agg_particles.csv", bonds="agg_bonds.csv", out="run1")

The input is agglo.generators.bpm's output (the same agglomerate as the LIGGGHTS deck).
Mapping (../shared/notes/yade-facts.md; the differences are in
docs/scenes/compression.md):

- bonds: ``CohFrictMat(momentRotationLaw=True)``; the cohesion is set for
  one step with an enlarged detection range and a near-zero Young's modulus
  (the bonding step's provisional forces otherwise leak into the next step),
  then every interaction that is not a listed bond is erased and each listed
  bond gets ``kn = EA/L0, ks = GA/L0, kr = EI/L0, ktw = GJ/L0``,
  ``normalAdhesion = sigma_max A``, ``shearAdhesion = tau_max A``,
  ``unp = penetrationDepth`` (no initial force), ``cohesionDisablesFriction``;
  law ``Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True)``.
  YADE breaks a bond on its normal or shear force alone: moments never break
  it (the BPM paper adds |M| r_b / I to the stresses);
- contacts: YADE's linear CohFrict contact with
  ``kn = 2 E R1 R2/(R1 + R2)``, friction mu (LIGGGHTS: Hertz-Mindlin);
- plates: two fixed boxes moving towards each other at speed/2 each
  (a free agglomerate between one moving plate bounces); the force is the
  mean of the two plates' |F_z|;
- damping: NewtonIntegrator's local damping ``damping`` (LIGGGHTS: bond
  damping and Hertz restitution).

Writes ``curve.csv`` (t displacement force F_top F_bottom intact broken) and
``run.json``.
"""

from __future__ import annotations

import csv
import json
import math
import os
import sys
import time

# under `yade -x` __file__ is /usr/bin/yade; the script is sys.argv[0]
_SELF = __file__ if __file__.endswith(".py") else sys.argv[0]

DEFAULTS = {
    "particles": "",
    "bonds": "",
    "out": ".",
    "speed": 0.02,
    "strain": 0.12,
    "dt": 0.0,
    "Ep": 2.5e8,
    "nup": 0.25,
    "mu": 0.3,
    "Eb1": 4.0e7,
    "Eb2": 1.0e7,
    "nub1": 0.3,
    "nub2": 0.3,
    "smax1": 1.0e6,
    "smax2": 1.0e6,
    "tmax1": 1.0e6,
    "tmax2": 1.0e6,
    "density": 2500.0,
    "damping": 0.2,
    "samples": 300,
}


def _interaction(O, i: int, j: int):
    """The interaction of bodies i, j, or None (YADE raises IndexError for a missing one)."""
    try:
        return O.interactions[i, j]
    except IndexError:
        return None


def _read(path: str) -> list[dict]:
    with open(path) as handle:
        return [dict(r) for r in csv.DictReader(handle)]


def run(**kwargs) -> dict:
    """Compress the agglomerate; keyword parameters as in ``DEFAULTS`` (dt 0: from the bond stiffness)."""
    from yade import O, utils
    from yade.wrapper import (
        Bo1_Box_Aabb,
        Bo1_Sphere_Aabb,
        CohFrictMat,
        ForceResetter,
        Ig2_Box_Sphere_ScGeom6D,
        Ig2_Sphere_Sphere_ScGeom6D,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_CohFrictMat_CohFrictMat_CohFrictPhys,
        Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
        NewtonIntegrator,
        PyRunner,
    )

    unknown = set(kwargs) - set(DEFAULTS)
    if unknown:
        raise ValueError(f"unknown parameter(s) {sorted(unknown)}; known: {sorted(DEFAULTS)}")
    p = {**DEFAULTS, **kwargs}
    for key, value in DEFAULTS.items():
        if isinstance(value, float):
            p[key] = float(p[key])
        elif isinstance(value, int):
            p[key] = int(p[key])
    if not p["particles"] or not p["bonds"]:
        raise ValueError(
            "particles=... and bonds=... (CSV tables of agglo.generators.bpm.write_bpm) are required"
        )
    for key in ("speed", "strain", "Ep", "Eb1", "Eb2", "density"):
        if not p[key] > 0:
            raise ValueError(f"{key} = {p[key]!r} is not allowed: it must be > 0")
    parts = _read(p["particles"])
    bonds = _read(p["bonds"])
    out = str(p["out"])
    os.makedirs(out, exist_ok=True)
    E = {1: p["Eb1"], 2: p["Eb2"]}
    NU = {1: p["nub1"], 2: p["nub2"]}
    SMAX = {1: p["smax1"], 2: p["smax2"]}
    TMAX = {1: p["tmax1"], 2: p["tmax2"]}

    O.reset()
    mat = O.materials.append(
        CohFrictMat(
            young=1e-3,
            poisson=p["nup"],
            frictionAngle=math.atan(p["mu"]),
            density=p["density"],
            isCohesive=True,
            momentRotationLaw=True,
            normalCohesion=1e30,
            shearCohesion=1e30,
        )
    )
    plate_mat = O.materials.append(
        CohFrictMat(
            young=p["Ep"],
            poisson=p["nup"],
            frictionAngle=math.atan(p["mu"]),
            density=p["density"],
            isCohesive=False,
        )
    )
    ids = {}
    zmin, zmax, rmax, xmax = math.inf, -math.inf, 0.0, 0.0
    for r in parts:
        x, y, z, rad = float(r["x"]), float(r["y"]), float(r["z"]), float(r["radius"])
        ids[int(r["id"])] = O.bodies.append(utils.sphere((x, y, z), rad, material=mat))
        zmin, zmax = min(zmin, z - rad), max(zmax, z + rad)
        rmax = max(rmax, rad)
        xmax = max(xmax, abs(x) + rad, abs(y) + rad)
    half = 1.5 * xmax
    thick = 2 * rmax
    bottom = O.bodies.append(
        utils.box((0, 0, zmin - 0.5 * thick), (half, half, 0.5 * thick), fixed=True, material=plate_mat)
    )
    top = O.bodies.append(
        utils.box((0, 0, zmax + 0.5 * thick), (half, half, 0.5 * thick), fixed=True, material=plate_mat)
    )
    gap_max = max(float(b["length"]) - 0.0 for b in bonds)
    factor = 1.0 + 1.5 * gap_max / (2 * rmax)
    collider = InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=factor), Bo1_Box_Aabb()])
    ig2 = Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=factor)
    ip2 = Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=True, setCohesionOnNewContacts=False)
    newton = NewtonIntegrator(damping=p["damping"])
    O.engines = [
        ForceResetter(),
        collider,
        InteractionLoop(
            [ig2, Ig2_Box_Sphere_ScGeom6D()],
            [ip2],
            [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True, always_use_moment_law=True)],
        ),
        newton,
    ]
    # time step: the stiffest bond's axial period, as the LIGGGHTS driver
    m_min = min(4 / 3 * math.pi * float(r["radius"]) ** 3 * p["density"] for r in parts)
    k_max = max(E[int(b["material"])] * math.pi * float(b["radius"]) ** 2 / float(b["length"]) for b in bonds)
    O.dt = p["dt"] if p["dt"] > 0 else 0.2 * 2 * math.pi * math.sqrt(m_min / k_max)
    # bonding step: cohesion for every interaction found, then keep only the listed bonds
    O.run(1, True)
    listed = {}
    for b in bonds:
        i, j = ids[int(b["id1"])], ids[int(b["id2"])]
        listed[(min(i, j), max(i, j))] = b
    for inter in list(O.interactions):
        key = (min(inter.id1, inter.id2), max(inter.id1, inter.id2))
        if key not in listed:
            O.interactions.erase(inter.id1, inter.id2)
    missing = 0
    for (i, j), b in listed.items():
        inter = _interaction(O, i, j)
        if inter is None or not inter.isReal:
            missing += 1
            continue
        m = int(b["material"])
        rb, L0 = float(b["radius"]), float(b["length"])
        A, I = math.pi * rb * rb, math.pi * rb**4 / 4
        G = E[m] / (2 * (1 + NU[m]))
        ph = inter.phys
        ph.kn, ph.ks = E[m] * A / L0, G * A / L0
        ph.kr, ph.ktw = E[m] * I / L0, G * 2 * I / L0
        ph.normalAdhesion, ph.shearAdhesion = SMAX[m] * A, TMAX[m] * A
        ph.unp = inter.geom.penetrationDepth
        ph.cohesionDisablesFriction = True
        ph.normalForce = ph.normalForce * 0
        ph.shearForce = ph.shearForce * 0
    if missing:
        raise RuntimeError(
            f"{missing} listed bonds found no interaction in the bonding step (detection factor {factor:.3g})"
        )
    O.materials[mat].young = p["Ep"]
    ig2.interactionDetectionFactor = 1.0
    collider.boundDispatcher.functors[0].aabbEnlargeFactor = 1.0
    for body in (bottom, top):
        O.bodies[body].state.vel = (0, 0, 0.5 * p["speed"] * (1 if body == bottom else -1))
    h0 = zmax - zmin
    nsteps = int(math.ceil(p["strain"] * h0 / (p["speed"] * O.dt)))
    every = max(1, nsteps // p["samples"])
    nb = len(listed)
    rows = []
    start = time.time()
    sys.path.insert(0, os.path.dirname(os.path.abspath(_SELF)))  # yade_scripts/agglo_progress.py
    from agglo_progress import Progress

    progress = Progress(every * (nsteps // every), "compression", O.iter)

    def sample() -> None:
        """One row of the curve, every ``every`` steps (a PyRunner: one O.run for the whole
        compression, each O.run call costs YADE about 20 ms of waiting)."""
        progress(O.iter)  # machine lines for the driver, else one line for a person
        intact = 0
        for i, j in listed:
            inter = _interaction(O, i, j)
            if inter is not None and inter.isReal and not inter.phys.cohesionBroken:
                intact += 1
        ft, fb = O.forces.f(top)[2], O.forces.f(bottom)[2]
        # the runner acts after step O.iter's forces, which are those of the positions
        # after O.iter - iter0 steps of the plates (as LIGGGHTS' output at that step)
        t = (O.iter - iter0) * O.dt
        rows.append((t, p["speed"] * t, 0.5 * (abs(ft) + abs(fb)), ft, fb, intact, nb - intact))

    import builtins

    builtins._agglo_compression_sample = sample
    iter0 = O.iter
    O.engines = O.engines + [PyRunner(iterPeriod=every, command="_agglo_compression_sample()")]
    O.run(every * (nsteps // every) + 1, True)  # + 1: the step of the last sample
    wall = time.time() - start
    tmp = os.path.join(out, "curve.csv.tmp")
    with open(tmp, "w") as handle:
        handle.write("t,displacement,force,F_top,F_bottom,intact,broken\n")
        for r in rows:
            handle.write(",".join(repr(float(v)) if isinstance(v, float) else str(v) for v in r) + "\n")
    os.replace(tmp, os.path.join(out, "curve.csv"))
    # the end state for pictures: positions, and which listed bonds are intact
    back = {body: pid for pid, body in ids.items()}
    with open(os.path.join(out, "final.csv"), "w") as handle:
        handle.write("id,x,y,z,radius\n")
        for body, pid in sorted(back.items(), key=lambda kv: kv[1]):
            pos = O.bodies[body].state.pos
            handle.write(f"{pid},{pos[0]!r},{pos[1]!r},{pos[2]!r},{O.bodies[body].shape.radius!r}\n")
    with open(os.path.join(out, "bonds_final.csv"), "w") as handle:
        handle.write("id1,id2,intact\n")
        for (i, j), b in listed.items():
            inter = _interaction(O, i, j)
            ok = inter is not None and inter.isReal and not inter.phys.cohesionBroken
            handle.write(f"{int(b['id1'])},{int(b['id2'])},{int(ok)}\n")
    info = {
        "parameters": p,
        "steps": nsteps,
        "dt": O.dt,
        "height": h0,
        "bonds": nb,
        "wall_seconds": wall,
        "steps_per_second": nsteps / wall if wall else 0.0,
    }
    with open(os.path.join(out, "run.json"), "w") as handle:
        json.dump(info, handle, indent=2, sort_keys=True)
    print(f"AGGLO_COMPRESSION_YADE steps={nsteps} dt={O.dt:.3g} wall={wall:.1f}")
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

"""YADE engine check: one sphere in free fall; prints its speed after N steps.

    yade -n -x yade_scripts/free_fall_check.py [steps] [dt] [g]

YADE's leapfrog integrator is exact for a constant force: the speed after
``steps`` steps is ``g * steps * dt``.  Used by the test suite and by
``agglo doctor`` to check that YADE runs headless.
"""

import sys

from yade import O, utils
from yade.wrapper import ForceResetter, NewtonIntegrator

args = sys.argv[1:]
steps = int(args[0]) if len(args) > 0 else 1000
dt = float(args[1]) if len(args) > 1 else 1e-4
g = float(args[2]) if len(args) > 2 else 9.81

O.bodies.append(utils.sphere((0, 0, 1.0), 0.1))
O.engines = [ForceResetter(), NewtonIntegrator(gravity=(0, 0, -g), damping=0.0)]
O.dt = dt
O.run(steps, True)
print(f"AGGLO_FREE_FALL vz={O.bodies[0].state.vel[2]!r} time={O.time!r}")

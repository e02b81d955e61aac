"""graspfn: how to orient a flat part without sensors, with a parallel-jaw gripper.

Reads a part (JSON, SVG or DXF, or points), computes its diameter and radius functions,
their extrema (found with certainty, not by sampling), its squeeze, push and push-grasp
functions, and the shortest plans, each checked by an independent path: right to its
stated precision, or refused with an exception.

>>> import graspfn, numpy as np
>>> part = graspfn.Part.polygon([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], name="L")
>>> a = part.analyze()
>>> sorted({e.kind for e in a.diameter_extrema})
['max', 'min']
>>> plan = a.plan("squeeze")
>>> plan.verified, len(plan.actions_deg)
(True, 3)
>>> a.diameter(np.linspace(0, np.pi, 5)).shape     # radians, vectorised
(5,)

Angles are degrees wherever the JSON has them (``angle_deg``, ``actions_deg``, …) and in
``plan(angle_error=…)``; the arguments of ``Analysis.diameter`` and ``Analysis.radius``
are radians, as numpy's functions take them. The conventions are those of graspfn's
command line (``graspfn analyze --json`` is ``Analysis.to_json()``).
"""

from ._errors import BadInput, Disagreement, Error, InternalError, NoPlan
from ._graspfn import (
    Analysis,
    Extremum,
    Hull,
    Part,
    Piece,
    Plan,
    Ramp,
    Stage,
    Transfer,
    __version__,
    batch,
    read,
)

__all__ = [
    "Analysis",
    "BadInput",
    "Disagreement",
    "Error",
    "Extremum",
    "Hull",
    "InternalError",
    "NoPlan",
    "Part",
    "Piece",
    "Plan",
    "Ramp",
    "Stage",
    "Transfer",
    "__version__",
    "batch",
    "read",
]

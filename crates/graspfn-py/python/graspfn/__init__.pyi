"""Type stubs of graspfn (the classes live in the Rust extension ``graspfn._graspfn``)."""

import os
from typing import Any, Callable, Dict, Iterable, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

StrPath = Union[str, "os.PathLike[str]"]
ArrayLike = npt.ArrayLike

class Error(Exception):
    """Base of graspfn's errors: ``message`` (naming file and place), ``file``, ``place``, ``reason``."""

    message: str
    file: Optional[str]
    place: str
    reason: str
    def __init__(self, message: str, file: Optional[str] = ..., place: str = ..., reason: Optional[str] = ...) -> None: ...

class BadInput(Error, ValueError):
    """The part cannot be read, or cannot be analysed to the promised precision."""

class NoPlan(Error):
    """The part has no plan of this kind (a disc, a curve of constant width)."""

class Disagreement(Error):
    """The analysis or a plan and its independent check disagree: no answer."""

class InternalError(Error):
    """A bug in graspfn, caught: please report it with the part file."""

def read(
    path: StrPath,
    *,
    element: Optional[str] = None,
    layer: Optional[str] = None,
    units: Optional[str] = None,
    join_tolerance: Optional[float] = None,
) -> Part:
    """Reads a part file (``.json``, ``.svg``, ``.dxf``; JSON for any other name) as
    ``graspfn analyze`` does. ``element``: the SVG element (or group) whose outline is the
    part; ``layer``: the DXF layer; ``units``: the unit of length to convert to (or to
    name); ``join_tolerance``: how far apart the ends of a drawing's pieces may be and
    still be joined. Raises ``BadInput``."""

def batch(
    paths: Union[StrPath, Iterable[StrPath]],
    *,
    jobs: Optional[int] = None,
    progress: Optional[Callable[[int, int], Any]] = None,
    units: Optional[str] = None,
    angle_error: float = 0.0,
) -> List[Dict[str, Any]]:
    """Every part file under ``paths`` (files; folders, recursively; globs such as
    ``"parts/**/*.dxf"``), analysed, checked and planned on ``jobs`` threads (default:
    one per core), with the GIL released: one dict per part in input order, exactly the
    JSON lines of ``graspfn batch`` (``file``, ``name``, ``warnings``, ``analysis``,
    ``squeeze``, ``push_grasp``, ``error``). A bad file is a record with its ``error``
    (``kind`` ``"bad-input"``, ``message``, ``place``), never an exception.
    ``progress(done, total)`` is called on this thread (first with 0), tqdm-style:
    ``progress=lambda d, t: bar.update(d - bar.n)``; an exception it raises (or Ctrl-C)
    stops the batch and is raised. ``angle_error``: degrees, as ``Analysis.plan``."""

class Part:
    """A part: from a file (``graspfn.read``), JSON (``Part.from_json``) or points
    (``Part.polygon``)."""

    @staticmethod
    def from_json(data: Union[str, bytes, Dict[str, Any]], *, units: Optional[str] = None) -> Part:
        """A part in the JSON part format: text, bytes or a dict (numpy arrays allowed in
        it). Raises ``BadInput`` (``file`` is ``"<json>"``)."""
    @staticmethod
    def polygon(
        points: Union[Sequence[Sequence[float]], npt.NDArray[Any]],
        *,
        name: Optional[str] = None,
        units: Optional[str] = None,
    ) -> Part:
        """A polygon from its vertices in boundary order: a list of ``[x, y]`` or an
        ``(n, 2)`` array. Raises ``BadInput`` (``file`` is ``"<polygon>"``)."""
    @property
    def name(self) -> str: ...
    @property
    def units(self) -> Optional[str]: ...
    @property
    def file(self) -> str:
        """The file read, or ``"<json>"`` / ``"<polygon>"``."""
    @property
    def warnings(self) -> List[str]: ...
    @property
    def arcs(self) -> int:
        """Arcs of the outline and its holes (a polygon's vertices)."""
    @property
    def holes(self) -> int: ...
    @property
    def is_polygon(self) -> bool: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]:
        """The outline's vertices (ends of its arcs), shape ``(n, 2)``."""
    def analyze(self) -> Analysis:
        """The analysis, checked by the independent path. Raises ``BadInput``,
        ``Disagreement``."""
    def _repr_svg_(self) -> Optional[str]: ...

class Extremum:
    """An extremum of ``d`` or ``r``."""

    @property
    def kind(self) -> Literal["max", "min"]: ...
    @property
    def angle_deg(self) -> float:
        """Jaw direction, degrees in ``[0, period)``."""
    @property
    def value(self) -> float: ...
    @property
    def contact(self) -> Literal["vertex-vertex", "vertex-arc", "arc-arc", "vertex", "arc"]: ...
    @property
    def points(self) -> List[Tuple[float, float]]: ...
    @property
    def params(self) -> Optional[List[Optional[float]]]:
        """Curve parameters of contacts on curved arcs; ``None`` when none is on a curve."""

class Ramp:
    """An interval of constant ``d`` or ``r``, degrees."""

    @property
    def from_deg(self) -> float: ...
    @property
    def to_deg(self) -> float: ...
    @property
    def value(self) -> float: ...

class Piece:
    """A step ``[from_deg, to_deg) → to_angle_deg`` or a ramp (``to_angle_deg`` is ``None``)."""

    @property
    def kind(self) -> Literal["step", "ramp"]: ...
    @property
    def from_deg(self) -> float: ...
    @property
    def to_deg(self) -> float: ...
    @property
    def to_angle_deg(self) -> Optional[float]: ...

class Transfer:
    """A squeeze, push or push-grasp function."""

    @property
    def period_deg(self) -> float: ...
    @property
    def symmetry_deg(self) -> float: ...
    @property
    def pieces(self) -> List[Piece]: ...

class Hull:
    """The convex hull."""

    @property
    def vertices(self) -> int:
        """How many vertices (the JSON's ``hull.vertices``)."""
    @property
    def perimeter(self) -> float: ...
    @property
    def points(self) -> npt.NDArray[np.float64]:
        """The vertices, shape ``(n, 2)``, counterclockwise."""

class Stage:
    """One action of a plan, degrees."""

    @property
    def action_deg(self) -> float: ...
    @property
    def interval_deg(self) -> Tuple[float, float]: ...
    @property
    def input_deg(self) -> Tuple[float, float]: ...
    @property
    def output_deg(self) -> Tuple[float, float]: ...

class Plan:
    """A verified plan (``graspfn plan --json``), degrees."""

    @property
    def kind(self) -> Literal["squeeze", "push-grasp"]: ...
    @property
    def actions_deg(self) -> List[float]: ...
    @property
    def final_deg(self) -> float: ...
    @property
    def symmetry_deg(self) -> float: ...
    @property
    def margin_deg(self) -> float: ...
    @property
    def angle_error_deg(self) -> float: ...
    @property
    def com_error(self) -> float: ...
    @property
    def shape_tolerance(self) -> float: ...
    @property
    def final_within_deg(self) -> float: ...
    @property
    def margin_beyond_deg(self) -> float: ...
    @property
    def verified(self) -> bool: ...
    @property
    def stages(self) -> List[Stage]: ...
    def to_json(self) -> str:
        """Exactly what ``graspfn plan PART [--push-grasp] --json`` prints."""
    def to_dict(self) -> Dict[str, Any]: ...

class Analysis:
    """A part's checked analysis. Angles in degrees, except the arguments of
    ``diameter`` and ``radius`` (radians)."""

    @property
    def part(self) -> Part: ...
    @property
    def name(self) -> str: ...
    @property
    def units(self) -> Optional[str]: ...
    @property
    def center_of_mass(self) -> Tuple[float, float]: ...
    @property
    def area(self) -> float: ...
    @property
    def hull(self) -> Hull: ...
    @property
    def diameter_extrema(self) -> List[Extremum]: ...
    @property
    def radius_extrema(self) -> List[Extremum]: ...
    @property
    def diameter_ramps(self) -> List[Ramp]: ...
    @property
    def radius_ramps(self) -> List[Ramp]: ...
    @property
    def diameter_period_deg(self) -> float: ...
    @property
    def diameter_symmetry_deg(self) -> float: ...
    @property
    def radius_period_deg(self) -> float: ...
    @property
    def radius_symmetry_deg(self) -> float: ...
    @property
    def squeeze(self) -> Transfer: ...
    @property
    def push(self) -> Transfer: ...
    @property
    def push_grasp(self) -> Transfer: ...
    @overload
    def diameter(self, theta: float) -> float:
        """``d(θ)`` at jaw directions ``theta`` in RADIANS: a float for a number, a
        float64 array of ``theta``'s shape for an array or list (NaN where not finite)."""
    @overload
    def diameter(self, theta: ArrayLike) -> npt.NDArray[np.float64]: ...
    @overload
    def radius(self, theta: float) -> float:
        """``r(θ)`` about the center of mass, ``theta`` in RADIANS, as ``diameter``."""
    @overload
    def radius(self, theta: ArrayLike) -> npt.NDArray[np.float64]: ...
    def plan(
        self,
        kind: Literal["squeeze", "push-grasp"] = "squeeze",
        *,
        angle_error: float = 0.0,
        com_error: float = 0.0,
        shape_tolerance: float = 0.0,
    ) -> Plan:
        """The shortest verified plan tolerating ±``angle_error`` DEGREES of gripper angle
        error. Raises ``NoPlan``, ``Disagreement``, ``ValueError``; ``com_error`` is a
        length (push-grasp plans of polygons without rotational symmetry);
        ``shape_tolerance`` a length: every vertex within it of its place (polygons
        without rotational symmetry), the part then oriented to within
        ``Plan.final_within_deg``."""
    def report(self, dir: StrPath, *, starts_deg: Optional[Sequence[float]] = None) -> List[str]:
        """Writes ``graspfn report``'s pictures and page into ``dir``; the paths written."""
    def to_json(self) -> str:
        """Exactly what ``graspfn analyze PART --json`` prints."""
    def to_dict(self) -> Dict[str, Any]: ...
    def _repr_svg_(self) -> str:
        """The part and its diameter function side by side."""

"""graspfn's exceptions (raised by the Rust extension ``graspfn._graspfn``)."""

from __future__ import annotations

import json
from typing import Any, Optional


class Error(Exception):
    """Base of graspfn's errors.

    ``str(e)`` and ``e.message`` are the whole message as the command line prints it
    after ``error:``, naming the file and the place
    (``part.json: polygon vertex 1: expected a number, not a string``); ``e.file`` is the
    file (``"<json>"``, ``"<polygon>"`` for parts made in memory), ``e.place`` the place
    in it (``""`` for the file as a whole), ``e.reason`` what is wrong, alone.
    """

    def __init__(
        self, message: str, file: Optional[str] = None, place: str = "", reason: Optional[str] = None
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = file
        self.place = place
        self.reason = message if reason is None else reason

    def __reduce__(self) -> Any:
        return (type(self), (self.message, self.file, self.place, self.reason))


class BadInput(Error, ValueError):
    """The part cannot be read, or cannot be analysed to the promised precision
    (the command line's exit status 2)."""


class NoPlan(Error):
    """The part has no plan of this kind (a disc, a curve of constant width): exit status 1."""


class Disagreement(Error):
    """The analysis or a plan and its independent check (``graspfn::verify``) disagree:
    graspfn gives no answer (exit status 3)."""


class InternalError(Error):
    """A bug in graspfn, caught: please report it with the part file."""


def _plain(o: Any) -> Any:
    if hasattr(o, "tolist"):  # numpy arrays and scalars
        return o.tolist()
    raise TypeError(f"Object of type {type(o).__name__} is not JSON serializable")


def _dumps(obj: Any) -> str:
    """``obj`` as JSON text for the part reader (numpy arrays allowed; NaN refused)."""
    return json.dumps(obj, allow_nan=False, default=_plain)

"""The pytest suite of the graspfn package: the command line is its oracle.

The `graspfn` binary is $GRASPFN_BIN, else target/release/graspfn of the workspace
(`cargo build --release -p graspfn-cli`).
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
EXAMPLES = sorted((ROOT / "examples").glob("*.json"))
DATA = ROOT / "crates" / "graspfn" / "tests" / "data"


def graspfn_bin() -> str:
    b = os.environ.get("GRASPFN_BIN") or str(ROOT / "target" / "release" / "graspfn")
    if not os.access(b, os.X_OK):
        pytest.fail(f"no graspfn binary at {b}: cargo build --release -p graspfn-cli, or set GRASPFN_BIN")
    return b


def cli(*args, cwd=ROOT):
    """`graspfn ARGS` at the repository's root: (exit status, stdout, stderr)."""
    p = subprocess.run([graspfn_bin(), *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    code, out, err = cli(*args)
    assert code == 0, err
    return json.loads(out)

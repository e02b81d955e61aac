"""Benchmarks of issue 14: `graspfn batch` throughput on 10^4 generated parts with
--jobs 1 and --jobs 2, and the Python call overhead of `Part.analyze()` on a small part.

    cargo build --release -p graspfn-cli -p graspfn-batch --example analyze_time
    python crates/graspfn-py/bench/bench.py [--parts 10000] [--calls 20000]

(in a venv with `pip install ./crates/graspfn-py numpy`). The parts are random
star-shaped polygons of 5 to 16 vertices and, one in ten, a polygon with a circular
arc, written as JSON files into a temporary folder (seed 14: the same parts every run).
"""

import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import graspfn

ROOT = Path(__file__).resolve().parents[3]
BIN = os.environ.get("GRASPFN_BIN") or str(ROOT / "target" / "release" / "graspfn")
RUST_TIME = ROOT / "target" / "release" / "examples" / "analyze_time"


def part(rng: random.Random, i: int) -> dict:
    n = rng.randint(5, 16)
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    pts = [[round(r * math.cos(a), 6), round(r * math.sin(a), 6)]
           for a, r in zip(angles, (rng.uniform(0.5, 1.5) for _ in range(n)))]
    if i % 10 == 9:
        # A polygon with one side bulged out into a half circle (on the chord from the
        # last vertex to the first, outside the part when that chord is a hull edge).
        (x0, y0), (x1, y1) = pts[-1], pts[0]
        c = [(x0 + x1) / 2, (y0 + y1) / 2]
        r = math.hypot(x1 - x0, y1 - y0) / 2
        a0 = math.degrees(math.atan2(y0 - c[1], x0 - c[0]))
        arcs = [{"type": "segment", "from": pts[k], "to": pts[k + 1]} for k in range(n - 1)]
        arcs.append({"type": "circular_arc", "center": c, "radius": r, "start_deg": a0, "end_deg": a0 + 180})
        return {"name": f"gen{i:05}", "boundary": arcs}
    return {"name": f"gen{i:05}", "polygon": pts}


def batch(folder: Path, jobs: int, out: Path) -> float:
    t = time.perf_counter()
    p = subprocess.run([BIN, "batch", str(folder), "-o", str(out), "--jobs", str(jobs)],
                       capture_output=True, text=True)
    dt = time.perf_counter() - t
    print(f"  graspfn batch --jobs {jobs}: exit {p.returncode}; {p.stderr.strip().splitlines()[-1]}")
    return dt


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--parts", type=int, default=10_000)
    ap.add_argument("--calls", type=int, default=20_000)
    args = ap.parse_args()
    rng = random.Random(14)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "parts"
        folder.mkdir()
        for i in range(args.parts):
            (folder / f"gen{i:05}.json").write_text(json.dumps(part(rng, i)))
        print(f"{args.parts} parts in {folder} ({os.cpu_count()} cores)")
        rates = {}
        for jobs in (1, 2):
            dt = batch(folder, jobs, Path(tmp) / f"r{jobs}.jsonl")
            rates[jobs] = args.parts / dt
            print(f"  --jobs {jobs}: {dt:.2f} s wall, {rates[jobs]:.0f} parts/s")
        lines = [json.loads(x) for x in (Path(tmp) / "r1.jsonl").read_text().splitlines()]
        bad = sum(1 for r in lines if r["error"])
        print(f"  records: {len(lines)}, errors: {bad}; speed-up at 2 jobs: {rates[2] / rates[1]:.2f}x")
        assert (Path(tmp) / "r1.jsonl").read_text() == (Path(tmp) / "r2.jsonl").read_text()

        t = time.perf_counter()
        recs = graspfn.batch(folder, jobs=2)
        dt = time.perf_counter() - t
        print(f"  graspfn.batch(jobs=2) from Python: {dt:.2f} s, {args.parts / dt:.0f} parts/s")
        assert recs == lines

    small = ROOT / "examples" / "lshape.json"
    p = graspfn.read(small)
    for _ in range(args.calls // 10):
        p.analyze()
    t = time.perf_counter()
    for _ in range(args.calls):
        p.analyze()
    py_us = (time.perf_counter() - t) / args.calls * 1e6
    print(f"Part.analyze() on {small.name} (6 vertices), {args.calls} calls: {py_us:.2f} µs per call")
    if RUST_TIME.exists():
        out = subprocess.run([str(RUST_TIME), str(small), str(args.calls)], capture_output=True, text=True)
        rust_us = float(out.stdout)
        print(f"  the same analysis and check in Rust alone: {rust_us:.2f} µs; "
              f"Python overhead: {py_us - rust_us:.2f} µs per call ({(py_us - rust_us) / py_us:.1%})")
    else:
        print(f"  (no {RUST_TIME}: cargo build --release -p graspfn-batch --example analyze_time)")
    a = p.analyze()
    for label, f in [("a.diameter(0.5)", lambda: a.diameter(0.5)), ("a.area (a getter)", lambda: a.area),
                     ("a.diameter_extrema (list of objects)", lambda: a.diameter_extrema)]:
        n = args.calls * 5
        t = time.perf_counter()
        for _ in range(n):
            f()
        print(f"  {label}: {(time.perf_counter() - t) / n * 1e6:.3f} µs per call")
    theta = np.linspace(0, math.pi, 1_000_000)
    t = time.perf_counter()
    a.diameter(theta)
    print(f"  a.diameter(10^6 angles): {(time.perf_counter() - t) * 1e3:.1f} ms "
          f"({(time.perf_counter() - t) / 1e6 * 1e9:.0f} ns per angle)")


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The large part files of the whole-process benchmarks (issue 15), written to a folder.

    python3 tools/bench-parts.py /tmp/parts

convex1m.json   a convex 10^6-gon: an ellipse 1000 x 600, vertices to 9 decimals
star1m.json     a star-shaped non-convex 10^6-gon: radius 1000 (1 + 0.3 cos 7t),
                every other vertex 0.1 % in and out, to 9 decimals
cubic1e5.json   10^5 cubic Beziers: the three-lobed curve radius 1000 (1 + 0.05 cos 3t)
                in tangent-continuous Hermite pieces, full precision
circle-N.json   N points of a circle of radius 100 at uniformly random angles, to 9
                decimals, N = 16 000 ... 128 000 (the planner's long plans)
jittered-N.json the same N points at angles 2 pi (k + u) / N, u uniform in +-0.3
"""
import json
import math
import os
import random
import sys


def polygon(name, pts, digits=9):
    body = ",".join(f"[{round(x, digits)!r},{round(y, digits)!r}]" for x, y in pts)
    return f'{{"name": "{name}", "polygon": [{body}]}}'


def lobed(n):
    r = lambda t: 1000 * (1 + 0.05 * math.cos(3 * t))
    dr = lambda t: -150 * math.sin(3 * t)
    p = lambda t: (r(t) * math.cos(t), r(t) * math.sin(t))
    d = lambda t: (dr(t) * math.cos(t) - r(t) * math.sin(t), dr(t) * math.sin(t) + r(t) * math.cos(t))
    h = 2 * math.pi / n
    arcs = []
    for k in range(n):
        a, b = k * h, (k + 1) * h
        (x0, y0), (x3, y3) = p(a), p(b % (2 * math.pi) if k + 1 == n else b)
        (dx0, dy0), (dx3, dy3) = d(a), d(b)
        pts = [[x0, y0], [x0 + dx0 * h / 3, y0 + dy0 * h / 3], [x3 - dx3 * h / 3, y3 - dy3 * h / 3], [x3, y3]]
        arcs.append({"type": "bezier", "points": pts})
    arcs[-1]["points"][3] = arcs[0]["points"][0]
    return json.dumps({"name": f"lobed {n}", "boundary": arcs})


def main(out):
    os.makedirs(out, exist_ok=True)
    n = 10**6
    files = {
        "convex1m.json": polygon("convex 1e6", [(1000 * math.cos(t), 600 * math.sin(t)) for t in (2 * math.pi * k / n for k in range(n))]),
        "star1m.json": polygon(
            "star 1e6",
            [
                (r * math.cos(t), r * math.sin(t))
                for k, t in ((k, 2 * math.pi * k / n) for k in range(n))
                for r in [1000 * (1 + 0.3 * math.cos(7 * t)) * (1 + (0.001 if k % 2 else -0.001))]
            ],
        ),
        "cubic1e5.json": lobed(10**5),
    }
    for m in [16_000, 32_000, 64_000, 128_000]:
        rnd = random.Random(m)
        t = sorted(2 * math.pi * rnd.random() for _ in range(m))
        files[f"circle-{m}.json"] = polygon(f"circle {m}", [(100 * math.cos(a), 100 * math.sin(a)) for a in t])
        t = [2 * math.pi * (k + rnd.uniform(-0.3, 0.3)) / m for k in range(m)]
        files[f"jittered-{m}.json"] = polygon(f"jittered {m}", [(100 * math.cos(a), 100 * math.sin(a)) for a in t])
    for name, text in files.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)
        print(name, len(text), "bytes")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "parts")

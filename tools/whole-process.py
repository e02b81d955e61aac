#!/usr/bin/env python3
"""Whole-process time and peak memory of graspfn commands on the benchmark parts
(issue 15), each beside the same run's `json.load` of the file as a yardstick.

    python3 tools/bench-parts.py /tmp/parts
    cargo build --release -p graspfn-cli
    python3 tools/whole-process.py /tmp/parts [target/release/graspfn]

Best of three runs of each; `/usr/bin/time` gives the peak resident size.
"""
import json
import os
import subprocess
import sys
import time


def run(cmd):
    best = None
    for _ in range(3):
        p = subprocess.run(["/usr/bin/time", "-f", "%e %M"] + cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        t, m = p.stderr.strip().splitlines()[-1].split()
        if best is None or float(t) < best[0]:
            best = (float(t), int(m) / 1000)
    return f"{best[0]:.2f} s, {best[1]:.0f} MB"


def load(path):
    best = 1e9
    for _ in range(3):
        t = time.time()
        with open(path) as f:
            json.load(f)
        best = min(best, time.time() - t)
    return f"{best:.2f} s"


def main(parts, exe):
    print("| file | analyze | plan | plan --push-grasp | json.load |")
    print("|---|---|---|---|---|")
    names = ["convex1m", "star1m", "cubic1e5"] + [f"circle-{n}" for n in (16000, 32000, 64000, 128000)]
    for name in names:
        path = os.path.join(parts, name + ".json")
        cells = [run([exe, "analyze", path]), run([exe, "plan", path]), run([exe, "plan", "--push-grasp", path]), load(path)]
        print(f"| {name} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "parts", sys.argv[2] if len(sys.argv) > 2 else "target/release/graspfn")

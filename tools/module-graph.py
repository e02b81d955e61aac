#!/usr/bin/env python3
# Usage: python3 tools/module-graph.py [REPO_ROOT] [-v]   (-v: the modules of every layer)
"""The library's import graph, resolved to the module that defines each item (re-exports followed):
layers (longest chain of imports below a module), strongly connected components, largest file."""
import os, re, sys
src = os.path.join(sys.argv[1] if len(sys.argv) > 1 else os.getcwd(), "crates", "graspfn", "src")
files = {}
for d, _, fs in os.walk(src):
    for f in fs:
        if f.endswith(".rs"):
            p = os.path.join(d, f)
            rel = os.path.relpath(p, src)[:-3]
            mod = rel[:-4] if rel.endswith("/mod") else rel
            mod = "" if mod == "lib" else mod.replace("/", "::")
            files[mod] = p
text = {}
for m, p in files.items():
    t = open(p, encoding="utf-8").read()
    text[m] = re.sub(r"(?s)#\[cfg\(test\)\]\s*mod tests\s*\{.*", "", t)
defs = {m: set(re.findall(r"^\s*pub(?:\([a-z]+\))? (?:fn|struct|enum|const|static|type|trait|mod) ([A-Za-z_][A-Za-z0-9_]*)", t, re.M)) for m, t in text.items()}
reexp = {}
for m, t in text.items():
    r = {}
    for mm in re.finditer(r"^pub use ([A-Za-z_:]+?)::\{?([^;]*?)\}?;", t, re.M | re.S):
        base = mm.group(1)
        for name in re.split(r"[,\s]+", mm.group(2)):
            name = name.strip()
            if not name or name == "self": continue
            name = name.split(" as ")[-1]
            r[name] = base
    reexp[m] = r
def absmod(m, base):
    if base.startswith("crate::"): return base[len("crate::"):]
    if base.startswith("super::"):
        return "::".join(m.split("::")[:-1] + [base[len("super::"):]]).strip(":")
    return (m + "::" + base) if m else base
def resolve(path, depth=0):
    parts = path.split("::")
    for k in range(len(parts), -1, -1):
        cand = "::".join(parts[:k])
        if cand in files:
            rest = parts[k:]
            if not rest or depth > 10: return cand
            name = rest[0]
            if name in defs[cand] and "::".join(parts[:k+1]) not in files: return cand
            if name in reexp[cand]:
                return resolve(absmod(cand, reexp[cand][name]) + "::" + "::".join(rest), depth + 1)
            return cand
    return None
graph = {m: set() for m in files}
for m, t in text.items():
    refs = re.findall(r"\bcrate::((?:[A-Za-z_][A-Za-z0-9_]*::)*[A-Za-z_][A-Za-z0-9_]*)", t)
    # relative uses in this file (children / super)
    for u in re.findall(r"^\s*(?:pub )?use ((?:self|super|[a-z_]+)::[^;]*);", t, re.M | re.S):
        if u.startswith("crate::") or u.startswith("std::"): continue
        head = u.split("::")[0]
        if head not in ("self", "super") and (m + "::" + head if m else head) not in files: continue
        base = u.split("::{")[0]
        names = re.findall(r"[A-Za-z_][A-Za-z0-9_]*", u.split("::{")[1]) if "::{" in u else [base.split("::")[-1]]
        b = absmod(m, "::".join(base.split("::")[:-1]) if "::{" not in u else base)
        for n in names: refs.append(b + "::" + n)
    for mm in re.findall(r"\b((?:super::)+[A-Za-z_][A-Za-z0-9_:]*)", t):
        refs.append(absmod(m, mm))
    kids = [k for k in files if k.startswith(m + "::" if m else "") and k != m and "::" not in k[len(m) + 2 if m else 0:]]
    for k in kids:
        short = k.split("::")[-1]
        for mm in re.findall(r"(?<![:\w])" + short + r"::([A-Za-z_][A-Za-z0-9_]*)", t):
            refs.append(k + "::" + mm)
    for r in refs:
        tgt = resolve(r)
        if tgt is not None and tgt != m: graph[m].add(tgt)
# Tarjan
sys.setrecursionlimit(10000)
index, low, stack, on, comps, c = {}, {}, [], set(), [], [0]
def strong(v):
    index[v] = low[v] = c[0]; c[0] += 1; stack.append(v); on.add(v)
    for w in graph[v]:
        if w not in index: strong(w); low[v] = min(low[v], low[w])
        elif w in on: low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop(); on.discard(w); comp.append(w)
            if w == v: break
        comps.append(comp)
for v in graph:
    if v not in index: strong(v)
cyc = [sorted(x) for x in comps if len(x) > 1]
comp_of = {v: i for i, x in enumerate(comps) for v in x}
layer = {}
for i, x in enumerate(comps):   # Tarjan emits components in reverse topological order
    below = [layer[comp_of[w]] for v in x for w in graph[v] if comp_of[w] != i]
    layer[i] = 1 + max(below, default=0)
nl = max(layer.values())
big = sorted(((sum(1 for _ in open(p, encoding="utf-8")), m or "lib") for m, p in files.items()), reverse=True)
print("%d modules, %d layers, %d cycles; largest file %s (%d lines)" % (len(files), nl, len(cyc), big[0][1], big[0][0]))
for x in cyc: print("cycle:", " <-> ".join(x))
if "-v" in sys.argv:
    for L in range(1, nl + 1):
        print("layer %2d: %s" % (L, ", ".join(sorted((v or "lib") for v in files if layer[comp_of[v]] == L))))

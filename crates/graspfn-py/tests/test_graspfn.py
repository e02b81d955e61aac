"""graspfn for Python against the command line: every field, every example; numpy in and
out; the exceptions; the pictures; batch."""

import json
import math
import pickle
import threading
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import graspfn
from conftest import DATA, EXAMPLES, ROOT, cli, cli_json

SVG = "{http://www.w3.org/2000/svg}svg"
LSHAPE = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]


def rel(p: Path) -> str:
    return str(p.relative_to(ROOT))


def test_the_package_docstring_example_runs():
    import doctest

    assert doctest.testmod(graspfn).failed == 0


# --- the flint stone (the paper's Example 1) -------------------------------------------


def test_flint_extrema_to_1e_9_degrees_of_the_command_line():
    want = cli_json("analyze", "examples/flint.json", "--json")
    a = graspfn.read(ROOT / "examples" / "flint.json").analyze()
    for got, exp in [(a.diameter_extrema, want["diameter"]["extrema"]), (a.radius_extrema, want["radius"]["extrema"])]:
        assert len(got) == len(exp) > 0
        for g, e in zip(got, exp):
            assert g.kind == e["kind"] and g.contact == e["contact"]
            assert abs(g.angle_deg - e["angle_deg"]) <= 1e-9
            assert abs(g.value - e["value"]) <= 1e-9 * e["value"]
    # The paper's values (§3.3): the maximum near 9.07°, the minimum near 97.49°.
    assert [round(e.angle_deg, 2) for e in a.diameter_extrema] == [9.07, 97.49]


# --- every field, every example --------------------------------------------------------


def function_dict(extrema, ramps, period, symmetry):
    ex = []
    for e in extrema:
        d = {"kind": e.kind, "angle_deg": e.angle_deg, "value": e.value, "contact": e.contact,
             "points": [list(p) for p in e.points]}
        if e.params is not None:
            d["params"] = e.params
        ex.append(d)
    return {"period_deg": period, "symmetry_deg": symmetry, "extrema": ex,
            "ramps": [{"from_deg": r.from_deg, "to_deg": r.to_deg, "value": r.value} for r in ramps]}


def transfer_dict(t):
    pieces = []
    for p in t.pieces:
        d = {"kind": p.kind, "from_deg": p.from_deg, "to_deg": p.to_deg}
        if p.to_angle_deg is not None:
            d["to_angle_deg"] = p.to_angle_deg
        pieces.append(d)
    return {"period_deg": t.period_deg, "symmetry_deg": t.symmetry_deg, "pieces": pieces}


def analysis_dict(a):
    d = {"name": a.name}
    if a.units is not None:
        d["units"] = a.units
    d.update({
        "center_of_mass": list(a.center_of_mass),
        "area": a.area,
        "hull": {"vertices": a.hull.vertices, "perimeter": a.hull.perimeter},
        "diameter": function_dict(a.diameter_extrema, a.diameter_ramps, a.diameter_period_deg, a.diameter_symmetry_deg),
        "radius": function_dict(a.radius_extrema, a.radius_ramps, a.radius_period_deg, a.radius_symmetry_deg),
        "squeeze": transfer_dict(a.squeeze),
        "push": transfer_dict(a.push),
        "push_grasp": transfer_dict(a.push_grasp),
    })
    return d


def plan_dict(p):
    return {
        "kind": p.kind, "actions_deg": p.actions_deg, "final_deg": p.final_deg, "symmetry_deg": p.symmetry_deg,
        "margin_deg": p.margin_deg, "certified_for": {"angle_error_deg": p.angle_error_deg, "com_error": p.com_error,
                                                   "shape_tolerance": p.shape_tolerance},
        "margin_beyond_deg": p.margin_beyond_deg, "final_within_deg": p.final_within_deg, "verified": p.verified,
        "stages": [{"action_deg": s.action_deg, "interval_deg": list(s.interval_deg), "input_deg": list(s.input_deg),
                    "output_deg": list(s.output_deg)} for s in p.stages],
    }


DRAWINGS = [DATA / "flint.svg", DATA / "shapes.svg", DATA / "d_shape.dxf", DATA / "stadium.dxf"]


@pytest.mark.parametrize("path", EXAMPLES + DRAWINGS, ids=lambda p: p.name)
def test_every_field_equals_the_command_line(path):
    code, out, err = cli("analyze", rel(path), "--json")
    assert code == 0, err
    a = graspfn.read(rel(path)).analyze()
    assert a.to_json() == out  # the very text
    assert analysis_dict(a) == json.loads(out)  # and each attribute
    assert a.to_dict() == json.loads(out)
    for kind, flags in [("squeeze", []), ("push-grasp", ["--push-grasp"])]:
        code, out, err = cli("plan", rel(path), *flags, "--json")
        if code == 1:
            with pytest.raises(graspfn.NoPlan) as e:
                a.plan(kind)
            assert err.splitlines()[0] == "graspfn: " + e.value.message
            continue
        assert code == 0, err
        p = a.plan(kind)
        assert p.verified
        assert p.to_json() == out
        assert plan_dict(p) == json.loads(out)


def test_angle_error_plans_equal_the_command_line():
    out = cli_json("plan", "examples/lshape.json", "--angle-error", "0.5", "--json")
    p = graspfn.read("examples/lshape.json").analyze().plan("squeeze", angle_error=0.5)
    assert plan_dict(p) == out
    assert p.angle_error_deg == 0.5 and p.margin_deg >= 0.5


def test_shape_tolerance_plans_equal_the_command_line():
    args = ["examples/lshape.json", "--push-grasp", "--shape-tolerance", "0.02", "--com-error", "0.01"]
    out = cli_json("plan", *args, "--json")
    p = graspfn.read("examples/lshape.json").analyze().plan(
        "push-grasp", shape_tolerance=0.02, com_error=0.01
    )
    assert plan_dict(p) == out
    assert p.verified and p.shape_tolerance == 0.02 and p.com_error == 0.01
    assert 0.0 < p.final_within_deg < 5.0


def test_in_memory_parts_equal_files():
    text = (ROOT / "examples" / "lshape.json").read_text()
    from_file = graspfn.read(ROOT / "examples" / "lshape.json").analyze().to_json()
    assert graspfn.Part.from_json(text).analyze().to_json() == from_file
    assert graspfn.Part.from_json(text.encode()).analyze().to_json() == from_file
    assert graspfn.Part.from_json(json.loads(text)).analyze().to_json() == from_file
    pts = json.loads(text)["polygon"]
    name = json.loads(text)["name"]
    by_list = graspfn.Part.polygon(pts, name=name, units="mm").analyze().to_json()
    by_array = graspfn.Part.polygon(np.array(pts, dtype=np.int64), name=name, units="mm").analyze().to_json()
    assert by_list == by_array == from_file


# --- numpy in and out ------------------------------------------------------------------


@pytest.fixture(scope="module")
def flint():
    return graspfn.read(ROOT / "examples" / "flint.json").analyze()


def test_numbers_give_floats(flint):
    for x in [0.5, 1, np.float64(0.5)]:
        assert type(flint.diameter(x)) is float
        assert type(flint.radius(x)) is float


@pytest.mark.parametrize("shape", [(), (0,), (7,), (2, 3), (2, 1, 4)])
def test_arrays_keep_their_shape_and_are_float64(flint, shape):
    theta = np.random.default_rng(1).uniform(-10, 10, size=shape)
    for f in (flint.diameter, flint.radius):
        y = f(theta)
        assert isinstance(y, np.ndarray) and y.shape == shape and y.dtype == np.float64


def test_vectorised_equals_per_point(flint):
    theta = np.linspace(-2 * math.pi, 2 * math.pi, 1001)
    d, r = flint.diameter(theta), flint.radius(theta)
    assert np.array_equal(d, np.array([flint.diameter(float(t)) for t in theta]))
    assert np.array_equal(r, np.array([flint.radius(float(t)) for t in theta]))
    assert np.array_equal(flint.diameter(theta.tolist()), d)  # a list is an array
    assert np.array_equal(flint.diameter(theta.astype(np.float32)), flint.diameter(theta.astype(np.float32).astype(np.float64)))
    # d(θ) = r(θ) + r(θ + π); period π for d.
    assert np.allclose(d, r + flint.radius(theta + math.pi), rtol=0, atol=1e-9)
    assert np.allclose(d, flint.diameter(theta + math.pi), rtol=0, atol=1e-9)


def test_values_at_extrema_and_the_bounds_between(flint):
    for e in flint.diameter_extrema:
        assert abs(flint.diameter(math.radians(e.angle_deg)) - e.value) <= 1e-9 * e.value
    for e in flint.radius_extrema:
        assert abs(flint.radius(math.radians(e.angle_deg)) - e.value) <= 1e-9 * e.value
    d = flint.diameter(np.linspace(0, math.pi, 20001))
    lo = min(e.value for e in flint.diameter_extrema)
    hi = max(e.value for e in flint.diameter_extrema)
    assert d.min() >= lo - 1e-9 and d.max() <= hi + 1e-9


def test_not_finite_is_nan(flint):
    y = flint.diameter(np.array([0.0, np.nan, np.inf, -np.inf]))
    assert not math.isnan(y[0]) and np.isnan(y[1:]).all()


def test_arrays_out(flint):
    part = flint.part
    assert part.vertices.shape == (3, 2) and part.vertices.dtype == np.float64
    pts = flint.hull.points
    assert pts.shape == (flint.hull.vertices, 2) and pts.dtype == np.float64
    sq = graspfn.Part.polygon(np.array([[0, 0], [2, 0], [2, 2], [0, 2]], dtype=np.float32)).analyze()
    assert sq.hull.points.tolist() == [[0, 0], [2, 0], [2, 2], [0, 2]]


# --- exceptions ------------------------------------------------------------------------

# Rows of the README's bad-input table (crates/graspfn-cli/tests/bad_input.rs checks them
# on the command line): the same message from Python.
BAD = ["bad/wrong_type.json", "bad/truncated.svg", "bad/gap.json", "bad/bowtie.svg", "bad/open_loop.dxf",
       "bad/not_json.json", "bad/empty.dxf", "bad/no_shape.json"]


@pytest.mark.parametrize("name", BAD)
def test_bad_input_as_the_command_line_says_it(name):
    code, _, err = cli("analyze", name, cwd=DATA)
    assert code == 2
    with pytest.raises(graspfn.BadInput) as e:
        import os
        cwd = os.getcwd()
        os.chdir(DATA)
        try:
            graspfn.read(name).analyze()
        finally:
            os.chdir(cwd)
    x = e.value
    assert "error: " + x.message == err.strip()
    assert str(x) == x.message and x.file == name
    head = f"{name}: {x.place}: " if x.place else f"{name}: "
    assert x.message == head + x.reason
    assert isinstance(x, ValueError) and isinstance(x, graspfn.Error)


def test_fields_of_bad_input():
    with pytest.raises(graspfn.BadInput) as e:
        graspfn.Part.from_json('{"polygon": [[0, 0], [1, "x"], [0, 1]]}')
    assert (e.value.file, e.value.place, e.value.reason) == (
        "<json>", "polygon vertex 1", "expected a number, not a string")
    assert e.value.message == "<json>: polygon vertex 1: expected a number, not a string"
    with pytest.raises(graspfn.BadInput) as e:
        graspfn.Part.polygon(np.zeros((4, 3)))
    assert e.value.file == "<polygon>" and e.value.place == "polygon"
    with pytest.raises(graspfn.BadInput) as e:
        graspfn.Part.polygon(np.array([[0, 0], [1, 0], [np.nan, 1]]))
    assert e.value.place == "polygon vertex 2" and e.value.reason == "a number is not finite"
    with pytest.raises(graspfn.BadInput) as e:
        graspfn.Part.polygon([[0, 0], [1, 0], [float("inf"), 1]])
    assert e.value.file == "<polygon>" and "JSON" in e.value.reason
    with pytest.raises(graspfn.BadInput) as e:
        graspfn.read("/nonexistent/part.json")
    assert (e.value.message, e.value.place) == ("/nonexistent/part.json: no such file", "")
    with pytest.raises(graspfn.BadInput) as e:
        graspfn.read(DATA / "shapes.svg", element="nope")
    assert e.value.place == "--element"
    # They survive pickling (multiprocessing).
    y = pickle.loads(pickle.dumps(e.value))
    assert (type(y), y.message, y.file, y.place, y.reason) == (type(e.value), e.value.message, e.value.file, e.value.place, e.value.reason)


def test_no_plan_and_its_fields():
    a = graspfn.read(ROOT / "examples" / "disc.json").analyze()
    assert len(a.diameter_ramps) == 1
    for kind in ["squeeze", "push-grasp"]:
        with pytest.raises(graspfn.NoPlan) as e:
            a.plan(kind)
        assert e.value.file == str(ROOT / "examples" / "disc.json")
        assert e.value.reason.startswith("no plan: the part's diameter (or radius) is constant")
        assert not isinstance(e.value, ValueError)


def test_arguments_refused(flint):
    with pytest.raises(ValueError, match="com_error"):
        flint.plan("squeeze", com_error=-0.1)
    with pytest.raises(graspfn.NoPlan, match="polygons only"):
        flint.plan("push-grasp", com_error=0.1)
    with pytest.raises(graspfn.NoPlan, match="polygons only"):
        flint.plan("squeeze", shape_tolerance=0.1)
    with pytest.raises(ValueError, match="shape_tolerance"):
        flint.plan("squeeze", shape_tolerance=-1.0)
    assert flint.plan("squeeze", com_error=0.0, shape_tolerance=0.0).verified
    with pytest.raises(ValueError, match="expected"):
        flint.plan("grasp")
    for bad in [-1.0, 90.0, float("nan")]:
        with pytest.raises(ValueError, match="angle_error"):
            flint.plan("squeeze", angle_error=bad)
    with pytest.raises(ValueError):
        flint.report("/tmp/never", starts_deg=[])
    with pytest.raises(TypeError):
        graspfn.Part.from_json(object())


# --- pictures, report ------------------------------------------------------------------


@pytest.mark.parametrize("path", [ROOT / "examples" / "flint.json", ROOT / "examples" / "pie.json", DATA / "shapes.svg"],
                         ids=lambda p: p.name)
def test_repr_svg_parses_as_svg(path):
    part = graspfn.read(path)
    for svg in [part._repr_svg_(), part.analyze()._repr_svg_()]:
        root = ET.fromstring(svg)
        assert root.tag == SVG and float(root.get("width")) > 0 and float(root.get("height")) > 0
    both = ET.fromstring(part.analyze()._repr_svg_())
    assert [c.tag for c in both] == [SVG, SVG]  # the part, its diameter function


def test_report_writes_the_files(tmp_path, flint):
    files = flint.report(tmp_path / "r", starts_deg=[0, 90])
    names = sorted(Path(f).name for f in files)
    assert "index.html" in names and "diameter.svg" in names
    for f in files:
        if f.endswith(".svg"):
            assert ET.parse(f).getroot().tag == SVG


def test_reprs(flint):
    assert repr(flint.part).startswith('<graspfn.Part "flint stone"')
    assert "Analysis" in repr(flint) and "Plan" in repr(flint.plan())
    assert all(repr(x) for x in flint.diameter_extrema + flint.squeeze.pieces + flint.plan().stages)


# --- batch -----------------------------------------------------------------------------


@pytest.fixture
def catalog(tmp_path):
    d = tmp_path / "catalog"
    (d / "sub").mkdir(parents=True)
    for name in ["lshape.json", "disc.json", "star.json"]:
        (d / name).write_text((ROOT / "examples" / name).read_text())
    (d / "sub" / "flint.svg").write_text((DATA / "flint.svg").read_text())
    (d / "sub" / "bad.json").write_text('{"polygon": [[0, 0], [1, "x"], [0, 1]]}')
    (d / "sub" / "truncated.svg").write_text((DATA / "bad" / "truncated.svg").read_text())
    (d / "notes.txt").write_text("not a part")
    return d


def test_batch_equals_the_command_line(catalog, tmp_path):
    out = tmp_path / "r.jsonl"
    code, _, err = cli("batch", catalog, "-o", out, "--jobs", "2")
    assert code == 2, err  # bad input among them
    want = [json.loads(line) for line in out.read_text().splitlines()]
    calls = []
    got = graspfn.batch(catalog, progress=lambda d, t: calls.append((d, t)))
    assert got == want
    assert [r["file"].replace(str(catalog), "") for r in got] == [
        "/disc.json", "/lshape.json", "/star.json", "/sub/bad.json", "/sub/flint.svg", "/sub/truncated.svg"]
    kinds = [r["error"] and r["error"]["kind"] for r in got]
    assert kinds == [None, None, None, "bad-input", None, "bad-input"]
    assert got[3]["error"]["place"] == "polygon vertex 1"
    assert got[0]["squeeze"]["error"]["kind"] == "no-plan"
    assert got[1]["squeeze"]["verified"] and got[1]["push_grasp"]["verified"]
    assert calls == [(i, 6) for i in range(7)]
    # One job or two, a list of paths or a glob: the same records.
    assert graspfn.batch([str(catalog)], jobs=1) == want
    assert graspfn.batch([catalog / "*.json", str(catalog / "sub" / "**" / "*.svg")]) == [
        want[0], want[1], want[2], want[4], want[5]]


def test_batch_plans_equal_those_of_analysis(catalog):
    rec = graspfn.batch(catalog / "lshape.json")[0]
    a = graspfn.read(catalog / "lshape.json").analyze()
    assert rec["squeeze"] == a.plan("squeeze").to_dict()
    assert rec["push_grasp"] == a.plan("push-grasp").to_dict()
    assert rec["analysis"]["area"] == a.area and rec["name"] == a.name


def test_batch_progress_that_raises_stops_it(catalog):
    def stop(done, total):
        if done == 2:
            raise KeyError("enough")
    with pytest.raises(KeyError, match="enough"):
        graspfn.batch(catalog, jobs=1, progress=stop)


def test_batch_of_nothing_warns(tmp_path):
    with pytest.warns(UserWarning, match="holds no part file"):
        assert graspfn.batch(tmp_path) == []
    with pytest.raises(graspfn.BadInput, match="not a valid glob"):
        graspfn.batch(str(tmp_path / "["))
    with pytest.raises(ValueError):
        graspfn.batch(tmp_path, jobs=0)


def test_threads_run_at_once(catalog):
    # The GIL is released while graspfn computes: threads may call it at once.
    results = {}

    def work(i):
        results[i] = [graspfn.read(catalog / "star.json").analyze().to_json() for _ in range(3)]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len({json.dumps(v) for v in results.values()}) == 1


def test_com_error_plans_equal_the_command_line():
    path = ROOT / "examples" / "random12.json"
    a = graspfn.read(str(path)).analyze()
    p = a.plan("push-grasp", angle_error=1.0, com_error=0.5)
    cli = cli_json("plan", path, "--push-grasp", "--angle-error", "1", "--com-error", "0.5", "--json")
    assert p.actions_deg == cli["actions_deg"] and p.com_error == 0.5 and p.verified
    assert cli["certified_for"] == {"angle_error_deg": 1.0, "com_error": 0.5, "shape_tolerance": 0.0}

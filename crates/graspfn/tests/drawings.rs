//! Drawings as input: SVG and DXF sample files in `tests/data/`, written for these tests,
//! read into parts whose extrema, areas and centers of mass are known by hand.
//!
//! The DXF samples are made by the `dxf` crate (`write_dxf_samples`);
//! `GRASPFN_WRITE_SAMPLES=1 cargo test --release -p graspfn --test drawings dxf_samples`
//! writes them again.

use graspfn::extrema::Kind;
use graspfn::read::{self, Loaded, ReadOptions};
use graspfn::{analyze, Analysis, Extrema, Point};
use std::f64::consts::PI;

fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn load(name: &str, opts: &ReadOptions) -> Loaded {
    read::read_file_with(&data(name), opts).unwrap_or_else(|e| panic!("{e}"))
}

fn analysis(name: &str, opts: &ReadOptions) -> Analysis {
    analyze(&load(name, opts).part).unwrap()
}

fn element(id: &str) -> ReadOptions {
    ReadOptions {
        element: Some(id.into()),
        ..ReadOptions::default()
    }
}

fn angle_gap(a_deg: f64, b_deg: f64, period: f64) -> f64 {
    let d = (a_deg - b_deg).rem_euclid(period);
    d.min(period - d)
}

/// The extrema are exactly these (kind, angle in degrees, value), in angle order.
fn assert_extrema(ex: &Extrema, expect: &[(Kind, f64, f64)], tol_deg: f64, tol: f64, what: &str) {
    let got: Vec<(Kind, f64, f64)> = ex
        .extrema
        .iter()
        .map(|e| (e.kind, e.angle.to_degrees(), e.value))
        .collect();
    assert_eq!(got.len(), expect.len(), "{what}: {got:?} vs {expect:?}");
    let period = ex.period.to_degrees();
    for (e, x) in expect.iter().enumerate() {
        let g = got
            .iter()
            .min_by(|a, b| angle_gap(a.1, x.1, period).total_cmp(&angle_gap(b.1, x.1, period)))
            .unwrap();
        assert_eq!(g.0, x.0, "{what} #{e}: kind at {}°: {got:?}", x.1);
        assert!(
            angle_gap(g.1, x.1, period) <= tol_deg,
            "{what} #{e}: angle {} vs {}",
            g.1,
            x.1
        );
        assert!(
            (g.2 - x.2).abs() <= tol,
            "{what} #{e}: value {} vs {}",
            g.2,
            x.2
        );
    }
}

// ---------------------------------------------------------------------------- SVG

/// The flint stone drawn as an SVG path of three cubic Béziers gives the extrema of
/// `examples/flint.json` to 1e-9°. The SVG gives `y_svg = −y` and the reader turns y up
/// about the viewBox's bottom edge `y = 2`, so the part read is the flint stone moved up
/// by 2: the same diameter function, and (about the centroids of both) the same radius
/// function, with every contact point moved by (0, 2).
#[test]
fn the_flint_stone_svg_has_the_extrema_of_the_json() {
    let svg = analysis("flint.svg", &ReadOptions::default());
    let json_text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/flint.json"
    ))
    .unwrap();
    let json = analyze(&read::json::parse_part(&json_text).unwrap()).unwrap();
    // The same part without the file's center of mass: the area centroid, as for the SVG.
    let mut v: serde_json::Value = serde_json::from_str(&json_text).unwrap();
    v["center_of_mass"] = serde_json::Value::Null;
    let json_c = analyze(&read::json::part_from_value(&v, "flint").unwrap()).unwrap();
    assert_eq!(svg.name, "flint stone");
    let shift = Point::new(0.0, 2.0).to_vec2();
    assert!((svg.area - json.area).abs() < 1e-12 * json.area);
    assert!((svg.center_of_mass - (json_c.center_of_mass + shift)).hypot() < 1e-12);
    for (a, b, what) in [
        (&svg.diameter, &json.diameter, "diameter"),
        (&svg.radius, &json_c.radius, "radius"),
    ] {
        assert_eq!(a.extrema.len(), b.extrema.len(), "{what}");
        for (x, y) in a.extrema.iter().zip(&b.extrema) {
            assert_eq!(x.kind, y.kind, "{what}");
            assert!(
                (x.angle - y.angle).abs().to_degrees() < 1e-9,
                "{what}: {} vs {}",
                x.angle.to_degrees(),
                y.angle.to_degrees()
            );
            assert!((x.value - y.value).abs() < 1e-9, "{what}");
            for (p, q) in x.contact.points.iter().zip(&y.contact.points) {
                assert!((*p - (*q + shift)).hypot() < 1e-9, "{what}: {p:?} vs {q:?}");
            }
        }
    }
    // And the paper's numbers (Fig. 7): the minimum at 97.49°, the maximum at 9.07°.
    assert!((svg.diameter.extrema[0].angle.to_degrees() - 9.0684730460).abs() < 1e-8);
}

/// `shapes.svg` holds a rounded rectangle, an ellipse made by scaling a circle, a
/// rotated rectangle in nested transformed groups, and a plain ellipse element; each is
/// chosen with `--element` and its extrema computed by hand.
#[test]
fn shapes_svg_extrema_by_hand() {
    let deg = |x: f64| x.to_degrees();
    // Rounded rectangle 10 × 6, corners of radius 1: the Minkowski sum of an 8 × 4
    // rectangle and a disc, so d(θ) = 8|sin θ| + 4|cos θ| + 2: minima 6 at 0° and 10 at
    // 90°, maxima √80 + 2 where tan θ = ±2.
    let a = analysis("shapes.svg", &element("rounded"));
    let t = deg(2f64.atan());
    let dmax = 80f64.sqrt() + 2.0;
    assert_extrema(
        &a.diameter,
        &[
            (Kind::Min, 0.0, 6.0),
            (Kind::Max, t, dmax),
            (Kind::Min, 90.0, 10.0),
            (Kind::Max, 180.0 - t, dmax),
        ],
        1e-9,
        1e-9,
        "rounded rectangle",
    );
    // The circle inside it is its hole.
    assert!((a.area - (60.0 - (4.0 - PI) - PI)).abs() < 1e-9);

    // Ellipse with semi-axes a = 5 (x), b = 3: d(θ) = 2√(25 sin²θ + 9 cos²θ), minimum 6 at
    // 0°, maximum 10 at 90°; r about the center: the half, minima 3 at 0° and 180°,
    // maxima 5 at 90° and 270°.
    let e = analysis("shapes.svg", &element("ellipse"));
    assert_extrema(
        &e.diameter,
        &[(Kind::Min, 0.0, 6.0), (Kind::Max, 90.0, 10.0)],
        1e-9,
        1e-9,
        "ellipse",
    );
    assert_extrema(
        &e.radius,
        &[
            (Kind::Min, 0.0, 3.0),
            (Kind::Max, 90.0, 5.0),
            (Kind::Min, 180.0, 3.0),
            (Kind::Max, 270.0, 5.0),
        ],
        1e-9,
        1e-9,
        "ellipse radius",
    );
    assert!((e.area - 15.0 * PI).abs() < 1e-9);

    // A circle of radius 2 scaled by (2, 1): an ellipse 4 × 2 (rational quadratic arcs).
    let s = analysis("shapes.svg", &element("stretched"));
    assert_extrema(
        &s.diameter,
        &[(Kind::Min, 0.0, 4.0), (Kind::Max, 90.0, 8.0)],
        1e-9,
        1e-9,
        "stretched circle",
    );

    // An 8 × 4 rectangle in groups translate(60 70) and rotate(30): SVG's rotate(30)
    // turns clockwise as seen, so the part is the rectangle turned by −30°: d(θ) =
    // 8|sin(θ + 30°)| + 4|cos(θ + 30°)|, minima 4 at 150° and 8 at 60°, maxima √80 at
    // −30° + atan 2 = 33.43° and 180° − 30° − atan 2 = 86.57°.
    let r = analysis("shapes.svg", &element("turned"));
    assert_extrema(
        &r.diameter,
        &[
            (Kind::Max, t - 30.0, 80f64.sqrt()),
            (Kind::Min, 60.0, 8.0),
            (Kind::Max, 150.0 - t, 80f64.sqrt()),
            (Kind::Min, 150.0, 4.0),
        ],
        1e-9,
        1e-9,
        "turned rectangle",
    );
    // Its center: the rectangle's (4, 2) turned by rotate(30) and moved by (60, 70), then
    // y turned up.
    let (sn, cs) = (30f64.to_radians()).sin_cos();
    let c = Point::new(
        60.0 + 4.0 * cs - 2.0 * sn,
        100.0 - (70.0 + 4.0 * sn + 2.0 * cs),
    );
    assert!((r.center_of_mass - c).hypot() < 1e-9);
}

/// Without `--element`, the closed outline of largest area is the part (the rounded
/// rectangle, with its hole) and the others are named in a warning.
#[test]
fn the_largest_outline_is_the_part_and_the_others_are_named() {
    let l = load("shapes.svg", &ReadOptions::default());
    assert_eq!(
        l.part.holes.len(),
        1,
        "the circle inside the rounded rectangle"
    );
    let w = l.warnings.join("\n");
    for id in ["ellipse#ellipse", "circle#stretched", "rect#turned"] {
        assert!(w.contains(id), "{w}");
    }
    assert!(w.contains("--element"), "{w}");
    // The hole (a circle of radius 1 at (22, 13)) moves the centroid away from it.
    let a = analyze(&l.part).unwrap();
    let big = 60.0 - (4.0 - PI);
    let x = (25.0 * big - 22.0 * PI) / (big - PI);
    assert!((a.center_of_mass - Point::new(x, 87.0)).hypot() < 1e-9);
    assert!(l.part.units.as_deref() == Some("mm"));
}

#[test]
fn every_path_command_absolute_and_relative_gives_the_same_part() {
    let a = load("commands.svg", &element("absolute")).part;
    let r = load("commands.svg", &element("relative")).part;
    let (aa, ra) = (analyze(&a).unwrap(), analyze(&r).unwrap());
    assert!((aa.area - ra.area).abs() < 1e-9 * aa.area);
    let moved = Point::new(100.0, 0.0).to_vec2();
    assert!((aa.center_of_mass + moved - ra.center_of_mass).hypot() < 1e-9);
    assert_eq!(aa.diameter.extrema.len(), ra.diameter.extrema.len());
    for (x, y) in aa.diameter.extrema.iter().zip(&ra.diameter.extrema) {
        assert!((x.angle - y.angle).abs() < 1e-9 && (x.value - y.value).abs() < 1e-9);
    }
    // Every command is there: M L H V C S Q T A Z.
    assert!(a.outline.arcs.len() >= 9);
}

#[test]
fn svg_units_come_from_the_view_box_and_width() {
    // flint.svg: width 80mm over a viewBox 8 wide, so a user unit is 10 mm.
    let l = load("flint.svg", &ReadOptions::default());
    assert_eq!(l.part.units, None);
    assert!(
        l.warnings.iter().any(|w| w.contains("10 mm")),
        "{:?}",
        l.warnings
    );
    let mm = load(
        "flint.svg",
        &ReadOptions {
            units: Some("mm".into()),
            ..ReadOptions::default()
        },
    );
    assert_eq!(mm.part.units.as_deref(), Some("mm"));
    let a = analyze(&mm.part).unwrap();
    assert!((a.diameter.extrema[0].value - 108.597800073).abs() < 1e-6);
    let cm = load(
        "flint.svg",
        &ReadOptions {
            units: Some("cm".into()),
            ..ReadOptions::default()
        },
    );
    let a = analyze(&cm.part).unwrap();
    assert!((a.diameter.extrema[0].value - 10.8597800073).abs() < 1e-9);
}

// ---------------------------------------------------------------------------- DXF

/// A stadium (10 × 4 with half-disc ends) as one closed LWPOLYLINE with bulges of 1, and
/// a CIRCLE hole of radius 1 at (3, 2). The stadium is the Minkowski sum of a segment of
/// length 10 and a disc of radius 2: d(θ) = 4 + 10|sin θ|, a minimum 4 at 0° and a
/// maximum 14 at 90°.
#[test]
fn lwpolyline_with_bulges() {
    let l = load("stadium.dxf", &ReadOptions::default());
    assert_eq!(l.part.holes.len(), 1);
    assert_eq!(l.part.units.as_deref(), Some("mm"));
    // The half discs stay circular arcs, exactly.
    assert!(l
        .part
        .outline
        .arcs
        .iter()
        .any(|a| matches!(a, graspfn::curve::Arc::Circular(_))));
    let a = analyze(&l.part).unwrap();
    let area = 40.0 + 4.0 * PI - PI;
    assert!((a.area - area).abs() < 1e-9, "{}", a.area);
    let x = (5.0 * (40.0 + 4.0 * PI) - 3.0 * PI) / area;
    assert!((a.center_of_mass - Point::new(x, 2.0)).hypot() < 1e-9);
    assert_extrema(
        &a.diameter,
        &[(Kind::Min, 0.0, 4.0), (Kind::Max, 90.0, 14.0)],
        1e-9,
        1e-9,
        "stadium",
    );
}

/// A bulge of 0.5 on the chord (0, 0)–(4, 0): included angle θ = 4·atan(0.5),
/// counterclockwise, radius 2.5, center (2, 1.5), so the arc bulges below the chord: a
/// circular segment of area r²(θ − sin θ)/2 whose centroid is 4r·sin³(θ/2)/(3(θ − sin θ))
/// below the center. With extrusion (0, 0, −1) the same numbers mirror it in x.
#[test]
fn a_bulge_bends_the_right_way_and_extrusion_mirrors() {
    let th = 4.0 * 0.5f64.atan();
    let r = 2.5;
    let area = r * r * (th - th.sin()) / 2.0;
    let y = 1.5 - 4.0 * r * (th / 2.0).sin().powi(3) / (3.0 * (th - th.sin()));
    for (layer, x) in [("0", 2.0), ("MIRRORED", -2.0)] {
        let a = analysis(
            "segment.dxf",
            &ReadOptions {
                layer: Some(layer.into()),
                ..ReadOptions::default()
            },
        );
        assert!((a.area - area).abs() < 1e-12, "{layer}: {}", a.area);
        assert!(
            (a.center_of_mass - Point::new(x, y)).hypot() < 1e-12,
            "{layer}: {:?}",
            a.center_of_mass
        );
    }
}

/// The flint stone as one clamped cubic SPLINE whose interior knots have multiplicity 3:
/// its Bézier pieces are the flint's three arcs, so its extrema are the JSON's.
#[test]
fn spline_flint_has_the_flint_extrema() {
    let a = analysis("flint_spline.dxf", &ReadOptions::default());
    let json = analyze(
        &read::read_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/flint.json"
        ))
        .unwrap(),
    )
    .unwrap();
    assert!((a.area - json.area).abs() < 1e-12 * json.area);
    for (x, y) in a.diameter.extrema.iter().zip(&json.diameter.extrema) {
        assert_eq!(x.kind, y.kind);
        assert!((x.angle - y.angle).abs().to_degrees() < 1e-9);
        assert!((x.value - y.value).abs() < 1e-9);
    }
    assert_eq!(a.diameter.extrema.len(), json.diameter.extrema.len());
}

/// A closed periodic cubic SPLINE (uniform unclamped knots, the control points of a
/// square (±3, ±3) wrapped round): split by knot insertion into four pieces. By its
/// symmetry the center of mass is the origin and the diameter function has period 90°,
/// with extrema at multiples of 45°; its area is that of a dense polygon through the
/// curve (de Boor, written here).
#[test]
fn periodic_spline_by_knot_insertion() {
    let l = load("periodic_spline.dxf", &ReadOptions::default());
    assert_eq!(l.part.outline.arcs.len(), 4);
    let a = analyze(&l.part).unwrap();
    assert!(a.center_of_mass.to_vec2().hypot() < 1e-12);
    assert!((a.diameter.symmetry.to_degrees() - 90.0).abs() < 1e-9);
    for e in &a.diameter.extrema {
        let d = e.angle.to_degrees() / 45.0;
        assert!((d - d.round()).abs() < 1e-9, "{}", e.angle.to_degrees());
    }
    // Uniform cubic B-spline, span by span: the area of 4·4000 points on it.
    let sq = [(3.0, 3.0), (-3.0, 3.0), (-3.0, -3.0), (3.0, -3.0)];
    let mut pts = vec![];
    for k in 0..4 {
        let p = |i: usize| sq[(k + i) % 4];
        for s in 0..4000 {
            let t = s as f64 / 4000.0;
            let b = [
                (1.0 - t).powi(3) / 6.0,
                (3.0 * t.powi(3) - 6.0 * t * t + 4.0) / 6.0,
                (-3.0 * t.powi(3) + 3.0 * t * t + 3.0 * t + 1.0) / 6.0,
                t.powi(3) / 6.0,
            ];
            let x: f64 = (0..4).map(|i| b[i] * p(i).0).sum();
            let y: f64 = (0..4).map(|i| b[i] * p(i).1).sum();
            pts.push(Point::new(x, y));
        }
    }
    let area = graspfn::geom::polygon_area(&pts).abs();
    assert!((a.area - area).abs() < 1e-5 * area, "{} vs {area}", a.area);
}

/// A D shape of LINE and ARC entities, in shuffled order and some drawn backwards,
/// joined into one loop: the square [0, 6]² with a half disc of radius 3 on its right.
/// d has minima 6 at 0° (the flat top and bottom) and 9 at 90° (the left side and the
/// arc's far point), and maxima 3 + 3√5 where the line from a left corner through the
/// arc's center is normal to the jaws: at 90° ± atan(1/2).
#[test]
fn line_and_arc_entities_join_into_a_loop() {
    let l = load("d_shape.dxf", &ReadOptions::default());
    assert_eq!(l.part.outline.arcs.len(), 4);
    let a = analyze(&l.part).unwrap();
    let area = 36.0 + 4.5 * PI;
    assert!((a.area - area).abs() < 1e-9);
    let x = (108.0 + 4.5 * PI * (6.0 + 4.0 / PI)) / area;
    assert!((a.center_of_mass - Point::new(x, 3.0)).hypot() < 1e-9);
    let t = 0.5f64.atan().to_degrees();
    let m = 3.0 + 3.0 * 5f64.sqrt();
    assert_extrema(
        &a.diameter,
        &[
            (Kind::Min, 0.0, 6.0),
            (Kind::Max, 90.0 - t, m),
            (Kind::Min, 90.0, 9.0),
            (Kind::Max, 90.0 + t, m),
        ],
        1e-9,
        1e-9,
        "D shape",
    );
}

/// `--layer` chooses the layer: `d_shape.dxf` also has a small square on layer
/// `OTHER`, far away.
#[test]
fn layer_chooses_the_entities() {
    let all = load("d_shape.dxf", &ReadOptions::default());
    assert!(
        all.warnings.iter().any(|w| w.contains("LWPOLYLINE")),
        "{:?}",
        all.warnings
    );
    let other = load(
        "d_shape.dxf",
        &ReadOptions {
            layer: Some("OTHER".into()),
            ..ReadOptions::default()
        },
    );
    let a = analyze(&other.part).unwrap();
    assert!((a.area - 1.0).abs() < 1e-12);
    let e = read::read_file_with(
        &data("d_shape.dxf"),
        &ReadOptions {
            layer: Some("NOPE".into()),
            ..ReadOptions::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("OUTLINE"), "{e}");
}

// ------------------------------------------------------------------- the samples

/// The DXF samples of `tests/data` are written by [`write_dxf_samples`] (with the `dxf`
/// crate, so that they are what a real DXF writer produces). This test writes them again
/// into a scratch folder and reads both: the committed files must give the same parts,
/// or the same errors, as the generator's. `GRASPFN_WRITE_SAMPLES=1` rewrites the
/// committed files instead, after a change to the generator.
#[test]
fn dxf_samples_are_what_their_generator_writes() {
    let committed = format!("{}/tests/data", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("GRASPFN_WRITE_SAMPLES").is_some() {
        write_dxf_samples(std::path::Path::new(&committed));
        return;
    }
    let scratch = std::env::temp_dir().join(format!("graspfn-dxf-samples-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    let written = write_dxf_samples(&scratch);
    assert!(written.len() >= 10, "{written:?}");
    let read = |dir: &str, name: &str| {
        read::read_file_with(&format!("{dir}/{name}"), &ReadOptions::default())
            .map(|l| format!("{:?} {:?}", l.part.outline.arcs, l.part.holes))
            .map_err(|e| e.to_string().replace(dir, "DIR"))
    };
    let scratch_dir = scratch.to_str().expect("UTF-8 temp dir").to_string();
    for name in &written {
        assert_eq!(read(&committed, name), read(&scratch_dir, name), "{name}");
    }
    let _ = std::fs::remove_dir_all(&scratch);
}

/// Writes the DXF samples into `dir` (and `dir/bad`); returns their names there.
fn write_dxf_samples(dir: &std::path::Path) -> Vec<String> {
    std::fs::create_dir_all(dir.join("bad")).expect("sample folder");
    let mut written = Vec::new();
    let mut out = |name: &str| {
        written.push(name.to_string());
        dir.join(name)
    };
    use dxf::entities::{Arc as DArc, Circle, Entity, EntityType, Line, LwPolyline, Spline};
    use dxf::enums::{AcadVersion, Units};
    use dxf::{Drawing, LwPolylineVertex, Point as DP};

    fn drawing() -> Drawing {
        let mut d = Drawing::new();
        d.header.version = AcadVersion::R2000;
        d
    }
    fn on(layer: &str, specific: EntityType) -> Entity {
        let mut e = Entity::new(specific);
        e.common.layer = layer.into();
        e
    }
    fn lw(pts: &[(f64, f64, f64)], closed: bool) -> EntityType {
        EntityType::LwPolyline(LwPolyline {
            vertices: pts
                .iter()
                .map(|&(x, y, bulge)| LwPolylineVertex {
                    x,
                    y,
                    bulge,
                    ..Default::default()
                })
                .collect(),
            flags: if closed { 1 } else { 0 },
            ..Default::default()
        })
    }
    fn spline(degree: i32, knots: Vec<f64>, pts: &[(f64, f64)], closed: bool) -> EntityType {
        EntityType::Spline(Spline {
            degree_of_curve: degree,
            knot_values: knots,
            control_points: pts.iter().map(|&(x, y)| DP::new(x, y, 0.0)).collect(),
            flags: if closed { 1 | 2 | 8 } else { 8 },
            ..Default::default()
        })
    }
    let line = |a: (f64, f64), b: (f64, f64)| {
        EntityType::Line(Line::new(DP::new(a.0, a.1, 0.0), DP::new(b.0, b.1, 0.0)))
    };

    let mut d = drawing();
    d.header.default_drawing_units = Units::Millimeters;
    d.add_entity(on(
        "0",
        lw(
            &[
                (0.0, 0.0, 0.0),
                (10.0, 0.0, 1.0),
                (10.0, 4.0, 0.0),
                (0.0, 4.0, 1.0),
            ],
            true,
        ),
    ));
    d.add_entity(on(
        "0",
        EntityType::Circle(Circle::new(DP::new(3.0, 2.0, 0.0), 1.0)),
    ));
    d.save_file(out("stadium.dxf")).unwrap();

    let mut d = drawing();
    let flint = [
        (0.0, 0.0),
        (-1.0, 3.0),
        (-1.0, 7.0),
        (1.0, 10.0),
        (3.0, 8.0),
        (5.0, 3.0),
        (4.0, 0.0),
        (3.0, -1.0),
        (2.0, -1.0),
        (0.0, 0.0),
    ];
    let knots = vec![0., 0., 0., 0., 1., 1., 1., 2., 2., 2., 3., 3., 3., 3.];
    d.add_entity(on("0", spline(3, knots, &flint, true)));
    d.save_file(out("flint_spline.dxf")).unwrap();

    let mut d = drawing();
    let sq = [
        (3.0, 3.0),
        (-3.0, 3.0),
        (-3.0, -3.0),
        (3.0, -3.0),
        (3.0, 3.0),
        (-3.0, 3.0),
        (-3.0, -3.0),
    ];
    let knots: Vec<f64> = (0..11).map(|i| i as f64).collect();
    d.add_entity(on("0", spline(3, knots, &sq, true)));
    d.save_file(out("periodic_spline.dxf")).unwrap();

    let mut d = drawing();
    d.add_entity(on("OUTLINE", line((6.0, 6.0), (0.0, 6.0))));
    d.add_entity(on(
        "OUTLINE",
        EntityType::Arc(DArc::new(DP::new(6.0, 3.0, 0.0), 3.0, -90.0, 90.0)),
    ));
    d.add_entity(on("OUTLINE", line((0.0, 0.0), (0.0, 6.0))));
    d.add_entity(on("OUTLINE", line((6.0, 0.0), (0.0, 0.0))));
    d.add_entity(on(
        "OTHER",
        lw(
            &[
                (100.0, 0.0, 0.0),
                (101.0, 0.0, 0.0),
                (101.0, 1.0, 0.0),
                (100.0, 1.0, 0.0),
            ],
            true,
        ),
    ));
    d.save_file(out("d_shape.dxf")).unwrap();

    // A circular segment: chord (0, 0)–(4, 0) and a bulge of 0.5; on layer MIRRORED the
    // same vertices with extrusion (0, 0, −1).
    let mut d = drawing();
    d.add_entity(on("0", lw(&[(0.0, 0.0, 0.5), (4.0, 0.0, 0.0)], true)));
    let mut m = on("MIRRORED", lw(&[(0.0, 0.0, 0.5), (4.0, 0.0, 0.0)], true));
    if let EntityType::LwPolyline(p) = &mut m.specific {
        p.extrusion_direction = dxf::Vector::new(0.0, 0.0, -1.0);
    }
    d.add_entity(m);
    d.save_file(out("segment.dxf")).unwrap();

    // Bad input: an open loop (the D shape without its left side).
    let mut d = drawing();
    d.add_entity(on("0", line((6.0, 6.0), (0.0, 6.0))));
    d.add_entity(on(
        "0",
        EntityType::Arc(DArc::new(DP::new(6.0, 3.0, 0.0), 3.0, -90.0, 90.0)),
    ));
    d.add_entity(on("0", line((6.0, 0.0), (0.0, 0.0))));
    d.save_file(out("bad/open_loop.dxf")).unwrap();

    // A LINE with a coordinate that is not a number.
    let mut d = drawing();
    d.add_entity(on("0", line((0.0, 0.0), (f64::NAN, 0.0))));
    d.save_file(out("bad/nan.dxf")).unwrap();

    // A SPLINE of degree 11.
    let mut d = drawing();
    let pts: Vec<(f64, f64)> = (0..12).map(|i| (i as f64, (i * i % 7) as f64)).collect();
    let mut knots = vec![0.0; 12];
    knots.extend(vec![1.0; 12]);
    d.add_entity(on("0", spline(11, knots, &pts, false)));
    d.save_file(out("bad/degree.dxf")).unwrap();

    // An ARC whose start and end angles are equal.
    let mut d = drawing();
    d.add_entity(on(
        "0",
        EntityType::Arc(DArc::new(DP::new(0.0, 0.0, 0.0), 2.0, 30.0, 30.0)),
    ));
    d.save_file(out("bad/zero_arc.dxf")).unwrap();

    // The D shape with its bottom drawn twice: an outline may not branch.
    let mut d = drawing();
    d.add_entity(on("0", line((6.0, 6.0), (0.0, 6.0))));
    d.add_entity(on(
        "0",
        EntityType::Arc(DArc::new(DP::new(6.0, 3.0, 0.0), 3.0, -90.0, 90.0)),
    ));
    d.add_entity(on("0", line((0.0, 0.0), (0.0, 6.0))));
    d.add_entity(on("0", line((6.0, 0.0), (0.0, 0.0))));
    d.add_entity(on("0", line((0.0, 0.0), (6.0, 0.0))));
    d.save_file(out("bad/branch.dxf")).unwrap();

    // A circle standing up, in the YZ plane.
    let mut d = drawing();
    let mut c = Circle::new(DP::new(0.0, 0.0, 0.0), 1.0);
    c.normal = dxf::Vector::new(1.0, 0.0, 0.0);
    d.add_entity(on("0", EntityType::Circle(c)));
    d.save_file(out("bad/off_plane.dxf")).unwrap();
    written
}

// ------------------------------------------------------------- reader details

fn svg(text: &str, opts: &ReadOptions) -> Result<Loaded, graspfn::PartError> {
    read::parse_bytes(text.as_bytes(), read::Format::Svg, "t", opts)
}

#[test]
fn svg_subpaths_groups_and_what_is_not_drawn() {
    // A square with a square subpath inside: the inner one is its hole.
    let l = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><path id="donut" d="M0 0 H10 V10 H0 Z M3 3 H7 V7 H3 Z"/></svg>"#,
        &ReadOptions::default(),
    )
    .unwrap();
    assert_eq!(l.part.holes.len(), 1);
    assert!((analyze(&l.part).unwrap().area - 84.0).abs() < 1e-12);
    // Hidden elements, defs and open paths are not read; <use> is named in a warning.
    let text = r##"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink">
        <defs><rect id="big" width="100" height="100"/></defs>
        <rect width="90" height="90" display="none"/>
        <rect width="80" height="80" style="fill: red; display:none"/>
        <use xlink:href="#big"/>
        <path d="M 0 0 L 50 50"/>
        <g id="grp" transform="translate(200 0)"><rect width="2" height="1"/><rect x="5" width="3" height="1"/></g>
        <polygon id="tri" points="0,0 4,0 0,3"/>
      </svg>"##;
    let l = svg(text, &ReadOptions::default()).unwrap();
    let w = l.warnings.join("\n");
    assert!(w.contains("<use>"), "{w}");
    assert!(w.contains("open subpaths"), "{w}");
    assert!(
        (analyze(&l.part).unwrap().area - 6.0).abs() < 1e-12,
        "the triangle"
    );
    // A group chooses among its own outlines: the larger rectangle.
    let l = svg(text, &element("grp")).unwrap();
    assert!((analyze(&l.part).unwrap().area - 3.0).abs() < 1e-12);
    // Errors name the element.
    let e = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><g transform="scale(1 0)"><rect width="1" height="1"/></g></svg>"#,
        &ReadOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("g at 1:41: the transform"), "{e}");
    let e = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><svg id="inner"/></svg>"#,
        &ReadOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e.place, "svg#inner");
    let e = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><rect id="r" width="-1" height="1"/></svg>"#,
        &ReadOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "rect#r: width is negative");
}

#[test]
fn svg_arcs_stay_circular_and_ellipses_exact() {
    // A disc from two arc commands: circular arcs, so the diameter is a ramp.
    let l = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 A 5 5 0 0 1 10 0 A 5 5 0 0 1 0 0 Z"/></svg>"#,
        &ReadOptions::default(),
    )
    .unwrap();
    assert!(l
        .part
        .outline
        .arcs
        .iter()
        .all(|a| matches!(a, graspfn::curve::Arc::Circular(_))));
    let a = analyze(&l.part).unwrap();
    assert!((a.area - 25.0 * PI).abs() < 1e-9);
    assert!(
        a.plan(graspfn::PlanKind::Squeeze).is_err(),
        "a disc has no plan"
    );
    // A rotated ellipse by arcs: semi-axes 6 and 2 turned by 30° (clockwise on screen,
    // so −30° once y is up): d has its minimum 4 at −30° and its maximum 12 at 60°.
    let l = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><path d="M 5.196152422706632 3 A 6 2 30 1 1 -5.196152422706632 -3 A 6 2 30 1 1 5.196152422706632 3 Z"/></svg>"#,
        &ReadOptions::default(),
    )
    .unwrap();
    let a = analyze(&l.part).unwrap();
    assert!((a.area - 12.0 * PI).abs() < 1e-9, "{}", a.area);
    assert_extrema(
        &a.diameter,
        &[(Kind::Max, 60.0, 12.0), (Kind::Min, 150.0, 4.0)],
        1e-9,
        1e-9,
        "rotated ellipse",
    );
}

#[test]
fn units_convert_json_and_dxf() {
    let opts = |u: &str| ReadOptions {
        units: Some(u.into()),
        ..ReadOptions::default()
    };
    let flint = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/flint.json");
    let cm = read::read_file_with(flint, &opts("cm")).unwrap();
    assert_eq!(cm.part.units.as_deref(), Some("cm"));
    let a = analyze(&cm.part).unwrap();
    assert!((a.diameter.extrema[0].value - 1.08597800073).abs() < 1e-10);
    let inch = load("stadium.dxf", &opts("in"));
    let a = analyze(&inch.part).unwrap();
    assert!((a.diameter.extrema[1].value - 14.0 / 25.4).abs() < 1e-12);
    // A unitless drawing is only labelled.
    let l = load("d_shape.dxf", &opts("furlong"));
    assert_eq!(l.part.units.as_deref(), Some("furlong"));
}

/// Places in a drawing are named in the drawing's terms, holes too: two overlapping
/// straight holes (rects) are named by their elements, never by the JSON's
/// `holes[k] edge i (vertex …)`.
#[test]
fn overlapping_holes_are_named_by_their_elements() {
    let e = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 20">
             <rect id="plate" x="0" y="0" width="20" height="20"/>
             <rect id="h1" x="2" y="2" width="6" height="6"/>
             <rect id="h2" x="5" y="5" width="6" height="6"/>
           </svg>"#,
        &ReadOptions::default(),
    )
    .map(|_| ())
    .unwrap_err()
    .to_string();
    assert!(!e.contains("holes[") && !e.contains("vertex"), "{e}");
    assert!(e.contains("rect#h1") && e.contains("rect#h2"), "{e}");
}

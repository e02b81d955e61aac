//! `index.html`: every picture inline, with the tables (extrema with contact kinds,
//! steps and ramps, plans with margins). One self-contained file: no script, no
//! stylesheet or font to fetch, readable without a network connection. It is also
//! well-formed XML, so that tests and scripts can parse it.

use crate::analysis::Analysis;
use crate::error::NoPlan;
use crate::plan::Plan;
use crate::report::files::file_in;
use crate::report::json::{
    analysis_report, plan_report, FunctionReport, PlanReport, TransferReport,
};
use crate::report::plot::{deg2, esc, num, plural, unit};
use std::fmt::Write;

/// The pictures by file name, as [`Report`](crate::report::files::Report) holds them.
pub struct Pictures<'a> {
    /// `(file name, SVG)` pairs.
    pub files: &'a [(String, String)],
}

impl Pictures<'_> {
    fn get(&self, name: &str) -> &str {
        file_in(self.files, name).unwrap_or("")
    }
}

const STYLE: &str = "
body { font-family: 'DejaVu Sans', Verdana, Helvetica, Arial, sans-serif; color: #222; max-width: 1000px; margin: 24px auto; padding: 0 16px; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; margin-top: 2em; border-bottom: 1px solid #ccc; padding-bottom: 4px; }
h3 { font-size: 1.05em; margin-top: 1.4em; }
nav a { margin-right: 1em; }
figure { margin: 1em 0; }
figure svg { max-width: 100%; height: auto; border: 1px solid #e6e6e6; }
figcaption { font-size: 0.9em; color: #555; margin-top: 4px; }
table { border-collapse: collapse; font-size: 0.88em; margin: 0.6em 0 1em; }
th, td { border: 1px solid #d6d6d6; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f2f4f7; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.max td.kind { color: #d55e00; font-weight: bold; }
tr.min td.kind { color: #0072b2; font-weight: bold; }
tr.ramp td.kind { color: #009e73; font-weight: bold; }
.no-plan { background: #fff4ec; border: 1.5px solid #d55e00; border-radius: 6px; padding: 10px 14px; }
.muted { color: #666; }
code { background: #f4f4f4; padding: 0 3px; }
";

/// Tables list at most this many rows; `graspfn analyze --json` lists every one.
const TABLE_LIMIT: usize = 200;

/// The row that says how many rows were left off.
fn more_rows(s: &mut String, n: usize, cols: usize) {
    if n > TABLE_LIMIT {
        let _ = writeln!(
            s,
            "<tr class=\"more\"><td colspan=\"{cols}\">… and {} more: <code>graspfn analyze PART --json</code> lists every one</td></tr>",
            n - TABLE_LIMIT
        );
    }
}

fn figure(s: &mut String, id: &str, file: &str, svg: &str, caption: &str) {
    let _ = writeln!(
        s,
        "<figure id=\"{id}\">\n{svg}<figcaption>{caption} (<a href=\"{file}\">{file}</a>)</figcaption>\n</figure>"
    );
}

fn function_table(s: &mut String, f: &FunctionReport, sym: &str, u: &str) {
    let _ = writeln!(
        s,
        "<table class=\"extrema\"><thead><tr><th>#</th><th>kind</th><th>θ (°)</th><th>{sym}(θ){}</th><th>contact</th><th>contact points</th></tr></thead><tbody>",
        if u.is_empty() { String::new() } else { format!(" ({})", esc(u.trim())) }
    );
    for (i, x) in f.extrema.iter().enumerate().take(TABLE_LIMIT) {
        let pts: Vec<String> = x
            .points
            .iter()
            .map(|p| format!("({}, {})", num(p[0], 4), num(p[1], 4)))
            .collect();
        let _ = writeln!(
            s,
            "<tr class=\"{k}\"><td class=\"num\">{}</td><td class=\"kind\">{k}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td><td>{}</td></tr>",
            i + 1,
            deg2(x.angle_deg),
            num(x.value, 6),
            x.contact,
            pts.join(" "),
            k = x.kind
        );
    }
    more_rows(s, f.extrema.len(), 6);
    for r in f.ramps.iter().take(TABLE_LIMIT) {
        let _ = writeln!(
            s,
            "<tr class=\"ramp\"><td></td><td class=\"kind\">ramp</td><td class=\"num\">[{}, {})</td><td class=\"num\">{}</td><td colspan=\"2\">constant value</td></tr>",
            deg2(r.from_deg),
            deg2(r.to_deg),
            num(r.value, 6)
        );
    }
    s.push_str("</tbody></table>\n");
}

fn transfer_table(s: &mut String, t: &TransferReport) {
    s.push_str("<table class=\"pieces\"><thead><tr><th>#</th><th>kind</th><th>from θ (°, included)</th><th>to θ (°, excluded)</th><th>θ' after</th></tr></thead><tbody>\n");
    for (i, p) in t.pieces.iter().enumerate().take(TABLE_LIMIT) {
        let _ = writeln!(
            s,
            "<tr class=\"{k}\"><td class=\"num\">{}</td><td class=\"kind\">{k}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
            i + 1,
            deg2(p.from_deg),
            deg2(p.to_deg),
            match p.to_angle_deg {
                Some(v) => format!("{}°", deg2(v)),
                None => "θ' = θ".into(),
            },
            k = p.kind
        );
    }
    more_rows(s, t.pieces.len(), 5);
    s.push_str("</tbody></table>\n");
}

fn plan_section(s: &mut String, title: &str, plan: &Result<Plan, NoPlan>) {
    let _ = writeln!(s, "<h3>{title}</h3>");
    match plan {
        Err(e) => {
            let _ = writeln!(
                s,
                "<p class=\"no-plan\"><strong>No plan.</strong> {}</p>",
                esc(&e.reason)
            );
        }
        Ok(p) => {
            let r: PlanReport = plan_report(p);
            let acts: Vec<String> = r
                .actions_deg
                .iter()
                .map(|&a| format!("{}°", deg2(a)))
                .collect();
            let _ = writeln!(
                s,
                "<table class=\"plan\"><tbody>\
                 <tr><th>actions</th><td>{} ({})</td></tr>\
                 <tr><th>final jaw direction θ</th><td class=\"num\">{}°</td></tr>\
                 <tr><th>oriented up to</th><td class=\"num\">{}°</td></tr>\
                 <tr><th>margin</th><td class=\"num\">±{}° per action</td></tr>\
                 <tr><th>verified</th><td>{}</td></tr></tbody></table>",
                r.actions_deg.len(),
                acts.join(", "),
                deg2(r.final_deg),
                num(r.symmetry_deg, 4),
                deg2(r.margin_deg),
                if r.verified {
                    "yes: propagated through its transfer function, and simulated on the part by the independent check"
                } else {
                    "NO"
                }
            );
            s.push_str("<table class=\"stages\"><thead><tr><th>action</th><th>gripper α (°)</th><th>interval the planner chose (°)</th><th>orientations before (width °)</th><th>after (width °)</th></tr></thead><tbody>\n");
            let period = p.period.to_degrees().round();
            for (i, st) in r.stages.iter().enumerate() {
                // The interval, lifted in the plan, shown from its start in [0, period).
                let from = st.interval_deg[0].rem_euclid(period);
                let to = from + (st.interval_deg[1] - st.interval_deg[0]);
                let _ = writeln!(
                    s,
                    "<tr><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">[{}, {})</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
                    i + 1,
                    deg2(st.action_deg),
                    deg2(from),
                    deg2(to),
                    deg2((st.input_deg[1] - st.input_deg[0]).max(0.0)),
                    deg2((st.output_deg[1] - st.output_deg[0]).max(0.0)),
                );
            }
            s.push_str("</tbody></table>\n");
        }
    }
}

/// The page.
pub fn index_html(
    a: &Analysis,
    squeeze: &Result<Plan, NoPlan>,
    push_grasp: &Result<Plan, NoPlan>,
    pictures: &Pictures,
) -> String {
    let r = analysis_report(a);
    // The unit is the file's text, like its name: escaped (a unit of
    // `<script>…</script>` ran on the server's origin).
    let u = esc(&unit(a));
    let mut s = String::with_capacity(64 * 1024);
    let _ = writeln!(
        s,
        "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n<title>graspfn report: {n}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n\
         <h1>{n}</h1>",
        n = esc(&a.name)
    );
    let _ = writeln!(
        s,
        "<p>Convex hull of {} vertices, perimeter {}{u}; center of mass ({}, {}){u}; area {}{}. \
         Angles are jaw directions θ in degrees, counterclockwise, in the part's own frame \
         (the frame of its file); world angles in the plan traces.</p>",
        r.hull.vertices,
        num(r.hull.perimeter, 4),
        num(r.center_of_mass[0], 4),
        num(r.center_of_mass[1], 4),
        num(r.area, 4),
        a.units
            .as_ref()
            .map(|u| format!(" {}²", esc(u)))
            .unwrap_or_default()
    );
    let plan_line = |p: &Result<Plan, NoPlan>, what: &str| match p {
        Ok(p) => format!(
            "{what}: {}, margin ±{}°",
            plural(p.actions.len(), "action"),
            deg2(p.margin.to_degrees())
        ),
        Err(_) => format!("{what}: no plan"),
    };
    let _ = writeln!(
        s,
        "<p><strong>{}</strong>; <strong>{}</strong>.</p>",
        plan_line(squeeze, "Squeeze plan"),
        plan_line(push_grasp, "Push-grasp plan")
    );
    s.push_str(
        "<nav><a href=\"#part\">Part</a><a href=\"#diameter\">Diameter</a><a href=\"#radius\">Radius</a>\
         <a href=\"#squeeze\">Squeeze</a><a href=\"#push\">Push</a><a href=\"#push-grasp\">Push-grasp</a>\
         <a href=\"#plans\">Plans</a></nav>\n",
    );
    let e = esc;

    s.push_str("<section id=\"part\"><h2>The part and its extrema</h2>\n");
    figure(
        &mut s,
        "fig-part",
        "part.svg",
        pictures.get("part.svg"),
        "The part, its convex hull (dashed) and center of mass; left, the contact chord of every \
         diameter extremum (minima solid, maxima dashed) and the jaws at the first minimum \
         (as the paper's Figs. 7 and 10); right, the radius extrema as lines from the center of \
         mass, with jaws at the minima (Fig. 14)",
    );
    s.push_str("</section>\n");

    s.push_str("<section id=\"diameter\"><h2>Diameter function d(θ)</h2>\n");
    figure(
        &mut s,
        "fig-diameter",
        "diameter.svg",
        pictures.get("diameter.svg"),
        "The diameter function over [0°, 180°), maxima ▲ and minima ▼ labelled with their angles, \
         ramps shaded (the paper's Fig. 2, top)",
    );
    let _ = writeln!(
        s,
        "<p class=\"muted\">Period 180°, symmetry {}°, {} extrema, {} ramps.</p>",
        num(r.diameter.symmetry_deg, 4),
        r.diameter.extrema.len(),
        r.diameter.ramps.len()
    );
    function_table(&mut s, &r.diameter, "d", &u);
    s.push_str("</section>\n");

    s.push_str("<section id=\"radius\"><h2>Radius function r(θ) about the center of mass</h2>\n");
    figure(
        &mut s,
        "fig-radius",
        "radius.svg",
        pictures.get("radius.svg"),
        "The radius function over [0°, 360°): the distance from the center of mass to the pushing jaw",
    );
    let _ = writeln!(
        s,
        "<p class=\"muted\">Period 360°, symmetry {}°, {} extrema, {} ramps.</p>",
        num(r.radius.symmetry_deg, 4),
        r.radius.extrema.len(),
        r.radius.ramps.len()
    );
    function_table(&mut s, &r.radius, "r", &u);
    s.push_str("</section>\n");

    for (id, file, title, caption, t) in [
        (
            "squeeze",
            "squeeze.svg",
            "Squeeze function S",
            "Steps and ramps of the squeeze function, the squeeze plan's intervals shaded (Fig. 2 bottom, Fig. 11)",
            &r.squeeze,
        ),
        (
            "push",
            "push.svg",
            "Push function P",
            "The push function (Fig. 15), the push-grasp plan's intervals shaded: the push is its first phase",
            &r.push,
        ),
        (
            "push-grasp",
            "push_grasp.svg",
            "Push-grasp function G",
            "The push-grasp function G = S ∘ P (Fig. 16), the push-grasp plan's intervals shaded",
            &r.push_grasp,
        ),
    ] {
        let _ = writeln!(s, "<section id=\"{id}\"><h2>{}</h2>", e(title));
        figure(&mut s, &format!("fig-{id}"), file, pictures.get(file), caption);
        let _ = writeln!(
            s,
            "<p class=\"muted\">Period {}°, symmetry {}°, {} pieces.</p>",
            num(t.period_deg, 4),
            num(t.symmetry_deg, 4),
            t.pieces.len()
        );
        transfer_table(&mut s, t);
        s.push_str("</section>\n");
    }

    s.push_str("<section id=\"plans\"><h2>Plans</h2>\n");
    plan_section(&mut s, "Squeeze plan", squeeze);
    figure(
        &mut s,
        "fig-plan-squeeze",
        "plan-squeeze.svg",
        pictures.get("plan-squeeze.svg"),
        "Traces of the squeeze plan from four initial orientations, one column each (the paper's Fig. 12)",
    );
    plan_section(&mut s, "Push-grasp plan", push_grasp);
    figure(
        &mut s,
        "fig-plan-push-grasp",
        "plan-push-grasp.svg",
        pictures.get("plan-push-grasp.svg"),
        "Traces of the push-grasp plan; the pushing jaw is orange (the paper's Fig. 17)",
    );
    figure(
        &mut s,
        "fig-robustness",
        "robustness.svg",
        pictures.get("robustness.svg"),
        "Plan length against gripper angle error: each length up to the largest error a plan of \
         that length tolerates (graspfn robustness)",
    );
    s.push_str("</section>\n");
    let _ = writeln!(
        s,
        "<footer><p class=\"muted\">Written by graspfn {}. Rao &amp; Goldberg, <em>Computing grasp functions</em>; \
         Goldberg, <em>Orienting polygonal parts without sensors</em>.</p></footer>\n</body>\n</html>",
        env!("CARGO_PKG_VERSION")
    );
    s
}

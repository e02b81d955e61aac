//! The summary of a batch, one CSV line per part (RFC 4180: fields with a comma, a quote
//! or a line break are quoted, quotes doubled).

use crate::{Outcome, Record};

/// The header line (no newline).
pub const HEADER: &str = "part,file,arcs,holes,diameter_symmetry_deg,radius_symmetry_deg,\
squeeze_length,squeeze_margin_deg,push_grasp_length,push_grasp_margin_deg,error";

fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn plan_fields(o: &Option<Outcome>) -> [String; 2] {
    match o.as_ref().and_then(Outcome::plan) {
        Some(p) => [p.actions_deg.len().to_string(), p.margin_deg.to_string()],
        None => [String::new(), String::new()],
    }
}

/// One line for a record (no newline): the part's name, its file, arcs, holes, the
/// symmetries of `d` and `r`, each plan's length and margin (empty where there is no
/// plan), and every failure's message without the file, a plan's after its kind
/// (`squeeze: no plan: …`), `; `-separated (empty when all went well).
pub fn row(r: &Record) -> String {
    let num = |x: Option<f64>| x.map(|x| x.to_string()).unwrap_or_default();
    let a = r.analysis.as_ref();
    let [sl, sm] = plan_fields(&r.squeeze);
    let [pl, pm] = plan_fields(&r.push_grasp);
    // The file is a column of its own: each message without it, the plans' named.
    let own = |m: &'_ str| -> String {
        m.strip_prefix(r.file.as_str())
            .and_then(|m| m.strip_prefix(": "))
            .unwrap_or(m)
            .to_string()
    };
    let plans = [("squeeze", &r.squeeze), ("push-grasp", &r.push_grasp)];
    let errors: Vec<String> = r
        .error
        .iter()
        .map(|f| own(&f.message))
        .chain(plans.iter().filter_map(|(kind, o)| {
            let f = o.as_ref()?.failure()?;
            Some(format!("{kind}: {}", own(&f.message)))
        }))
        .collect();
    [
        field(r.name.as_deref().unwrap_or("")),
        field(&r.file),
        a.map(|a| a.arcs.to_string()).unwrap_or_default(),
        a.map(|a| a.holes.to_string()).unwrap_or_default(),
        num(a.map(|a| a.diameter.symmetry_deg)),
        num(a.map(|a| a.radius.symmetry_deg)),
        sl,
        sm,
        pl,
        pm,
        field(&errors.join("; ")),
    ]
    .join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting() {
        assert_eq!(field("plain"), "plain");
        assert_eq!(field("a,b"), "\"a,b\"");
        assert_eq!(field("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(field("two\nlines"), "\"two\nlines\"");
        assert_eq!(HEADER.split(',').count(), 11);
    }

    #[test]
    fn rows_of_a_good_and_a_bad_part() {
        let ex = format!("{}/../../examples", env!("CARGO_MANIFEST_DIR"));
        let r = crate::process(&format!("{ex}/square.json"), &Default::default());
        let row = row(&r);
        let f: Vec<&str> = row.split(',').collect();
        assert_eq!(f.len(), 11, "{row}");
        assert_eq!(&f[2..6], ["4", "0", "90", "90"]);
        assert!(f[6].parse::<usize>().unwrap() >= 1);
        assert_eq!(f[10], "");
        let r = crate::process(&format!("{ex}/reuleaux.json"), &Default::default());
        assert!(super::row(&r).ends_with(",\"squeeze: no plan: the part's diameter (or radius) is constant: every orientation is stable, so no action turns the part (a disc, a curve of constant width)\""));
        let r = crate::process(&format!("{ex}/nope.json"), &Default::default());
        assert_eq!(
            super::row(&r),
            format!(",{ex}/nope.json,,,,,,,,,no such file")
        );
    }
}

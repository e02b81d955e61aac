//! The part files of a batch: files as given, folders walked recursively, globs matched.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// The part files that the inputs name, and what the user should know about them.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Expanded {
    /// The files, in the order of the inputs; each folder's and glob's sorted; each file
    /// once.
    pub files: Vec<String>,
    /// For people: inputs that name no part file, folders that cannot be read.
    pub warnings: Vec<String>,
}

/// Whether the file name has a part file's extension: `.json`, `.svg` or `.dxf`, in any
/// case.
pub fn is_part_file(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| graspfn::read::Format::of_name(e).is_some())
}

fn has_glob_chars(s: &str) -> bool {
    s.contains(['*', '?', '['])
}

/// The part files named by `inputs`: a file is taken as it is (whatever its extension,
/// as `graspfn analyze` takes it; one that does not exist becomes that part's error); a
/// folder gives every `.json`, `.svg` and `.dxf` file under it, recursively (names
/// beginning with `.` skipped), sorted; an input with `*`, `?` or `[` that is not a file
/// is a glob (`**` for any depth), whose matches are sorted, folders among them walked.
/// An invalid glob is an error; an input that names no part file is a warning.
pub fn expand<S: AsRef<str>>(inputs: &[S]) -> Result<Expanded, String> {
    let mut out = Expanded::default();
    let mut seen = HashSet::new();
    let mut add = |files: &mut Vec<String>, f: String| {
        if seen.insert(f.clone()) {
            files.push(f);
        }
    };
    for input in inputs {
        let input = input.as_ref();
        let path = Path::new(input);
        let before = out.files.len();
        if path.is_dir() {
            let mut found = vec![];
            walk(path, &mut found, &mut HashSet::new(), &mut out.warnings);
            found.sort();
            for f in found {
                add(&mut out.files, f);
            }
            if out.files.len() == before {
                out.warnings
                    .push(format!("{input}: holds no part file (.json, .svg, .dxf)"));
            }
        } else if path.exists() || !has_glob_chars(input) {
            add(&mut out.files, input.to_string());
        } else {
            let opts = glob::MatchOptions {
                require_literal_separator: true,
                ..glob::MatchOptions::new()
            };
            let matches = glob::glob_with(input, opts)
                .map_err(|e| format!("{input}: not a valid glob pattern: {e}"))?;
            let mut found = vec![];
            for m in matches {
                match m {
                    Ok(p) if p.is_dir() => {
                        let mut sub = vec![];
                        walk(&p, &mut sub, &mut HashSet::new(), &mut out.warnings);
                        sub.sort();
                        found.extend(sub);
                    }
                    Ok(p) if is_part_file(&p) => found.extend(name(&p, &mut out.warnings)),
                    Ok(_) => {}
                    Err(e) => out.warnings.push(format!(
                        "{}: cannot be read ({})",
                        e.path().display(),
                        e.error()
                    )),
                }
            }
            // The glob crate yields its matches sorted; folders' files are sorted too.
            for f in found {
                add(&mut out.files, f);
            }
            if out.files.len() == before {
                out.warnings
                    .push(format!("{input}: matches no part file (.json, .svg, .dxf)"));
            }
        }
    }
    Ok(out)
}

fn name(p: &Path, warnings: &mut Vec<String>) -> Option<String> {
    match p.to_str() {
        Some(s) => Some(s.to_string()),
        None => {
            warnings.push(format!(
                "{}: skipped: the name is not UTF-8",
                p.to_string_lossy()
            ));
            None
        }
    }
}

/// Every part file under `dir` (unsorted), following links to folders once each.
fn walk(
    dir: &Path,
    out: &mut Vec<String>,
    visited: &mut HashSet<PathBuf>,
    warnings: &mut Vec<String>,
) {
    if let Ok(c) = dir.canonicalize() {
        if !visited.insert(c) {
            return;
        }
    }
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) => {
            warnings.push(format!("{}: cannot be read ({e})", dir.display()));
            return;
        }
    };
    for entry in entries {
        let entry = match entry {
            Ok(e) => e,
            Err(e) => {
                warnings.push(format!("{}: cannot be read ({e})", dir.display()));
                continue;
            }
        };
        if entry.file_name().to_string_lossy().starts_with('.') {
            continue;
        }
        let p = entry.path();
        if p.is_dir() {
            walk(&p, out, visited, warnings);
        } else if is_part_file(&p) {
            out.extend(name(&p, warnings));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folders_globs_and_files() {
        let d = tempfile::tempdir().unwrap();
        let root = d.path();
        std::fs::create_dir_all(root.join("b/c")).unwrap();
        std::fs::create_dir_all(root.join(".hidden")).unwrap();
        for f in [
            "a.json",
            "b/z.SVG",
            "b/c/y.dxf",
            "b/notes.txt",
            ".hidden/h.json",
        ] {
            std::fs::write(root.join(f), "x").unwrap();
        }
        let r = root.to_str().unwrap();
        let e = expand(&[r]).unwrap();
        let rel: Vec<_> = e
            .files
            .iter()
            .map(|f| f.strip_prefix(r).unwrap().to_string())
            .collect();
        assert_eq!(rel, ["/a.json", "/b/c/y.dxf", "/b/z.SVG"]);
        assert!(e.warnings.is_empty());

        // A file given twice is taken once; a missing file is kept (its record says so).
        let a = format!("{r}/a.json");
        let e = expand(&[a.as_str(), r, "/nonexistent.json"]).unwrap();
        assert_eq!(e.files.len(), 4);
        assert_eq!(e.files[0], a);
        assert_eq!(e.files[3], "/nonexistent.json");

        // Globs: `*` stays in its folder, `**` goes down.
        let e = expand(&[format!("{r}/*.json")]).unwrap();
        assert_eq!(e.files, [a]);
        let e = expand(&[format!("{r}/**/*.dxf")]).unwrap();
        assert_eq!(e.files, [format!("{r}/b/c/y.dxf")]);
        let e = expand(&[format!("{r}/*.nothing")]).unwrap();
        assert!(e.files.is_empty());
        assert!(e.warnings[0].ends_with("matches no part file (.json, .svg, .dxf)"));
        assert!(expand(&[format!("{r}/[")])
            .unwrap_err()
            .contains("not a valid glob"));
    }
}

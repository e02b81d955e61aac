//! Readers of part files: JSON (the spec's format), SVG and DXF drawings. Every reader
//! returns a validated [`Part`] or an error that names the file and the place: an arc
//! index for JSON, an SVG element (`path#outline command 3 (C)`), a DXF entity by its
//! handle (`ARC 2F`).
//!
//! The drawing readers never flatten a curve: line segments, quadratic and cubic Bézier
//! curves stay what they are, circular arcs stay circular (so ramps are found exactly),
//! elliptical arcs become exact rational quadratic Bézier arcs, and NURBS are split into
//! rational Bézier pieces by knot insertion.

pub mod drawing;
pub mod dxf;
pub mod input;
pub mod json;
pub mod nurbs;
pub mod strict;
pub mod svg;
pub mod units;

use crate::error::{PartError, ReadError};
use crate::part::Part;
pub use input::{Loaded, LoopPlaces, PartInput, Places, ReadOptions};
use std::io::Read;
use std::path::Path;

/// The largest part file graspfn reads, in bytes.
pub const FILE_LIMIT: u64 = 256 * 1024 * 1024;

/// The format of a part file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// The JSON part format of the conventions.
    Json,
    /// An SVG drawing.
    Svg,
    /// A DXF drawing (ASCII or binary).
    Dxf,
}

impl Format {
    /// The format for a file name: by its extension, `.svg` and `.dxf` (any case) for
    /// drawings, JSON for anything else (and for `-`, standard input).
    pub fn of_path(path: &str) -> Format {
        if path == "-" {
            return Format::Json;
        }
        Path::new(path)
            .extension()
            .and_then(|e| e.to_str())
            .and_then(Format::of_name)
            .unwrap_or(Format::Json)
    }

    /// The format named `json`, `svg` or `dxf` (any case): a file extension, or the
    /// API's `format` parameter.
    pub fn of_name(name: &str) -> Option<Format> {
        match name.to_ascii_lowercase().as_str() {
            "json" => Some(Format::Json),
            "svg" => Some(Format::Svg),
            "dxf" => Some(Format::Dxf),
            _ => None,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Format::Json => "JSON part files",
            Format::Svg => "SVG drawings",
            Format::Dxf => "DXF drawings",
        }
    }
}

/// Reads a part file, or standard input for `-` (JSON), with default options; warnings
/// are dropped. The format is chosen by the file's extension ([`Format::of_path`]).
pub fn read_file(path: &str) -> Result<Part, ReadError> {
    read_file_with(path, &ReadOptions::default()).map(|l| l.part)
}

/// Reads a part file, or standard input for `-` (JSON), with the given options.
pub fn read_file_with(path: &str, opts: &ReadOptions) -> Result<Loaded, ReadError> {
    let wrap = |error: PartError| ReadError {
        file: path.to_string(),
        error,
    };
    let bytes = read_bytes(path).map_err(wrap)?;
    let stem = Path::new(path)
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|_| path != "-")
        .unwrap_or("part");
    let format = Format::of_path(path);
    if format == Format::Json {
        // The text is let go before the part is built from what was read of it (a
        // 10⁶-gon's 30 MB need not stay beside its arcs).
        let input = json_input(&bytes, stem, opts).map_err(wrap)?;
        drop(bytes);
        return json_loaded(input, opts).map_err(wrap);
    }
    parse_bytes(&bytes, format, stem, opts).map_err(wrap)
}

fn read_bytes(path: &str) -> Result<Vec<u8>, PartError> {
    let bytes = if path == "-" {
        let mut buf = Vec::new();
        std::io::stdin()
            .take(FILE_LIMIT + 1)
            .read_to_end(&mut buf)
            .map_err(|e| PartError::new("standard input", e.to_string()))?;
        buf
    } else {
        let meta = std::fs::metadata(path).map_err(|e| PartError::new("", io_message(&e)))?;
        if meta.is_dir() {
            return Err(PartError::new("", "is a directory, not a part file"));
        }
        if meta.len() > FILE_LIMIT {
            return Err(PartError::new(
                "",
                format!("{} bytes, more than the limit of {FILE_LIMIT}", meta.len()),
            ));
        }
        std::fs::read(path).map_err(|e| PartError::new("", io_message(&e)))?
    };
    if bytes.len() as u64 > FILE_LIMIT {
        return Err(PartError::new(
            "",
            format!("more than the limit of {FILE_LIMIT} bytes"),
        ));
    }
    Ok(bytes)
}

/// Reads a part from a file's bytes in the given format; `default_name` names a part
/// whose file gives no name. Errors name the place, not the file.
pub fn parse_bytes(
    bytes: &[u8],
    format: Format,
    default_name: &str,
    opts: &ReadOptions,
) -> Result<Loaded, PartError> {
    check_options(bytes, format, opts)?;
    match format {
        Format::Json => json_loaded(json_input(bytes, default_name, opts)?, opts),
        Format::Svg => svg::parse(bytes, default_name, opts),
        Format::Dxf => dxf::parse(bytes, default_name, opts),
    }
}

/// The options that do not apply to the format, a blank `--units`, an empty file.
fn check_options(bytes: &[u8], format: Format, opts: &ReadOptions) -> Result<(), PartError> {
    if opts.element.is_some() && format != Format::Svg {
        return Err(PartError::new(
            "--element",
            format!(
                "chooses an element of an SVG drawing; it does not apply to {}",
                format.name()
            ),
        ));
    }
    if opts.layer.is_some() && format != Format::Dxf {
        return Err(PartError::new(
            "--layer",
            format!(
                "chooses a layer of a DXF drawing; it does not apply to {}",
                format.name()
            ),
        ));
    }
    if let Some(u) = &opts.units {
        if u.trim().is_empty() {
            return Err(PartError::new("--units", "names no unit"));
        }
    }
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(PartError::new("", "the file is empty"));
    }
    Ok(())
}

/// A JSON part's text read (options checked as [`parse_bytes`] checks them), not yet
/// built.
fn json_input(
    bytes: &[u8],
    default_name: &str,
    opts: &ReadOptions,
) -> Result<crate::read::input::PartInput, PartError> {
    check_options(bytes, Format::Json, opts)?;
    json::input_from_bytes(bytes, default_name)
}

/// A JSON part built from what was read, in the units asked for.
fn json_loaded(
    input: crate::read::input::PartInput,
    opts: &ReadOptions,
) -> Result<Loaded, PartError> {
    let source = input.units.as_deref().and_then(units::mm_per_unit);
    let input = units::apply_to_input(input, source, opts)?;
    Ok(Loaded {
        part: input.build()?,
        warnings: vec![],
        places: Places::default(),
    })
}

fn io_message(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        _ => e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn places() -> Places {
        Places::new(vec![
            LoopPlaces {
                whole: "path#out".into(),
                arcs: vec![
                    "path#out command 1 (L)".into(),
                    "path#out command 2 (C)".into(),
                ],
            },
            LoopPlaces {
                whole: "circle#hole".into(),
                arcs: vec!["circle#hole".into()],
            },
        ])
    }

    #[test]
    fn places_are_renamed_in_the_files_terms() {
        let p = places();
        let e = p.rename(PartError::new(
            "boundary arc 1",
            "does not meet arc 0: the gap is 1e-3",
        ));
        assert_eq!(e.place, "path#out command 2 (C)");
        assert_eq!(
            e.message,
            "does not meet path#out command 1 (L): the gap is 1e-3"
        );
        let e = p.rename(PartError::new(
            "holes[0]",
            "the hole meets the outline at boundary arc 0",
        ));
        assert_eq!(e.place, "circle#hole");
        assert_eq!(
            e.message,
            "the hole meets the outline at path#out command 1 (L)"
        );
        let e = p.rename(PartError::new(
            "boundary",
            "the boundary encloses zero area",
        ));
        assert_eq!(e.place, "path#out");
        assert_eq!(e.message, "the boundary encloses zero area");
        // Unknown indices and other places stay as they are.
        let e = p.rename(PartError::new("boundary arc 7", "x in holes[3] arc 2"));
        assert_eq!(e.place, "boundary arc 7");
        assert_eq!(e.message, "x in holes[3] arc 2");
        let e = p.rename(PartError::new("center_of_mass", "outside"));
        assert_eq!(e.place, "center_of_mass");
        // JSON: nothing to rename.
        let e = Places::default().rename(PartError::new("boundary arc 1", "arc 0"));
        assert_eq!(e.place, "boundary arc 1");
    }
}

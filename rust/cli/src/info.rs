//! `cobweb info`: the chunk tree of each file, as text or as one JSON document per line (the
//! shape is cobweb-info's `Info`, which the wasm face shares).

use std::io::Write;

use cobweb_info::Info;
use cobweb_codec::{tree, Flavour};

use crate::files::{display_name, read_input};
use crate::report::{guarded, Failure, Reporter};

/// Runs `info` over every file; true when all could be read.
pub fn run(files: &[String], json: bool, reporter: Reporter) -> bool {
    let mut all_good = true;
    for path in files {
        let name = display_name(path);
        let result = guarded(|| {
            let bytes = read_input(path)?;
            let decoded = cobweb_codec::read(&bytes[..]).map_err(Failure::Read)?;
            drop(bytes);
            let (parents, tree_warnings) = tree::parents(&decoded.file);
            let info = cobweb_info::info(&name, &decoded);
            let mut warnings = decoded.warnings;
            warnings.extend(tree_warnings);
            Ok((info, parents, warnings))
        });
        match result {
            Ok((info, parents, warnings)) => {
                reporter.warnings(&name, &warnings);
                let shown = if json { print_json(&info) } else { print_text(&info, &parents) };
                if shown.is_err() {
                    // stdout closed (e.g. piped into `head`): nothing more to show.
                    return all_good;
                }
            }
            Err(failure) => {
                reporter.error(&name, &failure);
                all_good = false;
            }
        }
    }
    all_good
}

fn print_json(info: &Info) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    serde_json::to_writer(&mut out, info).map_err(std::io::Error::other)?;
    writeln!(out)
}

fn print_text(info: &Info, parents: &[Option<usize>]) -> std::io::Result<()> {
    let depths = depths(parents);
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{}: {} {}, {} chunks, {} warnings",
        info.file,
        flavour_name(info.flavour),
        info.version,
        info.chunks.len(),
        info.warnings.len()
    )?;
    writeln!(out, "{:>10} {:>10}  chunk", "offset", "size")?;
    for (chunk, depth) in info.chunks.iter().zip(depths) {
        let name = chunk.name.as_deref().map(|n| format!("  \"{n}\"")).unwrap_or_default();
        writeln!(
            out,
            "{:>10} {:>10}  {}{} V{} id {} parent {}{}",
            chunk.offset,
            chunk.size,
            indent(depth),
            chunk.kind,
            chunk.version,
            chunk.id,
            chunk.parent,
            name
        )?;
    }
    for w in &info.warnings {
        writeln!(out, "  warning [{}] at byte {}: {}", w.code, w.offset, w.message)?;
    }
    Ok(())
}

fn flavour_name(flavour: Flavour) -> &'static str {
    match flavour {
        Flavour::Ascii => "ascii",
        Flavour::Binary => "binary",
    }
}

/// Levels of the tree shown by indentation; a deeper chunk says its level instead. Two blanks a
/// level made the listing of a 15 MB file of 100,000 nested groups 10 GB long.
const INDENTED_LEVELS: usize = 32;

fn indent(depth: usize) -> String {
    if depth <= INDENTED_LEVELS {
        "  ".repeat(depth)
    } else {
        format!("{}[level {}] ", "  ".repeat(INDENTED_LEVELS), depth + 1)
    }
}

/// How deep each chunk is in the tree (0 for top level).
fn depths(parents: &[Option<usize>]) -> Vec<usize> {
    let mut depths: Vec<usize> = Vec::with_capacity(parents.len());
    for parent in parents {
        // Parents always come earlier, so their depth is known already.
        let depth = parent.and_then(|p| depths.get(p)).map_or(0, |d| d + 1);
        depths.push(depth);
    }
    depths
}

//! `cobweb info`: the chunk tree of each file, as text or as one JSON document per line.
// TODO: switch to cobweb_codec::info::info once that lands; the JSON shape here is the issue's.

use std::io::Write;

use cobweb_codec::{Body, Chunk, Decoded, Flavour, Warning};
use serde::Serialize;

use crate::files::{display_name, read_input};
use crate::report::{guarded, Failure, Reporter};
use crate::tree;

#[derive(Serialize, Debug)]
pub struct Info {
    pub file: String,
    pub flavour: &'static str,
    pub version: String,
    pub chunks: Vec<ChunkInfo>,
    pub warnings: Vec<WarningInfo>,
}

#[derive(Serialize, Debug)]
pub struct ChunkInfo {
    #[serde(rename = "type")]
    pub kind: String,
    pub version: String,
    pub id: u32,
    pub parent: u32,
    pub offset: u64,
    pub size: i64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}

#[derive(Serialize, Debug)]
pub struct WarningInfo {
    pub code: &'static str,
    pub message: String,
    #[serde(rename = "type", skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<u32>,
    pub offset: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<u32>,
}

pub fn flavour_name(flavour: Flavour) -> &'static str {
    match flavour {
        Flavour::Ascii => "ascii",
        Flavour::Binary => "binary",
    }
}

/// The name a chunk carries, when its type has one.
pub fn chunk_name(chunk: &Chunk) -> Option<String> {
    let node = match &chunk.body {
        Body::Group(g) => &g.node,
        Body::PolH(p) => &p.node,
        Body::Light(l) => &l.node,
        Body::Camera(c) => &c.node,
        Body::Bone(b) => &b.node,
        Body::Channel(c) => return Some(String::from_utf8_lossy(&c.name).into_owned()),
        _ => return None,
    };
    Some(node.name.text.clone())
}

fn warning_info(w: &Warning) -> WarningInfo {
    WarningInfo {
        code: w.code,
        message: w.message.clone(),
        kind: w.place.chunk.map(|(kind, _)| kind.display()),
        id: w.place.chunk.map(|(_, id)| id),
        offset: w.place.offset,
        line: (w.place.line > 0).then_some(w.place.line),
    }
}

/// The header's version field (`V00.01`), as written.
fn header_version(bytes: &[u8]) -> String {
    bytes.get(9..15).map(|v| String::from_utf8_lossy(v).into_owned()).unwrap_or_default()
}

pub fn describe(file_name: &str, bytes: &[u8], decoded: &Decoded) -> Info {
    Info {
        file: file_name.to_string(),
        flavour: flavour_name(decoded.file.flavour),
        version: header_version(bytes),
        chunks: decoded
            .file
            .chunks
            .iter()
            .map(|c| ChunkInfo {
                kind: c.header.kind.display(),
                version: format!("{}.{:02}", c.header.major, c.header.minor),
                id: c.header.id,
                parent: c.header.parent,
                offset: c.span.offset,
                size: c.span.declared_size,
                name: chunk_name(c),
            })
            .collect(),
        warnings: decoded.warnings.iter().map(warning_info).collect(),
    }
}

/// Runs `info` over every file; true when all could be read.
pub fn run(files: &[String], json: bool, reporter: Reporter) -> bool {
    let mut all_good = true;
    for path in files {
        let name = display_name(path);
        let result = guarded(|| {
            let bytes = read_input(path)?;
            let decoded = cobweb_codec::read(&bytes).map_err(Failure::Read)?;
            Ok((describe(&name, &bytes, &decoded), decoded))
        });
        match result {
            Ok((info, decoded)) => {
                reporter.warnings(&name, &decoded.warnings);
                let shown = if json { print_json(&info) } else { print_text(&info, &decoded) };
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

fn print_text(info: &Info, decoded: &Decoded) -> std::io::Result<()> {
    let parents = tree::parents(&decoded.file);
    let depths = tree::depths(&parents);
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{}: {} {}, {} chunks, {} warnings",
        info.file,
        info.flavour,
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
            "  ".repeat(depth),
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

//! cobweb-info: what a trueSpace file holds, as JSON. [`info`] is what `cobweb info --json`
//! prints for a file; [`chunk_details`] the decoded fields of one chunk (the viewer's details
//! panel). The CLI and the wasm face both use these; the codec itself knows no JSON.
//!
//! ```no_run
//! let bytes = std::fs::read("dwarf.cob").unwrap();
//! let decoded = cobweb_codec::read(&bytes).unwrap();
//! let info = cobweb_info::info("dwarf.cob", &decoded);
//! println!("{}", serde_json::to_string(&info).unwrap());
//! ```

use serde::Serialize;

use cobweb_codec::model::serde_text::to_text;
use cobweb_codec::model::*;
use cobweb_codec::{Code, Decoded, Warning, WarningCode};

mod details;
pub use details::chunk_details;

#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct Info {
    pub file: String,
    pub flavour: Flavour,
    /// The header's version field, `V00.01`.
    pub version: String,
    pub chunks: Vec<ChunkInfo>,
    pub warnings: Vec<WarningInfo>,
    /// Why the other flavour cannot hold this file as it is (its export would drop or refuse
    /// chunks); absent when it can.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flavour_bound: Option<String>,
}

#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct ChunkInfo {
    #[serde(rename = "type")]
    pub kind: String,
    /// `0.08`
    pub version: String,
    pub id: u32,
    pub parent: u32,
    /// Index in `chunks` of the chunk that owns this one (`tree::parents`), null at top level.
    pub parent_index: Option<usize>,
    pub offset: u64,
    /// The size field as written (binary -1 = unknown; ASCII sizes may be stale).
    pub size: i64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}

#[derive(Serialize, Clone, Debug, PartialEq)]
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

impl<C: Code> From<&Warning<C>> for WarningInfo {
    fn from(w: &Warning<C>) -> WarningInfo {
        WarningInfo {
            code: w.code.as_str(),
            message: w.message.clone(),
            kind: w.place.chunk.map(|(kind, _)| kind.display()),
            id: w.place.chunk.map(|(_, id)| id),
            offset: w.place.offset,
            line: (w.place.line > 0).then_some(w.place.line),
        }
    }
}

/// `Sphere,1` for dupecount 1, `Sphere` for 0; the name as it reads ([`Name::readable`]: up to
/// a NUL, UTF-8 where its bytes are). An empty name is `NoName`, as trueSpace spells it in its
/// ASCII files (`NoName,1`, not `,1`).
pub fn node_name(name: &Name) -> String {
    let text = name.readable();
    let text = if text.is_empty() { "NoName".to_string() } else { text };
    if name.dupecount == 0 {
        text
    } else {
        format!("{text},{}", name.dupecount)
    }
}

/// The name a chunk carries: its node name (Grou, PolH, Lght, Came, Bone) or channel name.
pub fn chunk_name(chunk: &Chunk) -> Option<String> {
    let node = match &chunk.body {
        Body::Group(g) => &g.node,
        Body::PolH(p) => &p.node,
        Body::Light(l) => &l.node,
        Body::Camera(c) => &c.node,
        Body::Bone(b) => &b.node,
        Body::Channel(c) => return Some(to_text(&c.name)),
        _ => return None,
    };
    Some(node_name(&node.name))
}

/// One entry per chunk in file order (END included), plus the reader's warnings and those of
/// parent resolution (`orphan-parent`).
pub fn info(file_name: &str, decoded: &Decoded) -> Info {
    let (parents, tree_warnings) = cobweb_codec::tree::parents(&decoded.file);
    Info {
        file: file_name.to_string(),
        flavour: decoded.file.flavour,
        version: "V00.01".to_string(),
        chunks: decoded
            .file
            .chunks
            .iter()
            .zip(parents)
            .map(|(c, parent_index)| ChunkInfo {
                kind: c.header.kind.display(),
                version: format!("{}.{:02}", c.header.major, c.header.minor),
                id: c.header.id,
                parent: c.header.parent,
                parent_index,
                offset: c.span.offset,
                size: c.span.declared_size,
                name: chunk_name(c),
            })
            .collect(),
        warnings: decoded.warnings.iter().chain(&tree_warnings).map(WarningInfo::from).collect(),
        flavour_bound: flavour_bound(decoded),
    }
}

/// `3 chunks cannot be written as binary; the first: ...`, from the readers' `flavour-bound`
/// warnings.
fn flavour_bound(decoded: &Decoded) -> Option<String> {
    let mut bound = decoded.warnings.iter().filter(|w| w.code == WarningCode::FlavourBound);
    let first = bound.next()?;
    let more = bound.count();
    Some(if more == 0 { first.message.clone() } else { format!("{} chunks cannot be written in the other flavour; the first: {}", more + 1, first.message) })
}


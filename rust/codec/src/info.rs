//! What `cobweb info --json` prints for a file, and the decoded fields of one chunk (for the
//! viewer's details panel). The CLI and the wasm face both use these.

use serde::Serialize;
use serde_json::{json, Value};

use crate::model::serde_text::to_text;
use crate::model::*;
use crate::{Decoded, Warning};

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

impl<C: crate::Code> From<&Warning<C>> for WarningInfo {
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

/// `Sphere,1` for dupecount 1, `Sphere` for 0.
pub fn node_name(name: &Name) -> String {
    if name.dupecount == 0 {
        name.text.clone()
    } else {
        format!("{},{}", name.text, name.dupecount)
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
    let (parents, tree_warnings) = crate::tree::parents(&decoded.file);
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
    let mut bound = decoded.warnings.iter().filter(|w| w.code == crate::WarningCode::FlavourBound);
    let first = bound.next()?;
    let more = bound.count();
    Some(if more == 0 { first.message.clone() } else { format!("{} chunks cannot be written in the other flavour; the first: {}", more + 1, first.message) })
}

fn node_json(n: &NodePrefix) -> Value {
    json!({ "name": node_name(&n.name), "axes": n.axes, "transform": n.transform })
}

fn to_value<T: Serialize>(v: &T) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}

/// The decoded fields of one chunk: counts, colours, texture paths, transform, shader
/// parameters. Bulk arrays (vertices, keys, thumbnail data) are summarised, not listed.
pub fn chunk_details(chunk: &Chunk) -> Value {
    let h = &chunk.header;
    let fields = match &chunk.body {
        Body::End => json!({}),
        Body::Group(g) => node_json(&g.node),
        Body::PolH(m) => {
            let holes = m.faces.iter().filter(|f| f.is_hole()).count();
            let mut materials: Vec<u16> = m.faces.iter().filter(|f| !f.is_hole()).map(|f| f.material).collect();
            materials.sort_unstable();
            materials.dedup();
            let mut v = node_json(&m.node);
            v["vertices"] = json!(m.vertices.len());
            v["uvs"] = json!(m.uvs.len());
            v["faces"] = json!(m.faces.len() - holes);
            v["holes"] = json!(holes);
            v["corners"] = json!(m.corners.len());
            v["materials_used"] = json!(materials);
            v["draw_flags"] = json!(m.draw_flags);
            v["radiosity_quality"] = json!(m.radiosity_quality);
            v
        }
        Body::Material(m) => to_value(m),
        Body::Unit(u) => to_value(u),
        Body::Layer(l) => to_value(l),
        Body::RadiosityQuality(r) => to_value(r),
        Body::Axes(a) => to_value(a),
        Body::ShaderBox(s) => to_value(s),
        Body::Thumbnail(t) => {
            let size = crate::thumbnail::decode(t).map(|rgb| json!([rgb.width, rgb.height])).unwrap_or(Value::Null);
            json!({ "header_bytes": t.header.len(), "pixels": size, "raw_size": t.raw_size, "zipped_bytes": t.zipped.len() })
        }
        Body::Channel(c) => json!({
            "name": to_text(&c.name),
            "type": to_text(&c.type_name),
            "vertex": c.vertex,
            "flags": c.flags,
            "keys": c.keys.len(),
            "first_time": c.keys.first().map(|k| k.time),
            "last_time": c.keys.last().map(|k| k.time),
        }),
        Body::Physics(p) => Value::Object(p.fields.iter().map(|(k, v)| (k.to_string(), to_value(v))).collect()),
        Body::Stream(s) => json!({ "version": s.version, "bytes": s.data.len() }),
        Body::Light(l) => to_value(l),
        Body::Camera(Camera { node, rest, .. }) | Body::Bone(Bone { node, rest, .. }) => {
            let mut v = node_json(node);
            v["uninterpreted_bytes"] = json!(rest.len());
            v
        }
        Body::Raw(r) => json!({
            "raw": true,
            "flavour": r.flavour,
            "bytes": r.data.len(),
            "note": "uninterpreted: kept as it is and written back unchanged in its own flavour",
        }),
    };
    json!({
        "type": h.kind.display(),
        "version": format!("{}.{:02}", h.major, h.minor),
        "id": h.id,
        "parent": h.parent,
        "offset": chunk.span.offset,
        "size": chunk.span.declared_size,
        "name": chunk_name(chunk),
        "fields": fields,
        // A salvaged chunk: its fields were read despite irregular text, which is kept as written.
        "salvaged": chunk.original.as_ref().map(|o| json!({ "normalised": o.normalised, "text_bytes": o.raw.data.len() })),
    })
}

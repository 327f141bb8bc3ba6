//! The decoded fields of one chunk: what the viewer's details panel shows.

use serde::Serialize;
use serde_json::{json, Value};

use cobweb_codec::model::serde_text::to_text;
use cobweb_codec::model::*;

use crate::{chunk_name, node_name};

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
            let size = cobweb_codec::thumbnail::decode(t).map(|rgb| json!([rgb.width, rgb.height])).unwrap_or(Value::Null);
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

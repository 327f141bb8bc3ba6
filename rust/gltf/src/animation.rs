//! Chan animation channels → glTF animations. `Move` keys are the object's world position and
//! `Rotate` keys its world orientation (w x y z), as the corpus shows (the dwarf's Move keys
//! rest at its Transform's translation); both become the node's local translation / rotation
//! under its parent's (static) world matrix. Times are frames at trueSpace's 30 frames per
//! second. Per-vertex channels become morph targets (see `morph`), stepped by a weights channel.

use std::collections::BTreeMap;

use gltf_json as json;
use json::validation::Checked::Valid;

use crate::warning::{Warning, WarningCode};
use cobweb_codec::{Body, Channel, ChannelKind, File};

use crate::buffer::Buffers;
use crate::math::{self, Mat4};
use crate::scene::{chunk_place, Scene};

use crate::morph::FPS;

/// A mesh node whose morph targets (one per key time) are to be stepped through.
pub struct MorphAnimation {
    pub node: u32,
    pub times: Vec<f32>,
    pub name: Vec<u8>,
    /// The PolH chunk, whose vertex channels this covers.
    pub chunk: usize,
}

/// Keys with strictly increasing, finite times (glTF requires it); later duplicates dropped.
fn usable_keys(c: &Channel) -> Vec<(f32, [f32; 4])> {
    let mut out: Vec<(f32, [f32; 4])> = Vec::with_capacity(c.keys.len());
    for k in &c.keys {
        let t = k.time / FPS;
        if t.is_finite() && t >= 0.0 && !matches!(out.last(), Some((last, _)) if t <= *last) && k.value.iter().all(|v| v.is_finite()) {
            out.push((t, k.value));
        }
    }
    out
}

fn quat_matrix(q: [f64; 4]) -> Mat4 {
    math::Trs { translation: [0.0; 3], rotation: q, scale: [1.0; 3] }.matrix()
}

#[allow(clippy::too_many_arguments)]
pub fn add(root: &mut json::Root, buffers: &mut Buffers, file: &File, scene: &Scene, nodes: &[u32], effective: &[Mat4], morphs: &[MorphAnimation], warnings: &mut Vec<Warning>) {
    let mut vertex_channels = 0usize;
    let mut first_vertex_channel = None;
    // One glTF animation per channel name ("AnimationSet0"), in first-seen order.
    let mut animations: BTreeMap<usize, (String, json::Animation)> = BTreeMap::new();
    let mut order: Vec<Vec<u8>> = Vec::new();
    for (n, sn) in scene.nodes.iter().enumerate() {
        let parent_inverse = sn.parent.and_then(|p| math::inverse(&effective[p])).unwrap_or(math::IDENTITY);
        let to_local = math::mul(&parent_inverse, &sn.conversion);
        for &k in &scene.owned[sn.chunk] {
            let Body::Channel(c) = &file.chunks[k].body else { continue };
            let path = match c.kind {
                Some(ChannelKind::Move) => json::animation::Property::Translation,
                Some(ChannelKind::Rotate) => json::animation::Property::Rotation,
                Some(ChannelKind::Vertex) => {
                    if morphs.iter().any(|m| m.chunk == sn.chunk) {
                        continue;
                    }
                    vertex_channels += 1;
                    first_vertex_channel.get_or_insert(k);
                    continue;
                }
                None => continue,
            };
            let keys = usable_keys(c);
            if keys.is_empty() {
                continue;
            }
            let times: Vec<f32> = keys.iter().map(|(t, _)| *t).collect();
            let values: Vec<f32> = match path {
                json::animation::Property::Translation => keys
                    .iter()
                    .flat_map(|(_, v)| {
                        let p = math::apply_point(&to_local, [v[0], v[1], v[2]]);
                        p.into_iter()
                    })
                    .collect(),
                _ => keys
                    .iter()
                    .flat_map(|(_, v)| {
                        // w x y z in the file; glTF wants x y z w.
                        let q = math::normalize_quat([v[1] as f64, v[2] as f64, v[3] as f64, v[0] as f64]);
                        let r = math::decompose(&math::mul(&to_local, &quat_matrix(q))).rotation;
                        r.map(|x| x as f32).into_iter()
                    })
                    .collect(),
            };
            let (type_, width) = match path {
                json::animation::Property::Translation => (json::accessor::Type::Vec3, 3),
                _ => (json::accessor::Type::Vec4, 4),
            };
            let input = buffers.floats(root, &times, json::accessor::Type::Scalar, times.len(), true);
            let output = buffers.floats(root, &values, type_, values.len() / width, false);
            let slot = match order.iter().position(|name| *name == c.name) {
                Some(i) => i,
                None => {
                    order.push(c.name.clone());
                    order.len() - 1
                }
            };
            let (_, anim) = animations.entry(slot).or_insert_with(|| {
                let name = String::from_utf8_lossy(&c.name).into_owned();
                (name.clone(), json::Animation { extensions: None, extras: None, channels: Vec::new(), name: Some(name), samplers: Vec::new() })
            });
            let sampler = json::Index::new(anim.samplers.len() as u32);
            anim.samplers.push(json::animation::Sampler { extensions: None, extras: None, input, interpolation: Valid(json::animation::Interpolation::Linear), output });
            anim.channels.push(json::animation::Channel {
                sampler,
                target: json::animation::Target { extensions: None, extras: None, node: json::Index::new(nodes[n]), path: Valid(path) },
                extensions: None,
                extras: None,
            });
        }
    }
    for m in morphs {
        let k = m.times.len();
        // Key i weighs target i fully: linear blending between keys is the vertices' motion.
        let mut weights = vec![0.0f32; k * k];
        for i in 0..k {
            weights[i * k + i] = 1.0;
        }
        let input = buffers.floats(root, &m.times, json::accessor::Type::Scalar, k, true);
        let output = buffers.floats(root, &weights, json::accessor::Type::Scalar, k * k, false);
        let slot = match order.iter().position(|name| *name == m.name) {
            Some(i) => i,
            None => {
                order.push(m.name.clone());
                order.len() - 1
            }
        };
        let (_, anim) = animations.entry(slot).or_insert_with(|| {
            let name = String::from_utf8_lossy(&m.name).into_owned();
            (name.clone(), json::Animation { extensions: None, extras: None, channels: Vec::new(), name: Some(name), samplers: Vec::new() })
        });
        let sampler = json::Index::new(anim.samplers.len() as u32);
        anim.samplers.push(json::animation::Sampler { extensions: None, extras: None, input, interpolation: Valid(json::animation::Interpolation::Linear), output });
        anim.channels.push(json::animation::Channel {
            sampler,
            target: json::animation::Target { extensions: None, extras: None, node: json::Index::new(m.node), path: Valid(json::animation::Property::MorphTargetWeights) },
            extensions: None,
            extras: None,
        });
    }
    for (_, (_, a)) in animations {
        root.animations.push(a);
    }
    if let Some(k) = first_vertex_channel {
        warnings.push(Warning {
            code: WarningCode::VertexAnimationSkipped,
            place: chunk_place(file, k),
            message: format!("{vertex_channels} per-vertex animation channels are not converted (no morph targets yet); the mesh is shown at rest"),
        });
    }
}

//! Chan animation channels → glTF animations. Not converted yet: the channels are reported,
//! once per file, so the user knows the motion is missing.

use gltf_json as json;

use cobweb_codec::{Body, File, Warning};

use crate::buffer::Buffers;
use crate::scene::{chunk_place, Scene};

pub fn add(_root: &mut json::Root, _buffers: &mut Buffers, file: &File, _scene: &Scene, _nodes: &[u32], warnings: &mut Vec<Warning>) {
    let channels: Vec<usize> = file.chunks.iter().enumerate().filter(|(_, c)| matches!(c.body, Body::Channel(_))).map(|(i, _)| i).collect();
    if let Some(&first) = channels.first() {
        warnings.push(Warning {
            code: "animation-skipped",
            place: chunk_place(file, first),
            message: format!("{} animation channels are not converted to glTF yet", channels.len()),
        });
    }
}

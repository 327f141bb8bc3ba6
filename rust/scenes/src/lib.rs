//! cobweb-scenes: trueSpace scenes made from the codec's model rather than read from a file:
//! [`sample::scene`], the scene the viewer opens with, and [`synth::uv_sphere`], the
//! benchmark's input (and `cobweb synth-sphere`'s output).

use cobweb_codec::model::*;

pub mod sample;
pub mod synth;

fn chunk(kind: ChunkType, major: u16, minor: u16, id: u32, parent: u32, body: Body) -> Chunk {
    Chunk { header: ChunkHeader { kind, major, minor, id, parent }, span: Span::default(), body, original: None }
}

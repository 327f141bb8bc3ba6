//! cobweb-interop: the formats other tools read and write, to and from trueSpace files.
//!
//! Out of trueSpace: [`obj_out`] (Wavefront OBJ + MTL, textures beside them) and [`stl_out`]
//! (binary STL), both from the triangles and world matrices the glTF converter builds
//! ([`triangles`]), so that every format shows the same surface.

pub mod obj_out;
pub mod stl_out;
pub mod triangles;

use cobweb_codec::Warning;

/// One file of a conversion's result: the main file first, then what travels with it (the
/// `.mtl`, textures), each named as it must be written beside the main file.
#[derive(Clone, Debug, PartialEq)]
pub struct OutFile {
    pub name: String,
    pub bytes: Vec<u8>,
}

/// What a conversion made, counted: what a reader of the result should find.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Objects (meshes) written.
    pub objects: usize,
    /// One per object and material: what OBJ readers make a mesh of.
    pub parts: usize,
    /// Vertex records written (OBJ `v` lines; STL has 3 per triangle).
    pub vertices: usize,
    pub triangles: usize,
}

#[derive(Clone, Debug)]
pub struct Exported {
    /// The main file first.
    pub files: Vec<OutFile>,
    pub warnings: Vec<Warning>,
    pub counts: Counts,
}

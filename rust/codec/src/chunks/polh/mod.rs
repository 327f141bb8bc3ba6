//! `PolH` V0.02–V0.08, the polygon mesh: its model, and both flavours' readers and writers
//! (`ascii`, with its parallel list reader `ascii_par` and its salvage `ascii_salvage`, and
//! `binary`). Which fields a version stores after the faces is in
//! [`registry::fields`](crate::registry::fields).

pub(crate) mod ascii;
mod ascii_par;
#[cfg(fuzzing)]
pub use ascii_par::read_lists_in_pieces_from;
pub(crate) mod ascii_salvage;
pub(crate) mod binary;
pub(crate) mod relaid;

use crate::model::{NodePrefix, Vec2, Vec3};

/// One entry of a PolH face list: a face or a hole belonging to the face before it.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub struct FaceEntry {
    /// Binary flags byte (0x08 = hole, 0x10 = backcull). For holes the hole bit is set.
    pub flags: u8,
    /// Material index (`mat#` of a child material). Holes store none; kept 0 for them.
    pub material: u16,
    /// Range into [`PolyMesh::corners`].
    pub first_corner: u32,
    pub corner_count: u16,
}

impl FaceEntry {
    pub const HOLE: u8 = 0x08;
    pub const BACKCULL: u8 = 0x10;
    pub fn is_hole(&self) -> bool {
        self.flags & Self::HOLE != 0
    }
}

/// A face corner: an index into the vertex list and one into the UV list (signed on disk).
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Corner {
    pub vertex: i32,
    pub uv: i32,
}

/// `PolH`: a polygon mesh, V0.02 to V0.08.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct PolyMesh {
    pub node: NodePrefix,
    /// Object-local positions ("World Vertices" in the file, despite the name).
    pub vertices: Vec<Vec3>,
    pub uvs: Vec<Vec2>,
    /// Faces and holes in file order; a hole belongs to the nearest face before it.
    pub faces: Vec<FaceEntry>,
    /// All corners of all faces and holes, flattened.
    pub corners: Vec<Corner>,
    /// V0.05 and later.
    pub draw_flags: Option<u32>,
    /// V0.06 and V0.07 only.
    pub radiosity_quality: Option<i16>,
}

impl PolyMesh {
    /// The face an entry of [`PolyMesh::faces`] belongs to: itself for a face, the nearest face
    /// before it for a hole (`None` for a hole with no face before it).
    pub fn outline_of(&self, entry: usize) -> Option<usize> {
        self.faces.get(..=entry)?.iter().rposition(|f| !f.is_hole())
    }

    /// The corners of one face or hole (empty if its range is out of bounds).
    pub fn corners_of(&self, face: &FaceEntry) -> &[Corner] {
        let start = face.first_corner as usize;
        self.corners.get(start..start + face.corner_count as usize).unwrap_or(&[])
    }
}

//! What the converters (glTF here, and the interchange formats) tell the user: their own warning codes (the codec's are about the file's
//! structure, these about what could not become glTF as it is).

use cobweb_codec::Code;

/// A converter warning: a codec [`cobweb_codec::Warning`] with the converter's codes.
pub type Warning = cobweb_codec::Warning<WarningCode>;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum WarningCode {
    /// A codec warning met again while building the scene (an orphan parent, say).
    Structure(cobweb_codec::WarningCode),
    /// A group whose transform cannot be inverted; its children keep their world matrices.
    SingularParent,
    /// Two materials of one mesh with the same number; the first is used.
    DuplicateMaterial,
    /// Faces name a material number the mesh does not have.
    MissingMaterial,
    /// A texture the file names was not among the files given.
    MissingTexture,
    /// A texture file that could not be decoded.
    BadTexture,
    /// A `Unit` value we do not know; metres assumed.
    UnknownUnit,
    /// Per-vertex animation that does not fit morph targets.
    VertexAnimationSkipped,
    /// Faces with zero area or fewer than 3 distinct points.
    DegenerateFace,
    /// Faces the triangulator could not take, fanned instead.
    TriangulationFallback,
    /// Faces naming vertices outside the vertex list.
    BadFace,
    /// Corners naming UVs outside the UV list.
    BadUv,
    /// Holes with no face before them.
    OrphanHole,
    /// Several files matched a texture's name; says which one was used.
    TextureChoice,
    /// A mesh with no triangle left to write (interchange formats).
    EmptyMesh,
}

impl WarningCode {
    pub const ALL: [WarningCode; 14] = [
        WarningCode::SingularParent,
        WarningCode::DuplicateMaterial,
        WarningCode::MissingMaterial,
        WarningCode::MissingTexture,
        WarningCode::BadTexture,
        WarningCode::UnknownUnit,
        WarningCode::VertexAnimationSkipped,
        WarningCode::DegenerateFace,
        WarningCode::TriangulationFallback,
        WarningCode::BadFace,
        WarningCode::BadUv,
        WarningCode::OrphanHole,
        WarningCode::TextureChoice,
        WarningCode::EmptyMesh,
    ];
}

impl Code for WarningCode {
    fn as_str(&self) -> &'static str {
        match self {
            WarningCode::Structure(c) => c.as_str(),
            WarningCode::SingularParent => "singular-parent",
            WarningCode::DuplicateMaterial => "duplicate-material",
            WarningCode::MissingMaterial => "missing-material",
            WarningCode::MissingTexture => "missing-texture",
            WarningCode::BadTexture => "bad-texture",
            WarningCode::UnknownUnit => "unknown-unit",
            WarningCode::VertexAnimationSkipped => "vertex-animation-skipped",
            WarningCode::DegenerateFace => "degenerate-face",
            WarningCode::TriangulationFallback => "triangulation-fallback",
            WarningCode::BadFace => "bad-face",
            WarningCode::BadUv => "bad-uv",
            WarningCode::OrphanHole => "orphan-hole",
            WarningCode::TextureChoice => "texture-choice",
            WarningCode::EmptyMesh => "empty-mesh",
        }
    }
}

impl std::fmt::Display for WarningCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Tests and callers may compare with the stable text form.
impl PartialEq<&str> for WarningCode {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_converter_warning_code_has_its_own_text() {
        let mut texts: Vec<_> = WarningCode::ALL.iter().map(Code::as_str).collect();
        texts.sort_unstable();
        texts.dedup();
        assert_eq!(texts.len(), WarningCode::ALL.len());
    }
}

//! What the converters (glTF here, and the interchange formats) tell the user: their own warning codes (the codec's are about the file's
//! structure, these about what could not become glTF as it is).

/// A converter warning: a codec [`cobweb_codec::Warning`] with the converter's codes.
pub type Warning = cobweb_codec::Warning<WarningCode>;

cobweb_codec::warning_codes! {
    /// What a converter warning is about; the codec's own codes come wrapped as `Structure`.
    pub enum WarningCode wraps
        /// A codec warning met again while building the scene (an orphan parent, say).
        Structure(cobweb_codec::WarningCode) {
        /// A group whose transform cannot be inverted; its children keep their world matrices.
        SingularParent = "singular-parent",
        /// Two materials of one mesh with the same number; the first is used.
        DuplicateMaterial = "duplicate-material",
        /// Faces name a material number the mesh does not have.
        MissingMaterial = "missing-material",
        /// A texture the file names was not among the files given.
        MissingTexture = "missing-texture",
        /// A texture file that could not be decoded.
        BadTexture = "bad-texture",
        /// A node transform with NaN or infinite entries, taken from the identity.
        BadTransform = "bad-transform",
        /// A `Unit` value we do not know; metres assumed.
        UnknownUnit = "unknown-unit",
        /// Per-vertex animation that does not fit morph targets.
        VertexAnimationSkipped = "vertex-animation-skipped",
        /// Faces with zero area or fewer than 3 distinct points.
        DegenerateFace = "degenerate-face",
        /// Faces the triangulator could not take, fanned instead.
        TriangulationFallback = "triangulation-fallback",
        /// Faces naming vertices outside the vertex list.
        BadFace = "bad-face",
        /// Corners naming UVs outside the UV list.
        BadUv = "bad-uv",
        /// Holes with no face before them.
        OrphanHole = "orphan-hole",
        /// A texture whose alpha channel is clear everywhere, taken as opaque.
        TextureAlphaIgnored = "texture-alpha-ignored",
        /// Several files matched a texture's name; says which one was used.
        TextureChoice = "texture-choice",
        /// A mesh with no triangle left to write (interchange formats).
        EmptyMesh = "empty-mesh",
        /// Objects nested deeper than glTF readers can walk, hung under an ancestor.
        DeepNesting = "deep-nesting",
        /// A name with characters trueSpace cannot store (one byte each, Latin-1), written
        /// with `?` for them (import into trueSpace).
        NameChanged = "name-changed",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converter_and_codec_codes_parse_back_from_their_texts() {
        for code in WarningCode::ALL {
            assert_eq!(WarningCode::parse(code.as_str()), Some(*code));
        }
        let orphan = WarningCode::Structure(cobweb_codec::WarningCode::OrphanParent);
        assert_eq!(WarningCode::parse("orphan-parent"), Some(orphan));
        assert_eq!(orphan.as_str(), "orphan-parent");
    }

    #[test]
    fn every_converter_warning_code_has_its_own_text_apart_from_the_codecs() {
        let mut texts: Vec<_> = WarningCode::ALL.iter().map(WarningCode::as_str).chain(cobweb_codec::WarningCode::ALL.iter().map(|c| c.as_str())).collect();
        texts.sort_unstable();
        texts.dedup();
        assert_eq!(texts.len(), WarningCode::ALL.len() + cobweb_codec::WarningCode::ALL.len());
    }
}

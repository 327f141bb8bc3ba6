//! Every chunk type this crate knows, in one table: its code, the versions whose layout we have,
//! whether it can own children, whether it starts with the node prefix, and the fields that come
//! and go with the version. Readers, writers, the tree builder and `info` ask this module; no
//! other module lists chunk types.

use crate::model::ChunkType;

/// What a reader and a writer need to know about one chunk type.
#[derive(Clone, Copy, Debug)]
pub struct Kind {
    pub code: ChunkType,
    /// For people: `polygon mesh`.
    pub title: &'static str,
    /// Major version and the inclusive range of minor versions whose layout we read and write.
    pub major: u16,
    pub minors: (u16, u16),
    /// Other chunks may name it as their parent. Chunks that describe the chunk they follow
    /// (materials' shader boxes, layers, channels) or the file (thumbnail, units) may not.
    pub owns_children: bool,
    /// Starts with name, local axes and transform (Grou, PolH, Lght, Came, Bone).
    pub node_prefix: bool,
}

impl Kind {
    pub fn knows_version(&self, major: u16, minor: u16) -> bool {
        major == self.major && (self.minors.0..=self.minors.1).contains(&minor)
    }
}

const fn kind(code: &[u8; 4], title: &'static str, major: u16, minors: (u16, u16), owns_children: bool, node_prefix: bool) -> Kind {
    Kind { code: ChunkType(*code), title, major, minors, owns_children, node_prefix }
}

/// The table. `Came` and `Bone` are known only as far as their node prefix (the rest is kept
/// verbatim), so any V0.x of them reads.
pub const KINDS: &[Kind] = &[
    kind(b"END ", "end of file", 1, (0, 0), false, false),
    kind(b"Grou", "group", 0, (1, 1), true, true),
    kind(b"PolH", "polygon mesh", 0, (2, 8), true, true),
    kind(b"Mat1", "material", 0, (5, 8), true, false),
    kind(b"PrTx", "procedural material", 0, (1, 8), true, false),
    kind(b"Unit", "units", 0, (1, 1), false, false),
    kind(b"OLay", "layer", 0, (1, 1), false, false),
    kind(b"ObRQ", "radiosity quality", 0, (1, 1), false, false),
    kind(b"Axes", "local axes", 0, (1, 1), false, false),
    kind(b"ShBx", "shader box", 0, (2, 4), false, false),
    kind(b"BitM", "thumbnail", 0, (1, 1), false, false),
    kind(b"Chan", "animation channel", 0, (11, 12), false, false),
    kind(b"PhAn", "physics", 0, (7, 7), false, false),
    kind(b"RSOb", "trueSpace 7 stream", 0, (1, 1), false, false),
    kind(b"Lght", "light", 0, (1, 8), true, true),
    kind(b"Came", "camera", 0, (0, u16::MAX), true, true),
    kind(b"Bone", "bone", 0, (0, u16::MAX), true, true),
];

/// The entry for a chunk type, if we know it in any version.
pub fn lookup(code: ChunkType) -> Option<&'static Kind> {
    KINDS.iter().find(|k| k.code == code)
}

/// Whether we have a layout for this type in this version; anything else is kept raw.
pub fn knows(code: ChunkType, major: u16, minor: u16) -> bool {
    lookup(code).is_some_and(|k| k.knows_version(major, minor))
}

/// For a version we have no layout for, of a type and major version we know: the known minor
/// whose layout is tried, the nearest one. A later trueSpace is likelier to have added a field
/// than to have moved one, so a chunk of a later version is read as the last version we know,
/// the bytes after its fields kept; one of an earlier version must read exactly. `None` for a
/// known version, and for a type or major version we do not know.
pub fn assumed_minor(code: ChunkType, major: u16, minor: u16) -> Option<u16> {
    let k = lookup(code)?;
    (k.code != ChunkType::END && k.major == major && !k.knows_version(major, minor)).then(|| minor.clamp(k.minors.0, k.minors.1))
}

/// The version a chunk is written under when its fields are written (not its bytes): its own,
/// or for a version read with an assumed layout, that layout's, so that a reader that knows the
/// real version does not take our fields for its own.
pub fn written_version(h: &crate::model::ChunkHeader) -> crate::model::ChunkHeader {
    match assumed_minor(h.kind, h.major, h.minor) {
        Some(minor) => crate::model::ChunkHeader { minor, ..*h },
        None => *h,
    }
}

/// Whether chunks may name this one as their parent. Types we do not know may (`.scn` files
/// have scene chunks we do not interpret that own objects).
pub fn can_own_children(code: ChunkType) -> bool {
    lookup(code).is_none_or(|k| k.owns_children)
}

/// The fields that depend on the chunk version, for every type that has such fields. Both
/// flavours' readers and writers, and the cross-flavour check, take them from here.
pub mod fields {
    /// `PolH`: a u32 DrawFlags after the faces from V0.05 on.
    pub fn polh_draw_flags(minor: u16) -> bool {
        minor >= 5
    }

    /// `PolH`: an i16 radiosity quality after DrawFlags in V0.06 and V0.07 only (V0.08 moved it
    /// to an `ObRQ` child).
    pub fn polh_radiosity(minor: u16) -> bool {
        minor == 6 || minor == 7
    }

    /// `Mat1`/`PrTx`: trueSpace 7 appends f32 kd to V0.08 (the same version also comes without).
    pub fn material_may_have_kd(minor: u16) -> bool {
        minor >= 8
    }

    /// `ShBx`: u16 flags after each record from V0.03 on.
    pub fn shader_box_flags(minor: u16) -> bool {
        minor >= 3
    }

    /// `Lght` with shadows on: a shadow resolution for map (2) and memory (4) shadows, and a
    /// sharpness after V0.03. Returns (resolution, sharpness).
    pub fn light_shadow_fields(minor: u16, shadows: i16, shadow_type: i16) -> (bool, bool) {
        let on = shadows != 0;
        (on && matches!(shadow_type, 2 | 4), on && minor > 3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unknown_minor_version_is_read_as_the_nearest_known_one() {
        assert_eq!(assumed_minor(ChunkType::POLH, 0, 9), Some(8));
        assert_eq!(assumed_minor(ChunkType::POLH, 0, 1), Some(2));
        assert_eq!(assumed_minor(ChunkType::POLH, 0, 8), None, "a known version needs no assumption");
        assert_eq!(assumed_minor(ChunkType::POLH, 1, 8), None, "another major version is another layout");
        assert_eq!(assumed_minor(ChunkType::END, 1, 1), None);
        assert_eq!(assumed_minor(ChunkType(*b"Scen"), 0, 1), None);
    }

    #[test]
    fn every_version_dependent_field_is_decided_alike_for_a_version_and_its_assumed_layout() {
        // The readers and writers decide fields from the header's minor; for an assumed layout
        // that must be the layout's own decision, or what is read would not be what is written.
        use fields::*;
        for minor in 0..40u16 {
            let a = |code| assumed_minor(code, 0, minor).unwrap_or(minor);
            assert_eq!(polh_draw_flags(minor), polh_draw_flags(a(ChunkType::POLH)), "PolH V0.{minor:02}");
            assert_eq!(polh_radiosity(minor), polh_radiosity(a(ChunkType::POLH)), "PolH V0.{minor:02}");
            assert_eq!(material_may_have_kd(minor), material_may_have_kd(a(ChunkType(*b"Mat1"))), "Mat1 V0.{minor:02}");
            assert_eq!(shader_box_flags(minor), shader_box_flags(a(ChunkType::SHBX)), "ShBx V0.{minor:02}");
            for (shadows, t) in [(1, 2), (1, 4), (1, 1), (0, 2)] {
                assert_eq!(light_shadow_fields(minor, shadows, t), light_shadow_fields(a(ChunkType(*b"Lght")), shadows, t), "Lght V0.{minor:02}");
            }
        }
    }

    #[test]
    fn no_type_is_listed_twice() {
        for (i, a) in KINDS.iter().enumerate() {
            assert!(KINDS[i + 1..].iter().all(|b| b.code != a.code), "{} twice", a.code);
        }
    }

    #[test]
    fn unknown_types_may_own_children_and_describing_chunks_may_not() {
        assert!(can_own_children(ChunkType(*b"Scen")));
        assert!(can_own_children(ChunkType::POLH));
        assert!(!can_own_children(ChunkType::SHBX));
        assert!(!can_own_children(ChunkType::END));
    }
}

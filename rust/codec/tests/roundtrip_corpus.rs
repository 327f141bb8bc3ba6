//! Between the flavours on the real corpus: binary → ASCII → binary is byte-identical, and
//! ASCII → binary → ASCII → binary gives the same binary twice.

use crate::common;

use cobweb_codec::{ascii, binary, read, Body, Flavour};
use common::{corpus_file, ASCII_FILES, BINARY_FILES};

#[test]
fn binary_file_to_ascii_to_binary_is_byte_identical() {
    for name in BINARY_FILES {
        let original = corpus_file(name);
        let model = binary::read(&original).unwrap_or_else(|e| panic!("{name}: {e}")).file;
        let text = ascii::write(&model).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(text.warnings.is_empty(), "{name}: {:?}", text.warnings);
        let back = ascii::read(&text.bytes).unwrap_or_else(|e| panic!("{name}: our ASCII does not read back: {e}"));
        assert!(back.warnings.is_empty(), "{name}: {:?}", back.warnings);
        for (a, b) in model.chunks.iter().zip(&back.file.chunks) {
            assert_eq!(a, b, "{name}: chunk {} id {} changed through ASCII", a.header.kind, a.header.id);
        }
        let again = binary::write(&back.file).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(again.bytes == original, "{name}: binary → ASCII → binary is not byte-identical");
    }
}

#[test]
fn ascii_file_to_binary_to_ascii_to_binary_gives_the_same_binary_twice() {
    for name in ASCII_FILES {
        let model = read(&corpus_file(name)).unwrap_or_else(|e| panic!("{name}: {e}")).file;
        let bin1 = binary::write(&model).unwrap_or_else(|e| panic!("{name}: {e}"));
        // Only the hand-edited molecule's materials (`rgb 1.0,1.0,1.0`, kept as written) are
        // normalised on the way to binary.
        let kept = model.chunks.iter().filter(|c| c.original.is_some()).count();
        assert_eq!(kept, if *name == "assimp/molecule_ascii.cob" { 3 } else { 0 }, "{name}");
        assert!(bin1.warnings.len() == kept && bin1.warnings.iter().all(|w| w.code == "normalised-chunk"), "{name}: {:?}", bin1.warnings);
        let text = ascii::write(&binary::read(&bin1.bytes).unwrap().file).unwrap();
        let bin2 = binary::write(&ascii::read(&text.bytes).unwrap().file).unwrap();
        assert!(bin1.bytes == bin2.bytes, "{name}: the two binaries differ");
    }
}

#[test]
fn ascii_and_binary_twins_agree_on_structure() {
    // dwarf.cob and dwarf_ascii.cob are the same model saved twice by trueSpace: ASCII rounds
    // floats (%g, %f), so compare what is exact: chunk headers, counts and integer fields.
    let b = binary::read(&corpus_file("assimp/dwarf.cob")).unwrap().file;
    let a = read(&corpus_file("assimp/dwarf_ascii.cob")).unwrap().file;
    assert_eq!(a.flavour, Flavour::Ascii);
    assert_eq!(a.chunks.len(), b.chunks.len());
    for (x, y) in a.chunks.iter().zip(&b.chunks) {
        assert_eq!(x.header, y.header);
        match (&x.body, &y.body) {
            (Body::PolH(p), Body::PolH(q)) => {
                assert_eq!(p.vertices.len(), q.vertices.len());
                assert_eq!(p.uvs.len(), q.uvs.len());
                assert_eq!(p.faces, q.faces);
                assert_eq!(p.corners, q.corners);
                assert_eq!(p.draw_flags, q.draw_flags);
                assert_eq!(p.node.name, q.node.name);
            }
            (Body::Channel(p), Body::Channel(q)) => {
                assert_eq!((&p.name, &p.type_name, p.kind, p.vertex, p.flags, p.keys.len()), (&q.name, &q.type_name, q.kind, q.vertex, q.flags, q.keys.len()));
            }
            (Body::Thumbnail(p), Body::Thumbnail(q)) => assert_eq!(p, q),
            (Body::Layer(p), Body::Layer(q)) => assert_eq!(p, q),
            (Body::Unit(p), Body::Unit(q)) => assert_eq!(p, q),
            (Body::RadiosityQuality(p), Body::RadiosityQuality(q)) => assert_eq!(p, q),
            (Body::ShaderBox(p), Body::ShaderBox(q)) => {
                assert_eq!(p.records.len(), q.records.len());
                for (r, s) in p.records.iter().zip(&q.records) {
                    assert_eq!((r.class, &r.name, &r.long_name, r.flags, r.params.len()), (s.class, &s.name, &s.long_name, s.flags, s.params.len()));
                }
            }
            (Body::Material(p), Body::Material(q)) => {
                assert_eq!((p.number, p.shader, p.facet, p.auto_angle, p.kd.is_some()), (q.number, q.shader, q.facet, q.auto_angle, q.kd.is_some()));
            }
            (Body::Group(_), Body::Group(_)) | (Body::End, Body::End) => {}
            (x, y) => panic!("bodies of different kinds: {x:?} / {y:?}"),
        }
    }
}

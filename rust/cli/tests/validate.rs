//! `cobweb validate`: the corpus is valid; a hand-made file with every kind of structural
//! problem gets each one reported with its chunk and place.

use crate::common;

use cobweb_codec::model::*;
use common::*;

#[test]
fn the_corpus_files_are_valid() {
    for file in BINARY_FILES.iter().chain(ASCII_FILES.iter()) {
        let run = cobweb(&["validate", &corpus_file(file)]);
        assert_eq!(run.code, 0, "{file}: {}", run.stderr);
        assert!(run.stdout_text().contains(": ok"), "{}", run.stdout_text());
    }
}

#[test]
fn quiet_validate_of_good_files_prints_nothing() {
    let run = cobweb(&["validate", "--quiet", &corpus_file("molecule.cob"), &corpus_file("spider_6_6_ascii.cob")]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stdout.is_empty());
    assert_eq!(run.stderr, "");
}

#[test]
fn the_damaged_file_is_invalid() {
    let dir = tempfile::tempdir().unwrap();
    let cut = dir.path().join("cut.cob").display().to_string();
    std::fs::write(&cut, cobweb_testkit::truncated_dwarf()).unwrap();
    let run = cobweb(&["validate", &corpus_file("molecule.cob"), &cut]);
    assert_eq!(run.code, 1);
    let first_error = run.stderr.lines().find(|l| l.starts_with("error: ")).unwrap_or_default();
    assert!(first_error.starts_with(&format!("error: {cut}: chunk Chan id 246229832 at byte 499643: ")) && first_error.contains("truncated"), "{}", run.stderr);
    assert!(!run.stderr.lines().any(|l| l.starts_with("warning:") && l.contains("truncated")), "said once, as an error: {}", run.stderr);
    std::fs::write(&cut, cobweb_testkit::dwarf_with_impossible_count().0).unwrap();
    let run = cobweb(&["validate", &cut]);
    assert_eq!(run.code, 1);
    assert!(run.stderr.lines().any(|l| l.starts_with(&format!("error: {cut}: chunk Chan")) && l.contains("key count 32791")), "{}", run.stderr);
    std::fs::write(&cut, cobweb_testkit::unreadable_dwarf()).unwrap();
    let run = cobweb(&["validate", &cut]);
    assert_eq!(run.code, 1);
    assert!(run.stderr.starts_with(&format!("error: {cut}: chunk BitM id 0 at byte 32: ")), "{}", run.stderr);
}

fn chunk(kind: ChunkType, minor: u16, id: u32, parent: u32, body: Body) -> Chunk {
    let major = if kind == ChunkType::END { 1 } else { 0 };
    cobweb_testkit::chunk(&kind.0, major, minor, id, parent, body)
}

/// A triangle mesh whose second face points past its vertices and UVs and uses a material that
/// does not exist, a third face with only two corners, and a Unit whose parent does not exist.
fn broken_model() -> File {
    let identity = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    let node = NodePrefix {
        name: Name { text: "Bad".into(), dupecount: 0 },
        axes: LocalAxes { center: [0.0; 3], x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0] },
        transform: identity,
    };
    let c = |vertex, uv| Corner { vertex, uv };
    let mesh = PolyMesh {
        node,
        vertices: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        uvs: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
        faces: vec![
            FaceEntry { flags: 0, material: 0, first_corner: 0, corner_count: 3 },
            FaceEntry { flags: 0, material: 2, first_corner: 3, corner_count: 3 },
            FaceEntry { flags: 0, material: 0, first_corner: 6, corner_count: 2 },
        ],
        corners: vec![c(0, 0), c(1, 1), c(2, 2), c(0, 0), c(5, 1), c(2, 7), c(0, 0), c(1, 1)],
        draw_flags: Some(0),
        radiosity_quality: None,
    };
    let material = Material { auto_angle: 32, ks: 0.5, exp: 0.3, ..Material::plain(0, Shader::Phong, Facet::Faceted, [1.0, 0.5, 0.25]) };
    File {
        flavour: Flavour::Binary,
        extras: Default::default(),
        chunks: vec![
            chunk(ChunkType::POLH, 8, 1, 0, Body::PolH(mesh)),
            chunk(ChunkType::MAT1, 8, 2, 1, Body::Material(material)),
            chunk(ChunkType::UNIT, 1, 3, 999, Body::Unit(Unit { units: 1 })),
            chunk(ChunkType::END, 0, 0, 0, Body::End),
        ],
    }
}

#[test]
fn each_structural_problem_is_reported_with_its_place() {
    let dir = tempfile::tempdir().unwrap();
    for flavour in [Flavour::Binary, Flavour::Ascii] {
        let written = cobweb_codec::write(&broken_model(), flavour).expect("the writer writes what it is given");
        let path = dir.path().join("bad.cob");
        std::fs::write(&path, &written.bytes).unwrap();
        let run = cobweb(&["validate", path.to_str().unwrap()]);
        assert_eq!(run.code, 1, "{flavour:?}: {}", run.stderr);
        let name = path.display().to_string();
        let polh = if flavour == Flavour::Binary {
            format!("error: {name}: chunk PolH id 1 at byte 32: ")
        } else {
            format!("error: {name}: chunk PolH id 1 at line 2: ")
        };
        let lines: Vec<&str> = run.stderr.lines().collect();
        let has = |prefix: &str, what: &str| lines.iter().any(|l| l.starts_with(prefix) && l.contains(what));
        assert!(has(&polh, "face 1 corner 1 uses vertex 5, but the mesh has 3 vertices"), "{flavour:?}: {}", run.stderr);
        assert!(has(&polh, "face 1 corner 2 uses UV 7, but the mesh has 3 UVs"), "{}", run.stderr);
        assert!(has(&polh, "use material 2, which no material of this mesh defines"), "{}", run.stderr);
        assert!(has(&polh, "face 2 has 2 corners"), "{}", run.stderr);
        assert!(has(&format!("error: {name}: chunk Unit id 3 at "), "parent id 999"), "{}", run.stderr);
        assert!(!run.stderr.contains("face 0 "), "face 0 is fine: {}", run.stderr);
    }
}

#[test]
fn a_folder_is_searched_for_truespace_files_and_each_is_checked() {
    // `cobweb validate archive/`: the molecule at the top, the spider two folders down and a
    // text file beside them; each model gets its line, the text file none. An empty folder is
    // an error of its own, and the exit code says so.
    let work = tempfile::tempdir().unwrap();
    let archive = work.path().join("archive");
    std::fs::create_dir_all(archive.join("bugs/legs")).unwrap();
    std::fs::copy(corpus_file("molecule.cob"), archive.join("molecule.cob")).unwrap();
    std::fs::copy(corpus_file("spider_6_6.cob"), archive.join("bugs/legs/spider.SCN")).unwrap();
    std::fs::write(archive.join("readme.txt"), "not a model").unwrap();
    let run = cobweb(&["validate", archive.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let text = run.stdout_text();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(lines[0].contains("bugs/legs/spider.SCN: ok") && lines[1].contains("molecule.cob: ok"), "{lines:?}");

    let empty = work.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let run = cobweb(&["validate", archive.to_str().unwrap(), empty.to_str().unwrap()]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(run.stderr.contains("no .cob or .scn files in this folder"), "{}", run.stderr);
    assert_eq!(run.stdout_text().lines().count(), 2, "the archive's files are still checked");
}

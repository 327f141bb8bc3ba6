//! `cobweb info`: the chunk tree, as text and as the JSON shape the issue fixes.

use crate::common;

use common::*;
use serde_json::Value;

fn info_json(file: &str) -> Value {
    let run = cobweb(&["info", "--json", &corpus_file(file)]);
    assert_eq!(run.code, 0, "{file}: {}", run.stderr);
    let text = run.stdout_text();
    assert_eq!(text.lines().count(), 1, "one JSON document per file, on one line");
    serde_json::from_str(&text).expect("info --json prints JSON")
}

fn count_of(doc: &Value, kind: &str) -> usize {
    doc["chunks"].as_array().unwrap().iter().filter(|c| c["type"].as_str().unwrap().trim_end() == kind).count()
}

#[test]
fn json_has_the_documented_fields_for_every_chunk() {
    for file in BINARY_FILES.iter().chain(ASCII_FILES.iter()) {
        let doc = info_json(file);
        assert_eq!(doc["file"].as_str().unwrap(), corpus_file(file));
        let flavour = if file.contains("ascii") { "ascii" } else { "binary" };
        assert_eq!(doc["flavour"], flavour, "{file}");
        assert!(doc["version"].as_str().unwrap().contains("00.01"), "{file}: {}", doc["version"]);
        assert!(doc["warnings"].is_array());
        let chunks = doc["chunks"].as_array().unwrap();
        for chunk in chunks {
            for key in ["type", "version", "id", "parent", "offset", "size"] {
                assert!(chunk.get(key).is_some(), "{file}: chunk without {key}: {chunk}");
            }
            assert_eq!(chunk["type"].as_str().unwrap().len(), 4, "{file}: {chunk}");
        }
        let last = chunks.last().unwrap();
        assert_eq!(last["type"], "END ", "{file}: END is listed last");
        assert_eq!(chunks[0]["offset"], 32, "{file}: the first chunk follows the 32-byte header");
    }
}

#[test]
fn json_counts_every_chunk_of_the_corpus_files() {
    let expected = [
        ("dwarf.cob", 1498),
        ("dwarf_ascii.cob", 1498),
        ("molecule.cob", 41),
        ("molecule_ascii.cob", 41),
        ("history/molecule_ascii.pre-5819.cob", 41),
        ("spider_4_3.cob", 20),
        ("spider_4_3_ascii.cob", 11),
        ("spider_6_6.cob", 19),
        ("spider_6_6_ascii.cob", 20),
    ];
    for (file, count) in expected {
        let doc = info_json(file);
        assert_eq!(doc["chunks"].as_array().unwrap().len(), count, "{file}");
    }
    let dwarf = info_json("dwarf.cob");
    assert_eq!(count_of(&dwarf, "Chan"), 1481);
    assert_eq!(count_of(&dwarf, "PolH"), 1);
    assert_eq!(count_of(&dwarf, "Mat1"), 2);
    let molecule = info_json("molecule_ascii.cob");
    assert_eq!(count_of(&molecule, "PolH"), 4);
    assert_eq!(count_of(&molecule, "OLay"), 16);
    assert_eq!(count_of(&molecule, "ShBx"), 4);
}

#[test]
fn binary_offsets_and_sizes_tile_the_file() {
    for file in BINARY_FILES {
        let doc = info_json(file);
        let chunks = doc["chunks"].as_array().unwrap();
        for pair in chunks.windows(2) {
            let end = pair[0]["offset"].as_u64().unwrap() + 20 + pair[0]["size"].as_u64().unwrap();
            assert_eq!(pair[1]["offset"].as_u64().unwrap(), end, "{file}: {} then {}", pair[0], pair[1]);
        }
        let len = std::fs::metadata(corpus_file(file)).unwrap().len();
        assert_eq!(chunks.last().unwrap()["offset"].as_u64().unwrap() + 20, len, "{file}: END closes the file");
    }
}

#[test]
fn json_names_the_meshes() {
    let doc = info_json("molecule.cob");
    let names: Vec<&str> = doc["chunks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["type"] == "PolH")
        .map(|c| c["name"].as_str().expect("a PolH has a name"))
        .collect();
    assert_eq!(names.len(), 4);
    assert!(names.iter().all(|n| !n.is_empty()), "{names:?}");
}

#[test]
fn one_json_document_per_file_in_order() {
    let files = [corpus_file("dwarf.cob"), corpus_file("molecule_ascii.cob")];
    let run = cobweb(&["info", "--json", &files[0], &files[1]]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let docs: Vec<Value> = run.stdout_text().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(docs.len(), 2);
    assert_eq!(docs[0]["file"].as_str().unwrap(), files[0]);
    assert_eq!(docs[1]["file"].as_str().unwrap(), files[1]);
}

#[test]
fn a_folder_gives_one_json_document_per_truespace_file_below_it() {
    // `cobweb info --json cd/`: the dwarf in a subfolder and the ASCII molecule at the top, in
    // the order a sorted walk finds them; the thumbnail beside them is not a model.
    let work = tempfile::tempdir().unwrap();
    let cd = work.path().join("cd");
    std::fs::create_dir_all(cd.join("dwarves")).unwrap();
    std::fs::copy(corpus_file("dwarf.cob"), cd.join("dwarves/dwarf.cob")).unwrap();
    std::fs::copy(corpus_file("molecule_ascii.cob"), cd.join("molecule.cob")).unwrap();
    std::fs::write(cd.join("molecule.jpg"), [0xff, 0xd8, 0xff]).unwrap();
    let run = cobweb(&["info", "--json", cd.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let docs: Vec<Value> = run.stdout_text().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let names: Vec<&str> = docs.iter().map(|d| d["file"].as_str().unwrap()).collect();
    assert_eq!(names, [cd.join("dwarves/dwarf.cob").to_str().unwrap(), cd.join("molecule.cob").to_str().unwrap()]);
    assert_eq!(count_of(&docs[0], "PolH"), count_of(&info_json(&corpus_file("dwarf.cob")), "PolH"));
}

#[test]
fn text_output_lists_the_tree() {
    let run = cobweb(&["info", &corpus_file("molecule.cob")]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let text = run.stdout_text();
    assert!(text.contains("binary"), "{text}");
    assert_eq!(text.lines().filter(|l| l.contains("PolH V0.08")).count(), 4, "{text}");
    // PolH chunks are children of the group, so they are indented deeper than it.
    let indent = |kind: &str| {
        let line = text.lines().find(|l| l.contains(kind)).unwrap();
        line.split_at(23).1.len() - line.split_at(23).1.trim_start().len()
    };
    assert!(indent("PolH") > indent("Grou"), "{text}");
}

#[test]
fn the_damaged_file_is_an_error_and_the_rest_still_print() {
    let dir = tempfile::tempdir().unwrap();
    let cut = dir.path().join("cut.cob").display().to_string();
    std::fs::write(&cut, cobweb_testkit::unreadable_dwarf()).unwrap();
    let run = cobweb(&["info", "--json", &cut, &corpus_file("molecule.cob")]);
    assert_eq!(run.code, 1);
    assert!(run.stderr.starts_with(&format!("error: {cut}: ")), "{}", run.stderr);
    assert_eq!(run.stdout_text().lines().count(), 1, "molecule.cob is still described");
}

/// An ASCII file of `n` Unit chunks whose Size is one byte short, as a writer that does not count
/// the last line break leaves every chunk: one `stale-size` warning per chunk.
fn stale_units(n: usize) -> Vec<u8> {
    let mut text = String::from("Caligari V00.01ALH             \n");
    for id in 1..=n {
        text.push_str(&format!("Unit V0.01 Id {id} Parent 0 Size 00000008\nUnits 2\n"));
    }
    text.push_str("END  V1.00 Id 0 Parent 0 Size        0");
    text.into_bytes()
}

#[test]
fn past_ten_warnings_of_one_kind_the_rest_are_counted_on_one_line_unless_all_are_asked_for() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("units.cob");
    std::fs::write(&path, stale_units(25)).unwrap();
    let path = path.display().to_string();

    let run = cobweb(&["info", &path]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let lines: Vec<&str> = run.stderr.lines().collect();
    assert_eq!(lines.len(), 11, "ten warnings and the count of the rest: {}", run.stderr);
    assert!(lines[..10].iter().all(|l| l.contains("Size says 8")), "{}", run.stderr);
    assert!(lines[9].contains("id 10 "), "the first ten, in file order: {}", lines[9]);
    assert!(lines[10].contains("15 more `stale-size` warnings not shown (--all-warnings"), "{}", lines[10]);
    // The listing itself (stdout) keeps every warning.
    assert_eq!(run.stdout_text().matches("warning [stale-size]").count(), 25);

    let all = cobweb(&["info", "--all-warnings", &path]);
    assert_eq!(all.stderr.lines().count(), 25, "{}", all.stderr);
    assert!(!all.stderr.contains("not shown"));
}

#[test]
fn a_chunk_nested_past_32_levels_says_its_level_instead_of_being_indented_further() {
    // 100 groups, each owned by the one before: two blanks a level would make the listing of
    // 100,000 such groups (15 MB) 10 GB long.
    let mut text = String::from("Caligari V00.01ALH             \n");
    for id in 1..=100u32 {
        let body = format!("Name G{id}\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
        text.push_str(&format!("Grou V0.01 Id {id} Parent {} Size {:08}\n{body}", id - 1, body.len() + 1));
    }
    text.push_str("END  V1.00 Id 0 Parent 0 Size        0");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("deep.cob");
    std::fs::write(&path, text).unwrap();
    let run = cobweb(&["info", &path.display().to_string()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let out = run.stdout_text();
    let line = |name: &str| out.lines().find(|l| l.ends_with(&format!("\"{name}\""))).unwrap_or_else(|| panic!("{name}: {out}")).to_string();
    assert!(line("G33").contains(&format!("{}Grou", " ".repeat(64))), "level 33 is indented 32 times");
    assert!(line("G34").contains(&format!("{}[level 34] Grou", " ".repeat(64))), "{}", line("G34"));
    assert!(line("G100").contains(&format!("{}[level 100] Grou", " ".repeat(64))), "{}", line("G100"));
    assert!(out.lines().all(|l| l.len() < 200), "no line grows with the depth");
}

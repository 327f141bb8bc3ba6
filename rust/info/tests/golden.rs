//! Golden `info` dumps of every corpus file: the chunk tree, warnings and flavour marks as a
//! reader sees them, one JSON line per chunk, checked in under tests/golden/ so that a change
//! to what the readers make of real files shows in a diff.
//! `COBWEB_UPDATE_GOLDEN=1 cargo test -p cobweb-info --test integration golden` writes them anew.

use cobweb_codec::read;
use cobweb_info as info;
use cobweb_testkit::corpus_file;
use std::fmt::Write;
use std::path::PathBuf;

const FILES: &[&str] = &[
    "assimp/dwarf.cob",
    "assimp/dwarf_ascii.cob",
    "assimp/molecule.cob",
    "assimp/molecule_ascii.cob",
    "assimp/spider_4_3.cob",
    "assimp/spider_4_3_ascii.cob",
    "assimp/spider_6_6.cob",
    "assimp/spider_6_6_ascii.cob",
    "assimp/history/molecule_ascii.pre-5819.cob",
    "assimp/history/dwarf.broken-pre-a50b94d.cob",
];

fn dump(name: &str) -> String {
    let mut out = String::new();
    match read(&corpus_file(name)) {
        Err(e) => writeln!(out, "error {} {}: {}", e.code(), e.place, e.message).unwrap(),
        Ok(decoded) => {
            let i = info::info(name, &decoded);
            writeln!(out, "file {} flavour {:?} version {}", i.file, i.flavour, i.version).unwrap();
            if let Some(why) = &i.flavour_bound {
                writeln!(out, "flavour-bound {why}").unwrap();
            }
            for c in &i.chunks {
                writeln!(out, "{}", serde_json::to_string(c).unwrap()).unwrap();
            }
            for w in &i.warnings {
                writeln!(out, "warning {}", serde_json::to_string(w).unwrap()).unwrap();
            }
        }
    }
    out
}

#[test]
fn info_of_every_corpus_file_matches_its_golden_dump() {
    let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden"));
    let update = std::env::var_os("COBWEB_UPDATE_GOLDEN").is_some();
    let mut changed = Vec::new();
    for name in FILES {
        let path = dir.join(format!("{}.info.txt", name.trim_start_matches("assimp/").replace('/', "_")));
        let now = dump(name);
        if update {
            std::fs::write(&path, &now).unwrap();
            continue;
        }
        let golden = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e} (COBWEB_UPDATE_GOLDEN=1 writes it)", path.display()));
        if golden != now {
            let line = golden.lines().zip(now.lines()).position(|(a, b)| a != b).unwrap_or(golden.lines().count().min(now.lines().count()));
            changed.push(format!("{name}: first difference at line {}", line + 1));
        }
    }
    assert!(changed.is_empty(), "info changed (COBWEB_UPDATE_GOLDEN=1 to accept):\n{}", changed.join("\n"));
}

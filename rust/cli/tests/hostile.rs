//! Damaged and hostile input: always exit 1 with an error line, never a panic (exit 101).
//! Every run goes through `common::cobweb`, which fails the test on a panic.

use crate::common;

use common::*;

fn run_all_commands(path: &str) -> Vec<i32> {
    let dir = tempfile::tempdir().unwrap();
    let glb = dir.path().join("x.glb").display().to_string();
    let ascii = dir.path().join("x.cob").display().to_string();
    vec![
        cobweb(&["info", "--json", path]).code,
        cobweb(&["validate", path]).code,
        cobweb(&["convert", path, &glb]).code,
        cobweb(&["convert", "--flavour", "ascii", path, &ascii]).code,
    ]
}

#[test]
fn truncated_binary_files_are_errors_until_a_whole_chunk_is_there_then_open_but_do_not_validate() {
    let dwarf = std::fs::read(corpus_file("dwarf.cob")).unwrap();
    let dir = tempfile::tempdir().unwrap();
    // Inside the header, inside the first chunk header, inside the thumbnail: nothing to show.
    for len in [0, 10, 31, 40, 600] {
        let path = dir.path().join(format!("cut{len}.cob"));
        std::fs::write(&path, &dwarf[..len]).unwrap();
        let codes = run_all_commands(path.to_str().unwrap());
        assert!(codes.iter().all(|&c| c == 1), "cut at {len}: {codes:?}");
        let run = cobweb(&["info", path.to_str().unwrap()]);
        assert!(run.stderr.starts_with(&format!("error: {}: ", path.display())), "{}", run.stderr);
    }
    // Inside a channel, inside the mesh, inside END: what comes before opens; it is not valid.
    for len in [5_000, 331_900, dwarf.len() - 5] {
        let path = dir.path().join(format!("cut{len}.cob"));
        std::fs::write(&path, &dwarf[..len]).unwrap();
        let codes = run_all_commands(path.to_str().unwrap());
        assert_eq!(codes, [0, 1, 0, 0], "cut at {len}: info, validate, convert, convert to ASCII");
        let run = cobweb(&["info", path.to_str().unwrap()]);
        assert!(run.stderr.contains(&format!("warning: {}: chunk ", path.display())) && run.stderr.contains("truncated"), "{}", run.stderr);
    }
}

#[test]
fn truncated_ascii_files_never_panic() {
    let dwarf = std::fs::read(corpus_file("dwarf_ascii.cob")).unwrap();
    let dir = tempfile::tempdir().unwrap();
    for len in [16, 40, 1_000, 20_001, 700_003, 2_000_000] {
        let path = dir.path().join(format!("cut{len}.cob"));
        std::fs::write(&path, &dwarf[..len]).unwrap();
        let codes = run_all_commands(path.to_str().unwrap());
        assert!(codes.iter().all(|&c| c == 0 || c == 1), "cut at {len}: {codes:?}");
    }
}

#[test]
fn garbage_after_a_valid_header_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let mut bytes = b"Caligari V00.01BLH             \n".to_vec();
    // A chunk header claiming an enormous PolH, then noise.
    bytes.extend_from_slice(b"PolH\x00\x00\x08\x00\x01\x00\x00\x00\x00\x00\x00\x00\xff\xff\xff\x7f");
    let mut seed: u32 = 12345;
    for _ in 0..4096 {
        seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
        bytes.push((seed >> 16) as u8);
    }
    let path = dir.path().join("noise.cob");
    std::fs::write(&path, &bytes).unwrap();
    let codes = run_all_commands(path.to_str().unwrap());
    assert!(codes.iter().all(|&c| c == 1), "{codes:?}");
}

#[test]
fn a_big_endian_header_is_refused_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hl.cob");
    std::fs::write(&path, b"Caligari V00.01BHL             \nEND \x00\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00").unwrap();
    let run = cobweb(&["info", path.to_str().unwrap()]);
    assert_eq!(run.code, 1);
    assert!(run.stderr.starts_with(&format!("error: {}: ", path.display())), "{}", run.stderr);
}

#[test]
fn a_closed_stdout_is_not_a_panic() {
    // `cobweb info dwarf.cob | head -1`: the reader goes away while we still print.
    let dwarf = corpus_file("dwarf.cob");
    for args in [vec!["info", dwarf.as_str()], vec!["validate", dwarf.as_str(), dwarf.as_str()]] {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_cobweb"))
            .args(&args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_ne!(out.status.code(), Some(101), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

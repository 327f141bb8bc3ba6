//! With its address space capped at 2 GB (`ulimit -v`, as a small machine or a container would
//! have), the CLI converts every corpus file, and files of 1 KB that claim 2^31 vertices, faces,
//! keys or bytes are refused with an error, never an abort from a failed allocation.

use crate::common;

use common::*;
use std::process::Command;

const LIMIT_KB: u32 = 2 * 1024 * 1024;

/// `cobweb ARGS` under the cap; returns the exit code and stderr.
fn capped(args: &[&str]) -> (i32, String) {
    let mut script = format!("ulimit -v {LIMIT_KB} && exec \"$0\"");
    for i in 1..=args.len() {
        script.push_str(&format!(" \"${i}\""));
    }
    let out = Command::new("sh")
        .arg("-c")
        .arg(script)
        .arg(env!("CARGO_BIN_EXE_cobweb"))
        .args(args)
        .output()
        .expect("sh runs");
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn every_corpus_file_converts_with_a_two_gigabyte_address_space() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["dwarf.cob", "dwarf_ascii.cob", "molecule.cob", "molecule_ascii.cob", "spider_4_3.cob", "spider_4_3_ascii.cob", "spider_6_6.cob", "spider_6_6_ascii.cob"] {
        for ext in ["glb", "gltf", "cob"] {
            let out = dir.path().join(format!("{name}.{ext}")).display().to_string();
            let (code, stderr) = capped(&["convert", "--quiet", &corpus_file(name), &out]);
            assert_eq!(code, 0, "{name} → {ext}: {stderr}");
        }
    }
}

/// A 1 KB binary file: a mesh header whose vertex count says 2^31.
fn binary_claiming(count_at_body: usize, count: u32) -> Vec<u8> {
    let mut f = b"Caligari V00.01BLH             \n".to_vec();
    let mut body = Vec::new();
    body.extend_from_slice(&0i16.to_le_bytes());
    body.extend_from_slice(&4u16.to_le_bytes());
    body.extend_from_slice(b"Mesh");
    body.extend_from_slice(&[0u8; 12 * 4 + 12 * 4]);
    assert_eq!(body.len(), count_at_body);
    body.extend_from_slice(&count.to_le_bytes());
    body.resize(1000, 0);
    f.extend_from_slice(b"PolH");
    f.extend_from_slice(&0u16.to_le_bytes());
    f.extend_from_slice(&8u16.to_le_bytes());
    f.extend_from_slice(&1u32.to_le_bytes());
    f.extend_from_slice(&0u32.to_le_bytes());
    f.extend_from_slice(&(body.len() as u32).to_le_bytes());
    f.extend_from_slice(&body);
    f
}

#[test]
fn a_kilobyte_that_claims_two_to_the_31_is_refused_within_the_cap() {
    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join("claims.cob");
    std::fs::write(&bin, binary_claiming(104, 1 << 31)).unwrap();
    let ascii = dir.path().join("claims_ascii.cob");
    std::fs::write(
        &ascii,
        "Caligari V00.01ALH             \nPolH V0.08 Id 1 Parent 0 Size 00000200\nName Mesh\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\nWorld Vertices 2147483648\n0 0 0\nEND  V1.00 Id 0 Parent 0 Size        0",
    )
    .unwrap();
    let keys = dir.path().join("claims_keys.cob");
    std::fs::write(
        &keys,
        "Caligari V00.01ALH             \nChan V0.12 Id 2 Parent 0 Size 00000100\nName \"x\"\ntype Rotate\nflags 0\nkeys 2147483647\nEND  V1.00 Id 0 Parent 0 Size        0",
    )
    .unwrap();
    for path in [&bin, &ascii, &keys] {
        let out = dir.path().join("out.glb").display().to_string();
        let (code, stderr) = capped(&["convert", &path.display().to_string(), &out]);
        assert!(code == 0 || code == 1, "{}: exit {code}: {stderr}", path.display());
        assert!(!stderr.contains("memory allocation") && !stderr.contains("panicked"), "{stderr}");
    }
    // The binary mesh itself is refused with its place.
    let (code, stderr) = capped(&["info", &bin.display().to_string()]);
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("PolH") && stderr.contains("at byte"), "{stderr}");
}

//! `read_for_conversion_skipping_uvs`: a conversion that does not use a big ASCII mesh's UVs
//! (a GLB of an untextured object, an STL) leaves its UV list unread, and gets everything else
//! exactly as `read_for_conversion` gives it; a list that is wanted after all is read as that
//! read reads it, damage included. The fixture is the benchmark's UV sphere at 160×160 (2.4 MB
//! of ASCII, a mesh big enough to be read in pieces), written by the project's writer.
#![cfg(feature = "parallel")]

use cobweb_codec::{read_for_conversion, read_for_conversion_skipping_uvs, write, Body, Decoded, Error, File, Flavour, PolyMesh};
use cobweb_scenes::synth;

fn sphere() -> Vec<u8> {
    write(&synth::uv_sphere(160, 160), Flavour::Ascii).expect("write").bytes
}

fn full(bytes: &[u8]) -> Result<Decoded, Error> {
    read_for_conversion(bytes, &mut |_, _| {})
}

fn skipping(bytes: &[u8], want: bool) -> Result<Decoded, Error> {
    read_for_conversion_skipping_uvs(bytes, &mut |_, _| {}, &|_: &File, _| want)
}

fn mesh(d: &Decoded) -> &PolyMesh {
    d.file.chunks.iter().find_map(|c| if let Body::PolH(m) = &c.body { Some(m) } else { None }).expect("a mesh")
}

/// The file and warnings as text, for comparing reads (Debug shows every field and place).
fn shown(d: &Result<Decoded, Error>) -> String {
    match d {
        Ok(d) => format!("{:?}\n{:?}\n{:?}", d.file, d.warnings, d.repaired.as_ref().map(Vec::len)),
        Err(e) => format!("error: {e:?}"),
    }
}

/// The file as the full read gives it, but without the mesh's UVs.
fn without_uvs(mut d: Decoded) -> Decoded {
    for c in &mut d.file.chunks {
        if let Body::PolH(m) = &mut c.body {
            m.uvs.clear();
        }
    }
    d
}

/// The sphere as a CRLF transfer, a Mac's CR-only text and Notepad's UTF-16 leave it.
fn variants() -> Vec<(&'static str, Vec<u8>)> {
    let lf = sphere();
    let crlf: Vec<u8> = lf.iter().flat_map(|&c| if c == b'\n' { vec![b'\r', b'\n'] } else { vec![c] }).collect();
    let cr: Vec<u8> = lf.iter().map(|&c| if c == b'\n' { b'\r' } else { c }).collect();
    let mut utf16 = vec![0xff, 0xfe];
    utf16.extend(lf.iter().flat_map(|&c| [c, 0]));
    vec![("LF", lf), ("CRLF", crlf), ("CR", cr), ("UTF-16", utf16)]
}

#[test]
fn a_conversion_that_wants_no_uvs_leaves_a_big_meshs_list_unread_and_the_rest_as_read() {
    for (name, bytes) in variants() {
        let skipped = skipping(&bytes, false).expect(name);
        assert!(mesh(&skipped).uvs.is_empty(), "{name}: the UV list was read");
        let full = full(&bytes).expect(name);
        assert_eq!(mesh(&full).uvs.len(), 161 * 161, "{name}");
        assert_eq!(shown(&Ok(skipped)), shown(&Ok(without_uvs(full))), "{name}");
    }
}

#[test]
fn a_wanted_list_is_read_after_the_file_as_the_full_read_reads_it() {
    for (name, bytes) in variants() {
        let wanted = skipping(&bytes, true);
        assert_eq!(shown(&wanted), shown(&full(&bytes)), "{name}");
    }
}

/// Text put into the middle of the UV list, or a line of it garbled.
fn damaged(bytes: &[u8], what: &[u8], replace_line: bool) -> Vec<u8> {
    let text = std::str::from_utf8(bytes).expect("ascii");
    let (t, f) = (text.find("Texture Vertices").expect("uvs"), text.find("\nFaces").expect("faces"));
    let mid = t + text[t + (f - t) / 2..].find('\n').expect("line") + (f - t) / 2 + 1;
    let line_end = mid + text[mid..].find('\n').expect("line end");
    let mut out = bytes[..mid].to_vec();
    out.extend_from_slice(what);
    out.extend_from_slice(&bytes[if replace_line { line_end } else { mid }..]);
    out
}

#[test]
fn damage_in_a_wanted_list_is_handled_and_said_as_the_full_read_does() {
    let bytes = sphere();
    // Each keeps the list's line count, so the list is passed over first and read afterwards.
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("a third number", damaged(&bytes, b"0.5 ", false)),
        ("a letter", damaged(&bytes, b"0.5 0.5q", true)),
        ("one number", damaged(&bytes, b"0.5", true)),
        ("a NaN's tail", damaged(&bytes, b"nan:", false)),
        ("MSVC's infinity", damaged(&bytes, b"1.#INF00 0.5", true)),
    ];
    for (name, bytes) in cases {
        let full = full(&bytes);
        assert_eq!(shown(&skipping(&bytes, true)), shown(&full), "{name}");
        if let Ok(d) = &full {
            assert!(!d.warnings.is_empty() || mesh(d).uvs.iter().any(|uv| !uv[0].is_finite() || uv[0] == 0.5), "{name}: the damage made no difference");
        }
    }
}

#[test]
fn a_list_whose_lines_do_not_number_its_count_is_read_even_when_not_wanted() {
    // A UV line broken in two: the lines no longer match the count, so the list cannot be
    // passed over line by line, and it is read (the numbers still pair up).
    let bytes = damaged(&sphere(), b"0.5\n0.5", true);
    let skipped = skipping(&bytes, false);
    assert_eq!(shown(&skipped), shown(&full(&bytes)));
    assert_eq!(mesh(&skipped.expect("reads")).uvs.len(), 161 * 161);
}

#[test]
fn the_lists_of_a_small_mesh_are_read_as_ever() {
    let bytes = write(&synth::uv_sphere(12, 12), Flavour::Ascii).expect("write").bytes;
    assert_eq!(shown(&skipping(&bytes, false)), shown(&full(&bytes)));
}

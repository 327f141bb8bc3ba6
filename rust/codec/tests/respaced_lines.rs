//! A line an editor re-spaced (two blanks for one, tabs to line values up) between its words,
//! outside quoted names: a label of several words (`Shader  class:`, `World\tVertices`), a
//! shader parameter (`file  name:\tstring "dwarf.jpg"`), the shader name. Before, such a
//! shader line was no parameter or name, and the dwarf lost its texture.
//!
//! Fixtures: the labelled lines of the molecule and of the dwarf (with four of its channels),
//! each re-spaced in turn.

use crate::common;
use crate::repeated_lines::labelled_lines;

use cobweb_codec::{read, write, Flavour};
use common::corpus_file;

/// Every blank outside double quotes made `with`.
fn respaced(line: &[u8], with: &[u8]) -> Vec<u8> {
    let mut quoted = false;
    let mut out = Vec::new();
    for &b in line {
        quoted ^= b == b'"';
        if b == b' ' && !quoted {
            out.extend_from_slice(with);
        } else {
            out.push(b);
        }
    }
    out
}

#[test]
fn a_line_respaced_with_blanks_or_tabs_between_its_words_reads_as_it_did() {
    for (name, bytes) in [("molecule_ascii.cob", corpus_file("assimp/molecule_ascii.cob")), ("dwarf_ascii.cob (4 channels)", common::dwarf_with_four_channels())] {
        let original = read(&bytes).unwrap();
        let lines = labelled_lines(&bytes);
        assert!(lines.len() > 60, "{name}: {} lines", lines.len());
        for (start, end) in lines {
            for with in [&b"  "[..], b"\t"] {
                let line = &bytes[start..end];
                let edited = respaced(line, with);
                if edited == line {
                    continue;
                }
                let shown = format!("{name}: `{}` with {with:?}", String::from_utf8_lossy(line).trim_end());
                let mutant = [&bytes[..start], &edited[..], &bytes[end..]].concat();
                let d = read(&mutant).unwrap_or_else(|e| panic!("{shown}: {e}"));
                assert_eq!(d.file.chunks.len(), original.file.chunks.len(), "{shown}");
                for (got, want) in d.file.chunks.iter().zip(&original.file.chunks) {
                    assert_eq!(got.body, want.body, "{shown}: chunk {} id {} reads otherwise", want.header.kind, want.header.id);
                }
                assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == mutant, "{shown}: not written back as it came");
            }
        }
    }
}

#[test]
fn a_shader_parameter_named_flags_is_a_parameter_and_the_records_flags_in_capitals_end_it() {
    // Hand-written: the record's `Flags:` typed in capitals (so the strict read fails), and a
    // parameter whose name is `flags` (a type word after the name makes it a parameter).
    let text = "Caligari V00.01ALH             \nShBx V0.04 Id 2 Parent 0 Size 00000000\nShader class: color\nShader name: \"plain color\" (plain)\nNumber of parameters: 2\ncolour: color (255, 255, 255)\nflags: float 1\nFLAGS: 3\nEND  V1.00 Id 0 Parent 0 Size        0";
    let d = read(text.as_bytes()).unwrap();
    let cobweb_codec::Body::ShaderBox(b) = &d.file.chunks[0].body else { panic!("{:?}", d.warnings) };
    let record = &b.records[0];
    let names: Vec<&[u8]> = record.params.iter().map(|p| &p.name[..]).collect();
    assert_eq!(names, [&b"colour"[..], b"flags"], "{:?}", d.warnings);
    assert_eq!(record.params[1].value, cobweb_codec::ShaderValue::Float(1.0));
    assert_eq!(record.flags, Some(3));
}

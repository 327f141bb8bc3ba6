//! The threaded ASCII PolH reader (feature `parallel`, src/ascii/polh_par.rs) gives what the
//! serial one gives: the same model, and on damage the same error at the same place.
#![cfg(feature = "parallel")]

use cobweb_codec::{read, write, Decoded, Error, Flavour};
use cobweb_scenes::synth;

/// The reader on one thread, where the lists are read serially.
fn serial<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("pool").install(f)
}

fn two<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new().num_threads(2).build().expect("pool").install(f)
}

fn sphere() -> Vec<u8> {
    write(&synth::uv_sphere(160, 160), Flavour::Ascii).expect("write").bytes
}

#[test]
fn threaded_reading_gives_the_serial_model() {
    let bytes = sphere();
    assert!(bytes.len() > 2 << 20, "big enough to be read in pieces");
    let a = serial(|| read(&bytes)).expect("serial");
    let b = two(|| read(&bytes)).expect("threaded");
    assert_eq!(format!("{:?}", a.file), format!("{:?}", b.file));
    assert_eq!(format!("{:?}", a.warnings), format!("{:?}", b.warnings));
}

/// Damage in the middle of each list: the threaded reader must report what the serial one
/// reports (same chunk, line, column, message), or read the same model.
#[test]
fn damage_mid_list_gives_the_serial_error() {
    let bytes = sphere();
    let text = String::from_utf8(bytes.clone()).expect("ascii");
    let at = |label: &str| text.find(label).expect("label");
    let (v, t, f) = (at("World Vertices"), at("Texture Vertices"), at("\nFaces"));
    let mid = |a: usize, b: usize| a + text[a + (b - a) / 2..].find('\n').expect("line") + (b - a) / 2 + 1;
    let end = text.rfind("DrawFlags").expect("DrawFlags");
    let cases: Vec<(usize, &[u8])> = vec![
        (mid(v, t), b"x"),
        (mid(v, t), b"1 "),
        (mid(v, t), b"\n"),
        (mid(t, f), b"0.5 "),
        (mid(t, f), b"nan:"),
        (mid(f, end), b"Face verts 3 flags 0 mat 0\n"),
        (mid(f, end), b"<1,2> "),
        (mid(f, end), b"Hole verts 0\n"),
        (mid(f, end), b"Face verts 99999 flags 0 mat 0\n"),
        (mid(f, end) + 3, b"Q"),
        (end - 2, b" <1,2>"),
        (t, b"Texture Vertices 1\n0 0\n"),
    ];
    for (pos, insert) in cases {
        let mut damaged = bytes.clone();
        damaged.splice(pos..pos, insert.iter().copied());
        let a = serial(|| read(&damaged));
        let b = two(|| read(&damaged));
        let show = |r: &Result<Decoded, Error>| match r {
            Ok(d) => format!("{:?} {:?}", d.file, d.warnings),
            Err(e) => format!("error {e:?}"),
        };
        assert!(show(&a) == show(&b), "inserting {:?} at {pos}", String::from_utf8_lossy(insert));
    }
}

/// A big mesh read exactly but laid out otherwise than the writer lays it out (a doubled blank
/// in its head's lists, or in its faces) keeps its text, and the note names the same line on
/// two threads (where head and faces are checked apart) as on one.
#[test]
fn layout_check_on_two_threads_names_the_serial_line() {
    let bytes = sphere();
    let text = String::from_utf8(bytes.clone()).expect("ascii");
    let at = |label: &str| text.find(label).expect("label");
    let (v, t, f) = (at("World Vertices"), at("Texture Vertices"), at("\nFaces"));
    let blank_after = |from: usize, what: char| from + text[from..].find(what).expect("blank");
    for pos in [blank_after(v + (t - v) / 2, ' '), blank_after(t + (f - t) / 3, ' '), blank_after(f + (text.len() - f) / 2, '>') + 1] {
        let mut odd = bytes.clone();
        odd.insert(pos, b' ');
        let line = 1 + odd[..pos].iter().filter(|&&c| c == b'\n').count();
        let a = serial(|| read(&odd)).expect("serial");
        let b = two(|| read(&odd)).expect("threaded");
        assert_eq!(format!("{:?}", a.warnings), format!("{:?}", b.warnings));
        assert_eq!(format!("{:?}", a.file), format!("{:?}", b.file));
        let mesh = b.file.chunks.iter().find(|c| c.original.is_some()).expect("the mesh keeps its text");
        let note = &mesh.original.as_ref().expect("original").normalised[0];
        assert!(note.starts_with(&format!("line {line}:")), "{note} (expected line {line})");
        assert_eq!(write(&b.file, Flavour::Ascii).expect("write").bytes, odd, "written back as it was");
    }
    // Untouched, the sphere is laid out as the writer lays it out: nothing kept.
    let plain = two(|| read(&bytes)).expect("threaded");
    assert!(plain.file.chunks.iter().all(|c| c.original.is_none()));
}

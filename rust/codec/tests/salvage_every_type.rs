//! Every chunk type the ASCII reader interprets survives the edits real files carry: one chunk
//! of each, in trueSpace 5 style (tests/common/ts5.rs), mutated one way at a time (extra blanks,
//! a stray line, CRLF, a wrapped line, a stale count, a label in other case, a missing quote).
//! Each mutated chunk must still be interpreted, with every field the clean chunk has (except
//! where the mutation itself destroys a value, said per case), be written back byte for byte as
//! ASCII, and convert to binary with a warning saying what was normalised.

mod common;

use cobweb_codec::*;
use common::ts5::{assemble, crlf, scene_chunks};

type Mutation = fn(&str) -> Option<String>;

/// Lines ending in a number get blanks in front and behind (`Name` lines excepted: their
/// trailing blanks are part of the name).
fn extra_blanks(body: &str) -> Option<String> {
    Some(body.lines().map(|l| if l.ends_with(|c: char| c.is_ascii_digit()) && !l.starts_with("Name") { format!("  {l}  \n") } else { format!("{l}\n") }).collect())
}

fn stray_line_after_two(body: &str) -> Option<String> {
    let lines: Vec<&str> = body.lines().collect();
    let k = 2.min(lines.len());
    Some(lines[..k].iter().chain(["; edited by hand"].iter()).chain(lines[k..].iter()).map(|l| format!("{l}\n")).collect())
}

fn stray_line_in_the_middle(body: &str) -> Option<String> {
    let lines: Vec<&str> = body.lines().collect();
    let k = lines.len() / 2 + 1;
    Some(lines[..k].iter().chain(["fixed by hand, see readme.txt"].iter()).chain(lines[k..].iter()).map(|l| format!("{l}\n")).collect())
}

/// The longest line of numbers broken in two at its middle blank, as an editor wraps it.
fn wrapped_line(body: &str) -> Option<String> {
    let lines: Vec<&str> = body.lines().collect();
    let (i, l) = lines.iter().enumerate().filter(|(_, l)| !l.starts_with("Name") && l.split(' ').filter(|w| !w.is_empty()).count() >= 3 && l.ends_with(|c: char| c.is_ascii_digit())).max_by_key(|(_, l)| l.len())?;
    let blanks: Vec<usize> = l.match_indices(' ').map(|(k, _)| k).collect();
    let cut = blanks[blanks.len() / 2];
    let mut out = lines.clone();
    let (a, b) = l.split_at(cut);
    let joined = format!("{a}\n{}", b.trim_start());
    out[i] = &joined;
    Some(out.iter().map(|l| format!("{l}\n")).collect())
}

/// The first count of the chunk, one more than there are.
fn stale_count(body: &str) -> Option<String> {
    for label in ["World Vertices ", "frames ", "Number of parameters: ", "ThumbNailHdrSize ", "Faces "] {
        if let Some(at) = body.find(label) {
            let start = at + label.len();
            let digits = body[start..].chars().take_while(char::is_ascii_digit).count();
            let n: u32 = body[start..start + digits].parse().ok()?;
            return Some(format!("{}{}{}", &body[..start], n + 1, &body[start + digits..]));
        }
    }
    body.contains("RosettaObjStreamSize:04").then(|| body.replace("RosettaObjStreamSize:04", "RosettaObjStreamSize:05"))
}

/// The label that starts the second line (or the first, when the second is numbers), in capitals.
fn label_in_capitals(body: &str) -> Option<String> {
    let lines: Vec<&str> = body.lines().collect();
    let k = [1, 0].into_iter().find(|&k| lines.get(k).is_some_and(|l| l.starts_with(|c: char| c.is_ascii_alphabetic())))?;
    let word = lines[k].split([' ', ':']).next()?;
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    out[k] = format!("{}{}", word.to_ascii_uppercase(), &lines[k][word.len()..]);
    Some(out.iter().map(|l| format!("{l}\n")).collect())
}

fn missing_quote(body: &str) -> Option<String> {
    let at = body.rfind('"')?;
    Some(format!("{}{}", &body[..at], &body[at + 1..]))
}

const MUTATIONS: &[(&str, Mutation)] = &[
    ("extra blanks", extra_blanks),
    ("a stray line after two", stray_line_after_two),
    ("a stray line in the middle", stray_line_in_the_middle),
    ("a wrapped line", wrapped_line),
    ("a stale count", stale_count),
    ("a label in capitals", label_in_capitals),
    ("a missing quote", missing_quote),
];

fn read(bytes: &[u8]) -> Decoded {
    ascii::read(bytes).expect("the file opens")
}

/// What must hold of a file with chunk `k` mutated: interpreted, fields as clean (unless
/// `lossy`), written back as it was, converted with a warning.
fn check(what: &str, bytes: &[u8], k: usize, clean: &Chunk, lossy: bool) -> Result<(), String> {
    let d = read(bytes);
    let c = &d.file.chunks[k];
    if matches!(c.body, Body::Raw(_)) {
        return Err(format!("{what}: kept as text only: {:?}", d.warnings));
    }
    // The text past a camera's or bone's prefix is kept as written: the edit is in it.
    let same = match (&c.body, &clean.body) {
        (Body::Camera(a), Body::Camera(b)) => a.node == b.node,
        (Body::Bone(a), Body::Bone(b)) => a.node == b.node,
        (a, b) => a == b,
    };
    if !lossy && !same {
        return Err(format!("{what}: fields differ\n  clean {:?}\n  read  {:?}\n  {:?}", clean.body, c.body, d.warnings));
    }
    let again = ascii::write(&d.file).map_err(|e| format!("{what}: {e}"))?;
    if again.bytes != bytes {
        return Err(format!("{what}: not written back byte for byte"));
    }
    let bin = binary::write(&d.file).map_err(|e| format!("{what}: binary: {e}"))?;
    let ascii_only = matches!(&c.body, Body::Camera(Camera { rest_flavour: Flavour::Ascii, .. }) | Body::Bone(Bone { rest_flavour: Flavour::Ascii, .. }));
    if c.original.is_some() && !ascii_only && !bin.warnings.iter().any(|w| w.code == "normalised-chunk" && w.place.chunk == Some((c.header.kind, c.header.id))) {
        return Err(format!("{what}: no normalised-chunk warning: {:?}", bin.warnings));
    }
    Ok(())
}

#[test]
fn every_interpreted_type_keeps_its_fields_through_every_edit() {
    let chunks = scene_chunks();
    let clean = read(&assemble(&chunks));
    assert!(clean.warnings.is_empty(), "{:?}", clean.warnings);
    let mut failures = Vec::new();
    for (k, (header, body)) in chunks.iter().enumerate() {
        for (name, mutate) in MUTATIONS {
            let Some(edited) = mutate(body) else { continue };
            let mut mutated = chunks.clone();
            mutated[k].1 = edited;
            let what = format!("{header} with {name}");
            // A quote taken away changes the quoted text it ended.
            let lossy = *name == "a missing quote";
            if let Err(e) = check(&what, &assemble(&mutated), k, &clean.file.chunks[k], lossy) {
                failures.push(e);
            }
        }
        let what = format!("{header} in a CRLF copy");
        if let Err(e) = check(&what, &crlf(&assemble(&chunks)), k, &clean.file.chunks[k], false) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

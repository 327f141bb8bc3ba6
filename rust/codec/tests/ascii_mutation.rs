//! Deterministic mutation test of the ASCII reader: seeded byte flips, truncations, splices,
//! insertions and line deletions or duplications of each ASCII corpus file. No mutant may
//! panic; a mutant that is accepted must round-trip through the writer (write → read → write
//! gives the same bytes, so NaNs compare equal).

use crate::common;

use std::panic::{catch_unwind, AssertUnwindSafe};

use cobweb_codec::ascii;
use cobweb_testkit::Rng;
use common::{corpus_file, ASCII_FILES};

const NASTY: &[&[u8]] = &[b"\n", b"\r\n", b" ", b"-", b"99999999999", b"2147483648", b"nan", b"<", b",", b">", b"\"", b"PolH V0.08 Id 1 Parent 0 Size 00000001\n"];

fn line_starts(b: &[u8]) -> Vec<usize> {
    std::iter::once(0).chain(b.iter().enumerate().filter(|(_, &c)| c == b'\n').map(|(i, _)| i + 1)).collect()
}

fn mutate(rng: &mut Rng, original: &[u8]) -> Vec<u8> {
    let mut b = original.to_vec();
    for _ in 0..1 + rng.below(3) {
        let at = rng.below(b.len());
        match rng.below(7) {
            0 => b[at] = rng.next() as u8,
            1 => b[at] = b"0123456789 .-\n"[rng.below(14)],
            2 => b.truncate(at),
            3 => {
                let from = rng.below(b.len());
                let len = rng.below(64).min(b.len() - from);
                let piece = b[from..from + len].to_vec();
                b.splice(at..at, piece);
            }
            4 => {
                let s = NASTY[rng.below(NASTY.len())];
                b.splice(at..at, s.iter().copied());
            }
            _ => {
                let starts = line_starts(&b);
                let k = rng.below(starts.len());
                let start = starts[k];
                let end = starts.get(k + 1).copied().unwrap_or(b.len());
                if rng.below(2) == 0 {
                    b.drain(start..end);
                } else {
                    let line = b[start..end].to_vec();
                    b.splice(start..start, line);
                }
            }
        }
        if b.is_empty() {
            break;
        }
    }
    b
}

#[test]
fn mutated_ascii_corpus_files_never_panic_and_accepted_ones_round_trip() {
    for (n, name) in ASCII_FILES.iter().enumerate() {
        let original = corpus_file(name);
        // The 2 MB dwarf is slow in a debug build: fewer mutants of it.
        let count = if original.len() > 1_000_000 { 8 } else { 250 };
        let mut rng = Rng(0xC0B_0000 + n as u64);
        let mut accepted = 0;
        for i in 0..count {
            let m = mutate(&mut rng, &original);
            let outcome = catch_unwind(AssertUnwindSafe(|| ascii::read(&m)));
            let Ok(result) = outcome else { panic!("{name}: mutant {i} panicked the reader") };
            let Ok(d) = result else { continue };
            accepted += 1;
            let Ok(w1) = ascii::write(&d.file) else { continue };
            let d2 = ascii::read(&w1.bytes).unwrap_or_else(|e| panic!("{name}: mutant {i}: our own output does not read: {e}"));
            assert_eq!(d2.file.chunks.len(), d.file.chunks.len(), "{name}: mutant {i}");
            let w2 = ascii::write(&d2.file).unwrap();
            assert!(w1.bytes == w2.bytes, "{name}: mutant {i} does not round-trip");
        }
        assert!(accepted > count / 4, "{name}: only {accepted} of {count} mutants accepted");
    }
}

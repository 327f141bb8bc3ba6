//! Deterministic mutation test: thousands of seeded byte flips, truncations, splices and
//! insertions of each binary corpus file. No mutant may panic; a mutant that is accepted must
//! round-trip (write → read gives an equal model, compared through the writer's bytes so that
//! NaNs compare equal), and must write back byte-identical unless the reader warned that it
//! dropped something.

use crate::common;

use std::panic::{catch_unwind, AssertUnwindSafe};

use cobweb_codec::binary;
use cobweb_testkit::Rng;
use common::{corpus_file, BINARY_FILES};

fn mutate(rng: &mut Rng, original: &[u8]) -> Vec<u8> {
    let mut m = original.to_vec();
    let n = m.len();
    match rng.below(6) {
        0 => {
            for _ in 0..1 + rng.below(4) {
                let i = rng.below(n);
                m[i] ^= (1 + rng.below(255)) as u8;
            }
        }
        1 => m.truncate(rng.below(n)),
        2 => {
            // Overwrite a range with bytes from elsewhere in the same file.
            let len = 1 + rng.below(64);
            let (from, to) = (rng.below(n.saturating_sub(len)), rng.below(n.saturating_sub(len)));
            let piece = original[from..from + len].to_vec();
            m[to..to + len].copy_from_slice(&piece);
        }
        3 => {
            let at = rng.below(n);
            let len = 1 + rng.below(16);
            m.drain(at..(at + len).min(n));
        }
        4 => {
            let at = rng.below(n);
            let from = rng.below(n.saturating_sub(32));
            let piece = original[from..from + 1 + rng.below(31)].to_vec();
            m.splice(at..at, piece);
        }
        _ => {
            // Counts and sizes at their extremes: 0xFFFFFFFF (size -1) or a huge value.
            let at = rng.below(n.saturating_sub(4));
            let v: u32 = if rng.below(2) == 0 { u32::MAX } else { 1 << (8 + rng.below(24)) };
            m[at..at + 4].copy_from_slice(&v.to_le_bytes());
        }
    }
    m
}

fn check_mutants(name: &str, count: usize, seed: u64) -> (usize, usize) {
    check_mutants_of(name, &corpus_file(name), count, seed)
}

fn check_mutants_of(name: &str, original: &[u8], count: usize, seed: u64) -> (usize, usize) {
    let mut rng = Rng(seed);
    let mut accepted = 0;
    for i in 0..count {
        let mutant = mutate(&mut rng, original);
        let outcome = catch_unwind(AssertUnwindSafe(|| binary::read(&mutant)));
        let decoded = match outcome {
            Err(_) => panic!("{name}: mutant {i} (seed {seed}) made the reader panic"),
            Ok(Err(_)) => continue,
            Ok(Ok(d)) => d,
        };
        accepted += 1;
        let written = binary::write(&decoded.file).unwrap_or_else(|e| panic!("{name}: mutant {i}: accepted but not writable: {e}"));
        // Bytes after END and odd header padding are kept too, so every accepted mutant is exact.
        assert!(written.bytes == mutant, "{name}: mutant {i} (seed {seed}) does not write back byte-identical");
        let again = binary::read(&written.bytes).unwrap_or_else(|e| panic!("{name}: mutant {i}: its rewrite does not read: {e}"));
        let rewritten = binary::write(&again.file).unwrap_or_else(|e| panic!("{name}: mutant {i}: {e}"));
        assert!(rewritten.bytes == written.bytes, "{name}: mutant {i} (seed {seed}) does not round-trip");
    }
    (count, accepted)
}

#[test]
fn mutated_molecule_files_never_panic_and_accepted_ones_round_trip() {
    let (n, accepted) = check_mutants(BINARY_FILES[1], 1500, 1);
    assert!(accepted > 0 && accepted < n, "{accepted} of {n} accepted");
}

#[test]
fn mutated_spider_files_never_panic_and_accepted_ones_round_trip() {
    check_mutants(BINARY_FILES[2], 300, 2);
    check_mutants(BINARY_FILES[3], 1000, 3);
}

/// The dwarf is 1 MB, mostly 1481 animation channels; mutating all of it is slow in a debug
/// build, so the mutants are made from the dwarf with its first 40 channels only (every other
/// chunk kept: mesh, materials, shader boxes, thumbnail, layers).
#[test]
fn mutated_dwarf_files_never_panic_and_accepted_ones_round_trip() {
    let mut dwarf = binary::read(&corpus_file(BINARY_FILES[0])).unwrap().file;
    let mut channels = 0;
    dwarf.chunks.retain(|c| {
        channels += usize::from(c.header.kind == cobweb_codec::ChunkType::CHAN);
        c.header.kind != cobweb_codec::ChunkType::CHAN || channels <= 40
    });
    let excerpt = binary::write(&dwarf).unwrap().bytes;
    check_mutants_of("dwarf excerpt", &excerpt, 600, 4);
}

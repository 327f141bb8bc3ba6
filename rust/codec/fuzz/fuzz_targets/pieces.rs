//! Big ASCII PolH lists read in pieces on two threads (as the CLI reads them) give what the
//! serial read gives (as the WASM build reads them), on small files: with the size from which
//! lists are read in pieces lowered to one byte (`cobweb_codec::read_lists_in_pieces_from`,
//! fuzzing builds only), any text after an ASCII header, and any bytes, read to the same model,
//! warnings or error both ways.
#![no_main]

#[cfg(fuzzing)]
use cobweb_codec::read_lists_in_pieces_from;
use libfuzzer_sys::fuzz_target;

/// Without `cfg(fuzzing)` (`cargo check` on stable) the size cannot be lowered.
#[cfg(not(fuzzing))]
fn read_lists_in_pieces_from(_bytes: usize) {}

fn check(bytes: &[u8]) {
    let read = |from: usize| {
        read_lists_in_pieces_from(from);
        format!("{:?}", cobweb_codec::read(bytes))
    };
    let serial = read(usize::MAX);
    let pieces = read(1);
    read_lists_in_pieces_from(0);
    if serial != pieces {
        let at = serial.bytes().zip(pieces.bytes()).position(|(a, b)| a != b).unwrap_or(serial.len().min(pieces.len()));
        let around = |s: &str| s.get(at.saturating_sub(200)..(at + 200).min(s.len())).unwrap_or("").to_string();
        panic!("read in pieces: {}\nread serially: {}", around(&pieces), around(&serial));
    }
}

fuzz_target!(|data: &[u8]| {
    let mut bytes = b"Caligari V00.01ALH             \n".to_vec();
    bytes.extend_from_slice(data);
    check(&bytes);
    check(data);
});

//! Any text behind an ASCII header: the reader returns, never panics.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut bytes = b"Caligari V00.01ALH             \n".to_vec();
    bytes.extend_from_slice(data);
    if let Ok(decoded) = cobweb_codec::ascii::read(&bytes) {
        let _ = cobweb_codec::ascii::write(&decoded.file);
    }
});

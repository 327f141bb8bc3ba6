//! Any bytes behind a binary header: the reader returns, never panics; what it accepts writes
//! back to the same bytes (bytes after END included).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut bytes = b"Caligari V00.01BLH             \n".to_vec();
    bytes.extend_from_slice(data);
    if let Ok(decoded) = cobweb_codec::binary::read(&bytes) {
        let written = cobweb_codec::binary::write(&decoded.file).expect("an accepted file must be writable");
        assert!(written.bytes == bytes, "accepted input does not write back byte-identical");
    }
});

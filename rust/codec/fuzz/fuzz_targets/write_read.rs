//! Whatever either reader accepts, written in each flavour, reads back; writing that again in
//! the same flavour gives the same bytes (write → read is a fixed point).
#![no_main]

use cobweb_codec::Flavour;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(decoded) = cobweb_codec::read(data) else { return };
    for flavour in [Flavour::Binary, Flavour::Ascii] {
        let Ok(first) = cobweb_codec::write(&decoded.file, flavour) else { continue };
        let again = cobweb_codec::read(&first.bytes).expect("written output must read back");
        let second = cobweb_codec::write(&again.file, flavour).expect("a read-back model must be writable");
        assert!(first.bytes == second.bytes, "{flavour:?}: write → read → write changed the bytes");
    }
});

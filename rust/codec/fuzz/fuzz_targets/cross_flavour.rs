//! The property the ASCII/binary toggle needs: whatever either reader accepts, each writer
//! writes unless the reader said at open time that the flavour cannot hold it (`flavour-bound`),
//! and write → read → write is a fixed point in each flavour.
#![no_main]

use cobweb_codec::{crossing, Flavour, WarningCode};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(decoded) = cobweb_codec::read(data) else { return };
    let bound = decoded.warnings.iter().any(|w| w.code == WarningCode::FlavourBound);
    for flavour in [Flavour::Binary, Flavour::Ascii] {
        let must = flavour == decoded.file.flavour || !bound;
        let first = match cobweb_codec::write(&decoded.file, flavour) {
            Ok(w) => w,
            Err(e) if !must => {
                assert!(flavour == crossing::other(decoded.file.flavour));
                let _ = e;
                continue;
            }
            Err(e) => panic!("{flavour:?}: a file read without a flavour-bound warning failed to write: {e}"),
        };
        let again = cobweb_codec::read(&first.bytes).expect("written output must read back");
        let second = cobweb_codec::write(&again.file, flavour).expect("a read-back model must be writable");
        assert!(first.bytes == second.bytes, "{flavour:?}: write → read → write changed the bytes");
    }
});

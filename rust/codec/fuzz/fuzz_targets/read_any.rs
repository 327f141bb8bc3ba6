//! The public entry point, header included: any bytes at all. The reader returns an error or a
//! file, never panics; a file it accepts writes back in its own flavour (a binary one byte for
//! byte, its text-mode damage undone if it had any), and its summary, chunk
//! details and structure checks (`validate`) are made.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = cobweb_codec::flavour_of(data);
    if let Ok(decoded) = cobweb_codec::read(data) {
        let written = cobweb_codec::write(&decoded.file, decoded.file.flavour).expect("an accepted file writes back in its own flavour");
        // A binary file goes back byte for byte: as it came, or as its text-mode damage was undone.
        if decoded.file.flavour == cobweb_codec::Flavour::Binary {
            assert!(written.bytes == decoded.repaired.as_deref().unwrap_or(data), "an accepted binary file does not write back byte-identical");
        }
        let _ = cobweb_info::info("fuzz.cob", &decoded);
        // `cobweb validate` and the viewer's problems panel.
        let _ = cobweb_codec::validate::check(&decoded.file);
        for i in 0..decoded.file.chunks.len().min(64) {
            let _ = cobweb_info::chunk_details(&decoded.file.chunks[i]);
        }
    }
});

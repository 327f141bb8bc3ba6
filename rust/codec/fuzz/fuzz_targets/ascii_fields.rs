//! The ASCII number and string readers alone (integers, floats, comma lists, counted paths,
//! quoted names, hex lines), on any text: they return a value or an error, never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    cobweb_codec::ascii::fields_fuzz(data);
});

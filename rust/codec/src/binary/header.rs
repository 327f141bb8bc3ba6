//! The 32-byte file header both flavours share: `Caligari V00.01` + `A`|`B` + `LH` + 13 spaces +
//! `\n`.

use crate::model::Flavour;
use crate::{Error, ErrorKind, Place, Warning, WarningCode};

pub const LEN: usize = 32;
const MAGIC: &[u8] = b"Caligari ";
const VERSION: &[u8] = b"V00.01";
const PADDING: &[u8] = b"             \n";

/// The header this crate writes for a flavour.
pub fn bytes(flavour: Flavour) -> [u8; LEN] {
    let mut h = [0u8; LEN];
    h[..9].copy_from_slice(MAGIC);
    h[9..15].copy_from_slice(VERSION);
    h[15] = match flavour {
        Flavour::Ascii => b'A',
        Flavour::Binary => b'B',
    };
    h[16..18].copy_from_slice(b"LH");
    h[18..].copy_from_slice(PADDING);
    h
}

fn at(offset: usize) -> Place {
    Place { offset: offset as u64, ..Place::default() }
}

/// Checks the header and says which flavour follows. Padding that differs from trueSpace's is
/// only a warning (the writer puts the standard padding back).
pub fn check(bytes: &[u8]) -> Result<(Flavour, Vec<Warning>), Error> {
    if bytes.is_empty() {
        return Err(Error::new(ErrorKind::NotCaligari, at(0), "the file is empty"));
    }
    let prefix = &bytes[..bytes.len().min(15)];
    let expected = [MAGIC, VERSION].concat();
    if prefix != &expected[..prefix.len()] || (bytes.len() >= 9 && &bytes[..9] != MAGIC) {
        if bytes.len() >= 9 && &bytes[..9] == MAGIC {
            // The file may end inside the version (`Caligari V0`): show what there is.
            let version = String::from_utf8_lossy(&bytes[9..bytes.len().min(15)]);
            let message = format!("this is a Caligari file of version {version:?}; only V00.01 is known");
            return Err(Error::unsupported(at(9), version, message));
        }
        return Err(Error::new(
            ErrorKind::NotCaligari,
            at(0),
            "not a trueSpace file: it does not start with \"Caligari V00.01\"",
        ));
    }
    if bytes.len() < LEN {
        let message = format!("the file ends after {} bytes, inside the 32-byte Caligari header", bytes.len());
        return Err(Error::truncated(at(bytes.len()), "the header", Some(LEN as u64), Some(bytes.len() as u64), message));
    }
    let flavour = match bytes[15] {
        b'A' => Flavour::Ascii,
        b'B' => Flavour::Binary,
        other => {
            let message = format!("unknown flavour {:?} in the header (expected A for ASCII or B for binary)", char::from(other));
            return Err(Error::unsupported(at(15), char::from(other), message));
        }
    };
    match &bytes[16..18] {
        b"LH" => {}
        b"HL" => {
            return Err(Error::unsupported(at(16), "HL", "big-endian (HL) trueSpace files are not supported; no known program writes them"))
        }
        other => {
            let found = String::from_utf8_lossy(other);
            return Err(Error::unsupported(at(16), found.clone(), format!("unknown byte order {found:?} in the header (expected LH)")));
        }
    }
    let mut warnings = Vec::new();
    if &bytes[18..LEN] != PADDING {
        warnings.push(Warning {
            code: WarningCode::OddHeader,
            place: at(18),
            message: "the header's padding is not 13 spaces and a newline; it is kept as it is".into(),
        });
    }
    Ok((flavour, warnings))
}

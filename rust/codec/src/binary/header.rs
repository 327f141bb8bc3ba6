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
            return Err(Error::new(
                ErrorKind::Unsupported,
                at(9),
                format!("this is a Caligari file of version {version:?}; only V00.01 is known"),
            ));
        }
        return Err(Error::new(
            ErrorKind::NotCaligari,
            at(0),
            "not a trueSpace file: it does not start with \"Caligari V00.01\"",
        ));
    }
    if bytes.len() < LEN {
        return Err(Error::new(
            ErrorKind::Truncated,
            at(bytes.len()),
            format!("the file ends after {} bytes, inside the 32-byte Caligari header", bytes.len()),
        ));
    }
    let flavour = match bytes[15] {
        b'A' => Flavour::Ascii,
        b'B' => Flavour::Binary,
        other => {
            return Err(Error::new(
                ErrorKind::Unsupported,
                at(15),
                format!("unknown flavour {:?} in the header (expected A for ASCII or B for binary)", char::from(other)),
            ))
        }
    };
    match &bytes[16..18] {
        b"LH" => {}
        b"HL" => {
            return Err(Error::new(
                ErrorKind::Unsupported,
                at(16),
                "big-endian (HL) trueSpace files are not supported; no known program writes them",
            ))
        }
        other => {
            return Err(Error::new(
                ErrorKind::Unsupported,
                at(16),
                format!("unknown byte order {:?} in the header (expected LH)", String::from_utf8_lossy(other)),
            ))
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

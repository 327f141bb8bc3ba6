//! Binary files that went through a text-mode transfer (FTP's ASCII mode, a mail gateway), which
//! turned every LF byte into CR LF. The header's own newline shows it for sure: a binary file's
//! first chunk type starts at byte 32, and a chunk type is printable, so `\r\n` at bytes 31–32
//! is that damage and nothing else. Every CR before an LF is taken out again (a CR of the
//! file's own, before its LF, was made CR CR LF, and keeps its first CR).
//!
//! The other damage (CR LF made LF) loses bytes that cannot be told back: the reader's error
//! names it (`garbage_header` in read.rs).

use crate::{Place, Warning, WarningCode};

/// The file with the damage undone and how many CRs were taken out, or `None` when the header
/// shows no such damage.
pub fn undo(bytes: &[u8]) -> Option<(Vec<u8>, usize)> {
    if bytes.get(31..33) != Some(b"\r\n") {
        return None;
    }
    let mut out = Vec::with_capacity(bytes.len());
    let mut crs = 0;
    for (i, &b) in bytes.iter().enumerate() {
        if b == b'\r' && bytes.get(i + 1) == Some(&b'\n') {
            crs += 1;
        } else {
            out.push(b);
        }
    }
    Some((out, crs))
}

pub fn warning(crs: usize) -> Warning {
    Warning {
        code: WarningCode::Crlf,
        place: Place { offset: 31, ..Place::default() },
        message: format!(
            "this binary file went through a text-mode transfer that turned every LF byte into CR LF ({crs} of them); that is undone, and offsets are those of the file as it was before"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::undo;

    #[test]
    fn every_cr_before_an_lf_is_taken_out_and_a_files_own_cr_kept() {
        let mut damaged = b"Caligari V00.01BLH             \r\n".to_vec();
        // The file's own bytes were: 0A, 0D 0A, 0D.
        damaged.extend_from_slice(b"\r\n\r\r\n\r");
        let (fixed, crs) = undo(&damaged).expect("damage seen");
        assert_eq!(&fixed[31..], b"\n\n\r\n\r");
        assert_eq!(crs, 3);
        assert_eq!(undo(b"Caligari V00.01BLH             \nBitM"), None);
    }
}

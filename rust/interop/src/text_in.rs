//! The text of an OBJ or MTL file as a forgiving reader takes it: UTF-8 when it is, else
//! Latin-1, byte for char, the way trueSpace itself stores names (many OBJ files of the
//! trueSpace era were written on Western Windows, `Würfel` as one byte 0xFC). tobj reads only
//! UTF-8 and drops the whole file over one such byte, even in a comment.
//!
//! OBJ's line continuation (a `\` ending the line) is read here too: tobj does not know it.

use std::borrow::Cow;

/// `bytes` as text, and whether it had to be read as Latin-1.
pub fn decode(bytes: &[u8]) -> (Cow<'_, str>, bool) {
    match std::str::from_utf8(bytes) {
        Ok(text) => (Cow::Borrowed(text.strip_prefix('\u{feff}').unwrap_or(text)), false),
        Err(_) => (Cow::Owned(bytes.iter().map(|&b| char::from(b)).collect()), true),
    }
}

/// The warning for a file read as Latin-1.
pub fn latin1_warning(file: &str) -> String {
    format!("{file} is not UTF-8; read as Latin-1 (names such as `Würfel` written on Western Windows)")
}

/// The logical lines of `text`, each with the 1-based number of its first physical line: a
/// line ending in `\` goes on with the next one (joined by a blank).
pub fn logical_lines(text: &str) -> impl Iterator<Item = (usize, Cow<'_, str>)> {
    let mut physical = text.lines().enumerate().peekable();
    std::iter::from_fn(move || {
        let (n, first) = physical.next()?;
        let Some(head) = first.strip_suffix('\\') else {
            return Some((n + 1, Cow::Borrowed(first)));
        };
        let mut joined = String::from(head);
        for (_, next) in physical.by_ref() {
            joined.push(' ');
            match next.strip_suffix('\\') {
                Some(more) => joined.push_str(more),
                None => {
                    joined.push_str(next);
                    break;
                }
            }
        }
        Some((n + 1, Cow::Owned(joined)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utf8_is_read_as_utf8_and_anything_else_as_latin1() {
        assert_eq!(decode("o Würfel".as_bytes()), (Cow::Borrowed("o Würfel"), false));
        assert_eq!(decode(b"o W\xfcrfel"), (Cow::Owned::<str>("o Würfel".into()), true));
        // A byte-order mark is not part of the first line's first word.
        assert_eq!(decode("\u{feff}v 0 0 0".as_bytes()).0, "v 0 0 0");
    }

    #[test]
    fn a_line_ending_in_a_backslash_goes_on_with_the_next_and_keeps_its_own_number() {
        let text = "v 0 0 0\nf 1 2 \\\r\n 3 \\\n4\nf 5 6 7\n";
        let lines: Vec<(usize, String)> = logical_lines(text).map(|(n, l)| (n, l.into_owned())).collect();
        assert_eq!(lines, [(1, "v 0 0 0".to_string()), (2, "f 1 2   3  4".to_string()), (5, "f 5 6 7".to_string())]);
    }
}

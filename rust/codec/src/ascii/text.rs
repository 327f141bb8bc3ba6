//! Text fields that run to the end of a line (names, channel names, shader names) and the
//! lossless quoted form used when trueSpace's plain form would not read back the same.
//!
//! Plain: the bytes as they are (`Name Sphere,1`). Quoted: `"..."` with `\\`, `\"`, `\n`, `\r`,
//! `\t` and `\xNN` escapes, used only when the plain form is ambiguous (a leading quote or blank,
//! a line break inside, a trailing CR).

/// Whether `text`, written plainly to the end of a line, would read back differently.
pub fn needs_quotes(text: &[u8]) -> bool {
    match (text.first(), text.last()) {
        (None, _) => false,
        (Some(b'"' | b' ' | b'\t'), _) => true,
        (_, Some(b'\r')) => true,
        _ => text.contains(&b'\n'),
    }
}

pub fn push_quoted(out: &mut Vec<u8>, text: &[u8]) {
    out.push(b'"');
    for &c in text {
        match c {
            b'\\' => out.extend_from_slice(b"\\\\"),
            b'"' => out.extend_from_slice(b"\\\""),
            b'\n' => out.extend_from_slice(b"\\n"),
            b'\r' => out.extend_from_slice(b"\\r"),
            b'\t' => out.extend_from_slice(b"\\t"),
            0..=0x1f | 0x7f => out.extend_from_slice(format!("\\x{c:02x}").as_bytes()),
            _ => out.push(c),
        }
    }
    out.push(b'"');
}

/// Reads a quoted form at the start of `s`; returns the text and the bytes after the closing quote.
pub fn parse_quoted(s: &[u8]) -> Option<(Vec<u8>, &[u8])> {
    let mut i = 1;
    if s.first() != Some(&b'"') {
        return None;
    }
    let mut out = Vec::new();
    while i < s.len() {
        match s[i] {
            b'"' => return Some((out, &s[i + 1..])),
            b'\\' => {
                let c = *s.get(i + 1)?;
                i += 2;
                out.push(match c {
                    b'\\' => b'\\',
                    b'"' => b'"',
                    b'n' => b'\n',
                    b'r' => b'\r',
                    b't' => b'\t',
                    b'x' => {
                        let h = std::str::from_utf8(s.get(i..i + 2)?).ok()?;
                        i += 2;
                        u8::from_str_radix(h, 16).ok()?
                    }
                    _ => return None,
                });
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    None
}

/// A whole-line text field: quoted when it parses as our quoted form, else plain.
pub fn read_field(line: &[u8]) -> Vec<u8> {
    if let Some((text, rest)) = parse_quoted(line) {
        if rest.is_empty() {
            return text;
        }
    }
    line.to_vec()
}

pub fn write_field(out: &mut Vec<u8>, text: &[u8]) {
    if needs_quotes(text) || (text.first() == Some(&b'"')) {
        push_quoted(out, text);
    } else {
        out.extend_from_slice(text);
    }
}

/// Name text is a `String` in the model, one char per stored byte (Latin-1), as the binary
/// reader makes it, so that any code page survives.
pub fn text_from_bytes(b: &[u8]) -> String {
    b.iter().map(|&c| char::from(c)).collect()
}

/// The stored bytes of a name; `None` when it has a character no single byte can hold.
pub fn bytes_from_text(s: &str) -> Option<Vec<u8>> {
    s.chars().map(|c| u8::try_from(u32::from(c)).ok()).collect()
}

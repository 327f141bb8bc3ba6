//! Names for files written side by side: a taken name gets a number, `skin~2.bmp`, `skin~3.bmp`...

/// `name` with `~n` before its extension (`skin.bmp`, 2 → `skin~2.bmp`).
pub fn numbered(name: &str, n: usize) -> String {
    match name.rsplit_once('.') {
        Some((stem, ext)) => format!("{stem}~{n}.{ext}"),
        None => format!("{name}~{n}"),
    }
}

/// The first of `name`, `name~2`, `name~3`... that `free` accepts; past 10,000 the last, so that
/// a `free` that never says yes cannot make the caller try for ever.
pub fn first_free(name: &str, mut free: impl FnMut(&str) -> bool) -> String {
    if free(name) {
        return name.to_string();
    }
    (2..10_000).map(|n| numbered(name, n)).find(|c| free(c)).unwrap_or_else(|| numbered(name, 10_000))
}

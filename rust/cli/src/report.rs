//! How a run talks to its user: `error: FILE: ...` and `warning: FILE: ...` on stderr, results
//! on stdout, and what can go wrong with one file.

use std::fmt;
use std::io::Write;

use cobweb_codec::{Code, Error, Place, Warning};

/// Warnings of one code printed per file before the rest are counted on one line: a file whose
/// every chunk has a stale size has one per chunk, and 80,000 lines bury the ones that matter.
pub const WARNINGS_PER_CODE: usize = 10;

/// Why one file could not be handled. Display gives the text after `error: FILE: `.
#[derive(Debug)]
pub enum Failure {
    /// The input is not a readable trueSpace file; the codec says where.
    Read(Error),
    /// The model could not be written or converted as asked.
    Convert(Error),
    /// The model could not become glTF.
    Gltf(cobweb_gltf::Error),
    /// The operating system refused (missing file, unwritable folder...).
    Io { action: &'static str, path: String, error: std::io::Error },
    /// Anything else worth a line (an output that would overwrite its input, ...).
    Other(String),
    /// A bug in cobweb: caught so that one file cannot take the others down.
    Panic(String),
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Read(e) => write!(f, "{e}"),
            Failure::Convert(e) if is_nowhere(&e.place) => write!(f, "cannot convert: {}", e.message),
            Failure::Convert(e) => write!(f, "cannot convert: {e}"),
            Failure::Gltf(cobweb_gltf::Error::Codec(e)) => Failure::Convert(e.clone()).fmt(f),
            Failure::Gltf(e) => write!(f, "cannot convert: {e}"),
            Failure::Io { action, path, error } => write!(f, "cannot {action} {path}: {error}"),
            Failure::Other(text) => f.write_str(text),
            Failure::Panic(text) => write!(f, "internal error (a bug in cobweb, please report it): {text}"),
        }
    }
}

/// A place that points nowhere (writers report problems of the model, not of a file position).
fn is_nowhere(place: &Place) -> bool {
    place.chunk.is_none() && place.offset == 0 && place.line == 0
}

/// Prints diagnostics; errors are always shown, the rest only without `--quiet`.
#[derive(Clone, Copy, Debug)]
pub struct Reporter {
    pub quiet: bool,
    /// Every warning, not the first [`WARNINGS_PER_CODE`] of each code (`--all-warnings`).
    pub all_warnings: bool,
}

/// Writes a line to stderr. A closed or broken stderr is ignored: `eprintln!` would panic.
pub fn to_stderr(text: &str) {
    let _ = writeln!(std::io::stderr().lock(), "{text}");
}

/// Writes a line to stdout, ignoring a closed pipe (`cobweb validate ... | head -1`).
pub fn to_stdout(text: &str) {
    let _ = writeln!(std::io::stdout().lock(), "{text}");
}

impl Reporter {
    pub fn error(&self, file: &str, what: &dyn fmt::Display) {
        to_stderr(&error_line(file, what));
    }

    pub fn warnings<C: Code>(&self, file: &str, warnings: &[Warning<C>]) {
        if self.quiet || warnings.is_empty() {
            return;
        }
        to_stderr(&self.warning_lines(file, warnings).join("\n"));
    }

    /// The lines [`Reporter::warnings`] prints: in order, each code's first
    /// [`WARNINGS_PER_CODE`] (all of them with `--all-warnings`), then a count of the rest.
    pub fn warning_lines<C: Code>(&self, file: &str, warnings: &[Warning<C>]) -> Vec<String> {
        let mut seen: Vec<(&'static str, usize)> = Vec::new();
        let mut lines = Vec::new();
        for w in warnings {
            let code = w.code.as_str();
            let n = match seen.iter_mut().find(|(c, _)| *c == code) {
                Some((_, n)) => n,
                None => {
                    seen.push((code, 0));
                    &mut seen.last_mut().expect("just pushed").1
                }
            };
            *n += 1;
            if self.all_warnings || *n <= WARNINGS_PER_CODE {
                lines.push(warning_line(file, w));
            }
        }
        for (code, n) in seen {
            if !self.all_warnings && n > WARNINGS_PER_CODE {
                let more = n - WARNINGS_PER_CODE;
                lines.push(format!("warning: {file}: {more} more `{code}` warning{} not shown (--all-warnings lists every one)", if more == 1 { "" } else { "s" }));
            }
        }
        lines
    }

    /// A result line on stdout (`FILE: ok`), left out with `--quiet`.
    pub fn result(&self, text: &str) {
        if !self.quiet {
            to_stdout(text);
        }
    }

    /// A line for the user that is not a result (summaries, "ok").
    pub fn note(&self, text: &str) {
        if !self.quiet {
            to_stderr(text);
        }
    }
}

pub fn error_line(file: &str, what: &dyn fmt::Display) -> String {
    format!("error: {file}: {what}")
}

pub fn warning_line<C: Code>(file: &str, w: &Warning<C>) -> String {
    if [IMPORT, RENAMED].contains(&w.code.as_str()) {
        // An import's notes name their place in the message (`meshes[2]`, `line 12`); a
        // renamed output has none in the input.
        return format!("warning: {file}: {}", w.message);
    }
    format!("warning: {file}: {w}")
}

/// The code of an importer's notes (glTF or OBJ into trueSpace), which are plain sentences.
pub const IMPORT: &str = "import";

/// The code of a batch's note that an output got a numbered name, another input having its own.
pub const RENAMED: &str = "output-renamed";

/// An importer's notes as warnings, so that they are printed (and counted past ten) as the
/// others are.
pub fn import_warnings(notes: Vec<String>) -> Vec<Warning<&'static str>> {
    notes.into_iter().map(|message| Warning { code: IMPORT, place: Place::default(), message }).collect()
}

/// Runs `work`, turning a panic into a [`Failure::Panic`] so the caller can go on.
pub fn guarded<T>(work: impl FnOnce() -> Result<T, Failure>) -> Result<T, Failure> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(work)) {
        Ok(result) => result,
        Err(payload) => {
            let text = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "panic".to_string());
            Err(Failure::Panic(text))
        }
    }
}

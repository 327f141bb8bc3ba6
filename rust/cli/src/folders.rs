//! What a folder given on the command line holds: its trueSpace files, found recursively.

use std::path::{Path, PathBuf};

use crate::report::{Failure, Reporter};

/// What is said of a folder given on the command line that holds no trueSpace file.
pub const NONE_FOUND: &str = "no .cob or .scn files in this folder";

fn is_caligari_name(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .map(|e| e.eq_ignore_ascii_case("cob") || e.eq_ignore_ascii_case("scn"))
        .unwrap_or(false)
}

/// Every .cob/.scn below `dir` (symlinked folders are not followed, so no loops), sorted, but
/// none in `skip`, the output folder (by its real path): a batch run again into a folder inside
/// its input would take the last run's outputs for inputs.
pub fn caligari_files(dir: &Path, skip: Option<&Path>, found: &mut Vec<PathBuf>, failures: &mut Vec<(String, Failure)>) {
    if skip.is_some_and(|skip| std::fs::canonicalize(dir).is_ok_and(|d| d == skip)) {
        return;
    }
    let entries = match std::fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(error) => {
            let name = dir.display().to_string();
            failures.push((name.clone(), Failure::Io { action: "list", path: name, error }));
            return;
        }
    };
    let mut paths: Vec<(PathBuf, bool)> = entries
        .filter_map(|e| e.ok())
        .map(|e| (e.path(), e.file_type().map(|t| t.is_dir()).unwrap_or(false)))
        .collect();
    paths.sort();
    for (path, is_dir) in paths {
        if is_dir {
            caligari_files(&path, skip, found, failures);
        } else if is_caligari_name(&path) && path.is_file() {
            found.push(path);
        }
    }
}

/// `paths` with each folder replaced by the trueSpace files below it (`info` and `validate`
/// take folders as `convert --out-dir` does); a folder that cannot be listed or holds none is
/// said as an error, and the second value is then false.
pub fn expand(paths: &[String], reporter: Reporter) -> (Vec<String>, bool) {
    let mut out = Vec::new();
    let mut failures = Vec::new();
    for path in paths {
        let dir = Path::new(path);
        if path == crate::files::STDIO || !dir.is_dir() {
            out.push(path.clone());
            continue;
        }
        let mut found = Vec::new();
        caligari_files(dir, None, &mut found, &mut failures);
        if found.is_empty() {
            failures.push((path.clone(), Failure::Other(NONE_FOUND.into())));
        }
        out.extend(found.iter().map(|f| f.display().to_string()));
    }
    for (name, failure) in &failures {
        reporter.error(name, failure);
    }
    (out, failures.is_empty())
}

//! `cobweb validate`: reads each file and prints the damage the reader met (a file cut short, a
//! damaged chunk header) and the codec's structure checks
//! ([`cobweb_codec::validate`]), each with its place.

use crate::files::{display_name, read_input};
use crate::report::{guarded, Failure, Reporter};
use cobweb_codec::WarningCode;

/// Warnings that make a file invalid: what it holds was not all there to read. (A missing END
/// is one of the structure checks.)
const DAMAGE: [WarningCode; 4] = [WarningCode::Truncated, WarningCode::DamagedHeader, WarningCode::ImpossibleCount, WarningCode::DamagedFaces];

/// Runs `validate` over every file; true when all are valid.
pub fn run(files: &[String], reporter: Reporter) -> bool {
    let mut all_good = true;
    for path in files {
        let name = display_name(path);
        let result = guarded(|| {
            let bytes = read_input(path)?;
            let decoded = cobweb_codec::read(&bytes[..]).map_err(Failure::Read)?;
            drop(bytes);
            let problems = cobweb_codec::validate::check(&decoded.file);
            Ok((decoded, problems))
        });
        match result {
            Ok((decoded, problems)) => {
                // A file cut short or damaged opens for viewing, but it is not a valid file.
                let (damage, warnings): (Vec<_>, Vec<_>) = decoded.warnings.iter().cloned().partition(|w| DAMAGE.contains(&w.code));
                reporter.warnings(&name, &warnings);
                for w in &damage {
                    reporter.error(&name, w);
                }
                for problem in &problems {
                    reporter.error(&name, problem);
                }
                if problems.is_empty() && damage.is_empty() {
                    reporter.result(&format!("{name}: ok ({} chunks)", decoded.file.chunks.len()));
                } else {
                    all_good = false;
                }
            }
            Err(failure) => {
                reporter.error(&name, &failure);
                all_good = false;
            }
        }
    }
    all_good
}

//! `cobweb convert --to T --out-dir DIR INPUT...`: many files, in parallel, one failure never
//! stopping the others.

use std::collections::{HashMap, HashSet};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::convert::{convert_bytes, same_file, stem_of, write_beside, Format};
use crate::files::{read_file, texture_dir, write_file};
use crate::report::{error_line, guarded, to_stderr, Failure, Reporter};

/// One file to convert and where its result goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Job {
    pub input: PathBuf,
    pub output: PathBuf,
    /// Why `output` is not the name the input would get (another input has that one).
    pub renamed: Option<String>,
}

/// The output name for `input`, found under `root` (a folder given on the command line) or
/// given directly (`root` None): the relative path is kept, the extension follows the format.
pub fn output_path(out_dir: &Path, root: Option<&Path>, input: &Path, format: Format) -> PathBuf {
    let relative = root
        .and_then(|r| input.strip_prefix(r).ok())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| input.file_name().map(PathBuf::from).unwrap_or_else(|| PathBuf::from("output")));
    let mut out = out_dir.join(relative);
    match format {
        Format::Glb => {
            out.set_extension("glb");
        }
        Format::Gltf => {
            out.set_extension("gltf");
        }
        Format::Obj => {
            out.set_extension("obj");
        }
        Format::Stl => {
            out.set_extension("stl");
        }
        Format::Caligari(_) => {
            if out.extension().is_none() || crate::convert::import_source(&input.to_string_lossy()).is_some() {
                out.set_extension("cob");
            }
        }
    }
    out
}

/// Turns the command line's inputs into jobs; inputs that cannot be used become failures.
pub fn plan(inputs: &[String], out_dir: &Path, format: Format) -> (Vec<Job>, Vec<(String, Failure)>) {
    let mut failures = Vec::new();
    let mut found: Vec<(Option<PathBuf>, PathBuf)> = Vec::new();
    let skip = std::fs::canonicalize(out_dir).ok();
    for input in inputs {
        let path = PathBuf::from(input);
        if path.is_dir() {
            let mut files = Vec::new();
            crate::folders::caligari_files(&path, skip.as_deref(), &mut files, &mut failures);
            if files.is_empty() {
                failures.push((input.clone(), Failure::Other(crate::folders::NONE_FOUND.into())));
            }
            found.extend(files.into_iter().map(|f| (Some(path.clone()), f)));
        } else if path.exists() {
            found.push((None, path));
        } else {
            let error = std::io::Error::from(std::io::ErrorKind::NotFound);
            failures.push((input.clone(), Failure::Io { action: "read", path: input.clone(), error }));
        }
    }
    // Every input by its real path: no output is written over one (a batch into the folder it
    // reads would otherwise replace one input with another's conversion).
    let sources: HashSet<PathBuf> = found.iter().filter_map(|(_, f)| std::fs::canonicalize(f).ok()).collect();
    let is_source = |p: &Path| std::fs::canonicalize(p).is_ok_and(|c| sources.contains(&c));
    // By lower-cased path: `Chair.glb` and `chair.glb` are one file on Windows and macOS, where
    // the folder may go next.
    let mut claimed: HashMap<String, PathBuf> = HashMap::new();
    let key = |p: &Path| p.to_string_lossy().to_lowercase();
    let mut jobs = Vec::new();
    for (root, file) in found {
        let wanted = output_path(out_dir, root.as_deref(), &file, format);
        if same_file(&file, &wanted) {
            failures.push((file.display().to_string(), Failure::Other(format!("the output {} is the input itself", wanted.display()))));
            continue;
        }
        let holder = claimed.get(&key(&wanted)).cloned();
        // The same file given twice (itself and its folder, say) is converted once.
        if holder.as_ref().is_some_and(|other| same_file(other, &file)) {
            continue;
        }
        // Two inputs of one relative path (two folders' `chair.cob`), or an output that is
        // another input: numbered, as a texture beside another is, rather than failed or
        // written over.
        let (output, renamed) = if holder.is_none() && !is_source(&wanted) {
            (wanted, None)
        } else {
            let leaf = wanted.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            let free = |c: &str| {
                let candidate = wanted.with_file_name(c);
                !claimed.contains_key(&key(&candidate)) && !is_source(&candidate)
            };
            let chosen = wanted.with_file_name(cobweb_interop::file_names::first_free(&leaf, free));
            let why = match holder {
                Some(other) => format!("{} is {}'s", wanted.display(), other.display()),
                None => format!("{} is an input of this batch", wanted.display()),
            };
            let note = format!("written as {}: {why}", chosen.display());
            (chosen, Some(note))
        };
        claimed.insert(key(&output), file.clone());
        jobs.push(Job { input: file, output, renamed });
    }
    (jobs, failures)
}

fn convert_job(job: &Job, format: Format) -> Result<Vec<cobweb_codec::Warning<&'static str>>, Failure> {
    let mut warnings = job.renamed.iter().map(|message| cobweb_codec::Warning { code: crate::report::RENAMED, place: Default::default(), message: message.clone() }).collect::<Vec<_>>();
    warnings.extend(convert_file(job, format)?);
    Ok(warnings)
}

fn convert_file(job: &Job, format: Format) -> Result<Vec<cobweb_codec::Warning<&'static str>>, Failure> {
    let bytes = read_file(&job.input)?;
    if let Some(source) = crate::convert::import_source(&job.input.to_string_lossy()) {
        let (out, warnings) = crate::convert::import_bytes(&bytes, &job.input, source, format, &stem_of(&job.output), &job.output)?;
        write_file(&job.output, &out.main)?;
        write_beside(&job.output, &out.beside)?;
        return Ok(crate::report::import_warnings(warnings));
    }
    let textures = texture_dir(&job.input.to_string_lossy());
    let (out, warnings) = convert_bytes(bytes, format, textures.as_deref(), &stem_of(&job.output), &job.output)?;
    write_file(&job.output, &out.main)?;
    write_beside(&job.output, &out.beside)?;
    Ok(warnings)
}

/// Runs the batch; true when every input converted.
pub fn run(inputs: &[String], out_dir: &Path, format: Format, reporter: Reporter) -> bool {
    let (jobs, mut failures) = plan(inputs, out_dir, format);
    for (name, failure) in &failures {
        reporter.error(name, failure);
    }
    let bar = if !reporter.quiet && std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(jobs.len() as u64);
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed_precise} {wide_msg}") {
            bar.set_style(style);
        }
        bar
    } else {
        ProgressBar::hidden()
    };
    let failed = Mutex::new(Vec::new());
    jobs.par_iter().for_each(|job| {
        let name = job.input.display().to_string();
        let result = guarded(|| convert_job(job, format));
        bar.set_message(name.clone());
        match result {
            Ok(warnings) => {
                if !reporter.quiet && !warnings.is_empty() {
                    let lines = reporter.warning_lines(&name, &warnings);
                    bar.suspend(|| to_stderr(&lines.join("\n")));
                }
            }
            Err(failure) => {
                bar.suspend(|| to_stderr(&error_line(&name, &failure)));
                if let Ok(mut failed) = failed.lock() {
                    failed.push((name, failure));
                }
            }
        }
        bar.inc(1);
    });
    bar.finish_and_clear();
    let mut job_failures = failed.into_inner().unwrap_or_default();
    job_failures.sort_by(|a, b| a.0.cmp(&b.0));
    let converted = jobs.len() - job_failures.len();
    // Inputs refused before converting (unreadable, the output its own input) count too.
    let inputs = jobs.len() + failures.len();
    failures.extend(job_failures);
    let mut summary = format!("converted {converted} of {inputs} files into {}", out_dir.display());
    if failures.is_empty() {
        reporter.note(&summary);
        return true;
    }
    summary.push_str(&format!("; {} failed:", failures.len()));
    for (name, _) in &failures {
        summary.push_str("\n  ");
        summary.push_str(name);
    }
    // Even a quiet batch owes its user the list of what failed.
    to_stderr(&summary);
    false
}

//! Shared by the integration tests: the corpus, and assimp 5.2.5 (apt `assimp-utils`) as the
//! outside reader of what we write. A missing assimp fails the test: it is part of the set-up.
#![allow(dead_code)]

use std::path::Path;
use std::process::Command;

/// `corpus/assimp`, the files trueSpace wrote (`CORPUS`: the damaged history/ copies are not
/// among them), and a corpus file read by the codec.
#[allow(unused_imports)]
pub use cobweb_testkit::{assimp as corpus, read_assimp as read, TRUESPACE as CORPUS};

/// What `assimp info` found: one (vertices, faces, primitive types) per mesh.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AssimpMesh {
    pub vertices: usize,
    pub faces: usize,
    pub types: String,
}

fn assimp_command() -> Command {
    let found = Command::new("assimp").arg("version").output();
    assert!(
        found.as_ref().map(|o| o.status.success()).unwrap_or(false),
        "assimp is not installed: run the set-up (node scripts/setup.mjs, or apt-get install -y --no-install-recommends assimp-utils)"
    );
    Command::new("assimp")
}

/// `assimp info FILE` (with its default post-processing: triangulation, joined vertices), the
/// per-mesh table parsed. Panics with assimp's output when it cannot read the file.
pub fn assimp_info(path: &Path) -> Vec<AssimpMesh> {
    assimp_info_with(path, &[])
}

/// `assimp info -r FILE`: no post-processing, the meshes as its importer made them.
pub fn assimp_info_raw(path: &Path) -> Vec<AssimpMesh> {
    assimp_info_with(path, &["-r"])
}

fn assimp_info_with(path: &Path, flags: &[&str]) -> Vec<AssimpMesh> {
    let out = assimp_command().arg("info").arg(path).args(flags).output().expect("assimp runs");
    let text = String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && text.contains("Importing file ...                   OK"), "assimp could not read {}:\n{text}", path.display());
    let table = text.split("Meshes:  (name)").nth(1).unwrap_or_else(|| panic!("no mesh table from assimp for {}:\n{text}", path.display()));
    let mut meshes = Vec::new();
    for line in table.lines().skip(1) {
        let Some(open) = line.find('[') else { break };
        let Some(close) = line.find(']') else { break };
        let inner = &line[open + 1..close];
        let (numbers, types) = inner.split_once('|').unwrap_or((inner, ""));
        let n: Vec<usize> = numbers.split('/').map(|s| s.trim().parse().expect("a count")).collect();
        meshes.push(AssimpMesh { vertices: n[0], faces: n[2], types: types.trim().to_string() });
    }
    meshes
}

/// `assimp export INPUT OUTPUT`: what assimp made of a file, written in a format of its own
/// choosing by extension. Panics with assimp's output when it fails.
pub fn assimp_export(input: &Path, output: &Path) {
    let out = assimp_command().arg("export").arg(input).arg(output).output().expect("assimp runs");
    assert!(out.status.success(), "assimp could not export {}:\n{}{}", input.display(), String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
}

pub fn temp_dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

pub fn write_all(dir: &Path, files: &[cobweb_interop::OutFile]) {
    for f in files {
        std::fs::write(dir.join(&f.name), &f.bytes).unwrap_or_else(|e| panic!("{}: {e}", f.name));
    }
}

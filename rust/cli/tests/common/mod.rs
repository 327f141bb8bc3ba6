//! Shared by the integration tests: the corpus, and running the built `cobweb` binary.
#![allow(dead_code)]

use std::io::Write;
use std::process::{Command, Stdio};

/// `corpus/assimp`, and its file lists (the binary files and their ASCII twins, the damaged one).
#[allow(unused_imports)]
pub use cobweb_testkit::{assimp as corpus, ASCII as ASCII_FILES, BINARY as BINARY_FILES, BROKEN};

/// The path of a file of `corpus/assimp`, as the CLI takes it.
pub fn corpus_file(name: &str) -> String {
    corpus().join(name).display().to_string()
}

pub struct Run {
    pub code: i32,
    pub stdout: Vec<u8>,
    pub stderr: String,
}

impl Run {
    pub fn stdout_text(&self) -> String {
        String::from_utf8_lossy(&self.stdout).into_owned()
    }
}

pub fn cobweb(args: &[&str]) -> Run {
    cobweb_with_stdin(args, None)
}

pub fn cobweb_with_stdin(args: &[&str], stdin: Option<&[u8]>) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cobweb"))
        .args(args)
        .stdin(if stdin.is_some() { Stdio::piped() } else { Stdio::null() })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("cobweb runs");
    if let Some(bytes) = stdin {
        let mut pipe = child.stdin.take().expect("stdin");
        let bytes = bytes.to_vec();
        // Written from a thread so a child that writes before reading cannot deadlock us.
        std::thread::spawn(move || {
            let _ = pipe.write_all(&bytes);
        });
    }
    let out = child.wait_with_output().expect("cobweb finishes");
    let run = Run {
        code: out.status.code().unwrap_or(-1),
        stdout: out.stdout,
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    };
    assert_ne!(run.code, 101, "cobweb panicked on {args:?}: {}", run.stderr);
    assert!(!run.stderr.contains("panicked"), "cobweb panicked on {args:?}: {}", run.stderr);
    run
}


/// Checks a GLB container: magic, version 2, the total length, and returns its JSON chunk.
pub fn glb_json(bytes: &[u8]) -> serde_json::Value {
    assert!(bytes.len() >= 20, "a GLB has a 12-byte header and a chunk");
    assert_eq!(&bytes[0..4], b"glTF");
    let word = |at: usize| u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]) as usize;
    assert_eq!(word(4), 2, "GLB version");
    assert_eq!(word(8), bytes.len(), "GLB length field");
    let json_len = word(12);
    assert_eq!(&bytes[16..20], b"JSON");
    serde_json::from_slice(&bytes[20..20 + json_len]).expect("the GLB JSON chunk parses")
}

//! Usage errors exit 2; `--help` works for every command.

use crate::common;

use common::*;

#[test]
fn usage_errors_exit_2() {
    let dwarf = corpus_file("dwarf.cob");
    let cases: Vec<Vec<&str>> = vec![
        vec![],
        vec!["frobnicate"],
        vec!["info"],
        vec!["validate"],
        vec!["convert"],
        vec!["convert", &dwarf],
        vec!["convert", &dwarf, "a.glb", "b.glb"],
        vec!["convert", &dwarf, "-"],
        vec!["convert", &dwarf, "out.png"],
        vec!["convert", "--to", "png", &dwarf, "out.glb"],
        vec!["convert", "--out-dir", "/tmp/cobweb-never", &dwarf],
        vec!["convert", "--to", "glb", "--out-dir", "/tmp/cobweb-never", "-"],
        // Standard input has no folder to write beside.
        vec!["convert", "--to", "glb", "-"],
        vec!["convert", "--flavour", "utf8", &dwarf, "out.cob"],
        vec!["info", "--bogus", &dwarf],
    ];
    for args in cases {
        let run = cobweb(&args);
        assert_eq!(run.code, 2, "{args:?}: {}", run.stderr);
        assert!(!run.stderr.is_empty(), "{args:?} explains itself");
    }
    assert!(!std::path::Path::new("/tmp/cobweb-never").exists());
}

#[test]
fn every_command_has_help() {
    for command in ["info", "convert", "validate"] {
        let run = cobweb(&[command, "--help"]);
        assert_eq!(run.code, 0, "{command}: {}", run.stderr);
        assert!(run.stdout_text().contains(&format!("Usage: cobweb {command}")), "{}", run.stdout_text());
    }
    let run = cobweb(&["--help"]);
    assert_eq!(run.code, 0);
    for command in ["info", "convert", "validate"] {
        assert!(run.stdout_text().contains(command));
    }
    assert!(!run.stdout_text().contains("synth-sphere"), "the benchmark's helper stays hidden");
}

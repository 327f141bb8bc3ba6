//! The glue writer as `npm run build` calls it. Being an integration test also makes
//! `cargo test --no-run` build the binary itself, in the same run as the tests and their shared
//! dependencies: `npm test` takes it from there instead of a second cargo run, which waited on
//! the first's lock of target/debug (50 s of a cold run's critical path).

use std::process::Command;

fn glue(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cobweb-bindgen")).args(args).output().expect("the glue writer runs")
}

#[test]
fn without_its_two_arguments_it_says_how_to_call_it() {
    let out = glue(&["only-one.wasm"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("usage: cobweb-bindgen <input.wasm> <out-dir>"));
}

#[test]
fn an_input_that_is_not_there_fails_naming_it() {
    let dir = std::env::temp_dir().join(format!("cobweb-bindgen-test-{}", std::process::id()));
    let out = glue(&["no-such-file.wasm", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such-file.wasm"), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(!dir.join("cobweb_wasm.js").exists());
}

//! `cobweb-bindgen <input.wasm> <out-dir>`: what `wasm-bindgen --target web --out-dir <out-dir>
//! <input.wasm>` does, with the same library the CLI wraps.
//!
//! Why not the CLI: `cargo install wasm-bindgen-cli` compiles 150 crates for the test runner's web
//! server, TLS and argument parsing (2m11-2m49 of a cold set-up on two cores), while this shares the
//! workspace's lock file, its pinned version and most of its compiled dependencies.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [input, out_dir] = args.as_slice() else {
        eprintln!("usage: cobweb-bindgen <input.wasm> <out-dir>");
        return ExitCode::from(2);
    };
    let mut bindgen = wasm_bindgen_cli_support::Bindgen::new();
    // The CLI's defaults for `--target web`: TypeScript declarations on, the default module path
    // kept (the glue finds its .wasm beside itself), names demangled.
    let result = bindgen.web(true).and_then(|b| {
        b.input_path(input).typescript(true).omit_default_module_path(false).demangle(true).generate(out_dir)
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cobweb-bindgen: {input}: {e:#}");
            ExitCode::FAILURE
        }
    }
}

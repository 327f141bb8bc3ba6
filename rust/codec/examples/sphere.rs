//! Writes the benchmark sphere to a file, or parses a file once (to measure peak memory with
//! `/usr/bin/time -v`):
//!
//! ```text
//! cargo run --release -p cobweb-codec --example sphere -- write /tmp/sphere.cob binary 700
//! /usr/bin/time -v target/release/examples/sphere parse /tmp/sphere.cob
//! ```

/// glibc's allocator tuned as the cobweb CLI tunes it (cli/src/alloc.rs): big freed buffers stay
/// in the heap for the next parse instead of being unmapped and faulted in afresh.
fn tune_allocator() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes allocator parameters; both values are in range.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 512 << 20);
    }
}

fn main() {
    tune_allocator();
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["write", path, flavour, ..] => {
            let n = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(700);
            let flavour = if flavour == "ascii" { cobweb_codec::Flavour::Ascii } else { cobweb_codec::Flavour::Binary };
            let written = match cobweb_codec::write(&cobweb_scenes::synth::uv_sphere(n, n), flavour) {
                Ok(w) => w,
                Err(e) => return eprintln!("error: {e}"),
            };
            if let Err(e) = std::fs::write(path, &written.bytes) {
                eprintln!("error: {path}: {e}");
            }
            println!("{path}: {} bytes", written.bytes.len());
        }
        ["parse", path, ..] => {
            let repeat: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
            let bytes = match std::fs::read(path) {
                Ok(b) => b,
                Err(e) => return eprintln!("error: {path}: {e}"),
            };
            for _ in 1..repeat {
                let _ = std::hint::black_box(cobweb_codec::read(&bytes));
            }
            let t = std::time::Instant::now();
            match cobweb_codec::read(&bytes) {
                Ok(d) => {
                    let s = t.elapsed().as_secs_f64();
                    println!("{path}: {} chunks, {:.1} MB in {:.1} ms = {:.0} MB/s", d.file.chunks.len(), bytes.len() as f64 / 1e6, s * 1e3, bytes.len() as f64 / 1e6 / s);
                }
                Err(e) => eprintln!("error: {path}: {e}"),
            }
        }
        _ => eprintln!("usage: sphere write PATH ascii|binary [N] | sphere parse PATH [REPEAT]"),
    }
}

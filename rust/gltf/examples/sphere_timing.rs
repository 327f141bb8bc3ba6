//! Times the benchmark's conversion natively: the generated 700 × 700 UV sphere → GLB.
//! `cargo run --release -p cobweb-gltf --example sphere_timing [segments rings]`

use std::time::Instant;

/// CPU time of this thread in seconds (Linux), so a busy shared machine does not skew it.
fn cpu() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    Some(s.split_whitespace().next()?.parse::<f64>().ok()? / 1e9)
}

fn main() {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<u32>().unwrap_or(700));
    let (segments, rings) = (args.next().unwrap_or(700), args.next().unwrap_or(700));
    let file = cobweb_scenes::synth::uv_sphere(segments, rings);
    let binary = cobweb_codec::write(&file, cobweb_codec::Flavour::Binary).expect("write binary").bytes;
    let ascii = cobweb_codec::write(&file, cobweb_codec::Flavour::Ascii).expect("write ASCII").bytes;
    if let Ok(path) = std::env::var("COBWEB_SAVE_GLB") {
        let glb = cobweb_gltf::to_glb(&file, &cobweb_gltf::NoTextures).expect("convert");
        std::fs::write(&path, &glb.bytes).expect("write");
    }
    for (label, bytes) in [("binary", &binary), ("ascii", &ascii)] {
        let mut best = f64::MAX;
        let mut best_convert = f64::MAX;
        let mut best_cpu = f64::MAX;
        let mut size = 0;
        for _ in 0..5 {
            let t0 = Instant::now();
            let decoded = cobweb_codec::read(bytes).expect("read");
            let t1 = Instant::now();
            let c1 = cpu();
            let glb = cobweb_gltf::to_glb(&decoded.file, &cobweb_gltf::NoTextures).expect("convert");
            let c2 = cpu();
            let t2 = Instant::now();
            size = glb.bytes.len();
            best = best.min((t2 - t0).as_secs_f64());
            best_convert = best_convert.min((t2 - t1).as_secs_f64());
            if let (Some(a), Some(b)) = (c1, c2) {
                best_cpu = best_cpu.min(b - a);
            }
        }
        println!(
            "{label}: input {:.1} MB, read+convert {:.1} ms, convert {:.1} ms (CPU {:.1} ms), GLB {:.2} MB",
            bytes.len() as f64 / 1e6,
            best * 1e3,
            best_convert * 1e3,
            best_cpu * 1e3,
            size as f64 / 1e6
        );
    }
}

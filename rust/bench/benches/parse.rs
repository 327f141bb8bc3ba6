//! Parse throughput on the 700 x 700 UV sphere the codec generates (trueSpace 6 style: PolH
//! V0.08 + Mat1 V0.08), in both flavours. Run: `cargo bench -p cobweb-bench --bench parse`.
//! `COBWEB_BENCH_SIZE=200` makes a smaller sphere for a quick look.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;
use std::time::Duration;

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

fn sphere_size() -> u32 {
    std::env::var("COBWEB_BENCH_SIZE").ok().and_then(|s| s.parse().ok()).unwrap_or(700)
}

fn parse(c: &mut Criterion) {
    tune_allocator();
    let n = sphere_size();
    let model = cobweb_scenes::synth::uv_sphere(n, n);
    let mut group = c.benchmark_group(format!("parse sphere {n}x{n}"));
    group.sample_size(20).measurement_time(Duration::from_secs(8)).warm_up_time(Duration::from_secs(2));
    for flavour in [cobweb_codec::Flavour::Binary, cobweb_codec::Flavour::Ascii] {
        let bytes = match cobweb_codec::write(&model, flavour) {
            Ok(w) => w.bytes,
            Err(e) => {
                eprintln!("skipping {flavour:?}: the writer failed: {e}");
                continue;
            }
        };
        eprintln!("{flavour:?}: {:.1} MB", bytes.len() as f64 / 1e6);
        group.throughput(Throughput::Bytes(bytes.len() as u64));
        group.bench_function(format!("{flavour:?}").to_lowercase(), |b| {
            b.iter(|| cobweb_codec::read(black_box(&bytes)).map(|d| d.file.chunks.len()))
        });
    }
    group.finish();

    let mut group = c.benchmark_group(format!("write sphere {n}x{n}"));
    group.sample_size(20).measurement_time(Duration::from_secs(8)).warm_up_time(Duration::from_secs(2));
    for flavour in [cobweb_codec::Flavour::Binary, cobweb_codec::Flavour::Ascii] {
        let Ok(w) = cobweb_codec::write(&model, flavour) else { continue };
        group.throughput(Throughput::Bytes(w.bytes.len() as u64));
        group.bench_function(format!("{flavour:?}").to_lowercase(), |b| {
            b.iter(|| cobweb_codec::write(black_box(&model), flavour).map(|w| w.bytes.len()))
        });
    }
    group.finish();
}

criterion_group!(benches, parse);
criterion_main!(benches);

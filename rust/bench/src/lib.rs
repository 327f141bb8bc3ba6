//! Nothing here: the crate exists for `benches/parse.rs` (run `cargo bench -p cobweb-bench`).

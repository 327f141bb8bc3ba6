//! `read_with_progress` reports a rising byte count that ends at the file's length, and keeps
//! reporting inside one big mesh (the viewer's bar would otherwise stand still through the
//! benchmark sphere, which is a single PolH).

use cobweb_codec::{read, read_with_progress, write, Flavour};
use cobweb_scenes::synth;

fn reports(bytes: &[u8]) -> Vec<(u64, u64)> {
    let mut seen = Vec::new();
    read_with_progress(bytes, &mut |done, total| seen.push((done, total))).expect("the sphere reads");
    seen
}

fn sphere(flavour: Flavour) -> Vec<u8> {
    // 300 x 300 = 90 000 faces: a few reports' worth of faces inside the one PolH.
    write(&synth::uv_sphere(300, 300), flavour).unwrap().bytes
}

fn assert_rises_to_the_end(seen: &[(u64, u64)], len: usize) {
    assert!(seen.iter().all(|&(_, total)| total == len as u64), "total is the file length");
    assert!(seen.windows(2).all(|w| w[0].0 <= w[1].0), "done never goes back: {seen:?}");
    assert_eq!(seen.last().map(|r| r.0), Some(len as u64), "the last report is the whole file");
}

#[test]
fn ascii_progress_moves_inside_a_single_big_mesh() {
    let bytes = sphere(Flavour::Ascii);
    let seen = reports(&bytes);
    assert_rises_to_the_end(&seen, bytes.len());
    // Reports strictly between the start and the end of the PolH chunk (it spans nearly the
    // whole file): without inner reports there would be none.
    let inner = seen.iter().filter(|&&(done, _)| done > 1000 && done < bytes.len() as u64 - 1000).count();
    assert!(inner >= 2, "reports inside the PolH: {seen:?}");
}

#[test]
fn binary_progress_rises_to_the_end() {
    let bytes = sphere(Flavour::Binary);
    let seen = reports(&bytes);
    assert_rises_to_the_end(&seen, bytes.len());
}

#[test]
fn reading_with_progress_gives_the_same_model_as_reading_without() {
    let bytes = sphere(Flavour::Ascii);
    let plain = read(&bytes).unwrap();
    let ticked = read_with_progress(&bytes, &mut |_, _| {}).unwrap();
    assert_eq!(plain.file, ticked.file);
}

//! Long loops cut into calls of their own, for WebAssembly engines that compile in tiers.
//!
//! A browser (V8, SpiderMonkey) runs a WebAssembly function first as quickly made baseline code
//! and compiles it again, optimised, once it has run a while; but only calls that start after
//! that run the optimised code. A loop over a whole mesh inside one call therefore stays in
//! baseline code to its end, however long it runs. Cut into calls of a few thousand items, the
//! same loop runs optimised from its first few milliseconds on. Native code has one tier, so
//! there the batches are inlined and the loop is what it was.

use std::ops::Range;

/// Items per call: big enough that a call costs nothing beside it, small enough that the engine
/// sees the function get hot and switches within a few milliseconds.
pub const BATCH: usize = 4096;

/// Runs `body` over `range` in consecutive slices of [`BATCH`] items, in order.
#[inline]
pub fn in_batches(range: Range<usize>, mut body: impl FnMut(Range<usize>)) {
    let Ok(()) = try_in_batches::<std::convert::Infallible>(range, |batch| {
        body(batch);
        Ok(())
    });
}

/// [`in_batches`] for a body that can fail: stops at the first error and returns it.
#[inline]
pub fn try_in_batches<E>(range: Range<usize>, mut body: impl FnMut(Range<usize>) -> Result<(), E>) -> Result<(), E> {
    let mut at = range.start;
    while at < range.end {
        let end = range.end.min(at.saturating_add(BATCH));
        one(&mut body, at..end)?;
        at = end;
    }
    Ok(())
}

/// How many times `byte` occurs in `haystack` (bytecount's SIMD count), a slice of 256 KiB per
/// call, for the same reason: a whole file's count in one call stays in baseline code.
pub fn count_byte(haystack: &[u8], byte: u8) -> usize {
    haystack.chunks(256 << 10).map(|slice| count_slice(slice, byte)).sum()
}

#[cfg_attr(target_arch = "wasm32", inline(never))]
fn count_slice(slice: &[u8], byte: u8) -> usize {
    bytecount::count(slice, byte)
}

// The call the engine counts and replaces: not inlined into the caller in WebAssembly.
#[cfg_attr(target_arch = "wasm32", inline(never))]
#[cfg_attr(not(target_arch = "wasm32"), inline)]
fn one<T, F: FnMut(Range<usize>) -> T>(body: &mut F, range: Range<usize>) -> T {
    body(range)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_cover_the_range_once_in_order() {
        for (start, end) in [
            (0, 0),
            (0, 1),
            (3, BATCH),
            (0, BATCH + 1),
            (7, 3 * BATCH + 5),
            (5, 5),
        ] {
            let mut seen = Vec::new();
            in_batches(start..end, |r| {
                assert!(r.len() <= BATCH && !r.is_empty());
                seen.extend(r);
            });
            assert_eq!(seen, (start..end).collect::<Vec<_>>());
        }
    }

    #[test]
    fn a_failing_batch_stops_the_rest() {
        let mut calls = 0;
        let r: Result<(), usize> = try_in_batches(0..5 * BATCH, |r| {
            calls += 1;
            if r.contains(&(2 * BATCH + 7)) {
                Err(r.start)
            } else {
                Ok(())
            }
        });
        assert_eq!((r, calls), (Err(2 * BATCH), 3));
    }

    #[test]
    fn bytes_are_counted_across_slices() {
        let mut text = vec![b'a'; (256 << 10) * 3 + 17];
        for i in (0..text.len()).step_by(1000) {
            text[i] = b'\n';
        }
        text[(256 << 10) - 1] = b'\n';
        text[256 << 10] = b'\n';
        let want = text.iter().filter(|&&b| b == b'\n').count();
        assert_eq!(count_byte(&text, b'\n'), want);
        assert_eq!(count_byte(&[], b'\n'), 0);
    }

    #[test]
    fn a_range_ending_at_the_top_of_usize_ends() {
        let mut count = 0usize;
        in_batches(usize::MAX - 10..usize::MAX, |r| count += r.len());
        assert_eq!(count, 10);
    }
}

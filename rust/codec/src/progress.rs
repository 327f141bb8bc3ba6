//! Progress of a long read, for callers that draw a bar (the viewer reports it from its worker,
//! where a 67 MB file takes most of a second).

/// Passes `(bytes done, bytes total)` to the caller's function: after each chunk, and every
/// [`Ticker::EVERY`] faces inside a mesh, so the bar keeps moving through a file that is one big
/// object.
pub(crate) struct Ticker<'p> {
    report: &'p mut dyn FnMut(u64, u64),
    total: u64,
}

impl<'p> Ticker<'p> {
    /// Faces between two reports inside one mesh: rare enough to cost nothing, often enough for
    /// a few dozen steps through the benchmark sphere.
    pub const EVERY: usize = 1 << 15;

    pub fn new(report: &'p mut dyn FnMut(u64, u64), total: usize) -> Ticker<'p> {
        Ticker { report, total: total as u64 }
    }

    pub fn at(&mut self, pos: usize) {
        (self.report)((pos as u64).min(self.total), self.total);
    }
}

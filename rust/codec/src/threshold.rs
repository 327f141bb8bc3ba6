//! Sizes from which big inputs take paths of their own, and which fuzzing builds can lower.
//!
//! Some paths are only taken by big inputs: PolH lists of a megabyte or more read in pieces,
//! meshes of tens of thousands of faces worked in halves (in `cobweb-gltf`). Fuzz inputs are
//! never that big. In a fuzzing build (`cfg(fuzzing)`, which cargo-fuzz sets) such a size can
//! be lowered, so that a small input goes the way a big one goes and the two ways can be
//! checked against each other. Elsewhere a threshold is the constant it was made with.

/// A size, lowerable in fuzzing builds.
pub struct Threshold {
    usual: usize,
    #[cfg(fuzzing)]
    lowered: std::sync::atomic::AtomicUsize,
}

impl Threshold {
    pub const fn new(usual: usize) -> Threshold {
        Threshold {
            usual,
            #[cfg(fuzzing)]
            lowered: std::sync::atomic::AtomicUsize::new(0),
        }
    }

    /// The size: the usual one, unless a fuzzing build lowered it.
    #[inline]
    pub fn get(&self) -> usize {
        #[cfg(fuzzing)]
        match self.lowered.load(std::sync::atomic::Ordering::Relaxed) {
            0 => {}
            lowered => return lowered,
        }
        self.usual
    }

    /// Fuzzing builds only: the size becomes `to`; 0 restores the usual one.
    #[cfg(fuzzing)]
    pub fn lower(&self, to: usize) {
        self.lowered.store(to, std::sync::atomic::Ordering::Relaxed);
    }
}

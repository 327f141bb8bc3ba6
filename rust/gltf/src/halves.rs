//! From how many faces a mesh's steps are worked in two halves.
//!
//! Only meshes of tens of thousands of faces take those paths (the normal sums in halves; pass
//! 2 in halves on two threads, their merge and the index buffer they share), and fuzz inputs
//! are never that big. In a fuzzing build (`cfg(fuzzing)`, which cargo-fuzz sets)
//! [`work_in_halves_from`] lowers the sizes, so that a mesh of a few faces goes the way a big
//! one goes, and pass 2 in halves can be checked against pass 2 in one go on the same mesh.
//! Elsewhere the sizes are the constants they always were.

/// The steps with a size of their own.
#[derive(Clone, Copy)]
pub(crate) enum Step {
    /// Pass 1's normal sums (and the check for plain faces before it). Their halves are added,
    /// which rounds otherwise than one sum in face order: every build takes the same path.
    Normals,
    /// Pass 2, whose halves give exactly the mesh one pass gives.
    #[cfg_attr(not(feature = "parallel"), allow(dead_code))]
    PassTwo,
}

#[cfg(fuzzing)]
static LOWERED: [std::sync::atomic::AtomicUsize; 2] = [std::sync::atomic::AtomicUsize::new(0), std::sync::atomic::AtomicUsize::new(0)];

/// `faces`, the size `step` works in halves from, unless the fuzzer lowered it.
#[inline]
pub(crate) fn from(step: Step, faces: usize) -> usize {
    #[cfg(fuzzing)]
    {
        match LOWERED[step as usize].load(std::sync::atomic::Ordering::Relaxed) {
            0 => faces,
            lowered => lowered,
        }
    }
    #[cfg(not(fuzzing))]
    {
        let _ = step;
        faces
    }
}

/// Fuzzing builds only: meshes of `normals` faces or more sum their normals in halves, and of
/// `pass_two` or more make their triangles in halves (with the `parallel` feature and a second
/// thread); 0 keeps a step's usual size.
#[cfg(fuzzing)]
pub fn work_in_halves_from(normals: usize, pass_two: usize) {
    LOWERED[Step::Normals as usize].store(normals, std::sync::atomic::Ordering::Relaxed);
    LOWERED[Step::PassTwo as usize].store(pass_two, std::sync::atomic::Ordering::Relaxed);
}

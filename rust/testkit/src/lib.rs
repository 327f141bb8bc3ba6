//! Shared by the test suites of every crate, written once: where the real trueSpace files are
//! (a missing corpus fails the test, it is never skipped), a seeded RNG that gives the same
//! mutants on every machine, and builders of small models for fixtures.

pub mod corpus;
pub mod fixtures;
pub mod rng;

pub use corpus::*;
pub use fixtures::*;
pub use rng::Rng;

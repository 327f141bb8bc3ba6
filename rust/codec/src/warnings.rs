//! One warning per odd line is right for a few lines and useless for thousands: a hand-damaged
//! mesh can skip every line of its lists, and the user would get a wall of identical sentences
//! (and the viewer a list it cannot draw quickly). Past the first few warnings of one code in one
//! chunk, the rest become a single warning that says how many there were and where the last was.
use std::collections::HashMap;

use crate::error::{Place, Warning, WarningCode};

/// Warnings of one code in one chunk kept whole; the rest are counted.
pub const KEPT_ALIKE: usize = 10;

/// `warnings` with each (code, chunk) run past [`KEPT_ALIKE`] folded into one summary, placed
/// where the first folded warning was.
pub fn fold_alike(warnings: Vec<Warning>) -> Vec<Warning> {
    let mut seen: HashMap<(WarningCode, Option<(crate::model::ChunkType, u32)>), usize> = HashMap::new();
    for warning in &warnings {
        *seen.entry((warning.code, warning.place.chunk)).or_default() += 1;
    }
    if seen.values().all(|&count| count <= KEPT_ALIKE) {
        return warnings;
    }
    // The last place of each folded group, for the summary's sentence.
    let mut last: HashMap<(WarningCode, Option<(crate::model::ChunkType, u32)>), Place> = HashMap::new();
    for warning in &warnings {
        let key = (warning.code, warning.place.chunk);
        if seen[&key] > KEPT_ALIKE {
            last.insert(key, warning.place);
        }
    }
    let mut taken: HashMap<_, usize> = HashMap::new();
    let mut kept = Vec::with_capacity(warnings.len().min(seen.len() * (KEPT_ALIKE + 1)));
    for warning in warnings {
        let key = (warning.code, warning.place.chunk);
        let count = seen[&key];
        let at = taken.entry(key).or_default();
        *at += 1;
        if *at <= KEPT_ALIKE {
            kept.push(warning);
        } else if *at == KEPT_ALIKE + 1 {
            let more = count - KEPT_ALIKE;
            let end = last[&key];
            let whereabouts = if end.line > 0 { format!("line {}", end.line) } else { format!("byte {}", end.offset) };
            let message = format!("and {more} more warnings like the one before in this chunk, the last at {whereabouts}");
            kept.push(Warning::new(warning.code, warning.place, message));
        }
    }
    kept
}

//! Which chunk owns which. Ids are not unique (`OLay` reuses its object's id; `BitM`, `RSOb` and
//! `END ` use 0), so a parent id means the nearest earlier chunk with that id that can own
//! children.
// TODO: replace with cobweb_codec::tree::parents once that lands.

use std::collections::HashMap;

use cobweb_codec::{ChunkType, File};

/// Chunks that never own children, so never answer to a parent id.
fn can_own(kind: ChunkType) -> bool {
    !matches!(kind, ChunkType::OLAY | ChunkType::END | ChunkType::BITM | ChunkType::RSOB)
}

/// For each chunk, the index of its parent chunk; `None` for top-level chunks (parent 0) and for
/// orphans, which [`orphans`] lists.
pub fn parents(file: &File) -> Vec<Option<usize>> {
    let mut owners: HashMap<u32, usize> = HashMap::new();
    let mut result = Vec::with_capacity(file.chunks.len());
    for (index, chunk) in file.chunks.iter().enumerate() {
        let parent = match chunk.header.parent {
            0 => None,
            id => owners.get(&id).copied(),
        };
        result.push(parent);
        if can_own(chunk.header.kind) {
            owners.insert(chunk.header.id, index);
        }
    }
    result
}

/// Chunks whose parent id names no earlier chunk that can own them.
pub fn orphans(file: &File, parents: &[Option<usize>]) -> Vec<usize> {
    file.chunks
        .iter()
        .zip(parents)
        .enumerate()
        .filter(|(_, (chunk, parent))| chunk.header.parent != 0 && parent.is_none())
        .map(|(index, _)| index)
        .collect()
}

/// How deep each chunk is in the tree (0 for top level).
pub fn depths(parents: &[Option<usize>]) -> Vec<usize> {
    let mut depths: Vec<usize> = Vec::with_capacity(parents.len());
    for parent in parents {
        // Parents always come earlier, so their depth is known already.
        let depth = parent.and_then(|p| depths.get(p)).map_or(0, |d| d + 1);
        depths.push(depth);
    }
    depths
}

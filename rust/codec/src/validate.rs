//! What a file's structure should satisfy beyond what the readers check: that parents exist,
//! that face and UV indices are in range, that every material number a face uses has a
//! material, and that counts add up. Every problem names its chunk and place. `cobweb validate`
//! prints these; the viewer can show them.

use std::collections::{BTreeMap, HashSet};

use crate::model::{Body, ChannelKind, ChunkType, File, PolyMesh};
use crate::{tree, Place};

/// At most this many index problems are listed per chunk; the rest are counted.
const LISTED_PER_CHUNK: usize = 10;

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// The chunk's header: its offset, and its line in an ASCII file.
    pub place: Place,
    pub what: String,
}

/// `chunk PolH id 5 at byte 1234: what` (`at line 12` for ASCII).
impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some((kind, id)) = self.place.chunk {
            write!(f, "chunk {} id {} ", kind.display().trim_end(), id)?;
        }
        if self.place.line > 0 {
            write!(f, "at line {}: {}", self.place.line, self.what)
        } else {
            write!(f, "at byte {}: {}", self.place.offset, self.what)
        }
    }
}

/// Collects one chunk's problems, listing the first few and counting the rest.
struct ChunkProblems<'a> {
    place: Place,
    out: &'a mut Vec<Problem>,
    listed: usize,
    unlisted: usize,
}

impl<'a> ChunkProblems<'a> {
    fn new(file: &File, index: usize, out: &'a mut Vec<Problem>) -> ChunkProblems<'a> {
        let chunk = &file.chunks[index];
        let h = &chunk.header;
        let place = Place { chunk: Some((h.kind, h.id)), offset: chunk.span.offset, line: chunk.span.line, column: 0 };
        ChunkProblems { place, out, listed: 0, unlisted: 0 }
    }

    fn push(&mut self, what: String) {
        if self.listed < LISTED_PER_CHUNK {
            self.out.push(Problem { place: self.place, what });
            self.listed += 1;
        } else {
            self.unlisted += 1;
        }
    }
}

impl Drop for ChunkProblems<'_> {
    fn drop(&mut self) {
        if self.unlisted > 0 {
            let what = format!("and {} more problems like these", self.unlisted);
            self.out.push(Problem { place: self.place, what });
        }
    }
}

fn check_mesh(mesh: &PolyMesh, problems: &mut ChunkProblems) {
    let vertices = mesh.vertices.len();
    let uvs = mesh.uvs.len();
    for (number, face) in mesh.faces.iter().enumerate() {
        let what = if face.is_hole() { "hole" } else { "face" };
        if number == 0 && face.is_hole() {
            problems.push(format!("hole {number} comes before any face it could belong to"));
        }
        if face.corner_count < 3 {
            problems.push(format!("{what} {number} has {} corners (a polygon needs 3)", face.corner_count));
        }
        let start = face.first_corner as usize;
        let Some(corners) = mesh.corners.get(start..start + face.corner_count as usize) else {
            problems.push(format!("{what} {number}'s corners run past the corner list"));
            continue;
        };
        for (k, corner) in corners.iter().enumerate() {
            if corner.vertex < 0 || corner.vertex as usize >= vertices {
                problems.push(format!(
                    "{what} {number} corner {k} uses vertex {}, but the mesh has {vertices} vertices",
                    corner.vertex
                ));
            }
            // A mesh without UVs has no UV indices worth checking.
            if uvs > 0 && (corner.uv < 0 || corner.uv as usize >= uvs) {
                problems.push(format!("{what} {number} corner {k} uses UV {}, but the mesh has {uvs} UVs", corner.uv));
            }
        }
    }
}

/// Material numbers that the faces of each mesh use, with how many faces and the first one.
fn used_materials(mesh: &PolyMesh) -> BTreeMap<u16, (usize, usize)> {
    let mut used = BTreeMap::new();
    for (number, face) in mesh.faces.iter().enumerate().filter(|(_, f)| !f.is_hole()) {
        used.entry(face.material).or_insert((0, number)).0 += 1;
    }
    used
}

/// Every problem in the file, in file order of the chunks they concern.
pub fn check(file: &File) -> Vec<Problem> {
    let mut problems = Vec::new();
    let (parents, _) = tree::parents(file);
    // A parent the viewer assumed (a material taken as the mesh's before it) is still a problem.
    for (index, (chunk, p)) in file.chunks.iter().zip(&parents).enumerate() {
        let parent = chunk.header.parent;
        let declared = p.is_some_and(|p| file.chunks[p].header.id == parent);
        if parent != 0 && !declared {
            ChunkProblems::new(file, index, &mut problems).push(format!("its parent id {parent} names no earlier chunk that can own it"));
        } else if parent == 0 && p.is_some() {
            ChunkProblems::new(file, index, &mut problems).push("it is at the top level, but it belongs to a mesh or a material".into());
        }
    }

    // Materials each mesh owns, by number.
    let mut defined: Vec<Vec<(u16, usize)>> = vec![Vec::new(); file.chunks.len()];
    for (index, chunk) in file.chunks.iter().enumerate() {
        if let (Body::Material(material), Some(owner)) = (&chunk.body, parents[index]) {
            defined[owner].push((material.number, index));
        }
    }

    for (index, chunk) in file.chunks.iter().enumerate() {
        match &chunk.body {
            Body::PolH(mesh) => {
                let mut found = ChunkProblems::new(file, index, &mut problems);
                check_mesh(mesh, &mut found);
                let numbers: HashSet<u16> = defined[index].iter().map(|(n, _)| *n).collect();
                for (material, (faces, first)) in used_materials(mesh) {
                    if !numbers.contains(&material) {
                        found.push(format!(
                            "{faces} faces (the first is face {first}) use material {material}, which no material of this mesh defines"
                        ));
                    }
                }
                let mut seen = HashSet::new();
                for (number, _) in &defined[index] {
                    if !seen.insert(*number) {
                        found.push(format!("two materials of this mesh have number {number}"));
                    }
                }
            }
            Body::Channel(channel) if channel.kind == Some(ChannelKind::Vertex) => {
                let owner = parents[index].map(|p| &file.chunks[p].body);
                if let (Some(vertex), Some(Body::PolH(mesh))) = (channel.vertex, owner) {
                    if vertex < 0 || vertex as usize >= mesh.vertices.len() {
                        ChunkProblems::new(file, index, &mut problems).push(format!(
                            "animates vertex {vertex}, but its mesh has {} vertices",
                            mesh.vertices.len()
                        ));
                    }
                }
            }
            _ => {}
        }
    }

    match file.chunks.last() {
        Some(last) if last.header.kind == ChunkType::END => {}
        Some(_) => {
            let index = file.chunks.len() - 1;
            ChunkProblems::new(file, index, &mut problems).push("the file does not end with an END chunk".into());
        }
        None => problems.push(Problem { place: Place { offset: 32, ..Place::default() }, what: "the file has no chunks".into() }),
    }
    problems
}


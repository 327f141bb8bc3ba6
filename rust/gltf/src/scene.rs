//! Chunks → a scene: which chunk owns which, the node tree (Grou, PolH, Lght, Came, Bone), each
//! node's local matrix in glTF space, its unique name, and the materials of each mesh.

use std::collections::{HashMap, HashSet};

use crate::warning::{Warning, WarningCode};
use cobweb_codec::{Body, File, Place};

use crate::math::{self, Mat4};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeKind {
    Group,
    Mesh,
    Light,
    Camera,
    Bone,
}

#[derive(Clone, Debug)]
pub struct SceneNode {
    /// Index into `file.chunks`.
    pub chunk: usize,
    pub kind: NodeKind,
    pub name: String,
    /// Index into [`Scene::nodes`].
    pub parent: Option<usize>,
    pub children: Vec<usize>,
    /// Object-to-world in glTF space (Y-up, metres).
    pub world: Mat4,
    /// trueSpace world → glTF world (unit scale × Z-up → Y-up) for this node's tree.
    pub conversion: Mat4,
}

#[derive(Clone, Debug)]
pub struct Scene {
    pub nodes: Vec<SceneNode>,
    pub roots: Vec<usize>,
    /// Owner chunk of every chunk (index into `file.chunks`).
    pub parents: Vec<Option<usize>>,
    /// Children chunk indices of every chunk, in file order.
    pub owned: Vec<Vec<usize>>,
}

/// Metres per trueSpace unit, by the `Unit` chunk's code (mm, cm, m, km, in, ft, yd, mi).
const METRES_PER_UNIT: [f64; 8] = [0.001, 0.01, 1.0, 1000.0, 0.0254, 0.3048, 0.9144, 1609.344];

fn place(file: &File, chunk: usize) -> Place {
    let c = &file.chunks[chunk];
    Place { chunk: Some((c.header.kind, c.header.id)), offset: c.span.offset, line: c.span.line, column: 0 }
}

fn node_of(body: &Body) -> Option<(NodeKind, &cobweb_codec::NodePrefix)> {
    match body {
        Body::Group(g) => Some((NodeKind::Group, &g.node)),
        Body::PolH(m) => Some((NodeKind::Mesh, &m.node)),
        Body::Light(l) => Some((NodeKind::Light, &l.node)),
        Body::Camera(c) => Some((NodeKind::Camera, &c.node)),
        Body::Bone(b) => Some((NodeKind::Bone, &b.node)),
        _ => None,
    }
}

fn readable_name(name: &cobweb_codec::Name, kind: NodeKind) -> String {
    let text = name.readable();
    let base = match text.trim() {
        "" => match kind {
            NodeKind::Group => "Group",
            NodeKind::Mesh => "Mesh",
            NodeKind::Light => "Light",
            NodeKind::Camera => "Camera",
            NodeKind::Bone => "Bone",
        },
        t => t,
    };
    if name.dupecount > 0 {
        format!("{base}.{}", name.dupecount)
    } else {
        base.to_string()
    }
}

/// Gives every name a numbered suffix when it is already taken.
#[derive(Default)]
pub struct UniqueNames {
    taken: HashSet<String>,
    /// The next suffix to try for each name asked for twice: without it the k-th copy of a
    /// name tried k candidates (20,000 objects of one name: 200 million).
    next: HashMap<String, u64>,
}

impl UniqueNames {
    pub fn new() -> UniqueNames {
        UniqueNames::default()
    }
    pub fn take(&mut self, wanted: String) -> String {
        if self.taken.insert(wanted.clone()) {
            return wanted;
        }
        let n = self.next.entry(wanted.clone()).or_insert(2);
        loop {
            let candidate = format!("{wanted}.{n}");
            *n += 1;
            if self.taken.insert(candidate.clone()) {
                return candidate;
            }
        }
    }
}

/// Levels of the node tree at most. glTF readers walk it recursively: three.js's loader ran out
/// of stack at 5,000 levels (a 750 KB file), and no trueSpace scene nests a tenth of this.
pub const MAX_DEPTH: usize = 64;

/// Hangs every node that would be deeper than [`MAX_DEPTH`] under its ancestor one level up
/// instead, which keeps its world matrix (and so its place); one warning counts them. Nodes come
/// after their parents, so each parent is final when its children are seen.
fn flatten_deep(nodes: &mut [SceneNode], file: &File, warnings: &mut Vec<Warning>) {
    let mut depth = vec![0usize; nodes.len()];
    let mut moved = 0usize;
    let mut first = None;
    for n in 0..nodes.len() {
        let Some(p) = nodes[n].parent else { continue };
        if depth[p] + 1 < MAX_DEPTH {
            depth[n] = depth[p] + 1;
            continue;
        }
        // `p` is at MAX_DEPTH - 1 >= 1, so it has a parent; `n` becomes its sibling.
        let Some(up) = nodes[p].parent else { continue };
        nodes[n].parent = Some(up);
        depth[n] = depth[p];
        moved += 1;
        first.get_or_insert(n);
    }
    let Some(n) = first else { return };
    // The children lists again, in file order, from the parents as they now are.
    for node in nodes.iter_mut() {
        node.children.clear();
    }
    for c in 0..nodes.len() {
        if let Some(p) = nodes[c].parent {
            nodes[p].children.push(c);
        }
    }
    warnings.push(Warning {
        code: WarningCode::DeepNesting,
        place: place(file, nodes[n].chunk),
        message: format!(
            "{moved} object{} nested more than {MAX_DEPTH} levels deep, from this one on, hang at level {MAX_DEPTH} under their ancestor there, where they were in the world (glTF readers cannot walk so deep a tree)",
            if moved == 1 { "" } else { "s" }
        ),
    });
}

/// Builds the node tree. A node whose owner is not a node (a PolH under a Mat1, say) is a root.
pub fn build(file: &File, warnings: &mut Vec<Warning>) -> Scene {
    let (parents, w) = cobweb_codec::tree::parents(file);
    warnings.extend(w.into_iter().map(|w| Warning::new(WarningCode::Structure(w.code), w.place, w.message)));
    let mut owned = vec![Vec::new(); file.chunks.len()];
    for (i, p) in parents.iter().enumerate() {
        if let Some(p) = *p {
            owned[p].push(i);
        }
    }
    let default_unit = file.chunks.iter().find_map(|c| match &c.body {
        Body::Unit(u) => Some(u.units),
        _ => None,
    });
    let mut names = UniqueNames::new();
    let mut nodes: Vec<SceneNode> = Vec::new();
    let mut node_of_chunk: HashMap<usize, usize> = HashMap::new();
    let mut conversion: Vec<Mat4> = Vec::new();
    for (i, c) in file.chunks.iter().enumerate() {
        let Some((kind, prefix)) = node_of(&c.body) else { continue };
        let parent = parents[i].and_then(|p| node_of_chunk.get(&p).copied());
        let own_world = math::from_transform(&prefix.transform);
        if prefix.transform[..3].iter().flatten().any(|v| !v.is_finite()) {
            warnings.push(Warning {
                code: WarningCode::BadTransform,
                place: place(file, i),
                message: format!("the transform of {} holds NaN or infinite numbers (trueSpace writes them for a degenerate object); those entries are taken from the identity", readable_name(&prefix.name, kind)),
            });
        }
        let conv = match parent {
            // A child's file matrix is already object-to-world, so its root's conversion
            // applies to it unchanged.
            Some(p) => conversion[p],
            None => {
                let unit = owned[i]
                    .iter()
                    .find_map(|&k| match &file.chunks[k].body {
                        Body::Unit(u) => Some(u.units),
                        _ => None,
                    })
                    .or(default_unit);
                let metres = match unit {
                    None => 1.0,
                    Some(u) => match METRES_PER_UNIT.get(u as usize) {
                        Some(m) if u >= 0 => *m,
                        _ => {
                            warnings.push(Warning {
                                code: WarningCode::UnknownUnit,
                                place: place(file, i),
                                message: format!("unit code {u} is not one trueSpace knows; coordinates taken as metres"),
                            });
                            1.0
                        }
                    },
                };
                math::mul(&math::scale(metres), &math::Z_UP_TO_Y_UP)
            }
        };
        let world = math::mul(&conv, &own_world);
        let index = nodes.len();
        nodes.push(SceneNode { chunk: i, kind, name: names.take(readable_name(&prefix.name, kind)), parent, children: Vec::new(), world, conversion: conv });
        conversion.push(conv);
        if let Some(p) = parent {
            nodes[p].children.push(index);
        }
        node_of_chunk.insert(i, index);
    }
    flatten_deep(&mut nodes, file, warnings);
    let roots = (0..nodes.len()).filter(|&n| nodes[n].parent.is_none()).collect();
    Scene { nodes, roots, parents, owned }
}

impl Scene {
    /// The chunks owned by `chunk` whose body matches `pick`.
    pub fn children_of<'a, T>(&self, file: &'a File, chunk: usize, pick: impl Fn(&'a Body) -> Option<T>) -> Vec<(usize, T)> {
        self.owned[chunk].iter().filter_map(|&k| pick(&file.chunks[k].body).map(|t| (k, t))).collect()
    }
}

pub fn chunk_place(file: &File, chunk: usize) -> Place {
    place(file, chunk)
}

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
    let base = match name.text.trim() {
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
pub struct UniqueNames(HashSet<String>);

impl UniqueNames {
    pub fn new() -> UniqueNames {
        UniqueNames(HashSet::new())
    }
    pub fn take(&mut self, wanted: String) -> String {
        if self.0.insert(wanted.clone()) {
            return wanted;
        }
        let mut n = 2;
        loop {
            let candidate = format!("{wanted}.{n}");
            if self.0.insert(candidate.clone()) {
                return candidate;
            }
            n += 1;
        }
    }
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

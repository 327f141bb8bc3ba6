//! Per-vertex `Chan` channels (trueSpace's morph animation, 1479 of them on the dwarf) → glTF
//! morph targets: one target per distinct key time, holding every vertex's displacement from
//! rest at that time (each vertex's own keys interpolated linearly), and a weights animation
//! that steps from one target to the next. Linear blending between consecutive one-hot weight
//! keys reproduces the linear motion between key times.

use cobweb_codec::{Channel, ChannelKind};

use crate::math::{self, Mat4};

pub const FPS: f32 = 30.0;

/// Targets for one mesh: displacement per output vertex per key time.
pub struct Morph {
    /// Key times in seconds, strictly increasing.
    pub times: Vec<f32>,
    /// `targets[k][o]`: displacement of output vertex `o` at `times[k]`.
    pub targets: Vec<Vec<[f32; 3]>>,
    /// The channels' name (the animation set they belong to).
    pub name: Vec<u8>,
}

/// More targets than this would make the file enormous for little gain; beyond it we give up.
const MAX_TARGETS: usize = 256;

fn position_at(keys: &[(f32, [f32; 3])], t: f32) -> [f32; 3] {
    match keys.iter().position(|(kt, _)| *kt >= t) {
        None => keys[keys.len() - 1].1,
        Some(0) => keys[0].1,
        Some(i) => {
            let (t0, a) = keys[i - 1];
            let (t1, b) = keys[i];
            let f = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
            [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f]
        }
    }
}

/// `channels`: the mesh's Vertex channels; `source[o]`: the file vertex of output vertex `o`;
/// `rest`: the file's vertex list; `residual`: the shear baked into the positions, if any.
/// Returns None when nothing moves (or there would be too many targets).
pub fn build(channels: &[&Channel], source: &[u32], rest: &[[f32; 3]], residual: Option<&Mat4>) -> Option<Morph> {
    let mut per_vertex: Vec<Option<Vec<(f32, [f32; 3])>>> = vec![None; rest.len()];
    let mut times: Vec<f32> = Vec::new();
    let mut name = Vec::new();
    for c in channels {
        if c.kind != Some(ChannelKind::Vertex) {
            continue;
        }
        let Some(v) = c.vertex.and_then(|v| usize::try_from(v).ok()).filter(|&v| v < rest.len()) else { continue };
        let mut keys: Vec<(f32, [f32; 3])> = Vec::with_capacity(c.keys.len());
        for k in &c.keys {
            let t = k.time / FPS;
            let p = [k.value[0], k.value[1], k.value[2]];
            if t.is_finite() && p.iter().all(|x| x.is_finite()) && keys.last().is_none_or_older(t) {
                keys.push((t, p));
            }
        }
        if keys.is_empty() {
            continue;
        }
        times.extend(keys.iter().map(|(t, _)| *t));
        if name.is_empty() {
            name = c.name.clone();
        }
        per_vertex[v] = Some(keys);
    }
    times.sort_by(f32::total_cmp);
    times.dedup();
    if times.len() < 2 || times.len() > MAX_TARGETS {
        return None;
    }
    let moved = |v: usize, t: f32| -> [f32; 3] {
        let Some(keys) = &per_vertex[v] else { return [0.0; 3] };
        let p = position_at(keys, t);
        let r = rest[v];
        match residual {
            Some(m) => {
                let (a, b) = (math::apply_point(m, p), math::apply_point(m, r));
                [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
            }
            None => [p[0] - r[0], p[1] - r[1], p[2] - r[2]],
        }
    };
    let targets = times.iter().map(|&t| source.iter().map(|&v| moved(v as usize, t)).collect()).collect();
    Some(Morph { times, targets, name })
}

trait OlderThan {
    fn is_none_or_older(&self, t: f32) -> bool;
}

impl OlderThan for Option<&(f32, [f32; 3])> {
    /// Key times must strictly increase; a repeated or earlier time is dropped.
    fn is_none_or_older(&self, t: f32) -> bool {
        match self {
            None => true,
            Some((last, _)) => t > *last,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cobweb_codec::Key;

    fn channel(vertex: i32, keys: &[(f32, [f32; 3])]) -> Channel {
        Channel {
            name: b"Set".to_vec(),
            type_name: b"Vertex".to_vec(),
            kind: Some(ChannelKind::Vertex),
            vertex: Some(vertex),
            flags: 0,
            keys: keys.iter().map(|(t, p)| Key { time: *t, acc: 0.0, tcb: None, value: [p[0], p[1], p[2], 0.0] }).collect(),
        }
    }

    #[test]
    fn each_key_time_becomes_a_target_of_displacements() {
        let rest = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]];
        let a = channel(0, &[(0.0, [0.0, 0.0, 0.0]), (30.0, [0.0, 0.0, 3.0])]);
        let b = channel(1, &[(0.0, [1.0, 0.0, 0.0]), (15.0, [1.0, 2.0, 0.0])]);
        let m = build(&[&a, &b], &[0, 1, 1], &rest, None).expect("moves");
        assert_eq!(m.times, vec![0.0, 0.5, 1.0]);
        assert_eq!(m.targets[1], vec![[0.0, 0.0, 1.5], [0.0, 2.0, 0.0], [0.0, 2.0, 0.0]]);
        assert_eq!(m.targets[2][0], [0.0, 0.0, 3.0], "vertex 0 at its last key");
        assert_eq!(m.targets[2][1], [0.0, 2.0, 0.0], "vertex 1 holds its last key");
    }
}

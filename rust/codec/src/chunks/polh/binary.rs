//! `PolH` V0.02–V0.08: the polygon mesh, the bulk of every file, so its arrays are read and
//! written in one pass over the bytes.

use crate::binary::cursor::{i32_at, Cursor};
use crate::binary::node::{read_prefix, write_prefix};
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;

/// What follows the face list in each version.
pub fn tail(minor: u16) -> (bool, bool) {
    use crate::registry::fields;
    (fields::polh_draw_flags(minor), fields::polh_radiosity(minor))
}

/// `sized`: a body that ends right after its faces (a writer that wrote this version's number
/// and an older version's layout) is read with the fields it lacks as 0, and its bytes kept.
pub fn read(cur: &mut Cursor, minor: u16, sized: bool) -> Result<PolyMesh, Error> {
    let node = read_prefix(cur)?;
    let nv = cur.u32("vertex count")?;
    let nv = cur.check_count(nv.into(), 12, "vertex")?;
    let vertices = cur.vec3_array(nv, "vertices")?;
    let nuv = cur.u32("UV count")?;
    let nuv = cur.check_count(nuv.into(), 8, "UV")?;
    let uvs = cur.vec2_array(nuv, "UVs")?;
    let nf = cur.u32("face count")?;
    // The smallest entry is a hole with no corners: flags byte + u16 count.
    let nf = cur.check_count(nf.into(), 3, "face")?;
    let (faces, corners) = read_faces(cur, nf)?;
    let (has_flags, has_radiosity) = tail(minor);
    let lacking = sized && cur.at_end() && (has_flags || has_radiosity);
    if lacking {
        cur.forgiven = Some("it ends after its faces, without the draw flags or radiosity quality its version has: taken as 0");
    }
    let draw_flags = if has_flags { Some(if lacking { 0 } else { cur.u32("draw flags")? }) } else { None };
    let radiosity_quality = if has_radiosity { Some(if lacking { 0 } else { cur.i16("radiosity quality")? }) } else { None };
    Ok(PolyMesh { node, vertices, uvs, faces, corners, draw_flags, radiosity_quality })
}

fn read_faces(cur: &mut Cursor, nf: usize) -> Result<(Vec<FaceEntry>, Vec<Corner>), Error> {
    let (faces, corners, done) = read_faces_upto(cur, nf);
    done.map(|()| (faces, corners))
}

/// The faces up to the first that runs past the chunk's end, and that face's error: a face is
/// pushed whole or not at all, so a cut list holds every face before the cut.
fn read_faces_upto(cur: &mut Cursor, nf: usize) -> (Vec<FaceEntry>, Vec<Corner>, Result<(), Error>) {
    let start = cur.pos();
    let data = &cur.file()[start..start + cur.remaining()];
    let mut faces = Vec::with_capacity(nf);
    // Quads dominate real meshes; a guess bounded by the bytes that remain.
    let mut corners: Vec<Corner> = Vec::with_capacity((nf * 4).min(data.len() / 8));
    let mut p = 0usize;
    let done = crate::batches::try_in_batches(0..nf, |batch| {
        for index in batch {
            let short = |p: usize| {
                let place = crate::Place { offset: (start + p) as u64, ..cur.place() };
                Error::truncated(place, "face", None, Some((data.len() - p) as u64), format!("face {index} of {nf} runs past the end of the chunk"))
            };
            let Some(&flags) = data.get(p) else { return Err(short(p)) };
            let hole = flags & FaceEntry::HOLE != 0;
            let head = if hole { 3 } else { 5 };
            let Some(h) = data.get(p..p + head) else { return Err(short(p)) };
            let count = u16::from_le_bytes([h[1], h[2]]);
            let material = if hole { 0 } else { u16::from_le_bytes([h[3], h[4]]) };
            p += head;
            let len = count as usize * 8;
            let Some(c) = data.get(p..p + len) else { return Err(short(p)) };
            let first_corner = u32::try_from(corners.len()).map_err(|_| short(p))?;
            // Triangles and quads are nearly every face: fixed-size copies the compiler unrolls.
            let corner = |i: usize| Corner { vertex: i32_at(c, 8 * i), uv: i32_at(c, 8 * i + 4) };
            match count {
                4 => corners.extend_from_slice(&[corner(0), corner(1), corner(2), corner(3)]),
                3 => corners.extend_from_slice(&[corner(0), corner(1), corner(2)]),
                _ => corners.extend(c.chunks_exact(8).map(|c| Corner { vertex: i32_at(c, 0), uv: i32_at(c, 4) })),
            }
            p += len;
            faces.push(FaceEntry { flags, material, first_corner, corner_count: count });
        }
        Ok(())
    });
    cur.set_pos(start + p);
    (faces, corners, done)
}

/// A mesh whose chunk the file's end cuts short (a download or copy that stopped): its node and
/// the vertices, UVs and whole faces before the cut, with the fields after it as a mesh without
/// them has them. `None` when even the node prefix is cut. The string says what was read.
pub fn read_cut(cur: &mut Cursor, minor: u16) -> Option<(PolyMesh, String)> {
    let node = read_prefix(cur).ok()?;
    let (has_flags, has_radiosity) = tail(minor);
    let mut mesh = PolyMesh {
        node,
        vertices: vec![],
        uvs: vec![],
        faces: vec![],
        corners: vec![],
        draw_flags: has_flags.then_some(0),
        radiosity_quality: has_radiosity.then_some(0),
    };
    let list = |cur: &mut Cursor, size: usize, what: &str| -> Option<(usize, usize)> {
        let declared = cur.u32(what).ok()? as usize;
        Some((declared, declared.min(cur.remaining() / size)))
    };
    let said = |n: usize, of: usize, what: &str| format!("{n} of {of} {what}");
    let Some((nv, v)) = list(cur, 12, "vertex count") else { return Some((mesh, "no vertices".into())) };
    mesh.vertices = cur.vec3_array(v, "vertices").ok()?;
    if v < nv {
        return Some((mesh, said(v, nv, "vertices")));
    }
    let Some((nuv, uv)) = list(cur, 8, "UV count") else { return Some((mesh, format!("all {nv} vertices, no UVs"))) };
    mesh.uvs = cur.vec2_array(uv, "UVs").ok()?;
    if uv < nuv {
        return Some((mesh, format!("all {nv} vertices, {}", said(uv, nuv, "UVs"))));
    }
    let Some((nf, _)) = list(cur, 3, "face count") else { return Some((mesh, format!("all {nv} vertices and {nuv} UVs, no faces"))) };
    let (faces, corners, _) = read_faces_upto(cur, nf.min(cur.remaining() / 3));
    let cut_in = if faces.len() < nf { said(faces.len(), nf, "faces") } else { format!("all {nf} faces; what follows them taken as 0") };
    let read = format!("all {nv} vertices and {nuv} UVs, {cut_in}");
    (mesh.faces, mesh.corners) = (faces, corners);
    Some((mesh, read))
}

/// A mesh whose face list damaged bytes broke (a flipped or zeroed byte in a corner count, say,
/// so that the list no longer ends where the chunk's tail begins), read the way a careful
/// person would: the node, vertices and UVs as ever; the faces one by one while each is
/// plausible (flags seen before or known, a material number below 1024, at least one corner,
/// every vertex and UV index in its list); at the first that is not, the next place from which
/// the faces read plausibly all the way to where the tail must begin, or for 16 faces on end
/// (bytes lost or added shift the tail), is taken, and the bytes between are passed over
/// (within 4 KiB of the damage); the tail fields last, from where the chunk puts them. `None`
/// when the vertices or UVs themselves do not read. The string says what was read.
pub fn read_damaged(cur: &mut Cursor, minor: u16) -> Option<(PolyMesh, String)> {
    let node = read_prefix(cur).ok()?;
    let nv = cur.u32("vertex count").ok()?;
    let nv = cur.check_count(nv.into(), 12, "vertex").ok()?;
    let vertices = cur.vec3_array(nv, "vertices").ok()?;
    let nuv = cur.u32("UV count").ok()?;
    let nuv = cur.check_count(nuv.into(), 8, "UV").ok()?;
    let uvs = cur.vec2_array(nuv, "UVs").ok()?;
    let declared = cur.u32("face count").ok()? as usize;
    let (has_flags, has_radiosity) = tail(minor);
    let start = cur.pos();
    let data = &cur.file()[start..start + cur.remaining()];
    let faces_end = data.len().checked_sub(4 * usize::from(has_flags) + 2 * usize::from(has_radiosity))?;
    // A face count the chunk cannot hold was damaged too: the list then ends where the tail begins.
    let mut nf = if declared.saturating_mul(3) <= faces_end { declared } else { usize::MAX };
    // No UVs may be a UV count damage made 0: UV indices are then not held to it.
    let limits = Plausible::new(nv, if nuv == 0 { 1 << 16 } else { nuv });
    let mut list = FaceList::new(limits);
    let mut p = 0usize;
    let mut skipped = Vec::new();
    // A bound on the faces tried from places that turn out wrong, so that no input can make
    // the search slow: each wrong place usually fails within a face or two, and none is tried
    // for more than 16.
    let mut budget = 4 * faces_end + (1 << 20);
    while p < faces_end {
        if list.faces.len() >= nf {
            // The count reached with bytes left before the tail (a count that damage made
            // smaller, zero even): it is taken for damaged when from here, or from just past
            // damage here, faces read plausibly all the way to the tail.
            let window = p..faces_end.min(p + 4096);
            match window.into_iter().find(|&q| list.reads_to_end(&data[..faces_end], q, &mut budget)) {
                Some(q) => {
                    if q > p {
                        skipped.push((start + p, q - p));
                    }
                    (p, nf) = (q, usize::MAX);
                    continue;
                }
                None => break,
            }
        }
        if let Some(len) = list.push(&data[..faces_end], p) {
            p += len;
            continue;
        }
        let window = (p + 1)..faces_end.min(p + 4096);
        let found = window.into_iter().find(|&q| list.reads_on(&data[..faces_end], q, nf, &mut budget));
        match found {
            Some(q) => {
                skipped.push((start + p, q - p));
                p = q;
            }
            None => break,
        }
    }
    let whole = p == faces_end;
    let t = &data[faces_end..];
    let draw_flags = has_flags.then(|| u32::from_le_bytes([t[0], t[1], t[2], t[3]]));
    let radiosity_quality = has_radiosity.then(|| {
        let at = 4 * usize::from(has_flags);
        i16::from_le_bytes([t[at], t[at + 1]])
    });
    let FaceList { faces, corners, .. } = list;
    let of = match nf {
        usize::MAX => format!("{} faces (its face count, {declared}, cannot be right)", faces.len()),
        nf => format!("{} of {nf} faces", faces.len()),
    };
    let passed: Vec<String> = skipped.iter().map(|(at, n)| format!("{n} byte{} at byte {at}", if *n == 1 { "" } else { "s" })).collect();
    let read = match (whole, passed.is_empty()) {
        (true, false) => format!("all {nv} vertices and {nuv} UVs, {of}, the damaged {} passed over", passed.join(", ")),
        (false, false) => format!("all {nv} vertices and {nuv} UVs, {of}, the damaged {} passed over, and from byte {} on nothing reads", passed.join(", "), start + p),
        _ => format!("all {nv} vertices and {nuv} UVs, {of}; from byte {} on nothing reads", start + p),
    };
    Some((PolyMesh { node, vertices, uvs, faces, corners, draw_flags, radiosity_quality }, read))
}

/// What a face must be to be taken for one in a damaged list.
pub(super) struct Plausible {
    nv: usize,
    nuv: usize,
    /// Flags bytes of the faces read so far.
    seen: [bool; 256],
}

impl Plausible {
    /// Indices below `nv` and `nuv`, and only the flags we know.
    pub(super) fn new(nv: usize, nuv: usize) -> Plausible {
        Plausible { nv, nuv, seen: [false; 256] }
    }
}

pub(super) struct FaceList {
    pub(super) faces: Vec<FaceEntry>,
    pub(super) corners: Vec<Corner>,
    limits: Plausible,
}

impl FaceList {
    pub(super) fn new(limits: Plausible) -> FaceList {
        FaceList { faces: Vec::new(), corners: Vec::new(), limits }
    }

    /// Whether exactly `nf` plausible faces read from `q` to the end of `data`; each face tried
    /// costs one of `budget`.
    pub(super) fn reads_exactly(&self, data: &[u8], mut q: usize, nf: usize, budget: &mut usize) -> bool {
        for _ in 0..nf {
            if *budget == 0 {
                return false;
            }
            *budget -= 1;
            match self.face_len(data, q) {
                Some(len) => q += len,
                None => return false,
            }
        }
        q == data.len()
    }

    /// The length of the plausible face at `p`, or `None`.
    fn face_len(&self, data: &[u8], p: usize) -> Option<usize> {
        let l = &self.limits;
        let &flags = data.get(p)?;
        if !(l.seen[usize::from(flags)] || flags & !(FaceEntry::HOLE | FaceEntry::BACKCULL) == 0) {
            return None;
        }
        let hole = flags & FaceEntry::HOLE != 0;
        let head = if hole { 3 } else { 5 };
        let h = data.get(p..p + head)?;
        let count = usize::from(u16::from_le_bytes([h[1], h[2]]));
        if !hole && (count == 0 || u16::from_le_bytes([h[3], h[4]]) >= 1024) {
            return None;
        }
        let c = data.get(p + head..p + head + 8 * count)?;
        let fits = c.chunks_exact(8).all(|c| {
            let (v, uv) = (i32_at(c, 0), i32_at(c, 4));
            usize::try_from(v).is_ok_and(|v| v < l.nv) && (-1..l.nuv as i64).contains(&i64::from(uv))
        });
        fits.then_some(head + 8 * count)
    }

    /// Reads the plausible face at `p` into the lists; its length.
    pub(super) fn push(&mut self, data: &[u8], p: usize) -> Option<usize> {
        let len = self.face_len(data, p)?;
        let flags = data[p];
        let hole = flags & FaceEntry::HOLE != 0;
        let head = if hole { 3 } else { 5 };
        let count = u16::from_le_bytes([data[p + 1], data[p + 2]]);
        let material = if hole { 0 } else { u16::from_le_bytes([data[p + 3], data[p + 4]]) };
        let first_corner = u32::try_from(self.corners.len()).ok()?;
        let c = &data[p + head..p + len];
        self.corners.extend(c.chunks_exact(8).map(|c| Corner { vertex: i32_at(c, 0), uv: i32_at(c, 4) }));
        self.faces.push(FaceEntry { flags, material, first_corner, corner_count: count });
        self.limits.seen[usize::from(flags)] = true;
        Some(len)
    }

    /// Whether faces read plausibly from `q` exactly to the end of `data`; each face tried costs
    /// one of `budget`.
    fn reads_to_end(&self, data: &[u8], mut q: usize, budget: &mut usize) -> bool {
        while q < data.len() {
            if *budget == 0 {
                return false;
            }
            *budget -= 1;
            match self.face_len(data, q) {
                Some(len) => q += len,
                None => return false,
            }
        }
        true
    }

    /// Whether faces read plausibly from `q` exactly to the end of `data`, or for 16 faces, or
    /// up to the `nf`-th face in all; each face tried costs one of `budget`.
    fn reads_on(&self, data: &[u8], mut q: usize, nf: usize, budget: &mut usize) -> bool {
        let mut n = self.faces.len();
        for _ in 0..16 {
            if q == data.len() || n == nf {
                return true;
            }
            if *budget == 0 {
                return false;
            }
            *budget -= 1;
            match self.face_len(data, q) {
                Some(len) => (q, n) = (q + len, n + 1),
                None => return false,
            }
        }
        true
    }
}

/// Whether the mesh's optional tail fields are the ones its version stores.
pub fn check_tail(mesh: &PolyMesh, minor: u16) -> Result<(), String> {
    let (has_flags, has_radiosity) = tail(minor);
    if has_flags != mesh.draw_flags.is_some() || has_radiosity != mesh.radiosity_quality.is_some() {
        return Err(format!(
            "PolH V0.{minor:02} {} draw flags and {} radiosity quality, but the mesh has {} and {}",
            if has_flags { "stores" } else { "has no" },
            if has_radiosity { "stores" } else { "has no" },
            if mesh.draw_flags.is_some() { "them" } else { "none" },
            if mesh.radiosity_quality.is_some() { "one" } else { "none" },
        ));
    }
    Ok(())
}

pub fn write(out: &mut Out, mesh: &PolyMesh, minor: u16) -> Result<(), Error> {
    check_tail(mesh, minor).map_err(|m| out.error(m))?;
    write_prefix(out, &mesh.node)?;
    out.count(mesh.vertices.len(), "vertex count")?;
    out.buf.reserve(mesh.vertices.len() * 12 + mesh.uvs.len() * 8 + mesh.faces.len() * 5 + mesh.corners.len() * 8 + 16);
    for v in &mesh.vertices {
        out.buf.extend_from_slice(&pack::<12>(v));
    }
    out.count(mesh.uvs.len(), "UV count")?;
    for v in &mesh.uvs {
        out.buf.extend_from_slice(&pack::<8>(v));
    }
    out.count(mesh.faces.len(), "face count")?;
    for (i, f) in mesh.faces.iter().enumerate() {
        let start = f.first_corner as usize;
        let Some(corners) = mesh.corners.get(start..start + f.corner_count as usize) else {
            return Err(out.error(format!(
                "face {i} refers to corners {start}..{} but the mesh has {}",
                start + f.corner_count as usize,
                mesh.corners.len()
            )));
        };
        // One copy per face: flags, count, [material], corners, assembled on the stack.
        let mut rec = [0u8; 5 + 8 * 4];
        let [c0, c1] = f.corner_count.to_le_bytes();
        let [m0, m1] = f.material.to_le_bytes();
        let head = if f.is_hole() { 3 } else { 5 };
        rec[..5].copy_from_slice(&[f.flags, c0, c1, m0, m1]);
        if corners.len() <= 4 {
            for (i, c) in corners.iter().enumerate() {
                rec[head + 8 * i..head + 8 * i + 8].copy_from_slice(&corner_bytes(c));
            }
            out.buf.extend_from_slice(&rec[..head + 8 * corners.len()]);
        } else {
            out.buf.extend_from_slice(&rec[..head]);
            for c in corners {
                out.buf.extend_from_slice(&corner_bytes(c));
            }
        }
    }
    if let Some(d) = mesh.draw_flags {
        out.u32(d);
    }
    if let Some(r) = mesh.radiosity_quality {
        out.i16(r);
    }
    Ok(())
}

#[inline(always)]
fn corner_bytes(c: &Corner) -> [u8; 8] {
    let [a, b, c_, d] = c.vertex.to_le_bytes();
    let [e, f, g, h] = c.uv.to_le_bytes();
    [a, b, c_, d, e, f, g, h]
}

/// Floats as little-endian bytes, `N` = 4 x the number of floats.
#[inline(always)]
fn pack<const N: usize>(v: &[f32]) -> [u8; N] {
    let mut out = [0u8; N];
    for (o, x) in out.chunks_exact_mut(4).zip(v) {
        o.copy_from_slice(&x.to_le_bytes());
    }
    out
}

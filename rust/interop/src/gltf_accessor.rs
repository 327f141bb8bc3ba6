//! A glTF accessor's elements as f32s, whatever its component type: floats, and the integers
//! KHR_mesh_quantization allows (gltfpack's default output), normalized to [0, 1] or [−1, 1] or
//! taken as they are, with sparse substitutions applied. The `gltf` crate's readers take every
//! POSITION and NORMAL as f32s, whatever the bytes are. Index accessors are read here too, as
//! u32s, so that no element is read by the crate's readers.
//!
//! The accessor and its sparse views are checked to lie inside their buffers before anything
//! is read ([`check`], called for every accessor of the file).

use gltf::accessor::DataType;

use crate::import::ImportError;

fn err(place: impl Into<String>, message: impl Into<String>) -> ImportError {
    ImportError::new(place, message)
}

/// Whether `a` and its sparse lists lie inside their bufferViews (each view was checked to lie
/// inside its buffer).
pub fn check(a: &gltf::Accessor) -> Result<(), ImportError> {
    let place = format!("accessors[{}]", a.index());
    let Some(view) = a.view() else {
        if a.count() > 0 {
            return Err(err(place, "has no bufferView (an all-zero accessor), which is not supported"));
        }
        return Ok(());
    };
    let size = a.size();
    let stride = view.stride().unwrap_or(size);
    let need = (a.count() as u128).checked_sub(1).map_or(0, |n| n * stride as u128 + size as u128) + a.offset() as u128;
    if need > view.length() as u128 {
        return Err(err(place, format!("{} elements need {need} bytes; its bufferView {} has {}", a.count(), view.index(), view.length())));
    }
    if let Some(sparse) = a.sparse() {
        let (indices, values) = (sparse.indices(), sparse.values());
        let index_size = indices.index_type().size() as u128;
        for (what, view, offset, element) in [("indices", indices.view(), indices.offset(), index_size), ("values", values.view(), values.offset(), size as u128)] {
            let need = sparse.count() as u128 * element + offset as u128;
            if need > view.length() as u128 {
                return Err(err(format!("{place}.sparse.{what}"), format!("{} elements need {need} bytes; bufferView {} has {}", sparse.count(), view.index(), view.length())));
            }
        }
    }
    Ok(())
}

/// One component at the start of `b`, as glTF reads it: normalized integers scaled to [0, 1]
/// or [−1, 1], others as they are.
#[inline]
fn component(b: &[u8], t: DataType, normalized: bool) -> f32 {
    let n = |v: f32, max: f32| if normalized { (v / max).max(-1.0) } else { v };
    match t {
        DataType::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
        DataType::I8 => n(f32::from(b[0] as i8), 127.0),
        DataType::U8 => n(f32::from(b[0]), 255.0),
        DataType::I16 => n(f32::from(i16::from_le_bytes([b[0], b[1]])), 32767.0),
        DataType::U16 => n(f32::from(u16::from_le_bytes([b[0], b[1]])), 65535.0),
        DataType::U32 => n(u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f32, u32::MAX as f32),
    }
}

/// The elements of `a` (of `N` components, as the caller checked), from `buffers`; checked
/// by [`check`] before.
pub fn floats<const N: usize>(a: &gltf::Accessor, buffers: &[Vec<u8>]) -> Result<Vec<[f32; N]>, ImportError> {
    let (t, normalized) = (a.data_type(), a.normalized());
    let width = t.size();
    elements(a, buffers, |b| std::array::from_fn(|j| component(&b[j * width..], t, normalized)))
}

/// The elements of an index accessor (U8, U16 or U32, as the caller checked), as u32s: read
/// here rather than by the `gltf` crate's reader, which underflows on an accessor of no
/// elements (glTF asks for one at least; found by the `import` fuzz target). Checked by
/// [`check`] before.
pub fn indices(a: &gltf::Accessor, buffers: &[Vec<u8>]) -> Result<Vec<u32>, ImportError> {
    let t = a.data_type();
    elements(a, buffers, |b| match t {
        DataType::U8 => u32::from(b[0]),
        DataType::U16 => u32::from(u16::from_le_bytes([b[0], b[1]])),
        _ => u32::from_le_bytes([b[0], b[1], b[2], b[3]]),
    })
}

/// Each element of `a` read by `read` from its bytes, sparse substitutions applied.
fn elements<E>(a: &gltf::Accessor, buffers: &[Vec<u8>], read: impl Fn(&[u8]) -> E) -> Result<Vec<E>, ImportError> {
    let place = format!("accessors[{}]", a.index());
    let Some(view) = a.view() else {
        return Err(err(place, "has no bufferView (an all-zero accessor), which is not supported"));
    };
    let buffer = &buffers[view.buffer().index()];
    let stride = view.stride().unwrap_or(a.size());
    let base = view.offset() + a.offset();
    let mut out: Vec<E> = (0..a.count()).map(|k| read(&buffer[base + k * stride..])).collect();
    if let Some(sparse) = a.sparse() {
        let (indices, values) = (sparse.indices(), sparse.values());
        let (iv, vv) = (indices.view(), values.view());
        let (ib, vb) = (&buffers[iv.buffer().index()][iv.offset() + indices.offset()..], &buffers[vv.buffer().index()][vv.offset() + values.offset()..]);
        let index_size = indices.index_type().size();
        for k in 0..sparse.count() {
            let at = &ib[k * index_size..];
            let i = match index_size {
                1 => usize::from(at[0]),
                2 => usize::from(u16::from_le_bytes([at[0], at[1]])),
                _ => u32::from_le_bytes([at[0], at[1], at[2], at[3]]) as usize,
            };
            let slot = out.get_mut(i).ok_or_else(|| err(format!("{place}.sparse.indices"), format!("index {i} is past the accessor's {} elements", a.count())))?;
            *slot = read(&vb[k * a.size()..]);
        }
    }
    Ok(out)
}

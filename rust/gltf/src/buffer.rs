//! The binary buffer and the accessors over it.

use gltf_json as json;
use json::validation::Checked::Valid;
use json::validation::USize64;

/// Accumulates the BIN chunk and the views and accessors that describe it.
///
/// Big arrays (a mesh's positions, normals and indices) are kept as the vectors the mesh
/// builder made, not copied into one growing buffer: the GLB is then written to its file in
/// pieces, or copied once into a buffer of its exact size. On the benchmark sphere that saves a
/// 24 MB buffer, its page faults and a copy of everything in it.
pub struct Buffers {
    /// In buffer order; `tail` follows them.
    segments: Vec<Segment>,
    /// Small views (and the padding between views), copied together.
    tail: Vec<u8>,
    /// Bytes so far, `segments` and `tail` together.
    len: usize,
}

enum Segment {
    Bytes(Vec<u8>),
    Words(Vec<u32>),
}

impl Segment {
    fn bytes(&self) -> &[u8] {
        match self {
            Segment::Bytes(b) => b,
            Segment::Words(w) => bytemuck::cast_slice(w),
        }
    }
}

/// Views of at least this many bytes keep their own vector; smaller ones are copied.
const OWN_FROM: usize = 1 << 16;

fn push_view(root: &mut json::Root, offset: usize, length: usize, target: Option<json::buffer::Target>) -> json::Index<json::buffer::View> {
    root.push(json::buffer::View {
        buffer: json::Index::new(0),
        byte_length: USize64(length as u64),
        byte_offset: Some(USize64(offset as u64)),
        byte_stride: None,
        name: None,
        target: target.map(Valid),
        extensions: None,
        extras: None,
    })
}

impl Buffers {
    pub fn new() -> Buffers {
        Buffers { segments: Vec::new(), tail: Vec::new(), len: 0 }
    }

    /// The buffer's length so far.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Zeros up to the next multiple of 4 (every view starts there, and so does what follows
    /// the BIN chunk).
    pub fn pad4(&mut self) {
        while self.len % 4 != 0 {
            self.tail.push(0);
            self.len += 1;
        }
    }

    /// Appends bytes as a new view (4-byte aligned, as every accessor type here needs).
    pub fn view(&mut self, root: &mut json::Root, bytes: &[u8], target: Option<json::buffer::Target>) -> json::Index<json::buffer::View> {
        self.pad4();
        let offset = self.len;
        self.tail.extend_from_slice(bytes);
        self.len += bytes.len();
        push_view(root, offset, bytes.len(), target)
    }

    /// [`Buffers::view`] of a vector the buffer takes over instead of copying (when big).
    pub fn view_owned<T: bytemuck::Pod>(&mut self, root: &mut json::Root, data: Vec<T>, target: Option<json::buffer::Target>) -> json::Index<json::buffer::View> {
        let length = std::mem::size_of_val(data.as_slice());
        if length < OWN_FROM {
            return self.view(root, bytemuck::cast_slice(&data), target);
        }
        let segment = match bytemuck::allocation::try_cast_vec::<T, u32>(data) {
            Ok(words) => Segment::Words(words),
            Err((_, data)) => match bytemuck::allocation::try_cast_vec::<T, u8>(data) {
                Ok(bytes) => Segment::Bytes(bytes),
                Err((_, data)) => Segment::Bytes(bytemuck::cast_slice(&data).to_vec()),
            },
        };
        self.pad4();
        let offset = self.len;
        if !self.tail.is_empty() {
            self.segments.push(Segment::Bytes(std::mem::take(&mut self.tail)));
        }
        self.segments.push(segment);
        self.len += length;
        push_view(root, offset, length, target)
    }

    /// The buffer's pieces, in order.
    pub fn pieces(&self) -> impl Iterator<Item = &[u8]> {
        self.segments.iter().map(Segment::bytes).chain(std::iter::once(self.tail.as_slice())).filter(|b| !b.is_empty())
    }

    /// The whole buffer in one vector.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.len);
        for piece in self.pieces() {
            out.extend_from_slice(piece);
        }
        out
    }

    #[allow(clippy::too_many_arguments)]
    fn accessor<T: bytemuck::Pod>(
        &mut self,
        root: &mut json::Root,
        data: Vec<T>,
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        target: json::buffer::Target,
        bounds: Option<(serde_json::Value, serde_json::Value)>,
    ) -> json::Index<json::Accessor> {
        let view = self.view_owned(root, data, Some(target));
        let (min, max) = match bounds {
            Some((a, b)) => (Some(a), Some(b)),
            None => (None, None),
        };
        root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64(count as u64),
            component_type: Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: None,
            type_: Valid(type_),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    /// VEC3 floats; with min/max when `bounds` (POSITION requires them).
    pub fn vec3(&mut self, root: &mut json::Root, data: Vec<[f32; 3]>, bounds: bool) -> json::Index<json::Accessor> {
        let b = bounds.then(|| {
            let mut lo = [f32::MAX; 3];
            let mut hi = [f32::MIN; 3];
            cobweb_codec::batches::in_batches(0..data.len(), |batch| {
                // By comparison rather than `f32::min`/`max`, which are calls to libm in WASM:
                // a NaN is passed over as they pass it, and of equal values the first is kept.
                for p in &data[batch] {
                    for k in 0..3 {
                        lo[k] = if p[k] < lo[k] { p[k] } else { lo[k] };
                        hi[k] = if p[k] > hi[k] { p[k] } else { hi[k] };
                    }
                }
            });
            (serde_json::json!(lo), serde_json::json!(hi))
        });
        let count = data.len();
        self.accessor(root, data, count, json::accessor::ComponentType::F32, json::accessor::Type::Vec3, json::buffer::Target::ArrayBuffer, b)
    }

    pub fn vec4(&mut self, root: &mut json::Root, data: Vec<[f32; 4]>) -> json::Index<json::Accessor> {
        let count = data.len();
        self.accessor(root, data, count, json::accessor::ComponentType::F32, json::accessor::Type::Vec4, json::buffer::Target::ArrayBuffer, None)
    }

    pub fn vec2(&mut self, root: &mut json::Root, data: Vec<[f32; 2]>) -> json::Index<json::Accessor> {
        let count = data.len();
        self.accessor(root, data, count, json::accessor::ComponentType::F32, json::accessor::Type::Vec2, json::buffer::Target::ArrayBuffer, None)
    }

    /// Triangle indices, as u16 when every index fits (half the size).
    pub fn indices(&mut self, root: &mut json::Root, data: Vec<u32>, vertex_count: usize) -> json::Index<json::Accessor> {
        let count = data.len();
        if vertex_count <= u16::MAX as usize {
            let mut narrow: Vec<u8> = Vec::with_capacity(count * 2);
            for &i in &data {
                narrow.extend_from_slice(&(i as u16).to_le_bytes());
            }
            self.accessor(root, narrow, count, json::accessor::ComponentType::U16, json::accessor::Type::Scalar, json::buffer::Target::ElementArrayBuffer, None)
        } else {
            self.accessor(root, data, count, json::accessor::ComponentType::U32, json::accessor::Type::Scalar, json::buffer::Target::ElementArrayBuffer, None)
        }
    }

    /// Animation data (no buffer-view target, as the specification asks).
    pub fn floats(&mut self, root: &mut json::Root, data: &[f32], type_: json::accessor::Type, count: usize, bounds: bool) -> json::Index<json::Accessor> {
        let view = self.view(root, bytemuck::cast_slice(data), None);
        let (min, max) = if bounds {
            let lo = data.iter().copied().fold(f32::MAX, f32::min);
            let hi = data.iter().copied().fold(f32::MIN, f32::max);
            (Some(serde_json::json!([lo])), Some(serde_json::json!([hi])))
        } else {
            (None, None)
        };
        root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64(count as u64),
            component_type: Valid(json::accessor::GenericComponentType(json::accessor::ComponentType::F32)),
            extensions: None,
            extras: None,
            type_: Valid(type_),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }
}

// glTF is little-endian; so is every target we build for (x86-64, aarch64, wasm32).
const _: () = assert!(cfg!(target_endian = "little"));

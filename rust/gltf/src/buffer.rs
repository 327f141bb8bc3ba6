//! The binary buffer and the accessors over it.

use gltf_json as json;
use json::validation::Checked::Valid;
use json::validation::USize64;

/// Accumulates the BIN chunk and the views and accessors that describe it.
pub struct Buffers {
    pub bin: Vec<u8>,
}

fn pad4(bin: &mut Vec<u8>) {
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
}

impl Buffers {
    pub fn new() -> Buffers {
        Buffers { bin: Vec::new() }
    }

    /// Room kept at the front for the GLB header and JSON, so that splicing them in front
    /// moves the buffer within its allocation instead of copying it to a new one.
    pub const HEADROOM: usize = 1 << 20;

    /// Makes room for `bytes` more, so big meshes do not copy the buffer as it grows.
    pub fn reserve(&mut self, bytes: usize) {
        self.bin.reserve(bytes);
    }

    /// Appends bytes as a new view (4-byte aligned, as every accessor type here needs).
    pub fn view(&mut self, root: &mut json::Root, bytes: &[u8], target: Option<json::buffer::Target>) -> json::Index<json::buffer::View> {
        pad4(&mut self.bin);
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64(bytes.len() as u64),
            byte_offset: Some(USize64(offset as u64)),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: None,
            extras: None,
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn accessor(
        &mut self,
        root: &mut json::Root,
        bytes: &[u8],
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        target: json::buffer::Target,
        bounds: Option<(serde_json::Value, serde_json::Value)>,
    ) -> json::Index<json::Accessor> {
        let view = self.view(root, bytes, Some(target));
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
    pub fn vec3(&mut self, root: &mut json::Root, data: &[[f32; 3]], bounds: bool) -> json::Index<json::Accessor> {
        let b = bounds.then(|| {
            let mut lo = [f32::MAX; 3];
            let mut hi = [f32::MIN; 3];
            for p in data {
                for k in 0..3 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            (serde_json::json!(lo), serde_json::json!(hi))
        });
        self.accessor(root, as_bytes3(data), data.len(), json::accessor::ComponentType::F32, json::accessor::Type::Vec3, json::buffer::Target::ArrayBuffer, b)
    }

    pub fn vec4(&mut self, root: &mut json::Root, data: &[[f32; 4]]) -> json::Index<json::Accessor> {
        self.accessor(root, bytemuck::cast_slice(data), data.len(), json::accessor::ComponentType::F32, json::accessor::Type::Vec4, json::buffer::Target::ArrayBuffer, None)
    }

    pub fn vec2(&mut self, root: &mut json::Root, data: &[[f32; 2]]) -> json::Index<json::Accessor> {
        self.accessor(root, as_bytes2(data), data.len(), json::accessor::ComponentType::F32, json::accessor::Type::Vec2, json::buffer::Target::ArrayBuffer, None)
    }

    /// Triangle indices, as u16 when every index fits (half the size).
    pub fn indices(&mut self, root: &mut json::Root, data: &[u32], vertex_count: usize) -> json::Index<json::Accessor> {
        if vertex_count <= u16::MAX as usize {
            let mut bytes = Vec::with_capacity(data.len() * 2);
            for &i in data {
                bytes.extend_from_slice(&(i as u16).to_le_bytes());
            }
            self.accessor(root, &bytes, data.len(), json::accessor::ComponentType::U16, json::accessor::Type::Scalar, json::buffer::Target::ElementArrayBuffer, None)
        } else {
            self.accessor(root, as_bytes_u32(data), data.len(), json::accessor::ComponentType::U32, json::accessor::Type::Scalar, json::buffer::Target::ElementArrayBuffer, None)
        }
    }

    /// Animation data (no buffer-view target, as the specification asks).
    pub fn floats(&mut self, root: &mut json::Root, data: &[f32], type_: json::accessor::Type, count: usize, bounds: bool) -> json::Index<json::Accessor> {
        let view = self.view(root, as_bytes_f32(data), None);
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

fn as_bytes3(d: &[[f32; 3]]) -> &[u8] {
    bytemuck::cast_slice(d)
}
fn as_bytes2(d: &[[f32; 2]]) -> &[u8] {
    bytemuck::cast_slice(d)
}
fn as_bytes_u32(d: &[u32]) -> &[u8] {
    bytemuck::cast_slice(d)
}
fn as_bytes_f32(d: &[f32]) -> &[u8] {
    bytemuck::cast_slice(d)
}

//! The thin wasm-bindgen face over cobweb-codec, cobweb-info and cobweb-gltf: an opaque `Document` handle
//! crosses the boundary, bytes and JSON strings go in and out. No format logic lives here.
//!
//! Errors are thrown as JS `Error`s whose message is a JSON object
//! `{"code", "cause", "fields", "message", "text", "file", "chunk": {"type", "id"} | null,
//! "offset", "line", "column"}`: `cause` is the group (`format`, `limits`, `cannot-write`),
//! `fields` its facts (`kind`, and `expected`/`found`, `count`/`available`, `field`... where the
//! cause has them), `message` the whole line and `text` the sentence alone, so the UI branches on
//! `code` and shows `text` with the place it builds from the fields, reading no message.

use cobweb_codec::{Decoded, Error, Flavour, Warning};
use cobweb_gltf::{Image, Stats, TextureSet};
use serde_json::{json, Value};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
pub struct Document {
    name: String,
    source: Vec<u8>,
    decoded: Decoded,
    /// Chunks whose layout is checked (see [`Document::open`]); all once the file was exported.
    checked: Vec<bool>,
    images: Vec<Image>,
    /// The model's folder inside a dropped folder ("" when dropped alone).
    folder: String,
    last_warnings: Vec<Warning<&'static str>>,
    last_stats: Stats,
}

/// A file's bytes, written by the worker straight into the codec's memory as the file is read.
///
/// Passing a file's bytes to [`Document::open`] copies them from a JS buffer of their own into
/// the codec's memory: for the 71 MB benchmark sphere a second 71 MB buffer, its fresh pages
/// and a copy. Here the worker reads the file in slices and copies each into place, so the
/// file is held once.
#[wasm_bindgen]
pub struct Incoming {
    bytes: Vec<u8>,
}

#[wasm_bindgen]
impl Incoming {
    /// Room for a file of `length` bytes; an error (code `out-of-memory`) when the codec's
    /// memory cannot hold it, instead of the trap a failed allocation would be.
    #[wasm_bindgen(constructor)]
    pub fn new(name: &str, length: usize) -> Result<Incoming, JsError> {
        let mut bytes = Vec::new();
        if bytes.try_reserve_exact(length).is_err() {
            let text = format!("too big for this browser: the codec ran out of memory for the file's {length} bytes");
            let message = format!("{name}: {text}");
            return Err(JsError::new(&json!({ "code": "out-of-memory", "message": message, "text": text, "file": name }).to_string()));
        }
        bytes.resize(length, 0);
        Ok(Incoming { bytes })
    }

    /// A view of the bytes to write into. Valid until the codec's memory next grows (any call
    /// into the codec may grow it), so it is asked for anew before each write and not kept.
    pub fn view(&mut self) -> js_sys::Uint8Array {
        // SAFETY: the view covers exactly the vector's initialised bytes, which stay where they
        // are while `self` lives (the vector is never resized); JS only writes plain bytes into
        // it, and Rust reads them only once `self` is given to `open_incoming`.
        unsafe { js_sys::Uint8Array::view_mut_raw(self.bytes.as_mut_ptr(), self.bytes.len()) }
    }

    pub fn length(&self) -> usize {
        self.bytes.len()
    }
}

#[wasm_bindgen]
impl Document {
    /// Reads a `.cob`/`.scn` file of either flavour. The read is the one for a conversion: the
    /// layout check, which only decides how a chunk is written back, is made on the chunks
    /// shown in detail and on the whole file before it is exported (half the read of a big
    /// ASCII mesh, spared when the model is only viewed).
    pub fn open(name: &str, bytes: Vec<u8>) -> Result<Document, JsError> {
        let decoded = cobweb_codec::read_for_conversion(&bytes, &mut |_, _| {}).map_err(|e| error(name, &e))?;
        Ok(Document::new(name.to_string(), bytes, decoded))
    }

    /// [`Document::open`], calling `progress(done, total)` (bytes read so far, file length) now
    /// and then, so the worker can post a moving progress bar during a long parse.
    pub fn open_with_progress(name: &str, bytes: Vec<u8>, progress: &js_sys::Function) -> Result<Document, JsError> {
        let mut report = |done: u64, total: u64| {
            // A throwing callback must not stop the read: progress is only a courtesy.
            let _ = progress.call2(&JsValue::NULL, &JsValue::from_f64(done as f64), &JsValue::from_f64(total as f64));
        };
        let decoded = cobweb_codec::read_for_conversion(&bytes, &mut report).map_err(|e| error(name, &e))?;
        Ok(Document::new(name.to_string(), bytes, decoded))
    }

    /// [`Document::open_with_progress`] over bytes the worker wrote into the codec's memory
    /// itself ([`Incoming`]), so that they are not copied in once more.
    pub fn open_incoming(name: &str, incoming: Incoming, progress: &js_sys::Function) -> Result<Document, JsError> {
        Document::open_with_progress(name, incoming.bytes, progress)
    }

    /// The built-in sample scene, made from the model by cobweb-scenes (shown on first visit).
    pub fn sample() -> Result<Document, JsError> {
        let file = cobweb_scenes::sample::scene();
        let bytes = cobweb_codec::write(&file, Flavour::Binary).map_err(|e| error("sample.cob", &e))?.bytes;
        Document::open("sample.cob", bytes)
    }

    fn new(name: String, source: Vec<u8>, mut decoded: Decoded) -> Document {
        // A binary file's text-mode damage undone: the chunks' spans are in these bytes.
        let source = decoded.repaired.take().unwrap_or(source);
        let checked = vec![false; decoded.file.chunks.len()];
        Document { name, source, decoded, checked, images: Vec::new(), folder: String::new(), last_warnings: Vec::new(), last_stats: Stats::default() }
    }

    pub fn name(&self) -> String {
        self.name.clone()
    }

    /// The file's own bytes, as opened (a binary file's text-mode damage undone).
    pub fn source(&self) -> Vec<u8> {
        self.source.clone()
    }

    /// The chunk list, as `cobweb info --json` prints it.
    pub fn info_json(&self) -> String {
        let info = cobweb_info::info(&self.name, &self.decoded);
        serde_json::to_string(&info).unwrap_or_else(|e| json!({ "error": e.to_string() }).to_string())
    }

    /// The layout check of the chunks `which`, each made once.
    fn check_layout(&mut self, which: std::ops::Range<usize>) {
        let which = which.start.min(self.checked.len())..which.end.min(self.checked.len());
        if self.checked[which.clone()].iter().all(|&c| c) {
            return;
        }
        cobweb_codec::check_layout(&mut self.decoded.file, &self.source, which.clone());
        self.checked[which].fill(true);
    }

    /// The decoded fields of one chunk (with whether it keeps its text, so checked first).
    pub fn chunk_json(&mut self, index: usize) -> String {
        self.check_layout(index..index.saturating_add(1));
        match self.decoded.file.chunks.get(index) {
            Some(chunk) => cobweb_info::chunk_details(chunk).to_string(),
            None => Value::Null.to_string(),
        }
    }

    /// One chunk's bytes as they are in the opened file, header included (for the hex view).
    pub fn chunk_source(&self, index: usize) -> Vec<u8> {
        let Some(chunk) = self.decoded.file.chunks.get(index) else { return Vec::new() };
        let start = usize::try_from(chunk.span.offset).unwrap_or(usize::MAX).min(self.source.len());
        let len = usize::try_from(chunk.span.len).unwrap_or(usize::MAX);
        self.source[start..start.saturating_add(len).min(self.source.len())].to_vec()
    }

    /// The trueSpace thumbnail as RGBA pixels (`[w lo, w hi, h lo, h hi, rgba...]`), if any.
    pub fn thumbnail_rgba(&self) -> Option<Vec<u8>> {
        self.decoded.file.chunks.iter().find_map(|c| match &c.body {
            cobweb_codec::Body::Thumbnail(t) => cobweb_codec::thumbnail::decode(t).ok(),
            _ => None,
        }).map(|rgb| {
            let mut out = Vec::with_capacity(4 + rgb.pixels.len() / 3 * 4);
            out.extend_from_slice(&(rgb.width as u16).to_le_bytes());
            out.extend_from_slice(&(rgb.height as u16).to_le_bytes());
            for p in rgb.pixels.chunks_exact(3) {
                out.extend_from_slice(&[p[0], p[1], p[2], 255]);
            }
            out
        })
    }

    /// An image dropped with the model (named by its path in a dropped folder, if any); textures
    /// are matched to it by base name.
    pub fn add_texture(&mut self, name: &str, bytes: Vec<u8>) {
        self.images.push(Image { name: name.to_string(), bytes });
    }

    /// Where the model lies in the drop (`cd/models`): of two same-named images, the one there wins.
    pub fn set_folder(&mut self, folder: &str) {
        self.folder = folder.to_string();
    }

    /// The dropped images, matched to the model's texture paths by base name.
    fn textures(&self) -> TextureSet {
        TextureSet::beside(self.images.clone(), &self.folder)
    }

    /// Binary glTF of the model. Its pieces are copied straight into the JS array: laying
    /// them out in one WASM vector first would cost a second copy of the whole GLB and grow
    /// the WASM memory by its size.
    pub fn glb(&mut self) -> Result<js_sys::Uint8Array, JsError> {
        let glb = self.glb_parts()?;
        let out = js_sys::Uint8Array::new_with_length(glb.len() as u32);
        let mut at = 0u32;
        for piece in glb.pieces() {
            let end = at + piece.len() as u32;
            out.subarray(at, end).copy_from(piece);
            at = end;
        }
        Ok(out)
    }

    /// The same GLB handed to `write` piece by piece, in order, each a view into the codec's
    /// memory that is valid only during that call (the callback must not call into the codec):
    /// a caller writing a file (Node) writes them straight from there. For the 23.5 MB GLB of
    /// the benchmark sphere, `glb()`'s JS array and its copy cost 19-21 ms. An exception thrown
    /// by `write` stops the writing and is thrown on, as it was.
    pub fn write_glb(&mut self, write: &js_sys::Function) -> Result<(), JsValue> {
        let glb = self.glb_parts()?;
        for piece in glb.pieces() {
            // SAFETY: the view covers the piece's initialised bytes, and nothing allocates in
            // the codec while it is alive: the callback is told not to call into the codec, and
            // the next view is made after it returns.
            let view = unsafe { js_sys::Uint8Array::view(piece) };
            write.call1(&JsValue::NULL, &view)?;
        }
        Ok(())
    }

    fn glb_parts(&mut self) -> Result<cobweb_gltf::Glb, JsError> {
        let parts = cobweb_gltf::to_glb_parts(&self.decoded.file, &self.textures(), &cobweb_gltf::Options::default())
            .map_err(|e| gltf_error(&self.name, &e))?;
        self.last_warnings = parts.warnings.into_iter().map(Warning::erased).collect();
        self.last_stats = parts.stats;
        Ok(parts.glb)
    }

    /// `.gltf` JSON with its buffer and images embedded.
    pub fn gltf(&mut self) -> Result<Vec<u8>, JsError> {
        let converted = cobweb_gltf::to_gltf(&self.decoded.file, &self.textures())
            .map_err(|e| gltf_error(&self.name, &e))?;
        self.last_warnings = converted.warnings.into_iter().map(Warning::erased).collect();
        Ok(converted.bytes)
    }

    /// The file written again in `flavour` (`"ascii"` or `"binary"`).
    pub fn export(&mut self, flavour: &str) -> Result<Vec<u8>, JsError> {
        let flavour = match flavour {
            "ascii" => Flavour::Ascii,
            "binary" => Flavour::Binary,
            other => return Err(JsError::new(&json!({ "code": "usage", "message": format!("unknown flavour {other:?}") }).to_string())),
        };
        self.check_layout(0..self.checked.len());
        let written = cobweb_codec::write(&self.decoded.file, flavour).map_err(|e| error(&self.name, &e))?;
        self.last_warnings = written.warnings.into_iter().map(Warning::erased).collect();
        Ok(written.bytes)
    }

    /// The codec's structure checks (what `cobweb validate` prints), each with its place.
    pub fn problems_json(&self) -> String {
        let problems = cobweb_codec::validate::check(&self.decoded.file);
        Value::Array(
            problems
                .iter()
                .map(|p| {
                    let mut v = place_json(&p.place);
                    v["message"] = json!(format!("{}: {p}", self.name));
                    v["text"] = json!(p.what);
                    v
                })
                .collect(),
        )
        .to_string()
    }

    /// Wavefront OBJ: `[{name, bytes}]`, the `.obj` first, then the `.mtl` and the dropped
    /// textures it names (the worker zips them).
    pub fn obj(&mut self, stem: &str) -> Result<js_sys::Array, JsError> {
        let exported = cobweb_interop::obj_out::to_obj(&self.decoded.file, stem, &self.textures()).map_err(|e| error(&self.name, &e))?;
        self.last_warnings = exported.warnings.into_iter().map(Warning::erased).collect();
        Ok(named_files(exported.files))
    }

    /// [`Document::obj`] for a folder that holds files already: `taken(name, bytes)` is true when
    /// `name` there holds other bytes, and the image then goes under a numbered name (the
    /// "convert all" zip, where models of one folder may each bring their own `skin.bmp`).
    pub fn obj_beside(&mut self, stem: &str, taken: &js_sys::Function) -> Result<js_sys::Array, JsError> {
        let taken = |name: &str, bytes: &[u8]| {
            let answer = taken.call2(&JsValue::NULL, &JsValue::from_str(name), &js_sys::Uint8Array::from(bytes));
            answer.ok().and_then(|v| v.as_bool()).unwrap_or(false)
        };
        let exported = cobweb_interop::obj_out::to_obj_beside(&self.decoded.file, stem, &self.textures(), &taken).map_err(|e| error(&self.name, &e))?;
        self.last_warnings = exported.warnings.into_iter().map(Warning::erased).collect();
        Ok(named_files(exported.files))
    }

    /// Binary STL of every object, in trueSpace's world space.
    pub fn stl(&mut self) -> Result<Vec<u8>, JsError> {
        let exported = cobweb_interop::stl_out::to_stl(&self.decoded.file, "model").map_err(|e| error(&self.name, &e))?;
        self.last_warnings = exported.warnings.into_iter().map(Warning::erased).collect();
        Ok(exported.files.into_iter().next().map(|f| f.bytes).unwrap_or_default())
    }

    /// Warnings of the last `glb`, `gltf`, `export`, `obj` or `stl` call.
    pub fn last_warnings_json(&self) -> String {
        Value::Array(self.last_warnings.iter().map(|w| warning(&self.name, w)).collect()).to_string()
    }

    /// Counts from the last `glb` call.
    pub fn stats_json(&self) -> String {
        let s = &self.last_stats;
        json!({ "nodes": s.nodes, "meshes": s.meshes, "vertices": s.vertices, "triangles": s.triangles,
                "materials": s.materials, "textures": s.textures, "missingTextures": s.missing_textures }).to_string()
    }
}

fn named_files(files: Vec<cobweb_interop::OutFile>) -> js_sys::Array {
    let out = js_sys::Array::new();
    for f in files {
        let entry = js_sys::Object::new();
        let _ = js_sys::Reflect::set(&entry, &"name".into(), &JsValue::from_str(&f.name));
        let _ = js_sys::Reflect::set(&entry, &"bytes".into(), &js_sys::Uint8Array::from(&f.bytes[..]).into());
        out.push(&entry);
    }
    out
}

/// The first of `name`, `name~2.ext`, `name~3.ext`... for which `taken(candidate)` is false: the
/// one rule the CLI, the importers and the viewer's "convert all" zip number files by.
#[wasm_bindgen]
pub fn first_free_name(name: &str, taken: &js_sys::Function) -> String {
    cobweb_interop::file_names::first_free(name, |candidate| {
        // A throwing callback takes the name as taken: a numbered name hides nothing.
        let answer = taken.call1(&JsValue::NULL, &JsValue::from_str(candidate));
        !answer.ok().and_then(|v| v.as_bool()).unwrap_or(true)
    })
}

/// A glTF/GLB or OBJ model (`name` tells which) → a trueSpace file of `flavour` (`"ascii"` or
/// `"binary"`). `names[i]`/`files[i]` are the other dropped files (a `.bin`, the `.mtl`, images).
/// Returns `{files: [{name, bytes}], warnings: [text]}`, the `.cob` (or `.scn`) first, then its
/// textures; throws `{code: "bad-input", message, file, place}` when the model cannot convert.
#[wasm_bindgen]
pub fn import_to_cob(name: &str, bytes: &[u8], names: Vec<String>, files: Vec<js_sys::Uint8Array>, flavour: &str) -> Result<JsValue, JsError> {
    let usage = |message: String| JsError::new(&json!({ "code": "usage", "message": message, "file": name }).to_string());
    let flavour = match flavour {
        "ascii" => Flavour::Ascii,
        "binary" => Flavour::Binary,
        other => return Err(usage(format!("unknown flavour {other:?}"))),
    };
    let source = cobweb_interop::Source::from_name(name).ok_or_else(|| usage(format!("{name}: not a .glb, .gltf or .obj file")))?;
    let set = cobweb_interop::FileSet(names.into_iter().zip(files.iter().map(|f| f.to_vec())).collect());
    let stem = name.rsplit(['/', '\\']).next().unwrap_or(name);
    let stem = stem.rsplit_once('.').map_or(stem, |(s, _)| s);
    let imported = cobweb_interop::to_cob(bytes, source, stem, &set, flavour).map_err(|e| {
        JsError::new(&json!({ "code": "bad-input", "message": format!("{name}: {e}"), "file": name, "place": e.place }).to_string())
    })?;
    let out = js_sys::Object::new();
    let _ = js_sys::Reflect::set(&out, &"files".into(), &named_files(imported.files).into());
    let warnings = js_sys::Array::new();
    for w in imported.warnings {
        warnings.push(&JsValue::from_str(&format!("{name}: {w}")));
    }
    let _ = js_sys::Reflect::set(&out, &"warnings".into(), &warnings.into());
    Ok(out.into())
}

fn place_json(place: &cobweb_codec::Place) -> Value {
    json!({
        "chunk": place.chunk.map(|(kind, id)| json!({ "type": kind.display(), "id": id })),
        "offset": place.offset,
        // Binary input has no lines.
        "line": (place.line > 0).then_some(place.line),
        "column": (place.line > 0).then_some(place.column),
    })
}

fn error(file: &str, e: &Error) -> JsError {
    let mut v = place_json(&e.place);
    v["code"] = json!(e.code());
    v["cause"] = json!(e.cause.name());
    v["fields"] = serde_json::to_value(&e.cause).unwrap_or(Value::Null);
    v["message"] = json!(format!("{file}: {e}"));
    v["text"] = json!(e.message);
    v["file"] = json!(file);
    JsError::new(&v.to_string())
}

/// A converter error as the codec's are shown: `cause` is `gltf` for the converter's own.
fn gltf_error(file: &str, e: &cobweb_gltf::Error) -> JsError {
    if let cobweb_gltf::Error::Codec(e) = e {
        return error(file, e);
    }
    let place = e.place();
    let mut v = place_json(&place);
    v["code"] = json!(e.code());
    v["cause"] = json!("gltf");
    v["message"] = json!(format!("{file}: {place}: {e}"));
    v["text"] = json!(e.to_string());
    v["file"] = json!(file);
    JsError::new(&v.to_string())
}

fn warning<C: cobweb_codec::Code>(file: &str, w: &Warning<C>) -> Value {
    let mut v = place_json(&w.place);
    v["code"] = json!(w.code.as_str());
    v["message"] = json!(format!("{file}: {w}"));
    v["text"] = json!(w.message);
    v
}

//! Converting one file: bytes in, bytes out, with the warnings both steps gave.

use std::path::Path;

use cobweb_codec::{Flavour, Warning};

use crate::args::{FlavourArg, Target};
use crate::files::{display_name, read_input, texture_dir, write_file, write_output, Input, STDIO};
use crate::report::{guarded, Failure, Reporter};

/// What to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Glb,
    Gltf,
    /// A trueSpace file; `None` keeps the input's flavour.
    Caligari(Option<Flavour>),
    Obj,
    Stl,
}

/// What a conversion writes: the output file, and files that travel with it (an OBJ's .mtl and
/// textures), named relative to the output's folder.
pub struct Output {
    pub main: Main,
    pub beside: Vec<cobweb_interop::OutFile>,
}

/// The output file's contents: a GLB stays in the converter's pieces, written without being
/// copied into one buffer first (24 MB, and its page faults, on the benchmark sphere).
pub enum Main {
    Bytes(Vec<u8>),
    Glb(cobweb_gltf::Glb),
}

impl crate::files::Payload for Main {
    fn write_to(&self, out: &mut dyn std::io::Write) -> std::io::Result<()> {
        match self {
            Main::Bytes(b) => out.write_all(b),
            Main::Glb(g) => g.write_to(out),
        }
    }
}

impl Format {
    pub fn from_target(target: Target, flavour: Option<FlavourArg>) -> Format {
        match target {
            Target::Glb => Format::Glb,
            Target::Gltf => Format::Gltf,
            Target::Ascii => Format::Caligari(Some(Flavour::Ascii)),
            Target::Binary => Format::Caligari(Some(Flavour::Binary)),
            Target::Obj => Format::Obj,
            Target::Stl => Format::Stl,
        }
        .with_flavour(flavour)
    }

    /// From an output file name's extension, case-insensitively.
    pub fn from_extension(path: &str, flavour: Option<FlavourArg>) -> Option<Format> {
        let ext = Path::new(path).extension()?.to_str()?.to_ascii_lowercase();
        let format = match ext.as_str() {
            "glb" => Format::Glb,
            "gltf" => Format::Gltf,
            "cob" | "scn" => Format::Caligari(None),
            "obj" => Format::Obj,
            "stl" => Format::Stl,
            _ => return None,
        };
        Some(format.with_flavour(flavour))
    }

    fn with_flavour(self, flavour: Option<FlavourArg>) -> Format {
        match (self, flavour) {
            (Format::Caligari(None), Some(f)) => Format::Caligari(Some(f.flavour())),
            (other, _) => other,
        }
    }
}

fn resolver(textures: Option<&Path>) -> Box<dyn cobweb_gltf::TextureResolver> {
    match textures {
        Some(dir) => Box::new(cobweb_gltf::DirectoryResolver::new(dir)),
        None => Box::new(cobweb_gltf::NoTextures),
    }
}

/// Decodes `bytes` and produces `format`; `stem` names an OBJ's .mtl, and `output` is where it
/// goes (its textures beside it). The input bytes and the model are dropped as soon as the next
/// step no longer needs them: on a 67 MB file that is most of the peak memory.
pub fn convert_bytes(bytes: Input, format: Format, textures: Option<&Path>, stem: &str, output: &Path) -> Result<(Output, Vec<Warning<&'static str>>), Failure> {
    let mut clock = Phases::start();
    // Only a trueSpace output needs the layout check (how each chunk is written back).
    let decoded = match format {
        Format::Caligari(_) => cobweb_codec::read(&bytes[..]),
        // A GLB has UVs only where there is a texture, an STL none: the rest need not be read.
        Format::Glb | Format::Gltf => cobweb_codec::read_for_conversion_skipping_uvs(&bytes[..], &mut |_, _| {}, &cobweb_gltf::uses_uvs),
        Format::Stl => cobweb_codec::read_for_conversion_skipping_uvs(&bytes[..], &mut |_, _| {}, &|_, _| false),
        Format::Obj => cobweb_codec::read_for_conversion(&bytes[..], &mut |_, _| {}),
    }
    .map_err(Failure::Read)?;
    drop(bytes);
    clock.mark("decode");
    let mut warnings: Vec<_> = decoded.warnings.into_iter().map(Warning::erased).collect();
    let file = decoded.file;
    let out = match format {
        Format::Caligari(flavour) => {
            let written = cobweb_codec::write(&file, flavour.unwrap_or(file.flavour)).map_err(Failure::Convert)?;
            warnings.extend(written.warnings.into_iter().map(Warning::erased));
            Main::Bytes(written.bytes)
        }
        Format::Obj | Format::Stl => {
            let exported = if format == Format::Obj {
                cobweb_interop::obj_out::to_obj_beside(&file, stem, resolver(textures).as_ref(), &|name, bytes| taken(&folder_of(output).join(name), bytes))
            } else {
                cobweb_interop::stl_out::to_stl(&file, stem)
            }
            .map_err(Failure::Convert)?;
            warnings.extend(exported.warnings.into_iter().map(Warning::erased));
            let mut files = exported.files.into_iter();
            let main = files.next().map(|f| f.bytes).unwrap_or_default();
            clock.mark(if format == Format::Obj { "OBJ" } else { "STL" });
            return Ok((Output { main: Main::Bytes(main), beside: files.collect() }, warnings));
        }
        Format::Glb | Format::Gltf => {
            let resolver = resolver(textures);
            if format == Format::Glb {
                let parts = cobweb_gltf::to_glb_parts(&file, resolver.as_ref(), &cobweb_gltf::Options::default()).map_err(Failure::Gltf)?;
                warnings.extend(parts.warnings.into_iter().map(Warning::erased));
                Main::Glb(parts.glb)
            } else {
                let converted = cobweb_gltf::to_gltf(&file, resolver.as_ref()).map_err(Failure::Gltf)?;
                warnings.extend(converted.warnings.into_iter().map(Warning::erased));
                Main::Bytes(converted.bytes)
            }
        }
    };
    clock.mark(if matches!(format, Format::Caligari(_)) { "encode" } else { "glTF" });
    Ok((Output { main: out, beside: Vec::new() }, warnings))
}

/// `COBWEB_TIMINGS=1` prints how long each step of a conversion took, on stderr: what the
/// benchmark's profile section is built from.
pub struct Phases(Option<std::time::Instant>);

impl Phases {
    pub fn start() -> Phases {
        Phases(std::env::var_os("COBWEB_TIMINGS").map(|_| std::time::Instant::now()))
    }

    pub fn mark(&mut self, step: &str) {
        if let Some(since) = self.0 {
            crate::report::to_stderr(&format!("timing: {step} {:.3} s", since.elapsed().as_secs_f64()));
            self.0 = Some(std::time::Instant::now());
        }
    }
}

/// The model format of an input other than trueSpace, by its extension.
pub fn import_source(input: &str) -> Option<cobweb_interop::Source> {
    cobweb_interop::Source::from_name(input)
}

/// A glTF or OBJ input → a trueSpace file (binary unless told), its textures written beside
/// it (at `output`). The files the model refers to are looked up beside the input.
pub fn import_bytes(bytes: &[u8], input: &Path, source: cobweb_interop::Source, format: Format, stem: &str, output: &Path) -> Result<(Output, Vec<String>), Failure> {
    let flavour = match format {
        Format::Caligari(f) => f.unwrap_or(Flavour::Binary),
        _ => return Err(Failure::Other("a glTF or OBJ input converts to a trueSpace file (.cob or .scn) only".into())),
    };
    let dir = input.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf();
    let taken = |name: &str, bytes: &[u8]| taken(&folder_of(output).join(name), bytes);
    let imported = cobweb_interop::to_cob_beside(bytes, source, stem, &cobweb_interop::DirectoryFiles(dir), flavour, &taken).map_err(|e| Failure::Other(e.to_string()))?;
    let mut files = imported.files.into_iter();
    let main = files.next().map(|f| f.bytes).unwrap_or_default();
    Ok((Output { main: Main::Bytes(main), beside: files.collect() }, imported.warnings))
}

/// `cobweb convert INPUT OUTPUT`; true on success.
pub fn run_single(input: &str, output: &str, format: Format, reporter: Reporter) -> bool {
    let name = display_name(input);
    let result = guarded(|| {
        if input != STDIO && output != STDIO && same_file(Path::new(input), Path::new(output)) {
            return Err(Failure::Other(format!("the output {output} is the input itself")));
        }
        if let Some(source) = import_source(input).filter(|_| input != STDIO) {
            let bytes = read_input(input)?;
            let (out, warnings) = import_bytes(&bytes, Path::new(input), source, format, &stem_of(Path::new(output)), Path::new(output))?;
            reporter.warnings(&name, &crate::report::import_warnings(warnings));
            write_output(output, &out.main)?;
            return write_beside(Path::new(output), &out.beside);
        }
        let mut clock = Phases::start();
        let bytes = read_input(input)?;
        clock.mark("read");
        let (out, warnings) = convert_bytes(bytes, format, texture_dir(input).as_deref(), &stem_of(Path::new(output)), Path::new(output))?;
        reporter.warnings(&name, &warnings);
        let mut clock = Phases::start();
        write_output(output, &out.main)?;
        write_beside(Path::new(output), &out.beside)?;
        drop(out);
        clock.mark("write");
        Ok(())
    });
    match result {
        Ok(()) => true,
        Err(failure) => {
            reporter.error(&name, &failure);
            false
        }
    }
}

/// An output's file name without its extension: what an OBJ's .mtl is named after.
pub fn stem_of(output: &Path) -> String {
    output.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "output".into())
}

/// The folder `output`'s companions go to (the current one for a bare name or standard output).
fn folder_of(output: &Path) -> &Path {
    output.parent().unwrap_or(Path::new(""))
}

/// Companions' paths this run has chosen, with a digest of their bytes: a batch converts side by
/// side, and one job must not choose a name another has just chosen for other bytes, before
/// either is written.
static CLAIMED: std::sync::Mutex<std::collections::BTreeMap<std::path::PathBuf, u64>> = std::sync::Mutex::new(std::collections::BTreeMap::new());

/// Whether writing `bytes` to `path` would replace other bytes: a file there already (one that
/// cannot be read counts: it is not ours to overwrite), or a companion this run is writing. A
/// path found free is claimed for `bytes`.
fn taken(path: &Path, bytes: &[u8]) -> bool {
    use std::hash::{Hash, Hasher};
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    bytes.hash(&mut hasher);
    let digest = hasher.finish();
    let mut claimed = CLAIMED.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    if let Some(&other) = claimed.get(path) {
        return other != digest;
    }
    if path.exists() && std::fs::read(path).map_or(true, |there| there != bytes) {
        return true;
    }
    claimed.insert(path.to_path_buf(), digest);
    false
}

/// Writes the files that travel with `output` into its folder.
pub fn write_beside(output: &Path, beside: &[cobweb_interop::OutFile]) -> Result<(), Failure> {
    for f in beside {
        write_file(&folder_of(output).join(&f.name), &f.bytes)?;
    }
    Ok(())
}

/// True when both paths exist and are the same file (writing one would destroy the other).
pub fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

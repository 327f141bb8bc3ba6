//! Reading inputs and writing outputs, where `-` means standard input or output.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use crate::report::Failure;

pub const STDIO: &str = "-";

/// How a file is named in messages.
pub fn display_name(path: &str) -> String {
    if path == STDIO {
        "<stdin>".to_string()
    } else {
        path.to_string()
    }
}

/// An input file's bytes: mapped when large, read otherwise.
pub enum Input {
    Owned(Vec<u8>),
    Mapped(memmap2::Mmap),
}

impl std::ops::Deref for Input {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        match self {
            Input::Owned(bytes) => bytes,
            Input::Mapped(map) => map,
        }
    }
}

/// Below this, reading is as quick as mapping and needs no care.
const MAP_FROM: u64 = 1 << 20;

pub fn read_input(path: &str) -> Result<Input, Failure> {
    if path == STDIO {
        let mut bytes = Vec::new();
        std::io::stdin().lock().read_to_end(&mut bytes).map_err(|error| Failure::Io {
            action: "read",
            path: "standard input".to_string(),
            error,
        })?;
        return Ok(Input::Owned(bytes));
    }
    read_file(Path::new(path))
}

/// Large files are mapped rather than read: reading a 70 MB file into a fresh buffer costs
/// more (a page fault and a copy per 4 KiB) than the ASCII parser's whole first pass.
pub fn read_file(path: &Path) -> Result<Input, Failure> {
    let io = |error| Failure::Io { action: "read", path: path.display().to_string(), error };
    let file = std::fs::File::open(path).map_err(io)?;
    let len = file.metadata().map_err(io)?.len();
    if len >= MAP_FROM {
        // SAFETY: the map is read-only and private to this process. Another process truncating
        // the file while we read it would be a SIGBUS, as it is for every tool that maps its
        // input (ripgrep, git); converting files that are being rewritten is not supported.
        let map = unsafe { memmap2::MmapOptions::new().populate().map(&file) };
        if let Ok(map) = map {
            return Ok(Input::Mapped(map));
        }
    }
    let mut bytes = Vec::with_capacity(len as usize);
    let mut file = file;
    file.read_to_end(&mut bytes).map_err(io)?;
    Ok(Input::Owned(bytes))
}

/// What can be written to an output: bytes, or a GLB still in pieces.
pub trait Payload {
    fn write_to(&self, out: &mut dyn Write) -> std::io::Result<()>;
}

impl Payload for [u8] {
    fn write_to(&self, out: &mut dyn Write) -> std::io::Result<()> {
        out.write_all(self)
    }
}

impl Payload for Vec<u8> {
    fn write_to(&self, out: &mut dyn Write) -> std::io::Result<()> {
        out.write_all(self)
    }
}

impl Payload for cobweb_gltf::Glb {
    fn write_to(&self, out: &mut dyn Write) -> std::io::Result<()> {
        cobweb_gltf::Glb::write_to(self, out)
    }
}

pub fn write_output(path: &str, bytes: &(impl Payload + ?Sized)) -> Result<(), Failure> {
    if path == STDIO {
        let mut out = std::io::stdout().lock();
        bytes.write_to(&mut out).and_then(|_| out.flush()).map_err(|error| Failure::Io {
            action: "write",
            path: "standard output".to_string(),
            error,
        })
    } else {
        write_file(Path::new(path), bytes)
    }
}

/// Writes a file, creating the folders it needs. A file already there is written over in place
/// and then cut to the new length, not emptied first: on ext4 (mounted with `discard`, as here)
/// emptying a 23.5 MB GLB and writing it again took 11-17 ms, writing over it 3-4 ms, since
/// emptying frees and discards its blocks and the write then allocates them again. Converting
/// to the same output again is what a user does after each change of the model.
pub fn write_file(path: &Path, bytes: &(impl Payload + ?Sized)) -> Result<(), Failure> {
    let io = |error| Failure::Io { action: "write", path: path.display().to_string(), error };
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(io)?;
    }
    let mut file = std::fs::OpenOptions::new().write(true).create(true).open(path).map_err(io)?;
    let regular = file.metadata().map_err(io)?.is_file();
    if !regular {
        // A FIFO or a device (`/dev/null`) has no length to cut.
        return bytes.write_to(&mut file).map_err(io);
    }
    let written = bytes.write_to(&mut file);
    // Cut after what was written even when the write failed, so that no old bytes trail it.
    let end = std::io::Seek::stream_position(&mut file).map_err(io)?;
    file.set_len(end).map_err(io)?;
    written.map_err(io)
}

/// The folder textures are looked up in: the input's own. Standard input has none.
pub fn texture_dir(path: &str) -> Option<PathBuf> {
    if path == STDIO {
        return None;
    }
    let parent = Path::new(path).parent()?;
    Some(if parent.as_os_str().is_empty() { PathBuf::from(".") } else { parent.to_path_buf() })
}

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

pub fn read_input(path: &str) -> Result<Vec<u8>, Failure> {
    if path == STDIO {
        let mut bytes = Vec::new();
        std::io::stdin().lock().read_to_end(&mut bytes).map_err(|error| Failure::Io {
            action: "read",
            path: "standard input".to_string(),
            error,
        })?;
        Ok(bytes)
    } else {
        std::fs::read(path).map_err(|error| Failure::Io { action: "read", path: path.to_string(), error })
    }
}

pub fn write_output(path: &str, bytes: &[u8]) -> Result<(), Failure> {
    if path == STDIO {
        let mut out = std::io::stdout().lock();
        out.write_all(bytes).and_then(|_| out.flush()).map_err(|error| Failure::Io {
            action: "write",
            path: "standard output".to_string(),
            error,
        })
    } else {
        write_file(Path::new(path), bytes)
    }
}

/// Writes a file, creating the folders it needs.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    let io = |error| Failure::Io { action: "write", path: path.display().to_string(), error };
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(io)?;
    }
    std::fs::write(path, bytes).map_err(io)
}

/// The folder textures are looked up in: the input's own. Standard input has none.
pub fn texture_dir(path: &str) -> Option<PathBuf> {
    if path == STDIO {
        return None;
    }
    let parent = Path::new(path).parent()?;
    Some(if parent.as_os_str().is_empty() { PathBuf::from(".") } else { parent.to_path_buf() })
}

//! effectc's runtime (a skeleton until the runtime issue): it will load the bundles `effectc
//! compile` writes, bind textures to units as glActiveTexture/glBindTexture did, and render frames
//! headlessly with wgpu. For now it reads a bundle and the shader files it names, which is the
//! part that depends only on the compiler's output format.

use std::path::{Path, PathBuf};

use effectc_compiler::Bundle;

/// A bundle with its shaders read from beside it.
#[derive(Debug)]
pub struct LoadedBundle {
    pub bundle: Bundle,
    /// Per shader of the bundle, in order: its WGSL text and SPIR-V words.
    pub shaders: Vec<(String, Vec<u32>)>,
}

/// Why a bundle could not be loaded.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LoadError {
    #[error("cannot read `{path}`: {source}")]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("`{path}` is not an effectc bundle: {message}")]
    Format { path: PathBuf, message: String },
}

/// Reads `NAME.bundle.ron` and the WGSL and SPIR-V files it names.
///
/// # Errors
/// A file is missing or unreadable, the bundle does not parse, or a SPIR-V file is not whole words.
pub fn load_bundle(path: &Path) -> Result<LoadedBundle, LoadError> {
    let read = |p: &Path| {
        std::fs::read(p).map_err(|source| LoadError::Read {
            path: p.to_path_buf(),
            source,
        })
    };
    let text = String::from_utf8_lossy(&read(path)?).into_owned();
    let bundle = Bundle::from_ron(&text).map_err(|e| LoadError::Format {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut shaders = Vec::new();
    for s in &bundle.shaders {
        let wgsl = String::from_utf8_lossy(&read(&dir.join(&s.wgsl))?).into_owned();
        let spv_path = dir.join(&s.spirv);
        let bytes = read(&spv_path)?;
        if bytes.len() % 4 != 0 {
            return Err(LoadError::Format {
                path: spv_path,
                message: format!(
                    "{} bytes is not a whole number of SPIR-V words",
                    bytes.len()
                ),
            });
        }
        let words = bytes
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        shaders.push((wgsl, words));
    }
    Ok(LoadedBundle { bundle, shaders })
}

//! Where the compiler's inputs are read from: the disk, or files held in memory.
//!
//! Every read of an input (an effect, a stage, an `#include`, the metadata and canonical paths
//! that confinement looks at) goes through this module. By default it reads the disk. Inside
//! [`in_memory`] it reads the files given instead, and nothing else: the playground compiles
//! the user's edited buffers in a browser this way (wasm32 has no file system), and so can an
//! editor or a test. Paths there stand in a virtual root folder `/`, the working folder: a
//! relative path is joined to it and everything is made canonical by its text alone
//! (`a/./b/../c` is `/a/c`). Nothing outside the files given can be read, so confinement there
//! has nothing to refuse.
//!
//! Consumes paths; produces bytes, lengths and canonical paths.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::io::{Error, ErrorKind, Result};
use std::path::{Component, Path, PathBuf};
use std::rc::Rc;

thread_local! {
    /// The files [`in_memory`] gave, while it runs.
    static MEMORY: RefCell<Option<Rc<Memory>>> = const { RefCell::new(None) };
}

/// Files by canonical path.
type Memory = BTreeMap<PathBuf, Vec<u8>>;

/// Runs `f` with the compiler reading `files` (path → contents) instead of the disk.
pub fn in_memory<R>(
    files: impl IntoIterator<Item = (PathBuf, Vec<u8>)>,
    f: impl FnOnce() -> R,
) -> R {
    let memory: Memory = files
        .into_iter()
        .map(|(p, bytes)| (rooted(&p), bytes))
        .collect();
    let previous = MEMORY.with(|m| m.replace(Some(Rc::new(memory))));
    // Restored however `f` ends, so a nested or a failed call leaves no files behind.
    struct Restore(Option<Rc<Memory>>);
    impl Drop for Restore {
        fn drop(&mut self) {
            let previous = self.0.take();
            MEMORY.with(|m| *m.borrow_mut() = previous);
        }
    }
    let _restore = Restore(previous);
    f()
}

fn memory() -> Option<Rc<Memory>> {
    MEMORY.with(|m| m.borrow().clone())
}

/// A path in memory: joined to the virtual root and normalized.
fn rooted(p: &Path) -> PathBuf {
    lexical(&Path::new("/").join(p))
}

/// `p` made absolute: joined to the working folder (in memory, the virtual root).
pub fn absolute(p: &Path) -> PathBuf {
    match memory() {
        Some(_) => rooted(p),
        None => std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()),
    }
}

fn not_found(path: &Path) -> Error {
    Error::new(
        ErrorKind::NotFound,
        format!("no file `{}` among the files given", path.display()),
    )
}

/// The size of a regular file, in bytes.
///
/// # Errors
/// The file is missing or unreadable, or not a regular file.
pub fn len(path: &Path) -> Result<u64> {
    match memory() {
        Some(m) => m
            .get(&rooted(path))
            .map(|b| b.len() as u64)
            .ok_or_else(|| not_found(path)),
        None => {
            let meta = std::fs::metadata(path)?;
            if !meta.is_file() {
                return Err(Error::other(
                    "not a regular file (a folder, a device or a pipe)",
                ));
            }
            Ok(meta.len())
        }
    }
}

/// Whether `path` is a regular file.
pub fn is_file(path: &Path) -> bool {
    match memory() {
        Some(m) => m.contains_key(&rooted(path)),
        None => path.is_file(),
    }
}

/// The canonical form of a path: symlinks resolved on the disk; in memory, the path itself,
/// made absolute and normalized by its text, if such a file or folder was given.
///
/// # Errors
/// Nothing is at the path.
pub fn canonicalize(path: &Path) -> Result<PathBuf> {
    match memory() {
        Some(m) => {
            let p = rooted(path);
            let exists = m.contains_key(&p) || m.keys().any(|k| k.starts_with(&p));
            if exists { Ok(p) } else { Err(not_found(path)) }
        }
        None => std::fs::canonicalize(path),
    }
}

/// Reads a whole regular file of at most `limit` bytes. On the disk, folders, devices and pipes
/// are refused before they are opened (reading `/dev/zero` never ends; opening a pipe waits for a
/// writer), and a file that grows past the limit while it is read is refused too.
///
/// # Errors
/// The file is missing or unreadable, not a regular file, or over `limit` bytes.
pub fn read(path: &Path, limit: u64) -> Result<Vec<u8>> {
    use std::io::Read;
    let too_large = |size: u64| {
        Error::other(format!(
            "the file is {size} bytes; the limit is {limit} bytes"
        ))
    };
    let size = len(path)?;
    if size > limit {
        return Err(too_large(size));
    }
    if let Some(m) = memory() {
        return m.get(&rooted(path)).cloned().ok_or_else(|| not_found(path));
    }
    let mut bytes = Vec::with_capacity(usize::try_from(size).unwrap_or(0));
    std::fs::File::open(path)?
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64));
    }
    Ok(bytes)
}

/// `a/./b/../c` → `a/c`, by the text alone.
pub fn lexical(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => match out.components().next_back() {
                Some(Component::Normal(_)) => {
                    out.pop();
                }
                Some(Component::RootDir | Component::Prefix(_)) => {}
                _ => out.push(".."),
            },
            c => out.push(c),
        }
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_files_are_read_instead_of_the_disk_and_only_inside() {
        let files = [(PathBuf::from("fx/a.frag"), b"void main() {}".to_vec())];
        in_memory(files, || {
            assert_eq!(len(Path::new("fx/./a.frag")).ok(), Some(14));
            assert!(is_file(Path::new("fx/sub/../a.frag")));
            assert!(!is_file(Path::new("Cargo.toml")));
            assert!(read(Path::new("fx/a.frag"), 10).is_err());
            assert_eq!(
                read(Path::new("fx/a.frag"), 100).ok(),
                Some(b"void main() {}".to_vec())
            );
            assert_eq!(
                canonicalize(Path::new("fx")).ok(),
                Some(PathBuf::from("/fx"))
            );
            assert_eq!(absolute(Path::new("fx/../b")), PathBuf::from("/b"));
            assert!(canonicalize(Path::new("nowhere")).is_err());
        });
        // Outside, the disk again.
        assert!(is_file(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("Cargo.toml")
                .as_path()
        ));
    }
}

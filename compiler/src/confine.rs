//! Confinement: an effect or a scene reads only files inside its root folder tree.
//!
//! The root of a file named on the command line is the nearest folder at or above the file's
//! own folder that holds a [`ROOT_MARKER`] file, or else the file's own folder. A path written in
//! an input (a stage file, an `#include`, a scene's effect, texture or mesh) is refused when it
//! is absolute, when its `..` steps leave the root, or when a symlink on the way leads outside
//! the root. [`Access::Anywhere`] (`--allow-outside`) lifts the rule.
//!
//! A refusal is decided before the file is opened, so its error never shows the file's contents.

use std::fmt;
use std::path::{Component, Path, PathBuf};

/// A file of this name makes its folder the root of every effect and scene below it (the
/// effect library keeps one, so its scenes in `scenes/` may name `../skybox.ron`).
pub const ROOT_MARKER: &str = ".effectc-root";

/// Which files an input may read.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Access {
    /// Inside the root found from the input's own path (see the module documentation).
    #[default]
    Confined,
    /// Inside this folder tree, whatever the input's own root (a caller's project folder).
    Within(PathBuf),
    /// Anywhere (`--allow-outside`).
    Anywhere,
}

impl Access {
    /// [`Access::Anywhere`] with `--allow-outside`, else [`Access::Confined`].
    pub fn allowing_outside(allow: bool) -> Access {
        if allow {
            Access::Anywhere
        } else {
            Access::Confined
        }
    }

    /// The folder tree `input` may read from, or `None` for anywhere.
    pub fn root_for(&self, input: &Path) -> Option<Root> {
        match self {
            Access::Confined => Some(Root::for_file(input)),
            Access::Within(dir) => Some(Root::new(dir)),
            Access::Anywhere => None,
        }
    }
}

/// Why a path was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    Absolute,
    ParentEscape,
    SymlinkEscape,
}

impl Rule {
    pub fn describe(self) -> &'static str {
        match self {
            Rule::Absolute => "absolute paths are not allowed",
            Rule::ParentEscape => "its `..` steps leave the root folder",
            Rule::SymlinkEscape => "a symlink on the way leads outside the root folder",
        }
    }
}

/// A path an input may not read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Violation {
    /// The path as written (or, for an include, as resolved).
    pub path: String,
    pub rule: Rule,
    /// The root folder, as the user named it where possible.
    pub root: PathBuf,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "`{}` is outside the root folder `{}`: {}",
            self.path,
            self.root.display(),
            self.rule.describe()
        )
    }
}

impl Violation {
    /// The advice printed under the error.
    pub fn help() -> String {
        format!(
            "an input reads only files below its root: its own folder, or the nearest folder \
             above it that holds a `{ROOT_MARKER}` file; pass --allow-outside to read it anyway"
        )
    }
}

/// A confinement root: the folder as named, that name made absolute (by its text), and its
/// canonical form.
#[derive(Clone, Debug)]
pub struct Root {
    shown: PathBuf,
    named: PathBuf,
    canonical: PathBuf,
}

impl Root {
    pub fn new(dir: &Path) -> Root {
        let shown = if dir.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            dir.to_path_buf()
        };
        let canonical = crate::files::canonicalize(&shown).unwrap_or_else(|_| absolute(&shown));
        Root::with(shown, canonical)
    }

    fn with(shown: PathBuf, canonical: PathBuf) -> Root {
        Root {
            named: lexical(&absolute(&shown)),
            shown,
            canonical,
        }
    }

    /// The root of a file named on the command line (see the module documentation).
    pub fn for_file(file: &Path) -> Root {
        let own = Root::new(file.parent().unwrap_or(Path::new("")));
        let mut dir = own.canonical.as_path();
        let mut ups = PathBuf::new();
        loop {
            if crate::files::is_file(&dir.join(ROOT_MARKER)) {
                let shown = if ups.as_os_str().is_empty() {
                    own.shown.clone()
                } else {
                    own.shown.join(&ups)
                };
                return Root::with(lexical(&shown), dir.to_path_buf());
            }
            match dir.parent() {
                Some(p) => {
                    dir = p;
                    ups.push("..");
                }
                None => return own,
            }
        }
    }

    pub fn path(&self) -> &Path {
        &self.shown
    }

    /// `written`, as found in a file in folder `base`, joined to `base` — or why it may not be
    /// read. Nothing is opened; only path metadata is looked at.
    ///
    /// # Errors
    /// The path is absolute, leaves the root by `..`, or leads out of it through a symlink.
    pub fn resolve(&self, base: &Path, written: &str) -> Result<PathBuf, Violation> {
        let w = Path::new(written);
        let rooted = w
            .components()
            .any(|c| matches!(c, Component::Prefix(_) | Component::RootDir));
        if rooted || w.is_absolute() {
            return Err(self.violation(written, Rule::Absolute));
        }
        let joined = base.join(w);
        self.check(&joined, written)?;
        Ok(joined)
    }

    /// Checks a path already joined to its base (an `#include` resolved by the preprocessor).
    ///
    /// # Errors
    /// As [`Root::resolve`]; an absolute path outside the root counts as absolute unless it has
    /// `..` steps.
    pub fn check(&self, joined: &Path, shown: &str) -> Result<(), Violation> {
        let lexical_path = lexical(&absolute(joined));
        // The path by its text: canonical bases (as the preprocessor gives) and bases the user
        // named (relative, possibly through a symlinked checkout) both count.
        let inside = self.contains(&lexical_path);
        if !inside {
            let climbs = Path::new(shown)
                .components()
                .any(|c| c == Component::ParentDir);
            let rule = if climbs {
                Rule::ParentEscape
            } else {
                Rule::Absolute
            };
            return Err(self.violation(shown, rule));
        }
        // The path as the file system resolves it: the deepest part inside the root that
        // exists (where nothing exists, the read fails as not found).
        // Not the lexical form: the system resolves `link/..` from where the link leads.
        let mut probe = absolute(joined);
        while self.contains(&probe) {
            if let Ok(real) = crate::files::canonicalize(&probe) {
                if !real.starts_with(&self.canonical) {
                    return Err(self.violation(shown, Rule::SymlinkEscape));
                }
                return Ok(());
            }
            if !probe.pop() {
                break;
            }
        }
        Ok(())
    }

    /// Whether `path` is below the root by its text, in either the canonical or the named form.
    fn contains(&self, path: &Path) -> bool {
        path.starts_with(&self.canonical) || path.starts_with(&self.named)
    }

    fn violation(&self, path: &str, rule: Rule) -> Violation {
        Violation {
            path: path.to_string(),
            rule,
            root: self.shown.clone(),
        }
    }
}

/// Reads a whole regular file of at most `limit` bytes ([`files::read`](crate::files::read)).
///
/// # Errors
/// The file is missing or unreadable, not a regular file, or over `limit` bytes.
pub fn read_file(path: &Path, limit: u64) -> std::io::Result<Vec<u8>> {
    crate::files::read(path, limit)
}

/// A folder that relative paths are read from, and the root they must stay inside.
#[derive(Clone, Debug)]
pub struct Folder {
    pub dir: PathBuf,
    /// `None`: anywhere.
    pub root: Option<Root>,
}

impl Folder {
    /// The folder of `file`, confined as `access` says.
    pub fn of_file(file: &Path, access: &Access) -> Folder {
        Folder {
            dir: file.parent().unwrap_or(Path::new("")).to_path_buf(),
            root: access.root_for(file),
        }
    }

    /// `written` joined to the folder, if it may be read.
    ///
    /// # Errors
    /// See [`Root::resolve`].
    pub fn resolve(&self, written: &str) -> Result<PathBuf, Violation> {
        match &self.root {
            Some(root) => root.resolve(&self.dir, written),
            None => Ok(self.dir.join(written)),
        }
    }
}

fn absolute(p: &Path) -> PathBuf {
    crate::files::absolute(p)
}

use crate::files::lexical;

#[cfg(test)]
mod tests {
    use super::*;

    fn root(dir: &str) -> Root {
        Root::new(Path::new(dir))
    }

    #[test]
    fn each_rule_by_the_path_alone() {
        // A root that does not exist: only the text of the path decides.
        let r = root("/nonexistent/lib");
        let base = Path::new("/nonexistent/lib/sub");
        assert!(r.resolve(base, "a.glsl").is_ok());
        assert!(r.resolve(base, "../b/./c.glsl").is_ok());
        assert!(r.resolve(base, "x/../../a.glsl").is_ok());
        let rule = |w: &str| r.resolve(base, w).map_err(|v| v.rule).err();
        assert_eq!(rule("/etc/passwd"), Some(Rule::Absolute));
        assert_eq!(rule("../../x.glsl"), Some(Rule::ParentEscape));
        assert_eq!(rule("a/../../../x.glsl"), Some(Rule::ParentEscape));
        let v = r.resolve(base, "../../x.glsl").err().map(|v| v.to_string());
        assert_eq!(
            v.as_deref(),
            Some(
                "`../../x.glsl` is outside the root folder `/nonexistent/lib`: its `..` steps leave the root folder"
            )
        );
    }

    #[test]
    fn access_picks_the_root() {
        let file = Path::new("/nonexistent/lib/fx.ron");
        let within = Access::Within(PathBuf::from("/nonexistent"));
        assert_eq!(
            within.root_for(file).map(|r| r.path().to_path_buf()),
            Some(PathBuf::from("/nonexistent"))
        );
        assert_eq!(
            Access::Confined
                .root_for(file)
                .map(|r| r.path().to_path_buf()),
            Some(PathBuf::from("/nonexistent/lib"))
        );
        assert!(Access::Anywhere.root_for(file).is_none());
        let f = Folder::of_file(file, &Access::Anywhere);
        assert_eq!(
            f.resolve("/etc/passwd").ok(),
            Some(PathBuf::from("/etc/passwd"))
        );
    }

    #[test]
    fn lexical_normalises() {
        assert_eq!(lexical(Path::new("a/./b/../c")), PathBuf::from("a/c"));
        assert_eq!(lexical(Path::new("a/../..")), PathBuf::from(".."));
        assert_eq!(lexical(Path::new("/a/../../b")), PathBuf::from("/b"));
    }
}

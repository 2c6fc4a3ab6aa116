//! `effectc watch`: compiles effects, then compiles them again whenever a file they read
//! changes (the effect, its stages, every `#include`), and renders a scene's frame after each
//! good round.
//!
//! Each round is `effectc compile`'s: the cache skips every effect whose inputs are unchanged,
//! so only what changed is compiled, and a failed compile writes nothing, so the last good
//! outputs stay. Diagnostics go to stderr as they come; one status line per round goes to
//! stdout (with `--message-format json`, one JSON object per round and line instead, its
//! diagnostics in it). A bad edit never ends the watch; only an error of the watcher itself
//! does.
//!
//! Consumes file-system events (notify: writes, creations, removals and renames, not reads;
//! a round starts when they have been quiet for [`DEBOUNCE`]); produces the outputs, the frame,
//! and lines.

use std::collections::BTreeSet;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Duration;

use effectc_compiler::{self as compiler, Options};
use effectc_runtime::{Backend, Gpu, Scene, scene};
use notify::{EventKind, RecursiveMode, Watcher as _};

use crate::{CompileArgs, Reporter};

#[derive(clap::Args)]
pub struct WatchArgs {
    #[command(flatten)]
    pub compile: CompileArgs,
    /// Output folder.
    #[arg(short, long, default_value = "out")]
    pub output: PathBuf,
    /// A scene to render after each good round.
    #[arg(long, requires = "frame")]
    pub render: Option<PathBuf>,
    /// The PNG the scene's frame is written to.
    #[arg(long)]
    pub frame: Option<PathBuf>,
}

/// How long the file system must be quiet before a round starts (an editor's save is often
/// several writes).
const DEBOUNCE: Duration = Duration::from_millis(150);

/// Runs until the watcher fails (or the process is stopped).
pub fn run(
    args: &WatchArgs,
    allow_outside: bool,
    out: &mut dyn Write,
    reporter: &mut Reporter,
) -> u8 {
    // A JSON round carries its own diagnostics: the reporter collects them, the round takes them.
    let json = reporter.json;
    let access = compiler::confine::Access::allowing_outside(allow_outside);
    let options = match crate::compile_options(&args.compile, &access, true) {
        Ok(o) => o,
        Err(e) => {
            let _ = writeln!(reporter.err, "error: {e}");
            return 2;
        }
    };
    let (tx, rx) = std::sync::mpsc::channel();
    let mut watcher = match notify::recommended_watcher(tx) {
        Ok(w) => w,
        Err(e) => {
            let _ = writeln!(reporter.err, "error: cannot watch files: {e}");
            return 1;
        }
    };
    let mut gpu = None;
    let mut watched: BTreeSet<PathBuf> = BTreeSet::new();
    // Every file a compile or the scene read, over all rounds (a failed compile, what it read
    // before it failed).
    let mut read: Vec<PathBuf> = Vec::new();
    let ours = Ours::new(&args.output, args.frame.as_deref());
    for round in 1.. {
        // The folders are watched before the round's compile (and before its line says it is
        // done), so an edit made as soon as the line appears is seen.
        watch_folders(&mut watcher, &mut watched, args, &read, reporter);
        let mut line = compile_round(args, &options, reporter, &mut read);
        if line.failed == 0
            && let (Some(scene_path), Some(frame)) = (&args.render, &args.frame)
        {
            line.rendered = Some(render(
                scene_path,
                frame,
                allow_outside,
                &mut gpu,
                &mut read,
            ));
        }
        read.sort();
        read.dedup();
        watch_folders(&mut watcher, &mut watched, args, &read, reporter);
        if json {
            let diagnostics = std::mem::take(&mut reporter.items);
            let _ = writeln!(out, "{}", line.to_json(round, diagnostics));
        } else {
            let _ = writeln!(out, "round {round}: {line}");
        }
        let _ = out.flush();
        // Wait for a change to something that is not one of our own outputs, then for quiet.
        // A change of metadata alone (times, permissions: what a read or a `touch` does) changes
        // nothing a compile reads, and the cache compares contents anyway.
        let relevant = |event: &notify::Event| {
            let changes = match event.kind {
                EventKind::Modify(notify::event::ModifyKind::Metadata(_)) => false,
                EventKind::Create(_) | EventKind::Modify(_) | EventKind::Remove(_) => true,
                _ => false,
            };
            changes && event.paths.iter().any(|p| !ours.contains(p))
        };
        loop {
            match rx.recv() {
                Ok(Ok(event)) if relevant(&event) => break,
                Ok(Ok(_)) => {}
                Ok(Err(e)) => {
                    let _ = writeln!(reporter.err, "warning: the watcher reported: {e}");
                }
                Err(_) => {
                    let _ = writeln!(reporter.err, "error: the file watcher stopped");
                    return 1;
                }
            }
        }
        while rx.recv_timeout(DEBOUNCE).is_ok() {}
    }
    0
}

/// Watches every folder holding a file any compile read (and the inputs themselves, which a
/// failed compile may not have listed) that is not watched yet. A folder that is gone (a branch
/// switch, a folder moved away) loses its watch with it: it is dropped, and its nearest
/// existing ancestor watched instead, so the folder coming back starts a round that watches it
/// again.
fn watch_folders(
    watcher: &mut notify::RecommendedWatcher,
    watched: &mut BTreeSet<PathBuf>,
    args: &WatchArgs,
    read: &[PathBuf],
    reporter: &mut Reporter,
) {
    let gone: Vec<PathBuf> = watched.iter().filter(|f| !f.is_dir()).cloned().collect();
    for f in gone {
        let _ = watcher.unwatch(&f);
        watched.remove(&f);
    }
    let folders: BTreeSet<PathBuf> = args
        .compile
        .paths
        .iter()
        .chain(args.render.iter())
        .chain(read.iter())
        .filter_map(|p| folder_of(p))
        .map(|f| {
            // A relative folder's last ancestor is the empty path: the current folder.
            let here = f.ancestors().find(|a| a.is_dir()).map(Path::to_path_buf);
            here.unwrap_or_else(|| PathBuf::from("."))
        })
        .collect();
    for f in folders {
        if watched.contains(&f) {
            continue;
        }
        match watcher.watch(&f, RecursiveMode::NonRecursive) {
            Ok(()) => {
                watched.insert(f);
            }
            Err(e) => {
                let _ = writeln!(reporter.err, "warning: cannot watch `{}`: {e}", f.display());
            }
        }
    }
}

/// What one round did, as its status line says it.
struct Round {
    compiled: usize,
    unchanged: usize,
    failed: usize,
    rendered: Option<Result<String, String>>,
}

impl Round {
    /// The round as one JSON object: `round`, the counts, `diagnostics` (as `compile`'s JSON
    /// prints them) and `rendered` (`{"frame": PATH}`, `{"error": TEXT}` or `null`).
    fn to_json(&self, round: u64, diagnostics: Vec<serde_json::Value>) -> serde_json::Value {
        let rendered = match &self.rendered {
            Some(Ok(frame)) => serde_json::json!({ "frame": frame }),
            Some(Err(e)) => serde_json::json!({ "error": e }),
            None => serde_json::Value::Null,
        };
        serde_json::json!({
            "round": round,
            "compiled": self.compiled,
            "unchanged": self.unchanged,
            "failed": self.failed,
            "diagnostics": diagnostics,
            "rendered": rendered,
        })
    }
}

impl std::fmt::Display for Round {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} compiled, {} unchanged, {} failed",
            self.compiled, self.unchanged, self.failed
        )?;
        if self.failed > 0 {
            write!(f, " (the last good outputs kept)")?;
        }
        match &self.rendered {
            Some(Ok(frame)) => write!(f, "; rendered {frame}"),
            Some(Err(e)) => write!(f, "; the frame was not rendered (the last one kept): {e}"),
            None => Ok(()),
        }
    }
}

/// Compiles what changed into the output folder, as `effectc compile` does; adds every file
/// read to `read`.
fn compile_round(
    args: &WatchArgs,
    options: &Options,
    reporter: &mut Reporter,
    read: &mut Vec<PathBuf>,
) -> Round {
    let mut round = Round {
        compiled: 0,
        unchanged: 0,
        failed: 0,
        rendered: None,
    };
    for path in &args.compile.paths {
        match crate::compile_input(path, &args.compile, Some(&args.output), options, reporter) {
            // A first round that finds everything up to date still follows every file read.
            crate::Compiled::Unchanged { read: r } => {
                read.extend(r);
                round.unchanged += 1;
            }
            crate::Compiled::Done { read: r } => {
                read.extend(r);
                round.compiled += 1;
            }
            crate::Compiled::Failed { read: r } => {
                read.extend(r);
                round.failed += 1;
            }
        }
    }
    round
}

/// Renders the scene strictly (an object that fails keeps the last frame) to `frame`.
fn render(
    scene_path: &Path,
    frame: &Path,
    allow_outside: bool,
    gpu: &mut Option<Gpu>,
    read: &mut Vec<PathBuf>,
) -> Result<String, String> {
    let gpu = match gpu {
        Some(g) => g,
        None => gpu.insert(Gpu::new(Backend::Auto).map_err(|e| e.to_string())?),
    };
    let options = scene::Options {
        allow_outside,
        ..Default::default()
    };
    let file = scene::SceneFile::read(scene_path).map_err(|e| e.to_string())?;
    let dir = folder_of(scene_path).unwrap_or_default();
    read.extend(file.objects.iter().map(|o| dir.join(&o.effect)));
    let mut scene = Scene::from_file(gpu, file, scene_path, &options).map_err(|e| e.to_string())?;
    let f = scene.render(gpu).map_err(|e| e.to_string())?;
    f.save_png(frame).map_err(|e| e.to_string())?;
    Ok(frame.display().to_string())
}

/// The folder a file is in (`.` for a bare name).
fn folder_of(p: &Path) -> Option<PathBuf> {
    let parent = p.parent()?;
    Some(if parent.as_os_str().is_empty() {
        PathBuf::from(".")
    } else {
        parent.to_path_buf()
    })
}

/// The watch's own outputs, whose events start no round: the output folder, the frame and the
/// temporary files they are written through.
struct Ours {
    output: PathBuf,
    frame: Option<PathBuf>,
}

impl Ours {
    fn new(output: &Path, frame: Option<&Path>) -> Ours {
        Ours {
            output: output.to_path_buf(),
            frame: frame.map(Path::to_path_buf),
        }
    }

    fn contains(&self, path: &Path) -> bool {
        // Canonical each time: the output folder appears with the first round's writes, and
        // the temporary files are gone by the time their events arrive.
        let canonical = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
        let in_folder = |p: &Path| match (folder_of(p), p.file_name()) {
            (Some(d), Some(n)) => canonical(&d).join(n),
            _ => p.to_path_buf(),
        };
        let path = in_folder(path);
        if path.starts_with(canonical(&self.output)) {
            return true;
        }
        // The frame, or a temporary file beside it named after it.
        self.frame.as_deref().map(in_folder).is_some_and(|f| {
            path.parent() == f.parent()
                && path
                    .file_name()
                    .zip(f.file_name())
                    .is_some_and(|(n, name)| n.to_string_lossy().contains(&*name.to_string_lossy()))
        })
    }
}

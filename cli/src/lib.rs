//! The `effectc` command line as a library: [`run`] takes the arguments and two writers and
//! returns the exit code (0 success, 1 an input error, 2 a usage error). `main.rs` hands it the
//! process's stdout and stderr; the tests hand it buffers.

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::{Parser, Subcommand, ValueEnum};

mod playground;
mod render;
mod watch;
use effectc_compiler::{self as compiler, Diagnostic, Options, Output, Sources, Stage, Targets};

/// `0.1.0 (naga 30.0.2, wgpu 30.0.2)`: the releases it is built against (`concat!` takes
/// literals only; a test holds them to Cargo.lock).
const VERSION: &str = concat!(env!("CARGO_PKG_VERSION"), " (naga 30.0.2, wgpu 30.0.2)");

#[derive(Parser)]
#[command(
    name = "effectc",
    version = VERSION,
    about = "Compiles classic OpenGL GLSL texture-mapping effects to validated WGSL and SPIR-V"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// How diagnostics are printed.
    #[arg(long, value_enum, default_value_t = MessageFormat::Human, global = true)]
    message_format: MessageFormat,
    /// Colour diagnostics: auto (on a terminal), always, never.
    #[arg(long, value_enum, default_value_t = Color::Auto, global = true)]
    color: Color,
    /// Let effects and scenes read files outside their root folder (absolute paths, `..`
    /// above the root, symlinks leading out). Off: such a path is an error naming it.
    #[arg(long, global = true)]
    allow_outside: bool,
}

#[derive(Clone, Copy, ValueEnum, PartialEq)]
enum MessageFormat {
    Human,
    Json,
}

#[derive(Clone, Copy, ValueEnum, PartialEq)]
enum Color {
    Auto,
    Always,
    Never,
}

#[derive(Clone, Copy, ValueEnum)]
enum StageArg {
    Vert,
    Frag,
}

#[derive(clap::Args)]
struct CompileArgs {
    /// Effect files (.ron) or single shaders (.vert .frag .vs .fs .glsl .wgsl ...).
    #[arg(required = true)]
    paths: Vec<PathBuf>,
    /// Stage of single shaders whose extension does not say.
    #[arg(long, value_enum)]
    stage: Option<StageArg>,
    /// Comma-separated targets: wgsl,spirv,glsl,msl,hlsl (default wgsl,spirv).
    #[arg(long, default_value = "wgsl,spirv")]
    target: String,
    /// Enable an effect feature (repeatable).
    #[arg(long = "feature")]
    features: Vec<String>,
    /// Treat warnings as errors.
    #[arg(long)]
    deny_warnings: bool,
    /// Make a derivative operation in non-uniform control flow (W0030) an error, as an effect's
    /// `uniformity: Strict` does.
    #[arg(long)]
    strict_uniformity: bool,
    /// Compile every input even where the output folder's cache says it is unchanged.
    #[arg(long)]
    force: bool,
    /// Sync every output to the disk before renaming it into place, so a power loss leaves the
    /// old file or the new one (the rename is atomic either way; without --sync a file written
    /// just before a power loss may come back empty, and the cache compiles it again).
    #[arg(long)]
    sync: bool,
    /// Read each written WGSL file back, parsing and validating it again as wgpu and browsers
    /// will (E0302, a check of naga's WGSL writer; about a quarter of a compile's time).
    /// `effectc check` always does; `compile` does only with --verify, or where the WGSL
    /// nests deeply enough to come near the WGSL parsers' limit (E0303).
    #[arg(long)]
    verify: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Compile effects or shaders and write the outputs.
    Compile {
        #[command(flatten)]
        args: CompileArgs,
        /// Output folder.
        #[arg(short, long, default_value = "out")]
        output: PathBuf,
    },
    /// Validate only; write nothing.
    Check {
        #[command(flatten)]
        args: CompileArgs,
    },
    /// Print units, bindings, uniforms and attributes.
    Reflect {
        /// An effect file or a single shader.
        path: PathBuf,
        #[arg(long, value_enum)]
        stage: Option<StageArg>,
        #[arg(long = "feature")]
        features: Vec<String>,
        /// JSON for tools.
        #[arg(long)]
        json: bool,
    },
    /// Explain a diagnostic code (`effectc explain E0103`); without one, list every code.
    Explain {
        /// A code such as E0103 or W0002.
        code: Option<String>,
    },
    /// Render a scene headlessly to a PNG.
    Render(render::RenderArgs),
    /// Render a scene under each quality setting and measure error against the reference and time.
    Accuracy(render::AccuracyArgs),
    /// Export a scene as a static WebGPU page (serve the folder, e.g. `python3 -m http.server`).
    Web(render::WebArgs),
    /// Write the playground: edit an effect's GLSL in the browser, see its diagnostics, WGSL and
    /// frame (build the compiler for wasm first: `bash playground/build.sh`).
    Playground(playground::PlaygroundArgs),
    /// Compile, then compile again whenever a file the effects read changes (their stages and
    /// includes too), keeping the last good outputs; with --render, draw the scene's frame
    /// after each good round. Runs until stopped (Ctrl-C).
    Watch(watch::WatchArgs),
    /// Print a completion script for a shell (`effectc completions bash > /etc/bash_completion.d/effectc`).
    Completions {
        /// bash, zsh, fish, elvish or powershell.
        shell: clap_complete::Shell,
    },
}

/// Runs the command line. `args` includes the program name.
pub fn run<I, T>(args: I, out: &mut dyn Write, err: &mut dyn Write, stderr_is_terminal: bool) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let text = e.render().to_string();
            return match e.kind() {
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion => {
                    let _ = write!(out, "{text}");
                    0
                }
                _ => {
                    let _ = write!(err, "{text}");
                    2
                }
            };
        }
    };
    run_cli(cli, out, err, stderr_is_terminal)
}

struct Reporter<'a> {
    err: &'a mut dyn Write,
    json: bool,
    color: bool,
    items: Vec<serde_json::Value>,
}

impl Reporter<'_> {
    fn report(&mut self, diagnostics: &[Diagnostic], sources: &Sources) {
        if diagnostics.is_empty() {
            return;
        }
        if self.json {
            if let serde_json::Value::Array(items) = sources.to_json(diagnostics) {
                self.items.extend(items);
            }
        } else {
            let _ = write!(self.err, "{}", sources.render(diagnostics, self.color));
        }
    }

    fn finish(self, out: &mut dyn Write) {
        if self.json {
            let _ = writeln!(out, "{}", serde_json::Value::Array(self.items));
        }
    }
}

fn run_cli(cli: Cli, out: &mut dyn Write, err: &mut dyn Write, stderr_is_terminal: bool) -> u8 {
    let color = match cli.color {
        Color::Always => true,
        Color::Never => false,
        Color::Auto => stderr_is_terminal && std::env::var_os("NO_COLOR").is_none(),
    };
    let mut reporter = Reporter {
        err,
        json: cli.message_format == MessageFormat::Json,
        color,
        items: Vec::new(),
    };
    let access = compiler::confine::Access::allowing_outside(cli.allow_outside);
    let json = reporter.json;
    // The scene commands print their own JSON object (with any compile diagnostics in it); the
    // watch one per round.
    if matches!(
        cli.command,
        Command::Render(_) | Command::Accuracy(_) | Command::Web(_) | Command::Completions { .. }
    ) {
        reporter.json = false;
    }
    let code = match cli.command {
        Command::Render(args) => render::run(&args, cli.allow_outside, json, out, reporter.err),
        Command::Accuracy(args) => {
            render::run_accuracy(&args, cli.allow_outside, json, out, reporter.err)
        }
        Command::Web(args) => render::run_web(&args, cli.allow_outside, json, out, reporter.err),
        Command::Playground(args) => playground::run(&args, out, reporter.err),
        Command::Watch(args) => {
            let code = watch::run(&args, cli.allow_outside, out, &mut reporter);
            // Its rounds printed their diagnostics; nothing is left to print at the end.
            reporter.json = false;
            code
        }
        Command::Completions { shell } => {
            use clap::CommandFactory as _;
            clap_complete::generate(shell, &mut Cli::command(), "effectc", out);
            0
        }
        Command::Compile { args, output } => {
            compile_all(&args, Some(&output), &access, &mut reporter)
        }
        Command::Check { args } => compile_all(&args, None, &access, &mut reporter),
        Command::Explain { code } => explain(code.as_deref(), out, reporter.err),
        Command::Reflect {
            path,
            stage,
            features,
            json,
        } => {
            let options = Options {
                features,
                access,
                ..Options::default()
            };
            match compile_one(&path, stage.map(to_stage), &options) {
                Ok(output) => {
                    reporter.report(&output.warnings, &output.sources);
                    if json {
                        match serde_json::to_string_pretty(&output.bundle) {
                            Ok(s) => {
                                let _ = writeln!(out, "{s}");
                            }
                            Err(e) => {
                                let _ = writeln!(reporter.err, "error: {e}");
                            }
                        }
                    } else {
                        let _ = write!(out, "{}", output.bundle.reflection_table());
                    }
                    0
                }
                Err(f) => {
                    reporter.report(&f.diagnostics, &f.sources);
                    1
                }
            }
        }
    };
    reporter.finish(out);
    code
}

fn to_stage(s: StageArg) -> Stage {
    match s {
        StageArg::Vert => Stage::Vertex,
        StageArg::Frag => Stage::Fragment,
    }
}

fn compile_one(
    path: &Path,
    stage: Option<Stage>,
    options: &Options,
) -> Result<Output, compiler::Failure> {
    if path.extension().is_some_and(|e| e == "ron") {
        compiler::compile_effect(path, options)
    } else {
        compiler::compile_shader(path, stage, options)
    }
}

/// The compiler options `compile`, `check` and `watch` share. A compile that `writes` reads
/// its WGSL back only with --verify (`check` always does).
///
/// # Errors
/// `--target` names no target.
fn compile_options(
    args: &CompileArgs,
    access: &compiler::confine::Access,
    writes: bool,
) -> Result<Options, String> {
    Ok(Options {
        targets: Targets::parse(&args.target)?,
        features: args.features.clone(),
        deny_warnings: args.deny_warnings,
        access: access.clone(),
        strict_uniformity: args.strict_uniformity,
        read_back: if !writes || args.verify {
            compiler::ReadBack::Always
        } else {
            compiler::ReadBack::WhenDeep
        },
        ..Options::default()
    })
}

fn compile_all(
    args: &CompileArgs,
    output: Option<&Path>,
    access: &compiler::confine::Access,
    reporter: &mut Reporter,
) -> u8 {
    let options = match compile_options(args, access, output.is_some()) {
        Ok(o) => o,
        Err(e) => {
            let _ = writeln!(reporter.err, "error: {e}");
            return 2;
        }
    };
    let mut failed = 0;
    let mut unchanged = 0;
    for path in &args.paths {
        match compile_input(path, args, output, &options, reporter) {
            Compiled::Unchanged { .. } => unchanged += 1,
            Compiled::Done { .. } => {}
            Compiled::Failed { .. } => failed += 1,
        }
    }
    if !reporter.json && args.paths.len() > 1 {
        let _ = writeln!(
            reporter.err,
            "{} of {} compiled{}{}",
            args.paths.len() - failed,
            args.paths.len(),
            if unchanged > 0 {
                format!(" ({unchanged} unchanged, not compiled again)")
            } else {
                String::new()
            },
            if failed > 0 {
                format!(", {failed} failed")
            } else {
                String::new()
            }
        );
    }
    u8::from(failed > 0)
}

/// What compiling one input did.
enum Compiled {
    /// The output folder's cache says its inputs did not change: not compiled again; the files
    /// its last compile read.
    Unchanged { read: Vec<PathBuf> },
    /// Compiled (and written, with an output folder); the files it read.
    Done { read: Vec<PathBuf> },
    /// It did not compile, or its outputs could not be written: nothing was written; the files
    /// it read before it failed (fixing any of them may fix it).
    Failed { read: Vec<PathBuf> },
}

/// Compiles one input as `compile` does, into `output` (or only checks, without one): skipped
/// where the cache says nothing changed (unless --force), its warnings and errors reported,
/// its outputs and cache entry written together.
fn compile_input(
    path: &Path,
    args: &CompileArgs,
    output: Option<&Path>,
    options: &Options,
    reporter: &mut Reporter,
) -> Compiled {
    if let Some(dir) = output
        && !args.force
        && let Some(read) = compiler::cache::fresh_inputs(dir, path, options)
    {
        return Compiled::Unchanged { read };
    }
    let out = match compile_one(path, args.stage.map(to_stage), options) {
        Ok(out) => out,
        Err(f) => {
            reporter.report(&f.diagnostics, &f.sources);
            let read = f.sources.names().map(PathBuf::from).filter(|p| p.is_file());
            return Compiled::Failed {
                read: read.collect(),
            };
        }
    };
    reporter.report(&out.warnings, &out.sources);
    let read = out.read.iter().map(|(p, _)| p.clone()).collect();
    let mut files = out.files.clone();
    // Effects with warnings are compiled again each time, so the warnings show.
    if out.warnings.is_empty() {
        files.push(compiler::cache::manifest(path, options, &out));
    }
    let durability = if args.sync {
        compiler::bundle::Durability::Synced
    } else {
        compiler::bundle::Durability::Atomic
    };
    if let Some(dir) = output
        && let Err(e) = compiler::bundle::write_atomically(dir, &files, durability)
    {
        let _ = writeln!(
            reporter.err,
            "error: cannot write the outputs of `{}` to `{}`: {e}",
            path.display(),
            dir.display()
        );
        return Compiled::Failed { read };
    }
    Compiled::Done { read }
}

/// `effectc explain`: one code's class and meaning, or the whole table.
fn explain(code: Option<&str>, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    use compiler::diag::Code;
    match code {
        None => {
            for c in Code::ALL {
                let _ = writeln!(out, "{c}  {:<22} {}", c.class().describe(), c.doc());
            }
            0
        }
        Some(text) => match Code::parse(text) {
            Some(c) => {
                let _ = writeln!(out, "{c} ({}): {}", c.class().describe(), c.doc());
                0
            }
            None => {
                let _ = writeln!(
                    err,
                    "error: `{text}` is not an effectc diagnostic code (run `effectc explain` for the list)"
                );
                2
            }
        },
    }
}

//! The bundle: everything the runtime needs to draw an effect without reading any GLSL — shader
//! files, texture units and their bindings, the uniform block layout, vertex inputs, sampler and
//! render state, view mode, features and a content hash.
//!
//! Consumes the compiled stages (naga modules) and the plan; produces a [`Bundle`] that
//! serialises to `NAME.bundle.ron` deterministically, and writes output files atomically.

use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::Stage;
use crate::effect::{
    AttributeSemantic, ClipDepth, RenderState, SamplerState, TextureKind, UniformSemantic, Value,
    ViewMode,
};

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Bundle {
    pub name: String,
    pub description: String,
    /// `effectc X.Y.Z (naga 30)`.
    pub compiler: String,
    /// SHA-256 of the compiler version, the effect file, every source read and the options.
    pub content_hash: String,
    /// Features enabled in this variant.
    pub features: Vec<String>,
    /// Every feature the effect offers: name → description.
    pub available_features: BTreeMap<String, String>,
    pub shaders: Vec<Shader>,
    pub textures: Vec<TextureBinding>,
    pub uniform_block: Option<UniformBlock>,
    pub vertex_inputs: Vec<VertexInput>,
    pub varyings: Vec<Varying>,
    pub render: RenderState,
    pub view: ViewMode,
    /// The clip-space depth range of the vertex stage (and of the projection semantics).
    #[serde(default)]
    pub clip_depth: ClipDepth,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Shader {
    pub stage: Stage,
    pub entry_point: String,
    /// File names beside the bundle.
    pub wgsl: String,
    pub spirv: String,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct Slot {
    pub group: u32,
    pub binding: u32,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TextureBinding {
    /// The sampler uniform's name in the GLSL.
    pub uniform: String,
    pub unit: u32,
    pub kind: TextureKind,
    pub mipmaps: bool,
    pub texture: Slot,
    pub sampler: Slot,
    pub sampler_state: SamplerState,
    /// Whether the texture bound here is sRGB by default (`GL_SRGB8_ALPHA8`: decoded when
    /// sampled); otherwise it is sampled as stored (`GL_RGBA8`). A scene may override it.
    /// Written only when set.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub srgb: bool,
    /// Stages that sample it.
    pub stages: Vec<Stage>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct UniformBlock {
    pub slot: Slot,
    /// Size in bytes (std140).
    pub size: u32,
    pub members: Vec<UniformMember>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct UniformMember {
    /// `lightColor`, `light.position`, `lights[2].color`.
    pub name: String,
    /// GLSL type as declared (`bool` even though it is stored as a 4-byte uint).
    pub ty: String,
    pub offset: u32,
    pub size: u32,
    /// Element count and stride, for arrays.
    pub array: Option<ArrayLayout>,
    pub semantic: Option<UniformSemantic>,
    pub default: Option<Value>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct ArrayLayout {
    pub count: u32,
    pub stride: u32,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct VertexInput {
    pub name: String,
    pub semantic: Option<AttributeSemantic>,
    pub location: u32,
    /// Its vertex format; written as wgpu's name (`"Float32x3"`).
    pub format: VertexFormat,
}

/// A vertex input's format, as wgpu names it. In a bundle file it is the name as a string, so
/// a bundle naming no format of these fails to load rather than to draw.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(into = "String", try_from = "String")]
pub enum VertexFormat {
    Float32,
    Float32x2,
    Float32x3,
    Float32x4,
    Sint32,
    Sint32x2,
    Sint32x3,
    Sint32x4,
    Uint32,
    Uint32x2,
    Uint32x3,
    Uint32x4,
}

impl VertexFormat {
    const ALL: [VertexFormat; 12] = [
        VertexFormat::Float32,
        VertexFormat::Float32x2,
        VertexFormat::Float32x3,
        VertexFormat::Float32x4,
        VertexFormat::Sint32,
        VertexFormat::Sint32x2,
        VertexFormat::Sint32x3,
        VertexFormat::Sint32x4,
        VertexFormat::Uint32,
        VertexFormat::Uint32x2,
        VertexFormat::Uint32x3,
        VertexFormat::Uint32x4,
    ];

    /// wgpu's name: `Float32x3`.
    pub fn name(self) -> &'static str {
        match self {
            VertexFormat::Float32 => "Float32",
            VertexFormat::Float32x2 => "Float32x2",
            VertexFormat::Float32x3 => "Float32x3",
            VertexFormat::Float32x4 => "Float32x4",
            VertexFormat::Sint32 => "Sint32",
            VertexFormat::Sint32x2 => "Sint32x2",
            VertexFormat::Sint32x3 => "Sint32x3",
            VertexFormat::Sint32x4 => "Sint32x4",
            VertexFormat::Uint32 => "Uint32",
            VertexFormat::Uint32x2 => "Uint32x2",
            VertexFormat::Uint32x3 => "Uint32x3",
            VertexFormat::Uint32x4 => "Uint32x4",
        }
    }
}

impl std::fmt::Display for VertexFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // `pad`, so that tables' widths (`{:10}`) apply.
        f.pad(self.name())
    }
}

impl From<VertexFormat> for String {
    fn from(f: VertexFormat) -> String {
        f.name().into()
    }
}

impl TryFrom<String> for VertexFormat {
    type Error = String;
    fn try_from(name: String) -> Result<Self, String> {
        VertexFormat::ALL
            .into_iter()
            .find(|f| f.name() == name)
            .ok_or_else(|| format!("`{name}` is no vertex format (Float32, Float32x2 … Uint32x4)"))
    }
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Varying {
    pub name: String,
    pub ty: String,
    pub location: u32,
    pub interpolation: Option<String>,
}

impl Bundle {
    /// The bundle as RON text; the same bundle always gives the same bytes.
    /// `effectc reflect`'s table: units, bindings, the uniform layout, vertex inputs and
    /// varyings.
    pub fn reflection_table(&self) -> String {
        use std::fmt::Write as _;
        let b = self;
        let mut s = String::new();
        let _ = writeln!(s, "effect {}  ({})", b.name, b.compiler);
        let _ = writeln!(s, "\ntextures");
        let _ = writeln!(
            s,
            "  {:<4} {:<24} {:<6} {:<14} {:<14} {:<18} {:<7} stages",
            "unit", "uniform", "kind", "texture", "sampler", "min/mag", "aniso"
        );
        for t in &b.textures {
            let stages: Vec<&str> = t.stages.iter().map(|s| s.short()).collect();
            let _ = writeln!(
                s,
                "  {:<4} {:<24} {:<6} {:<14} {:<14} {:<18} {:<7} {}",
                t.unit,
                t.uniform,
                format!("{:?}", t.kind),
                format!(
                    "@group({}) @binding({})",
                    t.texture.group, t.texture.binding
                ),
                format!("@binding({})", t.sampler.binding),
                format!("{:?}/{:?}", t.sampler_state.min, t.sampler_state.mag),
                t.sampler_state.anisotropy,
                stages.join(",")
            );
        }
        if let Some(u) = &b.uniform_block {
            let _ = writeln!(
                s,
                "\nuniforms  @group({}) @binding({}), {} bytes (std140)",
                u.slot.group, u.slot.binding, u.size
            );
            let _ = writeln!(
                s,
                "  {:<6} {:<6} {:<28} {:<8} semantic / default",
                "offset", "size", "name", "type"
            );
            for m in &u.members {
                let ty = match m.array {
                    Some(a) => format!("{}[{}]", m.ty, a.count),
                    None => m.ty.clone(),
                };
                let extra = match (&m.semantic, &m.default) {
                    (Some(sem), _) => format!("{sem:?}"),
                    (None, Some(d)) => format!("= {d:?}"),
                    _ => String::new(),
                };
                let _ = writeln!(
                    s,
                    "  {:<6} {:<6} {:<28} {:<8} {}",
                    m.offset, m.size, m.name, ty, extra
                );
            }
        }
        let _ = writeln!(s, "\nvertex inputs");
        for v in &b.vertex_inputs {
            let sem = v
                .semantic
                .map(|s| format!("{s:?}"))
                .unwrap_or_else(|| "-".into());
            let _ = writeln!(
                s,
                "  @location({}) {:<20} {:<10} {}",
                v.location, v.name, v.format, sem
            );
        }
        let _ = writeln!(s, "\nvaryings");
        for v in &b.varyings {
            let _ = writeln!(
                s,
                "  @location({}) {:<20} {:<8} {}",
                v.location,
                v.name,
                v.ty,
                v.interpolation.clone().unwrap_or_else(|| "smooth".into())
            );
        }
        s
    }
}

impl Bundle {
    /// The bundle as the `.bundle.ron` file holds it.
    ///
    /// # Errors
    /// RON could not write a value of the bundle.
    pub fn to_ron(&self) -> Result<String, ron::Error> {
        let config = ron::ser::PrettyConfig::new()
            .indentor("    ".to_string())
            .struct_names(true);
        let body = ron::ser::to_string_pretty(self, config)?;
        Ok(format!(
            "// Generated by effectc from the effect `{}`; regenerate with `effectc compile`.\n{body}\n",
            self.name
        ))
    }

    /// Reads a bundle written by [`Bundle::to_ron`].
    ///
    /// # Errors
    /// Not a bundle, or one of another format.
    pub fn from_ron(text: &str) -> Result<Bundle, ron::error::SpannedError> {
        ron::from_str(text)
    }
}

/// The vertex format of a GLSL attribute type.
pub fn vertex_format(ty: &str) -> Option<VertexFormat> {
    Some(match ty {
        "float" => VertexFormat::Float32,
        "vec2" => VertexFormat::Float32x2,
        "vec3" => VertexFormat::Float32x3,
        "vec4" => VertexFormat::Float32x4,
        "int" => VertexFormat::Sint32,
        "ivec2" => VertexFormat::Sint32x2,
        "ivec3" => VertexFormat::Sint32x3,
        "ivec4" => VertexFormat::Sint32x4,
        "uint" => VertexFormat::Uint32,
        "uvec2" => VertexFormat::Uint32x2,
        "uvec3" => VertexFormat::Uint32x3,
        "uvec4" => VertexFormat::Uint32x4,
        _ => return None,
    })
}

/// How far [`write_atomically`] goes before it renames the files into place.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Durability {
    /// Renamed into place without waiting for the disk, as cargo, rustc and the naga CLI leave
    /// their outputs: no reader ever sees half a file. After a power loss a file may be empty or
    /// old; the compile cache checks every output's hash, so the next build writes it again.
    #[default]
    Atomic,
    /// Every file also synced to the disk before the first rename (`effectc compile --sync`),
    /// so a power loss leaves the old file or the new one, never an empty one.
    Synced,
}

/// Writes files into `dir` atomically: each goes to a temporary file in the same folder and is
/// renamed over the target, so a reader never sees half a file. All temporaries are written
/// (and, with [`Durability::Synced`], synced) before the first rename, so a write error leaves
/// every earlier output's bytes untouched.
///
/// A target that is already a regular file holding exactly the bytes (a rebuild whose output
/// did not change) is not written again: it only gets a new modification time, so tools that
/// compare times see it made now. Where the time cannot be set, the file is written as any other.
///
/// # Errors
/// The folder cannot be created or a file cannot be written.
pub fn write_atomically(
    dir: &Path,
    files: &[(String, Vec<u8>)],
    durability: Durability,
) -> std::io::Result<()> {
    // Unique per process and per call, so concurrent writers never share a temporary file.
    static CALLS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    std::fs::create_dir_all(dir)?;
    let mut temps = Vec::new();
    let result = (|| {
        let mut written = Vec::new();
        for (name, bytes) in files {
            // `name` may have a folder (`.effectc-cache/x.ron`): the temporary goes beside its
            // target, so the rename never crosses file systems.
            let target = dir.join(name);
            if holds(&target, bytes) {
                continue;
            }
            let parent = target.parent().unwrap_or(dir);
            std::fs::create_dir_all(parent)?;
            let base = target
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let tmp = parent.join(format!(".{base}.{}.{call}.tmp", std::process::id()));
            let mut f = std::fs::File::create(&tmp)?;
            temps.push((tmp.clone(), target));
            f.write_all(bytes)?;
            written.push(f);
        }
        if durability == Durability::Synced {
            sync_together(&written)?;
        }
        // Closed before the renames, as a platform that refuses to rename open files wants.
        drop(written);
        for (tmp, target) in &temps {
            std::fs::rename(tmp, target)?;
        }
        Ok(())
    })();
    if result.is_err() {
        for (tmp, _) in &temps {
            let _ = std::fs::remove_file(tmp);
        }
    }
    result
}

/// Whether `target` is a regular file (not a link) holding exactly `bytes`, its modification
/// time then set to now; false where it cannot be read or its time cannot be set.
fn holds(target: &Path, bytes: &[u8]) -> bool {
    use std::io::Read as _;
    let Ok(meta) = std::fs::symlink_metadata(target) else {
        return false;
    };
    if !meta.file_type().is_file() || meta.len() != bytes.len() as u64 {
        return false;
    }
    let Ok(f) = std::fs::File::open(target) else {
        return false;
    };
    // One byte more than expected, to notice a file that grew since its length was read.
    let mut held = Vec::with_capacity(bytes.len() + 1);
    let read = (&f).take(bytes.len() as u64 + 1).read_to_end(&mut held);
    read.is_ok() && held == bytes && f.set_modified(std::time::SystemTime::now()).is_ok()
}

/// Syncs every file to the disk, each on a thread of its own: a sync waits for the disk to
/// flush (milliseconds on a virtual disk), and flushes issued together are served together, so
/// N files take about the time of one. Where a thread cannot be started, its file is synced on
/// this one.
fn sync_together(files: &[std::fs::File]) -> std::io::Result<()> {
    let Some((first, rest)) = files.split_first() else {
        return Ok(());
    };
    std::thread::scope(|scope| {
        let mut result = Ok(());
        let mut threads = Vec::new();
        for f in rest {
            match std::thread::Builder::new().spawn_scoped(scope, || f.sync_all()) {
                Ok(t) => threads.push(t),
                Err(_) => result = result.and(f.sync_all()),
            }
        }
        result = result.and(first.sync_all());
        for t in threads {
            let synced = t
                .join()
                .unwrap_or_else(|_| Err(std::io::Error::other("a sync thread panicked")));
            result = result.and(synced);
        }
        result
    })
}

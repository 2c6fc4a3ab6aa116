//! The compatibility profile's fixed-function entry points that glow (core GL only) lacks: the
//! matrix stacks, lights and materials that `gl_ModelViewMatrix`, `gl_LightSource` and
//! `gl_FrontMaterial` read, and the client arrays that feed `gl_Vertex`, `gl_Normal`,
//! `gl_Color` and `gl_MultiTexCoordN`; and `glClipControl` (core 4.5, missing from glow too).
//!
//! Consumes a loader (name → entry point); produces [`Legacy`], one typed pointer a function.

use std::ffi::c_void;

pub const MODELVIEW: u32 = 0x1700;
pub const PROJECTION: u32 = 0x1701;
pub const LIGHT0: u32 = 0x4000;
pub const AMBIENT: u32 = 0x1200;
pub const DIFFUSE: u32 = 0x1201;
pub const SPECULAR: u32 = 0x1202;
pub const POSITION: u32 = 0x1203;
pub const EMISSION: u32 = 0x1600;
pub const SHININESS: u32 = 0x1601;
pub const FRONT_AND_BACK: u32 = 0x0408;
pub const VERTEX_ARRAY: u32 = 0x8074;
pub const NORMAL_ARRAY: u32 = 0x8075;
pub const COLOR_ARRAY: u32 = 0x8076;
pub const TEXTURE_COORD_ARRAY: u32 = 0x8078;
pub const SECONDARY_COLOR_ARRAY: u32 = 0x845E;
pub const FOG_COORD_ARRAY: u32 = 0x8457;

type MatrixMode = unsafe extern "system" fn(u32);
type LoadMatrixf = unsafe extern "system" fn(*const f32);
type Lightfv = unsafe extern "system" fn(u32, u32, *const f32);
type Materialfv = unsafe extern "system" fn(u32, u32, *const f32);
type ClientState = unsafe extern "system" fn(u32);
type SizedPointer = unsafe extern "system" fn(i32, u32, i32, *const c_void);
type UnsizedPointer = unsafe extern "system" fn(u32, i32, *const c_void);
type ClientActiveTexture = unsafe extern "system" fn(u32);
type ClipControl = unsafe extern "system" fn(u32, u32);

/// The entry points, loaded from the current context.
pub struct Legacy {
    pub matrix_mode: MatrixMode,
    pub load_matrix: LoadMatrixf,
    pub light: Lightfv,
    pub material: Materialfv,
    pub enable_client_state: ClientState,
    pub disable_client_state: ClientState,
    pub vertex_pointer: SizedPointer,
    pub color_pointer: SizedPointer,
    pub secondary_color_pointer: SizedPointer,
    pub tex_coord_pointer: SizedPointer,
    pub normal_pointer: UnsizedPointer,
    pub fog_coord_pointer: UnsizedPointer,
    pub client_active_texture: ClientActiveTexture,
    pub clip_control: ClipControl,
}

impl Legacy {
    /// Loads every entry point.
    ///
    /// # Errors
    /// The name of the first one the context does not have.
    pub fn load(load: impl Fn(&str) -> *const c_void) -> Result<Legacy, &'static str> {
        macro_rules! entry {
            ($name:literal as $ty:ty) => {{
                let p = load($name);
                if p.is_null() {
                    return Err($name);
                }
                // SAFETY: the pointer is the context's entry point of this name, whose
                // signature the type alias spells as the GL specification gives it.
                unsafe { std::mem::transmute::<*const c_void, $ty>(p) }
            }};
        }
        Ok(Legacy {
            matrix_mode: entry!("glMatrixMode" as MatrixMode),
            load_matrix: entry!("glLoadMatrixf" as LoadMatrixf),
            light: entry!("glLightfv" as Lightfv),
            material: entry!("glMaterialfv" as Materialfv),
            enable_client_state: entry!("glEnableClientState" as ClientState),
            disable_client_state: entry!("glDisableClientState" as ClientState),
            vertex_pointer: entry!("glVertexPointer" as SizedPointer),
            color_pointer: entry!("glColorPointer" as SizedPointer),
            secondary_color_pointer: entry!("glSecondaryColorPointer" as SizedPointer),
            tex_coord_pointer: entry!("glTexCoordPointer" as SizedPointer),
            normal_pointer: entry!("glNormalPointer" as UnsizedPointer),
            fog_coord_pointer: entry!("glFogCoordPointer" as UnsizedPointer),
            client_active_texture: entry!("glClientActiveTexture" as ClientActiveTexture),
            clip_control: entry!("glClipControl" as ClipControl),
        })
    }
}

//! An OpenGL 4.5 compatibility-profile context with no window: EGL's surfaceless platform
//! (`EGL_MESA_platform_surfaceless`), a context made without a config
//! (`EGL_KHR_no_config_context`), current on the calling thread for as long as a [`Context`]
//! lives.
//!
//! Consumes nothing but the system's libEGL; produces a [`Context`] holding glow's function
//! table and the compatibility entry points glow does not have ([`Legacy`]).

use std::ffi::c_void;

use khronos_egl as egl;

use crate::error::{Error, Result};
use crate::legacy::Legacy;

/// `EGL_PLATFORM_SURFACELESS_MESA`.
const PLATFORM_SURFACELESS_MESA: egl::Enum = 0x31DD;
/// `EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT`.
const COMPATIBILITY_PROFILE_BIT: egl::Int = 0x2;

type Egl = egl::DynamicInstance<egl::EGL1_5>;

/// A current GL context; dropping it releases and destroys it.
pub struct Context {
    pub gl: glow::Context,
    pub legacy: Legacy,
    /// `GL_RENDERER` and `GL_VERSION`, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" and
    /// "4.5 (Compatibility Profile) Mesa 22.3.6".
    pub renderer: String,
    pub version: String,
    egl: Egl,
    display: egl::Display,
    context: egl::Context,
}

const INSTALL: &str = "OpenGL through EGL needs Mesa's EGL and llvmpipe: on Debian, \
                       `apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri`";

impl Context {
    /// Makes a context current on this thread.
    ///
    /// # Errors
    /// libEGL is missing, or the surfaceless platform or a 4.5 compatibility context cannot be
    /// made ([`Error::NoContext`], saying what to install).
    pub fn new() -> Result<Context> {
        let no_context = |step: &str, why: String| Error::NoContext {
            message: format!("{step}: {why}. {INSTALL}"),
        };
        // SAFETY: loading libEGL runs its initialisers; it is the system's EGL library.
        let egl = unsafe { Egl::load_required() }
            .map_err(|e| no_context("libEGL.so.1 could not be loaded", e.to_string()))?;
        // SAFETY: the surfaceless platform takes no native display.
        let display = unsafe {
            egl.get_platform_display(
                PLATFORM_SURFACELESS_MESA,
                egl::DEFAULT_DISPLAY,
                &[egl::ATTRIB_NONE],
            )
        }
        .map_err(|e| no_context("no surfaceless EGL display", e.to_string()))?;
        egl.initialize(display)
            .map_err(|e| no_context("eglInitialize failed", e.to_string()))?;
        egl.bind_api(egl::OPENGL_API)
            .map_err(|e| no_context("eglBindAPI(EGL_OPENGL_API) failed", e.to_string()))?;
        let attributes = [
            egl::CONTEXT_MAJOR_VERSION,
            4,
            egl::CONTEXT_MINOR_VERSION,
            5,
            egl::CONTEXT_OPENGL_PROFILE_MASK,
            COMPATIBILITY_PROFILE_BIT,
            egl::NONE,
        ];
        // SAFETY: EGL_NO_CONFIG_KHR is the null config (EGL_KHR_no_config_context).
        let no_config = unsafe { egl::Config::from_ptr(std::ptr::null_mut()) };
        let context = egl
            .create_context(display, no_config, None, &attributes)
            .map_err(|e| no_context("no OpenGL 4.5 compatibility context", e.to_string()))?;
        if let Err(e) = egl.make_current(display, None, None, Some(context)) {
            let _ = egl.destroy_context(display, context);
            return Err(no_context("eglMakeCurrent failed", e.to_string()));
        }
        let load = |name: &str| -> *const c_void {
            egl.get_proc_address(name)
                .map_or(std::ptr::null(), |f| f as *const c_void)
        };
        // SAFETY: the context is current on this thread; the loader returns its entry points.
        let gl = unsafe { glow::Context::from_loader_function(load) };
        let legacy = Legacy::load(load).map_err(|missing| {
            no_context(
                "the compatibility profile lacks an entry point",
                format!("`{missing}`"),
            )
        })?;
        use glow::HasContext;
        // SAFETY: plain queries on the current context.
        let (renderer, version) = unsafe {
            (
                gl.get_parameter_string(glow::RENDERER),
                gl.get_parameter_string(glow::VERSION),
            )
        };
        Ok(Context {
            gl,
            legacy,
            renderer,
            version,
            egl,
            display,
            context,
        })
    }
}

impl Drop for Context {
    fn drop(&mut self) {
        let _ = self.egl.make_current(self.display, None, None, None);
        let _ = self.egl.destroy_context(self.display, self.context);
    }
}

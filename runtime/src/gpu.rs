//! The headless GPU context: one wgpu instance, adapter, device and queue, with no window.
//!
//! Consumes a [`Backend`] choice; produces a [`Gpu`] whose errors are never lost and never
//! panic: wgpu's default handler for uncaptured errors panics, so the device gets one that only
//! records them, and every fallible call the runtime makes runs inside [`Gpu::scoped`], which
//! turns validation and out-of-memory errors into [`Error`]s.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::error::{Error, Result};

/// How long the runtime waits for the GPU before it gives up on a submission.
pub const GPU_TIMEOUT: Duration = Duration::from_secs(30);

/// Which graphics API wgpu drives.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Backend {
    /// Vulkan (on a machine without a GPU: Mesa's lavapipe).
    Vulkan,
    /// OpenGL ES / desktop GL through EGL (on a machine without a GPU: Mesa's llvmpipe).
    Gl,
    /// Whatever wgpu prefers; Vulkan first.
    #[default]
    Auto,
}

impl Backend {
    fn backends(self) -> wgpu::Backends {
        match self {
            Backend::Vulkan => wgpu::Backends::VULKAN,
            Backend::Gl => wgpu::Backends::GL,
            Backend::Auto => wgpu::Backends::all(),
        }
    }

    fn name(self) -> &'static str {
        match self {
            Backend::Vulkan => "Vulkan",
            Backend::Gl => "GL",
            Backend::Auto => "Vulkan, Metal, DX12 or GL",
        }
    }
}

impl std::str::FromStr for Backend {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "vulkan" => Ok(Backend::Vulkan),
            "gl" => Ok(Backend::Gl),
            "auto" => Ok(Backend::Auto),
            _ => Err(format!("unknown backend `{s}` (vulkan, gl or auto)")),
        }
    }
}

/// The message shown where no adapter is found: how to get a software one.
pub const INSTALL_HINT: &str = "; on Debian or Ubuntu without a GPU, `apt-get install mesa-vulkan-drivers libvulkan1` \
     gives Mesa's software Vulkan driver (lavapipe), and `libegl1 libegl-mesa0 libgl1-mesa-dri` its GL driver";

/// A headless device and its queue.
pub struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub adapter: wgpu::Adapter,
    /// Errors raised outside any error scope, and device loss.
    uncaptured: Arc<Mutex<Vec<String>>>,
    lost: Arc<Mutex<Option<String>>>,
}

impl Gpu {
    /// Whether a texture can be viewed with and without sRGB encoding (view formats): what an
    /// effect that switches `GL_FRAMEBUFFER_SRGB` for its draws needs of the frame.
    pub fn switches_srgb_views(&self) -> bool {
        self.adapter
            .get_downlevel_capabilities()
            .flags
            .contains(wgpu::DownlevelFlags::VIEW_FORMATS)
    }

    /// Opens the first adapter of `backend`.
    ///
    /// # Errors
    /// No adapter of that backend exists, or it refuses a device.
    pub fn new(backend: Backend) -> Result<Gpu> {
        // Auto tries the native APIs before GL, so that a machine with Vulkan never pays for
        // (or prints the warnings of) EGL's start-up.
        let tries: &[wgpu::Backends] = match backend {
            Backend::Auto => &[wgpu::Backends::PRIMARY, wgpu::Backends::GL],
            other => &[other.backends()],
        };
        let mut failure = String::new();
        let mut found = None;
        for &backends in tries {
            let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
            desc.backends = backends;
            let instance = wgpu::Instance::new(desc);
            match pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: None,
                ..Default::default()
            })) {
                Ok(a) => {
                    found = Some(a);
                    break;
                }
                Err(e) => failure = e.to_string(),
            }
        }
        let adapter = found.ok_or_else(|| Error::NoAdapter {
            backend: backend.name().into(),
            hint: format!(" ({failure}){INSTALL_HINT}"),
        })?;
        let info = adapter.get_info();
        // Anisotropy and timestamps are used where the adapter has them; nothing else beyond
        // WebGPU's defaults is asked for, so a frame that renders here renders in a browser.
        let wanted = wgpu::Features::TIMESTAMP_QUERY;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("effectc"),
            required_features: adapter.features() & wanted,
            required_limits: wgpu::Limits::default().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| Error::Device {
            adapter: info.name.clone(),
            message: e.to_string(),
        })?;
        let uncaptured = Arc::new(Mutex::new(Vec::new()));
        let sink = uncaptured.clone();
        // Kept until the next wait reports them ([`Gpu::wait`]); a flood keeps its first few.
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut v) = sink.lock()
                && v.len() < MAX_UNCAPTURED
            {
                v.push(error_text(&e));
            }
        }));
        let lost = Arc::new(Mutex::new(None));
        let lost_sink = lost.clone();
        // Destroyed counts too: a device destroyed by its owner is as unusable as a lost one.
        device.set_device_lost_callback(move |reason, message| {
            if let Ok(mut l) = lost_sink.lock() {
                *l = Some(format!("{reason:?}: {message}"));
            }
        });
        Ok(Gpu {
            device,
            queue,
            adapter,
            uncaptured,
            lost,
        })
    }

    /// `llvmpipe (LLVM 15.0.6, 256 bits) on Vulkan`.
    pub fn describe(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} on {:?}", info.name, info.backend)
    }

    /// Whether the adapter is a software rasterizer (lavapipe, llvmpipe).
    pub fn is_software(&self) -> bool {
        self.adapter.get_info().device_type == wgpu::DeviceType::Cpu
    }

    /// Runs `f` inside validation and out-of-memory error scopes. `effect` and `what` name the
    /// thing being created, for the error message.
    ///
    /// # Errors
    /// wgpu reported an error while `f` ran, or the device is lost.
    pub fn scoped<T>(&self, effect: &str, what: &str, f: impl FnOnce() -> T) -> Result<T> {
        self.check_lost()?;
        let oom = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = f();
        let v = pollster::block_on(validation.pop());
        let o = pollster::block_on(oom.pop());
        if let Some(e) = o {
            return Err(Error::OutOfMemory {
                doing: format!("creating {what} of effect `{effect}`: {e}"),
            });
        }
        if let Some(e) = v {
            return Err(Error::Wgpu {
                effect: effect.into(),
                what: what.into(),
                message: error_text(&e),
            });
        }
        self.check_lost()?;
        Ok(value)
    }

    /// Waits for all submitted work, at most [`GPU_TIMEOUT`], and reports what wgpu raised
    /// outside any error scope since the last wait.
    ///
    /// # Errors
    /// The wait timed out, the device was lost, or wgpu raised errors outside a scope
    /// ([`Error::Uncaptured`]).
    pub fn wait(&self, doing: &str) -> Result<()> {
        self.device
            .poll(wgpu::PollType::Wait {
                submission_index: None,
                timeout: Some(GPU_TIMEOUT),
            })
            .map_err(|e| match e {
                wgpu::PollError::Timeout => Error::Timeout {
                    doing: doing.into(),
                    seconds: GPU_TIMEOUT.as_secs(),
                },
                other => Error::DeviceLost {
                    message: other.to_string(),
                },
            })?;
        self.check_lost()?;
        let messages = self.take_uncaptured();
        if messages.is_empty() {
            Ok(())
        } else {
            Err(Error::Uncaptured {
                doing: doing.into(),
                messages,
            })
        }
    }

    fn check_lost(&self) -> Result<()> {
        if let Ok(l) = self.lost.lock()
            && let Some(message) = l.as_ref()
        {
            return Err(Error::DeviceLost {
                message: message.clone(),
            });
        }
        Ok(())
    }

    /// Errors wgpu raised outside any scope since the last call or wait (normally none).
    pub fn take_uncaptured(&self) -> Vec<String> {
        self.uncaptured
            .lock()
            .map(|mut v| std::mem::take(&mut *v))
            .unwrap_or_default()
    }
}

/// Uncaptured errors kept between two waits.
const MAX_UNCAPTURED: usize = 16;

/// wgpu's error with its chain of causes, which is where the useful part usually is.
fn error_text(e: &wgpu::Error) -> String {
    use std::error::Error as _;
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        let s_text = s.to_string();
        if !text.contains(&s_text) {
            text.push_str(": ");
            text.push_str(&s_text);
        }
        source = s.source();
    }
    text
}

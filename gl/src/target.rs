//! Where draws go: the frame's framebuffer (read back with `glReadPixels`) and the rendered
//! textures' (a GL program's render targets: RGBA8 cube maps and 2D views with their mip
//! chains, 32-bit float depth maps).
//!
//! Consumes sizes and formats; produces framebuffers bound for drawing.

use effectc_runtime::{Frame, Pixels};
use glow::HasContext;

use crate::draw::{check, gl_failed};
use crate::error::{Error, Result};

/// The frame's framebuffer: SRGB8_ALPHA8 colour (sRGB-capable, as a default framebuffer
/// usually is: it encodes only while `GL_FRAMEBUFFER_SRGB` is on, which the scene sets and an
/// effect may switch for its draws) and 32-bit float depth, multisampled where the scene asks,
/// resolved into a single-sample one to be read.
pub struct Framebuffer {
    width: u32,
    height: u32,
    srgb: bool,
    draw: glow::Framebuffer,
    resolve: Option<glow::Framebuffer>,
}

impl Framebuffer {
    pub fn new(
        gl: &glow::Context,
        width: u32,
        height: u32,
        msaa: u32,
        srgb: bool,
    ) -> Result<Framebuffer> {
        let colour = glow::SRGB8_ALPHA8;
        let (w, h) = (width as i32, height as i32);
        // SAFETY: GL calls on the current context with objects made here.
        unsafe {
            let make = |samples: u32, with_depth: bool| -> Result<glow::Framebuffer> {
                let fb = gl.create_framebuffer().map_err(gl_failed)?;
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fb));
                let attach = |format: u32, attachment: u32| -> Result<()> {
                    let rb = gl.create_renderbuffer().map_err(gl_failed)?;
                    gl.bind_renderbuffer(glow::RENDERBUFFER, Some(rb));
                    if samples > 1 {
                        gl.renderbuffer_storage_multisample(
                            glow::RENDERBUFFER,
                            samples as i32,
                            format,
                            w,
                            h,
                        );
                    } else {
                        gl.renderbuffer_storage(glow::RENDERBUFFER, format, w, h);
                    }
                    gl.framebuffer_renderbuffer(
                        glow::FRAMEBUFFER,
                        attachment,
                        glow::RENDERBUFFER,
                        Some(rb),
                    );
                    Ok(())
                };
                attach(colour, glow::COLOR_ATTACHMENT0)?;
                if with_depth {
                    attach(glow::DEPTH_COMPONENT32F, glow::DEPTH_ATTACHMENT)?;
                }
                let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
                if status != glow::FRAMEBUFFER_COMPLETE {
                    return Err(Error::Gl {
                        code: status,
                        during: "making the frame's framebuffer (incomplete)".into(),
                    });
                }
                Ok(fb)
            };
            let resolve = if msaa > 1 {
                Some(make(1, false)?)
            } else {
                None
            };
            let draw = make(msaa, true)?;
            let frame = Framebuffer {
                width,
                height,
                srgb,
                draw,
                resolve,
            };
            frame.encode(gl, srgb);
            check(gl, "making the framebuffer")?;
            Ok(frame)
        }
    }

    /// Switches `GL_FRAMEBUFFER_SRGB`: whether the draws that follow encode their output.
    pub fn encode(&self, gl: &glow::Context, on: bool) {
        // SAFETY: a GL call on the current context.
        unsafe {
            if on {
                gl.enable(glow::FRAMEBUFFER_SRGB);
            } else {
                gl.disable(glow::FRAMEBUFFER_SRGB);
            }
        }
    }

    /// Binds the frame's framebuffer for drawing, its viewport set.
    pub fn bind(&self, gl: &glow::Context) {
        // SAFETY: GL calls on the current context with the framebuffer made here.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(self.draw));
            gl.viewport(0, 0, self.width as i32, self.height as i32);
        }
    }

    /// Resolves (if multisampled) and reads the frame back, top row first.
    pub fn read(&self, gl: &glow::Context) -> Result<Frame> {
        let (w, h) = (self.width as i32, self.height as i32);
        let mut rgba = vec![0u8; (self.width * self.height * 4) as usize];
        // SAFETY: GL calls on the current context; `rgba` holds the whole frame.
        unsafe {
            let read_from = match self.resolve {
                Some(resolve) => {
                    gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.draw));
                    gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(resolve));
                    gl.blit_framebuffer(
                        0,
                        0,
                        w,
                        h,
                        0,
                        0,
                        w,
                        h,
                        glow::COLOR_BUFFER_BIT,
                        glow::NEAREST,
                    );
                    resolve
                }
                None => self.draw,
            };
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(read_from));
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
            gl.read_pixels(
                0,
                0,
                w,
                h,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelPackData::Slice(Some(&mut rgba)),
            );
        }
        check(gl, "reading the frame back")?;
        // GL's rows run bottom to top.
        let row = (self.width * 4) as usize;
        let flipped: Vec<u8> = rgba.chunks_exact(row).rev().flatten().copied().collect();
        Ok(Frame {
            width: self.width,
            height: self.height,
            pixels: Pixels::Rgba8(flipped),
            srgb: self.srgb,
            gpu_ms: None,
        })
    }
}

/// What a rendered texture holds.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Holds {
    /// RGBA8 colour with a full mip chain, 2D or a cube map.
    Colour,
    /// 32-bit float depth, one level (a shadow map).
    Depth,
}

/// A rendered texture and the framebuffer that draws into it.
pub struct RenderTexture {
    pub texture: glow::Texture,
    /// `GL_TEXTURE_2D` or `GL_TEXTURE_CUBE_MAP`.
    pub target: u32,
    pub width: u32,
    pub height: u32,
    pub holds: Holds,
    framebuffer: glow::Framebuffer,
    depth: Option<glow::Renderbuffer>,
}

impl RenderTexture {
    /// A texture of `width × height` (each face of a cube map), with its framebuffer.
    ///
    /// # Errors
    /// A GL call failed.
    pub fn new(
        gl: &glow::Context,
        target: u32,
        width: u32,
        height: u32,
        holds: Holds,
    ) -> Result<RenderTexture> {
        let (w, h) = (width as i32, height as i32);
        // SAFETY: GL calls on the current context with objects made here.
        unsafe {
            let texture = gl.create_texture().map_err(gl_failed)?;
            gl.bind_texture(target, Some(texture));
            let (internal, format, ty) = match holds {
                Holds::Colour => (glow::RGBA8, glow::RGBA, glow::UNSIGNED_BYTE),
                Holds::Depth => (glow::DEPTH_COMPONENT32F, glow::DEPTH_COMPONENT, glow::FLOAT),
            };
            let images: Vec<u32> = if target == glow::TEXTURE_CUBE_MAP {
                (0..6)
                    .map(|f| glow::TEXTURE_CUBE_MAP_POSITIVE_X + f)
                    .collect()
            } else {
                vec![target]
            };
            for image in images {
                gl.tex_image_2d(
                    image,
                    0,
                    internal as i32,
                    w,
                    h,
                    0,
                    format,
                    ty,
                    glow::PixelUnpackData::Slice(None),
                );
            }
            if holds == Holds::Colour {
                gl.generate_mipmap(target);
            }
            gl.bind_texture(target, None);
            let framebuffer = gl.create_framebuffer().map_err(gl_failed)?;
            let depth = if holds == Holds::Colour {
                let rb = gl.create_renderbuffer().map_err(gl_failed)?;
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(rb));
                gl.renderbuffer_storage(glow::RENDERBUFFER, glow::DEPTH_COMPONENT32F, w, h);
                gl.bind_renderbuffer(glow::RENDERBUFFER, None);
                Some(rb)
            } else {
                None
            };
            check(gl, "making a rendered texture")?;
            Ok(RenderTexture {
                texture,
                target,
                width,
                height,
                holds,
                framebuffer,
                depth,
            })
        }
    }

    /// Binds the framebuffer drawing into `face` (0 for a 2D texture), its viewport set.
    ///
    /// # Errors
    /// The framebuffer is incomplete.
    pub fn bind(&self, gl: &glow::Context, face: u32) -> Result<()> {
        let image = if self.target == glow::TEXTURE_CUBE_MAP {
            glow::TEXTURE_CUBE_MAP_POSITIVE_X + face
        } else {
            self.target
        };
        // SAFETY: GL calls on the current context with objects made here.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(self.framebuffer));
            match self.holds {
                Holds::Colour => {
                    gl.framebuffer_texture_2d(
                        glow::FRAMEBUFFER,
                        glow::COLOR_ATTACHMENT0,
                        image,
                        Some(self.texture),
                        0,
                    );
                    gl.framebuffer_renderbuffer(
                        glow::FRAMEBUFFER,
                        glow::DEPTH_ATTACHMENT,
                        glow::RENDERBUFFER,
                        self.depth,
                    );
                    gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
                }
                Holds::Depth => {
                    gl.framebuffer_texture_2d(
                        glow::FRAMEBUFFER,
                        glow::DEPTH_ATTACHMENT,
                        image,
                        Some(self.texture),
                        0,
                    );
                    gl.draw_buffers(&[glow::NONE]);
                    gl.read_buffer(glow::NONE);
                }
            }
            let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
            if status != glow::FRAMEBUFFER_COMPLETE {
                return Err(Error::Gl {
                    code: status,
                    during: "making a rendered texture's framebuffer (incomplete)".into(),
                });
            }
            gl.viewport(0, 0, self.width as i32, self.height as i32);
        }
        Ok(())
    }

    /// Makes the mip chain of a colour texture from its drawn base level.
    pub fn generate_mips(&self, gl: &glow::Context) {
        if self.holds == Holds::Colour {
            // SAFETY: GL calls on the current context with the texture made here.
            unsafe {
                gl.bind_texture(self.target, Some(self.texture));
                gl.generate_mipmap(self.target);
                gl.bind_texture(self.target, None);
            }
        }
    }
}

//! Renders meshes to images without a window, for PNG export and snapshot tests. Works
//! on software adapters too (lavapipe, llvmpipe), so it runs on machines with no GPU.

use std::fmt::Display;
use std::sync::mpsc;

use super::gpu::{GpuMesh, PlotPipeline};
use super::mesh::Mesh;
use super::pipelines::over_picture;

/// The format rendered to: 8-bit, no sRGB conversion, so colours pass through unchanged.
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The anti-aliasing wanted; adapters that cannot do it get single sampling.
const MSAA_SAMPLES: u32 = 4;

/// Why a figure could not be rendered or its image converted.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("no GPU adapter found: install mesa-vulkan-drivers for a CPU renderer ({0})")]
    NoAdapter(String),
    #[error("could not open the GPU device: {0}")]
    Device(String),
    #[error("figure size {width}x{height} has no pixels")]
    EmptyFigure { width: u32, height: u32 },
    #[error("figure size {width}x{height} exceeds the GPU's limit of {limit} pixels")]
    FigureTooLarge { width: u32, height: u32, limit: u32 },
    #[error(
        "figure size {width}x{height} needs {bytes} bytes of readback, over the GPU's limit of {limit}"
    )]
    ReadbackTooLarge {
        width: u32,
        height: u32,
        bytes: u64,
        limit: u64,
    },
    #[error("GPU error while rendering: {0}")]
    Gpu(String),
    #[error("could not read the rendered image back from the GPU: {0}")]
    Readback(String),
    #[error("could not encode PNG: {0}")]
    PngEncode(String),
    #[error("could not decode PNG: {0}")]
    PngDecode(String),
}

/// An 8-bit RGBA image, rows top first, no padding: what a render reads back.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RgbaImage {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<u8>,
}

impl RgbaImage {
    /// The pixel at column `x`, row `y` (from the top), or `None` outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let start = (y as usize * self.width as usize + x as usize) * 4;
        let bytes = self.pixels.get(start..start + 4)?;
        Some([bytes[0], bytes[1], bytes[2], bytes[3]])
    }
}

/// A GPU device of its own with the targets of the last render kept, so repeated
/// renders at one size allocate nothing new.
#[derive(Debug)]
pub struct OffscreenRenderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
    pipeline: PlotPipeline,
    max_dimension: u32,
    max_buffer_size: u64,
    targets: Option<Targets>,
    mesh: Option<GpuMesh>,
}

/// The textures and readback buffer for one image size.
#[derive(Debug)]
struct Targets {
    width: u32,
    height: u32,
    /// The multisampled texture drawn into; `None` when single sampling.
    msaa_view: Option<wgpu::TextureView>,
    resolve: wgpu::Texture,
    resolve_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_bytes_per_row: u32,
}

impl OffscreenRenderer {
    /// Opens the best adapter there is: a hardware GPU first, else a software one.
    /// Backends are tried one group at a time (Vulkan, Metal and DX12 before GL), so
    /// that GL's EGL start-up, which probes for a Wayland display and complains on
    /// stderr without one, only runs when nothing else renders. `WGPU_BACKEND` (e.g.
    /// `gl`) narrows the choice.
    pub fn new() -> Result<Self, RenderError> {
        let mut last_error = String::from("no backend tried");
        let mut found = None;
        for backends in [wgpu::Backends::PRIMARY, wgpu::Backends::SECONDARY] {
            let instance = wgpu::Instance::new(
                wgpu::InstanceDescriptor {
                    backends,
                    ..wgpu::InstanceDescriptor::new_without_display_handle()
                }
                .with_env(),
            );
            let request = instance.request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: None,
                apply_limit_buckets: false,
            });
            match pollster::block_on(request) {
                Ok(adapter) => {
                    found = Some(adapter);
                    break;
                }
                Err(e) => last_error = one_line(e),
            }
        }
        let adapter = found.ok_or(RenderError::NoAdapter(last_error))?;

        let flags = adapter.get_texture_format_features(FORMAT).flags;
        let sample_count = if flags.sample_count_supported(MSAA_SAMPLES)
            && flags.contains(wgpu::TextureFormatFeatureFlags::MULTISAMPLE_RESOLVE)
        {
            MSAA_SAMPLES
        } else {
            1
        };

        // The adapter's own limits: big figures need more than the WebGPU defaults.
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("quadrant offscreen"),
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device(one_line(e)))?;

        let pipeline = guarded(&device, || PlotPipeline::new(&device, FORMAT, sample_count))?;
        let limits = device.limits();
        Ok(Self {
            info: adapter.get_info(),
            pipeline,
            max_dimension: limits.max_texture_dimension_2d,
            max_buffer_size: limits.max_buffer_size,
            device,
            queue,
            targets: None,
            mesh: None,
        })
    }

    /// The adapter's name and backend, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) on vulkan".
    pub fn adapter_info(&self) -> String {
        format!("{} on {}", self.info.name, self.info.backend)
    }

    /// 4 with multisampling, 1 where the adapter cannot.
    pub fn sample_count(&self) -> u32 {
        self.pipeline.sample_count()
    }

    /// The renderer's device, for tests and benchmarks of other targets on it.
    pub fn device_and_queue(&self) -> (&wgpu::Device, &wgpu::Queue) {
        (&self.device, &self.queue)
    }

    /// Draws `mesh` over its background at its own size and reads the pixels back.
    pub fn render(&mut self, mesh: &Mesh) -> Result<RgbaImage, RenderError> {
        let result = self.render_inner(mesh);
        if result.is_err() {
            // A failure may leave the readback buffer mapped or the buffers half
            // written: start afresh next time.
            self.targets = None;
            self.mesh = None;
        }
        result
    }

    fn render_inner(&mut self, mesh: &Mesh) -> Result<RgbaImage, RenderError> {
        let (width, height) = (mesh.width_px, mesh.height_px);
        if width == 0 || height == 0 {
            return Err(RenderError::EmptyFigure { width, height });
        }
        if width > self.max_dimension || height > self.max_dimension {
            return Err(RenderError::FigureTooLarge {
                width,
                height,
                limit: self.max_dimension,
            });
        }
        let padded_bytes_per_row = (width * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let readback_size = u64::from(padded_bytes_per_row) * u64::from(height);
        if readback_size > self.max_buffer_size {
            return Err(RenderError::ReadbackTooLarge {
                width,
                height,
                bytes: readback_size,
                limit: self.max_buffer_size,
            });
        }

        let device = &self.device;
        guarded(device, || {
            if self
                .targets
                .as_ref()
                .is_none_or(|t| t.width != width || t.height != height)
            {
                self.targets = Some(Targets::new(
                    device,
                    width,
                    height,
                    self.pipeline.sample_count(),
                    padded_bytes_per_row,
                    readback_size,
                ));
            }
            match &mut self.mesh {
                Some(gpu_mesh) => gpu_mesh.update(device, &self.queue, mesh),
                None => self.mesh = Some(self.pipeline.upload(device, &self.queue, mesh)),
            }
            let (Some(targets), Some(gpu_mesh)) = (&self.targets, &self.mesh) else {
                return;
            };
            let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("offscreen render"),
            });
            {
                let [r, g, b, a] = mesh.background.map(f64::from);
                let clear = wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                };
                let attachment = match &targets.msaa_view {
                    Some(msaa_view) => wgpu::RenderPassColorAttachment {
                        view: msaa_view,
                        depth_slice: None,
                        resolve_target: Some(&targets.resolve_view),
                        // Only the resolved image is read.
                        ops: wgpu::Operations {
                            store: wgpu::StoreOp::Discard,
                            ..clear
                        },
                    },
                    None => wgpu::RenderPassColorAttachment {
                        view: &targets.resolve_view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: clear,
                    },
                };
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("offscreen plot"),
                    color_attachments: &[Some(attachment)],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                self.pipeline.draw(&mut pass, gpu_mesh);
            }
            // The text over the resolved picture, at one sample.
            {
                let mut pass = over_picture(&mut encoder, "offscreen text", &targets.resolve_view);
                self.pipeline.draw_text(&mut pass, gpu_mesh);
            }
            encoder.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture: &targets.resolve,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyBufferInfo {
                    buffer: &targets.readback,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(targets.padded_bytes_per_row),
                        rows_per_image: Some(height),
                    },
                },
                wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: 1,
                },
            );
            self.queue.submit([encoder.finish()]);
        })?;

        let targets = self
            .targets
            .as_ref()
            .ok_or_else(|| RenderError::Readback("no render targets".to_string()))?;
        targets.read(device)
    }
}

impl Targets {
    fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        sample_count: u32,
        padded_bytes_per_row: u32,
        readback_size: u64,
    ) -> Self {
        let texture = |label, sample_count, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count,
                dimension: wgpu::TextureDimension::D2,
                format: FORMAT,
                usage,
                view_formats: &[],
            })
        };
        let msaa_view = (sample_count > 1).then(|| {
            texture(
                "offscreen msaa",
                sample_count,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
            .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let resolve = texture(
            "offscreen image",
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let resolve_view = resolve.create_view(&wgpu::TextureViewDescriptor::default());
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("offscreen readback"),
            size: readback_size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            width,
            height,
            msaa_view,
            resolve,
            resolve_view,
            readback,
            padded_bytes_per_row,
        }
    }

    /// Waits for the submitted copy, then unpads the rows into an image.
    fn read(&self, device: &wgpu::Device) -> Result<RgbaImage, RenderError> {
        read_mapped(
            device,
            &self.readback,
            self.width,
            self.height,
            self.padded_bytes_per_row,
        )
    }
}

/// Reads an `Rgba8Unorm` texture (made with `COPY_SRC`) back into an image: what a
/// kept picture shows, for tests.
pub fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
) -> Result<RgbaImage, RenderError> {
    let (width, height) = (texture.width(), texture.height());
    let padded_bytes_per_row = (width * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("texture readback"),
        size: u64::from(padded_bytes_per_row) * u64::from(height),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("texture readback"),
    });
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded_bytes_per_row),
                rows_per_image: Some(height),
            },
        },
        texture.size(),
    );
    queue.submit([encoder.finish()]);
    read_mapped(device, &readback, width, height, padded_bytes_per_row)
}

/// Waits for the copy submitted into `readback`, then unpads its rows into an image.
fn read_mapped(
    device: &wgpu::Device,
    readback: &wgpu::Buffer,
    width: u32,
    height: u32,
    padded_bytes_per_row: u32,
) -> Result<RgbaImage, RenderError> {
    let (sender, receiver) = mpsc::channel();
    readback
        .slice(..)
        .map_async(wgpu::MapMode::Read, move |result| {
            // The receiver outlives the poll below; if the render already gave
            // up, nobody is left to tell, and the mapping is dropped with it.
            sender.send(result).ok();
        });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| RenderError::Readback(one_line(e)))?;
    receiver
        .try_recv()
        .map_err(|_| RenderError::Readback("the buffer mapping never finished".to_string()))?
        .map_err(|e| RenderError::Readback(one_line(e)))?;

    let row_bytes = width as usize * 4;
    let mut pixels = Vec::with_capacity(row_bytes * height as usize);
    {
        let mapped = readback
            .get_mapped_range(..)
            .map_err(|e| RenderError::Readback(one_line(e)))?;
        for row in mapped.chunks_exact(padded_bytes_per_row as usize) {
            pixels.extend_from_slice(&row[..row_bytes]);
        }
    }
    readback.unmap();
    Ok(RgbaImage {
        width,
        height,
        pixels,
    })
}

/// Runs `work`, turning the wgpu validation and out-of-memory errors it raises into a
/// [`RenderError`] instead of wgpu's default panic.
fn guarded<T>(device: &wgpu::Device, work: impl FnOnce() -> T) -> Result<T, RenderError> {
    let out_of_memory = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
    let validation = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let value = work();
    let validation_error = pollster::block_on(validation.pop());
    let memory_error = pollster::block_on(out_of_memory.pop());
    match validation_error.or(memory_error) {
        Some(error) => Err(RenderError::Gpu(one_line(error))),
        None => Ok(value),
    }
}

/// wgpu's errors span several lines; the project's messages are one line.
fn one_line(error: impl Display) -> String {
    error
        .to_string()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::mesh::Vertex;

    /// An opaque white square from (0, 0) to (8, 8) on a black 32x32 canvas.
    fn square() -> Mesh {
        let color = [1.0; 4];
        let corners = [[0.0, 0.0], [8.0, 0.0], [8.0, 8.0], [0.0, 8.0]];
        Mesh {
            skipped_shapes: 0,
            width_px: 32,
            height_px: 32,
            background: [0.0, 0.0, 0.0, 1.0],
            vertices: corners
                .map(|position_px| Vertex::solid(position_px, color))
                .to_vec(),
            indices: vec![0, 1, 2, 0, 2, 3],
            glyphs: Vec::new(),
            text_index_count: 0,
        }
    }

    #[test]
    fn transform_moves_the_mesh_and_survives_updates() {
        let mut renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
        let white = Some([255, 255, 255, 255]);
        let black = Some([0, 0, 0, 255]);

        let image = renderer.render(&square()).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((image.pixel(7, 7), image.pixel(8, 8)), (white, black));

        // Twice the size, moved to the bottom right quarter.
        let gpu_mesh = renderer.mesh.as_ref().unwrap();
        gpu_mesh.set_transform(&renderer.queue, [2.0, 2.0], [16.0, 16.0]);
        let image = renderer.render(&square()).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(image.pixel(7, 7), black);
        assert_eq!(image.pixel(15, 15), black);
        assert_eq!(image.pixel(16, 16), white);
        assert_eq!(image.pixel(31, 31), white);
        assert_eq!(image.pixel(31, 15), black);

        // Back to the identity.
        let gpu_mesh = renderer.mesh.as_ref().unwrap();
        gpu_mesh.set_transform(&renderer.queue, [1.0, 1.0], [0.0, 0.0]);
        let image = renderer.render(&square()).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((image.pixel(7, 7), image.pixel(16, 16)), (white, black));
    }

    #[test]
    fn names_the_adapter() {
        let renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
        let info = renderer.adapter_info();
        println!("adapter: {info}, {}x MSAA", renderer.sample_count());
        assert!(info.contains(" on "), "{info}");
    }
}

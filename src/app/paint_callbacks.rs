//! What the app draws into egui's render pass itself, through egui_wgpu paint
//! callbacks: the panels' background and the plot textures.
//!
//! Why not egui's own shapes: egui's fragment shader costs a software rasterizer
//! (lavapipe) some 60 ns for every pixel it covers, against a few ns for a flat colour
//! or a plain texture copy. The panels' background and the plots are most of the
//! window, so drawing them here leaves egui to shade only its widgets.

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use eframe::egui;
use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, RenderState, ScreenDescriptor};
use eframe::wgpu;

use crate::plot::gpu::{GpuMesh, PlotPipeline};
use crate::plot::mesh::Mesh;
use crate::plot::pipelines::{MAIN_ENTRY_POINTS, PipelineSpec, render_pipeline};

const BLIT_SHADER: &str = include_str!("../../shaders/blit.wgsl");

/// A process-wide unique number: names a texture or a mesh's contents.
pub fn unique_key() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

/// The GPU side, kept in egui_wgpu's callback resources.
struct PaintResources {
    /// Flat-colour meshes (the backdrop), for the window's format and sample count.
    fill: PlotPipeline,
    backdrop: Option<(u64, GpuMesh)>,
    blit: PlotBlit,
    /// Each registered texture's bind group, by its key.
    textures: HashMap<u64, wgpu::BindGroup>,
}

/// A bind group layout of one filterable 2D texture (binding 0) and its sampler
/// (binding 1), read by a fragment shader.
pub fn sampled_texture_layout(device: &wgpu::Device, label: &str) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    })
}

/// Makes the window able to run the app's callbacks. `sample_count` is the
/// multisampling egui's renderer was created with (wgpu rejects a pipeline that does
/// not match the pass).
pub fn install(render_state: &RenderState, sample_count: u32) {
    let device = &render_state.device;
    let samples = sample_count.max(1);
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(PaintResources {
            fill: PlotPipeline::new(device, render_state.target_format, samples),
            backdrop: None,
            blit: PlotBlit::new(device, render_state.target_format, samples),
            textures: HashMap::new(),
        });
}

/// The copy of a plot texture into the window (shaders/blit.wgsl).
struct PlotBlit {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
}

impl PlotBlit {
    /// For a pass into a target of `format` at `samples` per pixel.
    fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Self {
        let layout = sampled_texture_layout(device, "plot blit layout");
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "plot blit",
                shader: BLIT_SHADER,
                entry_points: MAIN_ENTRY_POINTS,
                bind_group_layouts: &[&layout],
                vertex: None,
                target_format: format,
                sample_count: samples,
                // A plot covers its area with its own opaque background.
                blend: None,
            },
        );
        // Nearest: the texture has the viewport's size, texel for pixel.
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("plot blit"),
            mag_filter: wgpu::FilterMode::Nearest,
            min_filter: wgpu::FilterMode::Nearest,
            ..wgpu::SamplerDescriptor::default()
        });
        Self {
            pipeline,
            layout,
            sampler,
        }
    }

    fn bind_group(&self, device: &wgpu::Device, view: &wgpu::TextureView) -> wgpu::BindGroup {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("plot blit"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        })
    }

    /// Copies the texture of `bind_group` onto the pass's viewport, which must have
    /// the texture's size.
    fn draw(&self, pass: &mut wgpu::RenderPass<'_>, bind_group: &wgpu::BindGroup) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.draw(0..6, 0..1);
    }
}

/// The format of the plot textures [`paint_texture`] shows in a window of `window`'s
/// format: the window's own where it is 8-bit RGBA or BGRA (sRGB or not), so that the
/// copy is texel for texel in one format (which lavapipe copies without a shader for
/// each pixel, shaders/blit.wgsl); `Rgba8Unorm` for any other. Never sRGB: a plot's
/// colours are stored as they are drawn, as in exports.
pub fn plot_texture_format(window: wgpu::TextureFormat) -> wgpu::TextureFormat {
    match window.remove_srgb_suffix() {
        wgpu::TextureFormat::Bgra8Unorm => wgpu::TextureFormat::Bgra8Unorm,
        _ => wgpu::TextureFormat::Rgba8Unorm,
    }
}

/// Makes `view` (a texture of [`plot_texture_format`]) the one [`paint_texture`]
/// shows for `key`.
pub fn register_texture(render_state: &RenderState, key: u64, view: &wgpu::TextureView) {
    let mut renderer = render_state.renderer.write();
    let Some(resources) = renderer.callback_resources.get_mut::<PaintResources>() else {
        return;
    };
    let bind_group = resources.blit.bind_group(&render_state.device, view);
    resources.textures.insert(key, bind_group);
}

/// Shows the texture registered for `key`, stretched over `rect` (which should have
/// its size in pixels).
pub fn paint_texture(painter: &egui::Painter, rect: egui::Rect, key: u64) {
    painter.add(egui_wgpu::Callback::new_paint_callback(rect, Blit { key }));
}

/// The backdrop's contents: the window's size in pixels and colour, and their key.
#[derive(Clone)]
pub struct Backdrop {
    key: u64,
    mesh: Arc<Mesh>,
}

/// Fills the whole window with `color` behind everything else: the panels' background,
/// for panels given no fill of their own. `backdrop` keeps the mesh between frames.
pub fn paint_backdrop(ctx: &egui::Context, color: egui::Color32, backdrop: &mut Option<Backdrop>) {
    let rect = ctx.content_rect();
    let pixels_per_point = ctx.pixels_per_point();
    let width_px = (rect.width() * pixels_per_point).round().max(1.0) as u32;
    let height_px = (rect.height() * pixels_per_point).round().max(1.0) as u32;
    let rgba = color.to_normalized_gamma_f32();
    let current = backdrop.as_ref().is_some_and(|b| {
        (b.mesh.width_px, b.mesh.height_px, b.mesh.background) == (width_px, height_px, rgba)
    });
    if !current {
        *backdrop = Some(Backdrop {
            key: unique_key(),
            mesh: Arc::new(Mesh::filled(width_px, height_px, rgba)),
        });
    }
    if let Some(backdrop) = backdrop {
        ctx.layer_painter(egui::LayerId::background()).add(
            egui_wgpu::Callback::new_paint_callback(rect, backdrop.clone()),
        );
    }
}

impl CallbackTrait for Backdrop {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(resources) = resources.get_mut::<PaintResources>() {
            match &mut resources.backdrop {
                Some((key, _)) if *key == self.key => {}
                Some((key, gpu)) => {
                    gpu.update(device, queue, &self.mesh);
                    *key = self.key;
                }
                None => {
                    let gpu = resources.fill.upload(device, queue, &self.mesh);
                    resources.backdrop = Some((self.key, gpu));
                }
            }
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        if let Some(resources) = resources.get::<PaintResources>()
            && let Some((_, gpu)) = &resources.backdrop
        {
            resources.fill.draw(pass, gpu);
        }
    }
}

struct Blit {
    key: u64,
}

impl CallbackTrait for Blit {
    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        // egui has set the viewport to this callback's rect and the scissor to its clip.
        if let Some(resources) = resources.get::<PaintResources>()
            && let Some(bind_group) = resources.textures.get(&self.key)
        {
            resources.blit.draw(pass, bind_group);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::offscreen::{OffscreenRenderer, read_texture};

    /// A texture of `format` and `size` whose every texel differs from its
    /// neighbours', with its bytes as stored.
    fn numbered_texture(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        format: wgpu::TextureFormat,
        (width, height): (u32, u32),
        usage: wgpu::TextureUsages,
    ) -> (wgpu::Texture, Vec<u8>) {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("test"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: usage | wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let bytes: Vec<u8> = (0..width * height * 4)
            .map(|i| (i % 4 * 64 + i / 4 % 61 + i / 4 / width * 3) as u8)
            .collect();
        queue.write_texture(
            texture.as_image_copy(),
            &bytes,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(width * 4),
                rows_per_image: None,
            },
            texture.size(),
        );
        (texture, bytes)
    }

    /// The plot's copy into a window, in either format a window may have: every texel
    /// lands on its pixel unchanged, nothing outside the viewport is touched. On
    /// lavapipe the BGRA case is the path it copies without a shader for each pixel.
    #[test]
    fn the_plot_blit_copies_texel_for_pixel_in_rgba_and_bgra_windows() {
        let renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
        let (device, queue) = renderer.device_and_queue();
        let (plot, window) = ((301, 203), (400, 300));
        let at = (13, 70);
        for format in [
            wgpu::TextureFormat::Rgba8Unorm,
            wgpu::TextureFormat::Bgra8Unorm,
        ] {
            assert_eq!(plot_texture_format(format), format);
            let (texture, bytes) = numbered_texture(
                device,
                queue,
                format,
                plot,
                wgpu::TextureUsages::TEXTURE_BINDING,
            );
            let (target, _) = numbered_texture(
                device,
                queue,
                format,
                window,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            );
            let blit = PlotBlit::new(device, format, 1);
            let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
            let bind_group = blit.bind_group(device, &view);
            let target_view = target.create_view(&wgpu::TextureViewDescriptor::default());
            let mut encoder = device.create_command_encoder(&Default::default());
            {
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("test"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &target_view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    ..Default::default()
                });
                // As egui sets them for a paint callback.
                pass.set_viewport(
                    at.0 as f32,
                    at.1 as f32,
                    plot.0 as f32,
                    plot.1 as f32,
                    0.0,
                    1.0,
                );
                pass.set_scissor_rect(at.0, at.1, plot.0, plot.1);
                blit.draw(&mut pass, &bind_group);
            }
            queue.submit([encoder.finish()]);
            let shown = read_texture(device, queue, &target).unwrap_or_else(|e| panic!("{e}"));
            let mut wrong = 0;
            for y in 0..window.1 {
                for x in 0..window.0 {
                    let Some(got) = shown.pixel(x, y) else {
                        panic!("no pixel at {x}, {y}");
                    };
                    let inside =
                        (at.0..at.0 + plot.0).contains(&x) && (at.1..at.1 + plot.1).contains(&y);
                    let want = if inside {
                        let i = (((y - at.1) * plot.0 + x - at.0) * 4) as usize;
                        [bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]
                    } else {
                        [0, 0, 0, 255]
                    };
                    wrong += usize::from(got != want);
                }
            }
            assert_eq!(wrong, 0, "{format:?}: {wrong} pixels not their texel's");
        }
    }
}

//! Figures on screen: the plot engine's mesh drawn by [`PlotPipeline`] into a texture
//! on egui's own wgpu device, which a paint callback copies into the window
//! ([`super::paint_callbacks`]). A settled figure
//! is drawn with 4x MSAA (anti-aliased whatever egui's own multisampling is); while a
//! mouse button is held (dragging a slider or the plot), frames are drawn with one
//! sample, which a software rasterizer does several times faster.

use eframe::egui;
use eframe::egui_wgpu::RenderState;
use eframe::wgpu;

use super::paint_callbacks::{self, unique_key};
use crate::plot::gpu::{GpuMesh, PlotPipeline};
use crate::plot::mesh::Mesh;

const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
const SAMPLES: u32 = 4;

/// How carefully to draw a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quality {
    /// One sample: for frames during an interaction.
    Fast,
    /// 4x MSAA: once the figure has settled.
    Fine,
}

struct Targets {
    size: (u32, u32),
    msaa: wgpu::TextureView,
    resolve: wgpu::TextureView,
}

pub struct PlotTexture {
    pipeline: PlotPipeline,
    fast_pipeline: PlotPipeline,
    mesh: Option<GpuMesh>,
    fast_mesh: Option<GpuMesh>,
    targets: Option<Targets>,
    /// Names the texture to the paint callback that shows it.
    key: u64,
}

fn target(
    device: &wgpu::Device,
    size: (u32, u32),
    samples: u32,
    usage: wgpu::TextureUsages,
) -> wgpu::TextureView {
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some("quadrant plot"),
            size: wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: samples,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage,
            view_formats: &[],
        })
        .create_view(&wgpu::TextureViewDescriptor::default())
}

impl PlotTexture {
    pub fn new(render_state: &RenderState) -> Self {
        Self {
            pipeline: PlotPipeline::new(&render_state.device, FORMAT, SAMPLES),
            fast_pipeline: PlotPipeline::new(&render_state.device, FORMAT, 1),
            mesh: None,
            fast_mesh: None,
            targets: None,
            key: unique_key(),
        }
    }

    /// Shows the texture in `rect` (the size in pixels of the last mesh drawn).
    pub fn paint(&self, painter: &egui::Painter, rect: egui::Rect) {
        if self.targets.is_some() {
            paint_callbacks::paint_texture(painter, rect, self.key);
        }
    }

    /// Draws `mesh` into the texture (none when it is larger than the device allows).
    pub fn draw(&mut self, render_state: &RenderState, mesh: &Mesh, quality: Quality) {
        let (device, queue) = (&render_state.device, &render_state.queue);
        let size = (mesh.width_px.max(1), mesh.height_px.max(1));
        let max = device.limits().max_texture_dimension_2d;
        if size.0 > max || size.1 > max {
            self.targets = None;
            return;
        }
        let resized = self.targets.as_ref().is_none_or(|t| t.size != size);
        if resized {
            self.targets = Some(Targets {
                size,
                msaa: target(
                    device,
                    size,
                    SAMPLES,
                    wgpu::TextureUsages::RENDER_ATTACHMENT,
                ),
                resolve: target(
                    device,
                    size,
                    1,
                    wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
                ),
            });
        }
        // Each pipeline keeps its own buffers: their bind groups belong to its layout.
        let (pipeline, slot) = match quality {
            Quality::Fine => (&self.pipeline, &mut self.mesh),
            Quality::Fast => (&self.fast_pipeline, &mut self.fast_mesh),
        };
        match slot {
            Some(gpu) => gpu.update(device, queue, mesh),
            None => *slot = Some(pipeline.upload(device, mesh)),
        }
        let Some(targets) = self.targets.as_ref() else {
            return;
        };
        // Fast frames draw straight into the texture egui shows; fine ones resolve into it.
        let (view, resolve_target) = match quality {
            Quality::Fine => (&targets.msaa, Some(&targets.resolve)),
            Quality::Fast => (&targets.resolve, None),
        };
        let store = match quality {
            Quality::Fine => wgpu::StoreOp::Discard,
            Quality::Fast => wgpu::StoreOp::Store,
        };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("quadrant plot"),
        });
        {
            let [r, g, b, a] = mesh.background.map(f64::from);
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("quadrant plot"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                        store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let (pipeline, gpu) = match quality {
                Quality::Fine => (&self.pipeline, &self.mesh),
                Quality::Fast => (&self.fast_pipeline, &self.fast_mesh),
            };
            if let Some(gpu) = gpu {
                pipeline.draw(&mut pass, gpu);
            }
        }
        queue.submit([encoder.finish()]);
        if resized {
            paint_callbacks::register_texture(render_state, self.key, &targets.resolve);
        }
    }
}

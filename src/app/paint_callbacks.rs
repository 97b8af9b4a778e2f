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
    blit: wgpu::RenderPipeline,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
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
    // The blit loads texels (shaders/blit.wgsl): the layout's sampler goes unused.
    let blit_layout = sampled_texture_layout(device, "plot blit layout");
    let blit = render_pipeline(
        device,
        &PipelineSpec {
            label: "plot blit",
            shader: BLIT_SHADER,
            entry_points: MAIN_ENTRY_POINTS,
            bind_group_layouts: &[&blit_layout],
            vertex: None,
            target_format: render_state.target_format,
            sample_count: samples,
            // A plot covers its area with its own opaque background.
            blend: None,
        },
    );
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("plot blit"),
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..wgpu::SamplerDescriptor::default()
    });
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(PaintResources {
            fill: PlotPipeline::new(device, render_state.target_format, samples),
            backdrop: None,
            blit,
            blit_layout,
            sampler,
            textures: HashMap::new(),
        });
}

/// Makes `view` (an `Rgba8Unorm` texture) the one [`paint_texture`] shows for `key`.
pub fn register_texture(render_state: &RenderState, key: u64, view: &wgpu::TextureView) {
    let mut renderer = render_state.renderer.write();
    let Some(resources) = renderer.callback_resources.get_mut::<PaintResources>() else {
        return;
    };
    let bind_group = render_state
        .device
        .create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("plot blit"),
            layout: &resources.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&resources.sampler),
                },
            ],
        });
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
            pass.set_pipeline(&resources.blit);
            pass.set_bind_group(0, bind_group, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}

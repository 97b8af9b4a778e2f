//! The painter's GPU side, kept in egui_wgpu's callback resources: the pipeline of
//! `shaders/egui_meshes.wgsl`, the copies of egui's managed textures, and the buffers
//! that hold one frame's meshes.

use std::collections::HashMap;
use std::mem::size_of;

use eframe::egui::{TextureId, epaint};
use eframe::egui_wgpu::ScreenDescriptor;
use eframe::wgpu;

use super::FrameMeshes;
use crate::app::paint_callbacks::sampled_texture_layout;
use crate::plot::pipelines::{
    MAIN_ENTRY_POINTS, MeshBuffers, PipelineSpec, render_pipeline, uniform_buffer, uniform_layout,
};

const SHADER: &str = include_str!("../../../shaders/egui_meshes.wgsl");

/// A managed texture's copy on the GPU.
pub(super) struct MirroredTexture {
    texture: wgpu::Texture,
    options: epaint::textures::TextureOptions,
    pub(super) bind_group: wgpu::BindGroup,
}

/// The GPU side, in egui_wgpu's callback resources.
pub(super) struct PainterResources {
    pub(super) pipeline: wgpu::RenderPipeline,
    screen_buffer: wgpu::Buffer,
    pub(super) screen_bind_group: wgpu::BindGroup,
    screen_size_points: [f32; 2],
    texture_layout: wgpu::BindGroupLayout,
    pub(super) textures: HashMap<TextureId, MirroredTexture>,
    samplers: HashMap<epaint::textures::TextureOptions, wgpu::Sampler>,
    /// Textures egui freed, dropped once the frame that may still use them is drawn.
    free_next_frame: Vec<TextureId>,
    pub(super) buffers: MeshBuffers,
    /// The frame whose meshes the buffers hold.
    pub(super) uploaded_frame: u64,
}

const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Uint32];

impl PainterResources {
    pub(super) fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        samples: u32,
    ) -> Self {
        let screen_layout = uniform_layout(device, "egui meshes screen", 16);
        let texture_layout = sampled_texture_layout(device, "egui meshes texture");
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "egui meshes",
                shader: SHADER,
                entry_points: MAIN_ENTRY_POINTS,
                bind_group_layouts: &[&screen_layout, &texture_layout],
                vertex: Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<epaint::Vertex>() as wgpu::BufferAddress,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &VERTEX_ATTRIBUTES,
                }),
                target_format,
                sample_count: samples,
                // egui's colours are premultiplied.
                blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
            },
        );
        let (screen_buffer, screen_bind_group) =
            uniform_buffer(device, &screen_layout, "egui meshes screen", &[0; 16]);
        Self {
            pipeline,
            screen_buffer,
            screen_bind_group,
            screen_size_points: [0.0, 0.0],
            texture_layout,
            textures: HashMap::new(),
            samplers: HashMap::new(),
            free_next_frame: Vec::new(),
            buffers: MeshBuffers::new("egui meshes"),
            uploaded_frame: 0,
        }
    }

    /// Brings the textures and buffers up to `frame`, once per frame (the frame's first
    /// run does it).
    pub(super) fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        frame: &FrameMeshes,
    ) {
        if self.uploaded_frame == frame.id {
            return;
        }
        self.uploaded_frame = frame.id;
        for id in std::mem::take(&mut self.free_next_frame) {
            if let Some(mirrored) = self.textures.remove(&id) {
                mirrored.texture.destroy();
            }
        }
        let deltas = frame
            .pending
            .lock()
            .map(|mut pending| std::mem::take(&mut *pending))
            .unwrap_or_default();
        for changes in deltas {
            for (id, change) in &changes.set {
                self.apply(device, queue, *id, change);
            }
            self.free_next_frame.extend(changes.free);
        }
        let ppp = screen.pixels_per_point.max(f32::MIN_POSITIVE);
        let size_points = screen.size_in_pixels.map(|px| px.max(1) as f32 / ppp);
        if size_points != self.screen_size_points {
            self.screen_size_points = size_points;
            let uniform = [size_points[0], size_points[1], 0.0, 0.0];
            queue.write_buffer(&self.screen_buffer, 0, bytemuck::cast_slice(&uniform));
        }
        self.buffers.write(
            device,
            queue,
            bytemuck::cast_slice(&frame.vertices),
            bytemuck::cast_slice(&frame.indices),
        );
    }

    /// One texture change: a whole new image, or a patch of an existing one.
    fn apply(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        id: TextureId,
        change: &epaint::ImageDelta,
    ) {
        let epaint::ImageData::Color(image) = &change.image;
        let [width, height] = image.size.map(|n| u32::try_from(n).unwrap_or(u32::MAX));
        if width == 0 || height == 0 || image.pixels.len() != image.size[0] * image.size[1] {
            return;
        }
        let origin = match change.pos {
            None => {
                let texture = device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("egui texture mirror"),
                    size: wgpu::Extent3d {
                        width,
                        height,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: wgpu::TextureFormat::Rgba8Unorm,
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                });
                let bind_group = texture_bind_group(
                    device,
                    &self.texture_layout,
                    &mut self.samplers,
                    &texture,
                    change.options,
                );
                if let Some(old) = self.textures.insert(
                    id,
                    MirroredTexture {
                        texture,
                        options: change.options,
                        bind_group,
                    },
                ) {
                    old.texture.destroy();
                }
                wgpu::Origin3d::ZERO
            }
            Some([x, y]) => wgpu::Origin3d {
                x: u32::try_from(x).unwrap_or(u32::MAX),
                y: u32::try_from(y).unwrap_or(u32::MAX),
                z: 0,
            },
        };
        let Some(mirrored) = self.textures.get_mut(&id) else {
            return;
        };
        let size = mirrored.texture.size();
        let fits = origin.x.checked_add(width).is_some_and(|x| x <= size.width)
            && origin
                .y
                .checked_add(height)
                .is_some_and(|y| y <= size.height);
        if !fits {
            return;
        }
        if mirrored.options != change.options {
            mirrored.options = change.options;
            mirrored.bind_group = texture_bind_group(
                device,
                &self.texture_layout,
                &mut self.samplers,
                &mirrored.texture,
                change.options,
            );
        }
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &mirrored.texture,
                mip_level: 0,
                origin,
                aspect: wgpu::TextureAspect::All,
            },
            bytemuck::cast_slice(&image.pixels),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * width),
                rows_per_image: Some(height),
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
    }
}

/// The bind group that samples `texture` as `options` ask.
fn texture_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    samplers: &mut HashMap<epaint::textures::TextureOptions, wgpu::Sampler>,
    texture: &wgpu::Texture,
    options: epaint::textures::TextureOptions,
) -> wgpu::BindGroup {
    let sampler = samplers
        .entry(options)
        .or_insert_with(|| sampler(device, options));
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("egui texture mirror"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(
                    &texture.create_view(&wgpu::TextureViewDescriptor::default()),
                ),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::Sampler(sampler),
            },
        ],
    })
}

/// The sampler egui's texture options ask for (no mipmaps: egui's own textures have
/// none).
fn sampler(device: &wgpu::Device, options: epaint::textures::TextureOptions) -> wgpu::Sampler {
    use epaint::textures::{TextureFilter, TextureWrapMode};
    let filter = |f| match f {
        TextureFilter::Nearest => wgpu::FilterMode::Nearest,
        TextureFilter::Linear => wgpu::FilterMode::Linear,
    };
    let address_mode = match options.wrap_mode {
        TextureWrapMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        TextureWrapMode::Repeat => wgpu::AddressMode::Repeat,
        TextureWrapMode::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("egui texture mirror"),
        mag_filter: filter(options.magnification),
        min_filter: filter(options.minification),
        address_mode_u: address_mode,
        address_mode_v: address_mode,
        ..wgpu::SamplerDescriptor::default()
    })
}

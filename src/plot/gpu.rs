//! Draws plot [`Mesh`]es with wgpu, into any render pass: the offscreen renderer's or an
//! egui_wgpu paint callback's.
//!
//! The pipeline blends straight-alpha colours in gamma space, so the target must be a
//! non-sRGB format (such as `Rgba8Unorm`) for the pixels to match egui and SVG viewers.

use std::mem::size_of;
use std::ops::Range;

use bytemuck::{Pod, Zeroable};
use wgpu::util::DeviceExt;

use super::atlas::GlyphAtlas;
use super::mesh::{Mesh, Vertex};
use super::pipelines::{MAIN_ENTRY_POINTS, MeshBuffers, PipelineSpec, render_pipeline};

const SHADER: &str = include_str!("../../shaders/plot.wgsl");

/// The shader's `View` uniform: where pixels land and the pan/zoom applied to them.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
struct ViewUniform {
    viewport_px: [f32; 2],
    scale: [f32; 2],
    offset: [f32; 2],
    _pad: [f32; 2],
}

/// Byte offset of `scale` (then `offset`) in [`ViewUniform`], for partial writes.
const TRANSFORM_OFFSET: wgpu::BufferAddress = 8;

const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x4, 2 => Float32x2];

/// How a run of a mesh's triangles is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shading {
    /// Their colours blended over what is there (straight alpha).
    Blended,
    /// All opaque (alpha 1): written without blending where [`PlotPipeline::with_opaque`]
    /// made the pipeline for it, to the same pixels.
    Opaque,
    /// Glyph quads, on a target of one sample: each pixel's alpha times the glyph's
    /// coverage there, blended.
    Glyphs,
}

/// The render pipelines for plot meshes, for one target format and sample count.
#[derive(Debug)]
pub struct PlotPipeline {
    pipeline: wgpu::RenderPipeline,
    /// The same without blending, for runs of opaque triangles (see [`Self::with_opaque`]).
    opaque: Option<wgpu::RenderPipeline>,
    /// Glyph quads, at one sample (over the resolved picture). Their own pipeline
    /// keeps the texture read out of every other triangle's shading: a software
    /// rasterizer shades blocks of pixels together and would run both sides of a
    /// branch.
    glyphs: wgpu::RenderPipeline,
    bind_group_layout: wgpu::BindGroupLayout,
    target_format: wgpu::TextureFormat,
    sample_count: u32,
}

/// The glyph quads' entry points in the plot shader.
const GLYPH_ENTRY_POINTS: [&str; 2] = ["vs_glyph", "fs_glyph"];

impl PlotPipeline {
    /// `target_format` and `sample_count` must match the render pass it will draw in
    /// (wgpu rejects a mismatch when drawing).
    pub fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        sample_count: u32,
    ) -> Self {
        let bind_group_layout = plot_layout(device);
        let layouts = [&bind_group_layout];
        let pipeline = render_pipeline(
            device,
            &Self::spec(
                &layouts,
                MAIN_ENTRY_POINTS,
                target_format,
                sample_count,
                true,
            ),
        );
        let glyphs = render_pipeline(
            device,
            &Self::spec(&layouts, GLYPH_ENTRY_POINTS, target_format, 1, true),
        );
        Self {
            pipeline,
            opaque: None,
            glyphs,
            bind_group_layout,
            target_format,
            sample_count,
        }
    }

    fn spec<'a>(
        layouts: &'a [&'a wgpu::BindGroupLayout],
        entry_points: [&'a str; 2],
        target_format: wgpu::TextureFormat,
        sample_count: u32,
        blend: bool,
    ) -> PipelineSpec<'a> {
        PipelineSpec {
            label: "plot pipeline",
            shader: SHADER,
            entry_points,
            bind_group_layouts: layouts,
            vertex: Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<Vertex>() as wgpu::BufferAddress,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &VERTEX_ATTRIBUTES,
            }),
            target_format,
            sample_count,
            // Straight-alpha colours.
            blend: blend.then_some(wgpu::BlendState::ALPHA_BLENDING),
        }
    }

    /// Also a pipeline that writes colours without blending, for
    /// [`Self::draw_run`] of opaque triangles: over an opaque colour the blend gives
    /// the colour itself, so the pixels are the same, and a software rasterizer
    /// skips reading and mixing each sample it covers.
    pub fn with_opaque(mut self, device: &wgpu::Device) -> Self {
        let layouts = [&self.bind_group_layout];
        let spec = Self::spec(
            &layouts,
            MAIN_ENTRY_POINTS,
            self.target_format,
            self.sample_count,
            false,
        );
        self.opaque = Some(render_pipeline(device, &spec));
        self
    }

    pub fn target_format(&self) -> wgpu::TextureFormat {
        self.target_format
    }

    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    /// Copies `mesh` to new GPU buffers (its glyphs to an atlas of its own), with the
    /// identity transform. Empty vertex or index lists get no buffer (wgpu rejects
    /// zero-size buffers in some uses).
    pub fn upload(&self, device: &wgpu::Device, queue: &wgpu::Queue, mesh: &Mesh) -> GpuMesh {
        let view = ViewUniform {
            viewport_px: viewport_of(mesh),
            scale: [1.0, 1.0],
            offset: [0.0, 0.0],
            _pad: [0.0, 0.0],
        };
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("plot view"),
            contents: bytemuck::bytes_of(&view),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let atlas = GlyphAtlas::new(device);
        let bind_group = plot_bind_group(device, &self.bind_group_layout, &uniform, &atlas);
        let mut gpu = GpuMesh {
            buffers: MeshBuffers::new("plot"),
            index_count: 0,
            text_start: 0,
            uniform,
            bind_group,
            layout: self.bind_group_layout.clone(),
            atlas,
        };
        gpu.update(device, queue, mesh);
        gpu
    }

    /// Records the draw of `mesh`'s shapes (nothing for an empty one), in a pass of
    /// the pipeline's sample count. The pass may be any lifetime, `'static` included,
    /// as egui_wgpu's paint callbacks get.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, mesh: &GpuMesh) {
        self.draw_run(pass, mesh, 0..mesh.text_start, Shading::Blended);
    }

    /// Records the draw of `mesh`'s text, in a pass of one sample over the picture
    /// [`Self::draw`] drew, resolved.
    pub fn draw_text(&self, pass: &mut wgpu::RenderPass<'_>, mesh: &GpuMesh) {
        self.draw_run(
            pass,
            mesh,
            mesh.text_start..mesh.index_count,
            Shading::Glyphs,
        );
    }

    /// Records the draw of the triangles of `mesh` at `indices` (the part of the range
    /// inside the mesh's whole triangles), shaded as `shading` says.
    pub fn draw_run(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        mesh: &GpuMesh,
        indices: Range<u32>,
        shading: Shading,
    ) {
        let (Some(vertices), Some(index_buffer)) = (&mesh.buffers.vertices, &mesh.buffers.indices)
        else {
            return;
        };
        let range = indices.start.min(mesh.index_count)..indices.end.min(mesh.index_count);
        if range.is_empty() {
            return;
        }
        let pipeline = match (shading, &self.opaque) {
            (Shading::Glyphs, _) => &self.glyphs,
            (Shading::Opaque, Some(unblended)) => unblended,
            _ => &self.pipeline,
        };
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, &mesh.bind_group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_index_buffer(index_buffer.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(range, 0, 0..1);
    }
}

/// A mesh on the GPU: vertex and index buffers, its view uniform, the glyphs its text
/// shows, and their bind group.
pub struct GpuMesh {
    buffers: MeshBuffers,
    /// Indices to draw: whole triangles only, and none without vertices.
    index_count: u32,
    /// Where the text's indices start (see [`Mesh::text_index_count`]).
    text_start: u32,
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    layout: wgpu::BindGroupLayout,
    atlas: GlyphAtlas,
}

impl std::fmt::Debug for GpuMesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GpuMesh")
            .field("index_count", &self.index_count)
            .finish_non_exhaustive()
    }
}

impl GpuMesh {
    /// Replaces the contents with `mesh`, writing into the existing buffers when they
    /// are big enough (grown to the next power of two when not, so a mesh that grows
    /// frame by frame reallocates rarely). Sets the viewport to the mesh's size and
    /// keeps the transform.
    pub fn update(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, mesh: &Mesh) {
        let placed;
        let vertices = if mesh.glyphs.is_empty() {
            &mesh.vertices
        } else {
            let mut moved = mesh.vertices.clone();
            if self.atlas.place(device, queue, &mut moved, &mesh.glyphs) {
                self.bind_group = plot_bind_group(device, &self.layout, &self.uniform, &self.atlas);
            }
            placed = moved;
            &placed
        };
        self.buffers.write(
            device,
            queue,
            bytemuck::cast_slice(vertices),
            bytemuck::cast_slice(&mesh.indices),
        );
        self.index_count = drawable_index_count(mesh);
        self.text_start = self.index_count.saturating_sub(mesh.text_index_count);
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&viewport_of(mesh)));
    }

    /// Pans and zooms without re-tessellating: each vertex is drawn at
    /// `position_px * scale + offset` (in the mesh's pixels). Takes effect at the next
    /// submission on `queue`.
    pub fn set_transform(&self, queue: &wgpu::Queue, scale: [f32; 2], offset: [f32; 2]) {
        let transform = [scale[0], scale[1], offset[0], offset[1]];
        queue.write_buffer(
            &self.uniform,
            TRANSFORM_OFFSET,
            bytemuck::cast_slice(&transform),
        );
    }

    /// How many indices a draw uses (0 for an empty mesh).
    pub fn index_count(&self) -> u32 {
        self.index_count
    }
}

/// The plot shader's bind group layout: the view uniform (binding 0, vertex stage) and
/// the glyph atlas (binding 1, a texture the fragment stage loads texels of).
fn plot_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("plot view layout"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(size_of::<ViewUniform>() as u64),
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
        ],
    })
}

fn plot_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    uniform: &wgpu::Buffer,
    atlas: &GlyphAtlas,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("plot view"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(atlas.view()),
            },
        ],
    })
}

/// The mesh's canvas size, never zero so the shader does not divide by it.
fn viewport_of(mesh: &Mesh) -> [f32; 2] {
    [mesh.width_px.max(1) as f32, mesh.height_px.max(1) as f32]
}

/// Whole triangles only, and nothing without vertices (indices would read a stale or
/// missing vertex buffer).
fn drawable_index_count(mesh: &Mesh) -> u32 {
    if mesh.vertices.is_empty() {
        return 0;
    }
    let whole = mesh.indices.len() - mesh.indices.len() % 3;
    // u32::MAX is a multiple of 3, so the clamp keeps whole triangles.
    u32::try_from(whole).unwrap_or(u32::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::offscreen::OffscreenRenderer;

    /// egui_wgpu keeps paint-callback resources in a `Send + Sync` type map.
    #[test]
    fn pipeline_and_mesh_can_live_in_egui_callback_resources() {
        fn send_sync<T: Send + Sync + 'static>() {}
        send_sync::<PlotPipeline>();
        send_sync::<GpuMesh>();
    }

    #[test]
    fn empty_meshes_get_no_buffers_and_buffers_grow_by_powers_of_two() {
        let renderer = OffscreenRenderer::new().unwrap_or_else(|e| panic!("{e}"));
        let (device, queue) = renderer.device_and_queue();
        let pipeline = PlotPipeline::new(device, wgpu::TextureFormat::Rgba8Unorm, 1);
        let empty = Mesh {
            skipped_shapes: 0,
            width_px: 10,
            height_px: 10,
            ..Mesh::default()
        };
        let mut gpu_mesh = pipeline.upload(device, queue, &empty);
        let buffers = &gpu_mesh.buffers;
        assert!(buffers.vertices.is_none() && buffers.indices.is_none());
        assert_eq!(gpu_mesh.index_count(), 0);

        let vertex = Vertex::solid([0.0, 0.0], [1.0; 4]);
        let mesh = Mesh {
            skipped_shapes: 0,
            vertices: vec![vertex; 3],
            indices: vec![0, 1, 2, 0],
            ..empty.clone()
        };
        gpu_mesh.update(device, queue, &mesh);
        let size = |b: &Option<wgpu::Buffer>| b.as_ref().map(wgpu::Buffer::size);
        assert_eq!(
            size(&gpu_mesh.buffers.vertices),
            Some(128),
            "3 vertices of 32 bytes"
        );
        assert_eq!(size(&gpu_mesh.buffers.indices), Some(16));
        assert_eq!(gpu_mesh.index_count(), 3, "whole triangles only");

        // Emptied again: the buffers stay for reuse, but nothing is drawn.
        gpu_mesh.update(device, queue, &empty);
        assert_eq!(size(&gpu_mesh.buffers.vertices), Some(128));
        assert_eq!(gpu_mesh.index_count(), 0);

        // Indices without vertices draw nothing either.
        let dangling = Mesh {
            skipped_shapes: 0,
            indices: vec![0, 1, 2],
            ..empty
        };
        gpu_mesh.update(device, queue, &dangling);
        assert_eq!(gpu_mesh.index_count(), 0);
    }
}

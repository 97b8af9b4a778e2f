//! What every render pipeline and mesh buffer of the project shares (the plot meshes',
//! the plot blit's, the kept picture's resolve, the widget painter's): a pipeline built
//! from a [`PipelineSpec`], uniform buffers, growing vertex and index buffers, and the
//! pass that draws over a picture.

use wgpu::util::DeviceExt;

/// The vertex and fragment entry points of a shader with one of each.
pub const MAIN_ENTRY_POINTS: [&str; 2] = ["vs_main", "fs_main"];

/// What one of the project's render pipelines is made of (the plot meshes', the plot
/// blit's, the widget painter's): the rest is the same for all of them (triangle
/// lists, no culling, no depth).
pub struct PipelineSpec<'a> {
    pub label: &'a str,
    /// WGSL source.
    pub shader: &'a str,
    /// The vertex and the fragment shader's entry points in it.
    pub entry_points: [&'a str; 2],
    pub bind_group_layouts: &'a [&'a wgpu::BindGroupLayout],
    /// The one vertex buffer's layout; None for a shader that makes its own vertices.
    pub vertex: Option<wgpu::VertexBufferLayout<'a>>,
    pub target_format: wgpu::TextureFormat,
    /// Must match the render pass it draws in (wgpu rejects a mismatch when drawing).
    pub sample_count: u32,
    /// None writes the colour as it is (an opaque copy).
    pub blend: Option<wgpu::BlendState>,
}

/// The render pipeline `spec` describes.
pub fn render_pipeline(device: &wgpu::Device, spec: &PipelineSpec<'_>) -> wgpu::RenderPipeline {
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(spec.label),
        source: wgpu::ShaderSource::Wgsl(spec.shader.into()),
    });
    let bind_group_layouts: Vec<Option<&wgpu::BindGroupLayout>> =
        spec.bind_group_layouts.iter().copied().map(Some).collect();
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(spec.label),
        bind_group_layouts: &bind_group_layouts,
        immediate_size: 0,
    });
    let vertex_buffers = [spec.vertex.clone()];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some(spec.entry_points[0]),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: if spec.vertex.is_some() {
                &vertex_buffers
            } else {
                &[]
            },
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState {
            count: spec.sample_count,
            mask: !0,
            alpha_to_coverage_enabled: false,
        },
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some(spec.entry_points[1]),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: spec.target_format,
                blend: spec.blend,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A render pass that draws over what `view` (one sample) already holds and keeps it:
/// the resolved picture's text, the resolve of a kept picture's rectangles.
pub fn over_picture<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &str,
    view: &wgpu::TextureView,
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Load,
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// A bind group layout of one uniform buffer of `size` bytes (binding 0), read by a
/// vertex shader.
pub fn uniform_layout(device: &wgpu::Device, label: &str, size: u64) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(size),
            },
            count: None,
        }],
    })
}

/// A uniform buffer of `contents` and its bind group of `layout`.
pub fn uniform_buffer(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    label: &str,
    contents: &[u8],
) -> (wgpu::Buffer, wgpu::BindGroup) {
    let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: buffer.as_entire_binding(),
        }],
    });
    (buffer, bind_group)
}

/// A vertex and an index buffer that grow as the meshes written into them do: the
/// plot meshes' and the widget painter's frames.
#[derive(Debug)]
pub struct MeshBuffers {
    label: &'static str,
    pub vertices: Option<wgpu::Buffer>,
    pub indices: Option<wgpu::Buffer>,
}

impl MeshBuffers {
    /// No buffers yet; `label` names them for wgpu's messages.
    pub fn new(label: &'static str) -> Self {
        Self {
            label,
            vertices: None,
            indices: None,
        }
    }

    /// Writes the vertex and index bytes, replacing a buffer by a bigger one when it is
    /// missing or too small (grown to the next power of two, so a mesh that grows
    /// frame by frame reallocates rarely). Empty data leaves a buffer as it is.
    pub fn write(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        vertices: &[u8],
        indices: &[u8],
    ) {
        write_or_grow(
            device,
            queue,
            &mut self.vertices,
            self.label,
            vertices,
            wgpu::BufferUsages::VERTEX,
        );
        write_or_grow(
            device,
            queue,
            &mut self.indices,
            self.label,
            indices,
            wgpu::BufferUsages::INDEX,
        );
    }
}

/// Writes `data` into `buffer`, replacing the buffer by a bigger one when it is missing
/// or too small. Empty data leaves the buffer as it is, for reuse.
fn write_or_grow(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &mut Option<wgpu::Buffer>,
    label: &str,
    data: &[u8],
    usage: wgpu::BufferUsages,
) {
    if data.is_empty() {
        return;
    }
    let needed = data.len() as wgpu::BufferAddress;
    if buffer.as_ref().is_none_or(|b| b.size() < needed) {
        let max = device.limits().max_buffer_size & !(wgpu::COPY_BUFFER_ALIGNMENT - 1);
        let grown = needed.checked_next_power_of_two().unwrap_or(needed);
        let size = grown.min(max).max(needed);
        *buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: usage | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        }));
    }
    if let Some(buffer) = buffer {
        queue.write_buffer(buffer, 0, data);
    }
}

//! egui's widgets drawn by the app's own pipeline instead of egui_wgpu's.
//!
//! Why: egui_wgpu's fragment shader keeps a second, hand-filtered texture path behind
//! a uniform switch (for reproducible test snapshots). A software rasterizer such as
//! lavapipe evaluates both sides of that branch for every pixel, so the side panel's
//! and tab row's 100 000 or so widget pixels cost 7-8 ms of a 1280x800 frame: more
//! than all the plots together. `shaders/egui_meshes.wgsl` samples the texture once,
//! which is egui_wgpu's default path, and draws the same picture in about a third of
//! the time.
//!
//! How: a plugin takes each frame's shapes where egui hands them to the painter
//! (`output_hook`), tessellates them, and replaces each run of meshes by one paint
//! callback that draws the run. Other paint callbacks (the plots and the backdrop)
//! keep their place between the runs, so the drawing order stays egui's. The plugin
//! mirrors egui's managed textures (the font atlas) from the frame's texture deltas,
//! which egui_wgpu receives as before; a mesh on a texture it has not mirrored (a
//! user texture) is handed back to egui_wgpu as a mesh shape.

use std::collections::{HashMap, HashSet};
use std::mem::size_of;
use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use eframe::egui::{self, ClippedPrimitive, FullOutput, Rect, TextureId, epaint};
use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, RenderState, ScreenDescriptor};
use eframe::wgpu;

use super::paint_callbacks::sampled_texture_layout;
use crate::plot::gpu::write_or_grow;

const SHADER: &str = include_str!("../../shaders/egui_meshes.wgsl");

/// Draws egui's meshes in this window from now on. Windows with an sRGB target are
/// left to egui_wgpu, whose shader converts the colours for them.
pub fn install(ctx: &egui::Context, render_state: &RenderState, sample_count: u32) {
    if render_state.target_format.is_srgb() {
        return;
    }
    let resources = PainterResources::new(
        &render_state.device,
        render_state.target_format,
        sample_count.max(1),
    );
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(resources);
    ctx.add_plugin(MeshPainter::default());
}

/// One frame's texture changes, as egui sent them.
struct TextureChanges {
    /// Each texture's changes in order.
    set: Vec<(TextureId, epaint::ImageDelta)>,
    /// Textures to drop once the frame is drawn.
    free: Vec<TextureId>,
}

/// The texture changes egui has sent and the GPU copies have not yet had.
type PendingDeltas = Arc<Mutex<Vec<TextureChanges>>>;

/// The plugin: runs at the end of each egui pass.
#[derive(Default)]
struct MeshPainter {
    pending: PendingDeltas,
    /// The managed textures whose whole image has come, and not yet freed: the ones
    /// the mirror can draw with.
    mirrored: HashSet<TextureId>,
}

/// A process-wide frame number: tells the resources whether a frame is uploaded.
fn next_frame_id() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

impl egui::Plugin for MeshPainter {
    fn debug_name(&self) -> &'static str {
        "quadrant mesh painter"
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut FullOutput) {
        let delta = &output.textures_delta;
        if !delta.is_empty() {
            for (id, changes) in &delta.set {
                if changes.iter().any(|change| change.pos.is_none()) {
                    self.mirrored.insert(*id);
                }
            }
            for id in &delta.free {
                self.mirrored.remove(id);
            }
            let changes = TextureChanges {
                set: (delta.set.iter())
                    .flat_map(|(id, changes)| changes.iter().map(|change| (*id, change.clone())))
                    .collect(),
                free: delta.free.iter().copied().collect(),
            };
            if let Ok(mut pending) = self.pending.lock() {
                pending.push(changes);
            }
        }
        let shapes = std::mem::take(&mut output.shapes);
        let primitives = ctx.tessellate(shapes, output.pixels_per_point);
        output.shapes = self.paint_jobs(ctx.viewport_rect(), primitives);
    }
}

impl MeshPainter {
    /// The frame as shapes for egui_wgpu: a callback for each run of meshes this
    /// painter draws, the other callbacks and meshes as they were.
    fn paint_jobs(
        &self,
        screen_rect: Rect,
        primitives: Vec<ClippedPrimitive>,
    ) -> Vec<epaint::ClippedShape> {
        let mut frame = FrameMeshes {
            id: next_frame_id(),
            pending: Arc::clone(&self.pending),
            ..FrameMeshes::default()
        };
        // Runs as ranges of `frame.draws`, each at its place among the other shapes.
        let mut jobs: Vec<Job> = Vec::new();
        for ClippedPrimitive {
            clip_rect,
            primitive,
        } in primitives
        {
            match primitive {
                epaint::Primitive::Mesh(mesh) if self.mirrored.contains(&mesh.texture_id) => {
                    let Some(draw) = frame.push(clip_rect, &mesh) else {
                        continue;
                    };
                    match jobs.last_mut() {
                        Some(Job::Run(run)) => run.end = draw + 1,
                        _ => jobs.push(Job::Run(draw..draw + 1)),
                    }
                }
                epaint::Primitive::Mesh(mesh) => jobs.push(Job::Shape(epaint::ClippedShape::new(
                    clip_rect,
                    egui::Shape::mesh(mesh),
                ))),
                epaint::Primitive::Callback(callback) => jobs.push(Job::Shape(
                    epaint::ClippedShape::new(clip_rect, egui::Shape::Callback(callback)),
                )),
            }
        }
        let frame = Arc::new(frame);
        jobs.into_iter()
            .map(|job| match job {
                Job::Shape(shape) => shape,
                Job::Run(draws) => epaint::ClippedShape::new(
                    screen_rect,
                    egui_wgpu::Callback::new_paint_callback(
                        screen_rect,
                        MeshRun {
                            frame: Arc::clone(&frame),
                            draws,
                        },
                    ),
                ),
            })
            .collect()
    }
}

enum Job {
    Run(Range<usize>),
    Shape(epaint::ClippedShape),
}

/// One mesh of a frame, inside the frame's shared buffers.
struct Draw {
    clip_rect: Rect,
    texture: TextureId,
    indices: Range<u32>,
    base_vertex: i32,
}

/// Every mesh this painter draws in one frame, in one vertex and one index list.
#[derive(Default)]
struct FrameMeshes {
    id: u64,
    vertices: Vec<epaint::Vertex>,
    indices: Vec<u32>,
    draws: Vec<Draw>,
    /// The texture changes to apply before the frame is drawn.
    pending: PendingDeltas,
}

impl FrameMeshes {
    /// Appends `mesh`; its draw's number, or None for an empty mesh or one past the
    /// index range a draw can address.
    fn push(&mut self, clip_rect: Rect, mesh: &epaint::Mesh) -> Option<usize> {
        if mesh.indices.is_empty() {
            return None;
        }
        let base_vertex = i32::try_from(self.vertices.len()).ok()?;
        let start = u32::try_from(self.indices.len()).ok()?;
        let end = u32::try_from(self.indices.len() + mesh.indices.len()).ok()?;
        self.vertices.extend_from_slice(&mesh.vertices);
        self.indices.extend_from_slice(&mesh.indices);
        self.draws.push(Draw {
            clip_rect,
            texture: mesh.texture_id,
            indices: start..end,
            base_vertex,
        });
        Some(self.draws.len() - 1)
    }
}

/// The paint callback of one run of meshes.
struct MeshRun {
    frame: Arc<FrameMeshes>,
    draws: Range<usize>,
}

impl CallbackTrait for MeshRun {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(resources) = resources.get_mut::<PainterResources>() {
            resources.prepare(device, queue, screen, &self.frame);
        }
        Vec::new()
    }

    fn paint(
        &self,
        info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        let Some(resources) = resources.get::<PainterResources>() else {
            return;
        };
        let (Some(vertices), Some(indices)) = (&resources.vertices, &resources.indices) else {
            return;
        };
        if resources.uploaded_frame != self.frame.id {
            return;
        }
        let [width_px, height_px] = info.screen_size_px;
        pass.set_viewport(0.0, 0.0, width_px as f32, height_px as f32, 0.0, 1.0);
        pass.set_pipeline(&resources.pipeline);
        pass.set_bind_group(0, &resources.screen_bind_group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
        let draws = self.frame.draws.get(self.draws.clone()).unwrap_or_default();
        for draw in draws {
            let Some(texture) = resources.textures.get(&draw.texture) else {
                continue;
            };
            let Some([x, y, w, h]) =
                scissor_px(draw.clip_rect, info.pixels_per_point, info.screen_size_px)
            else {
                continue;
            };
            pass.set_scissor_rect(x, y, w, h);
            pass.set_bind_group(1, &texture.bind_group, &[]);
            pass.draw_indexed(draw.indices.clone(), draw.base_vertex, 0..1);
        }
    }
}

/// `clip_rect` (points) as a scissor rectangle in pixels inside the screen, or None
/// where nothing of it is on the screen.
fn scissor_px(clip_rect: Rect, pixels_per_point: f32, screen_px: [u32; 2]) -> Option<[u32; 4]> {
    let to_px = |points: f32, limit: u32| {
        (points * pixels_per_point).round().clamp(0.0, limit as f32) as u32
    };
    let x0 = to_px(clip_rect.min.x, screen_px[0]);
    let y0 = to_px(clip_rect.min.y, screen_px[1]);
    let x1 = to_px(clip_rect.max.x, screen_px[0]);
    let y1 = to_px(clip_rect.max.y, screen_px[1]);
    (x1 > x0 && y1 > y0).then(|| [x0, y0, x1 - x0, y1 - y0])
}

/// A managed texture's copy on the GPU.
struct MirroredTexture {
    texture: wgpu::Texture,
    options: epaint::textures::TextureOptions,
    bind_group: wgpu::BindGroup,
}

/// The GPU side, in egui_wgpu's callback resources.
struct PainterResources {
    pipeline: wgpu::RenderPipeline,
    screen_buffer: wgpu::Buffer,
    screen_bind_group: wgpu::BindGroup,
    screen_size_points: [f32; 2],
    texture_layout: wgpu::BindGroupLayout,
    textures: HashMap<TextureId, MirroredTexture>,
    samplers: HashMap<epaint::textures::TextureOptions, wgpu::Sampler>,
    /// Textures egui freed, dropped once the frame that may still use them is drawn.
    free_next_frame: Vec<TextureId>,
    vertices: Option<wgpu::Buffer>,
    indices: Option<wgpu::Buffer>,
    /// The frame whose meshes the buffers hold.
    uploaded_frame: u64,
}

const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Uint32];

impl PainterResources {
    fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat, samples: u32) -> Self {
        let screen_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("egui meshes screen"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(16),
                },
                count: None,
            }],
        });
        let texture_layout = sampled_texture_layout(device, "egui meshes texture");
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("egui meshes"),
            bind_group_layouts: &[Some(&screen_layout), Some(&texture_layout)],
            immediate_size: 0,
        });
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("egui meshes"),
            source: wgpu::ShaderSource::Wgsl(SHADER.into()),
        });
        // egui's colours are premultiplied.
        let over = wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::One,
            dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
            operation: wgpu::BlendOperation::Add,
        };
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("egui meshes"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_main"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<epaint::Vertex>() as wgpu::BufferAddress,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &VERTEX_ATTRIBUTES,
                })],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState {
                count: samples,
                mask: !0,
                alpha_to_coverage_enabled: false,
            },
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_main"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
                    blend: Some(wgpu::BlendState {
                        color: over,
                        alpha: over,
                    }),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let screen_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("egui meshes screen"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let screen_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("egui meshes screen"),
            layout: &screen_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: screen_buffer.as_entire_binding(),
            }],
        });
        Self {
            pipeline,
            screen_buffer,
            screen_bind_group,
            screen_size_points: [0.0, 0.0],
            texture_layout,
            textures: HashMap::new(),
            samplers: HashMap::new(),
            free_next_frame: Vec::new(),
            vertices: None,
            indices: None,
            uploaded_frame: 0,
        }
    }

    /// Brings the textures and buffers up to `frame`, once per frame (the frame's first
    /// run does it).
    fn prepare(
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
        write_or_grow(
            device,
            queue,
            &mut self.vertices,
            "egui vertices",
            bytemuck::cast_slice(&frame.vertices),
            wgpu::BufferUsages::VERTEX,
        );
        write_or_grow(
            device,
            queue,
            &mut self.indices,
            "egui indices",
            bytemuck::cast_slice(&frame.indices),
            wgpu::BufferUsages::INDEX,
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

#[cfg(test)]
mod tests {
    use super::*;
    use egui_kittest::Harness;
    use egui_kittest::wgpu::WgpuTestRenderer;

    /// Widgets of every kind the side panel has: text, a frame, a slider, a button,
    /// a check box, and a scrolled, clipped list.
    struct Widgets {
        rudder_deg: f64,
        fixed: bool,
    }

    impl eframe::App for Widgets {
        fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
            egui::CentralPanel::default().show(ui, |ui| {
                ui.heading("Zigzag 20/20");
                ui.label("ψ_s = 20.0 deg, δ_m = 20.0 deg");
                ui.add(egui::Slider::new(&mut self.rudder_deg, -35.0..=35.0).text("rudder"));
                ui.checkbox(&mut self.fixed, "fixed duration");
                ui.button("Play").on_hover_text("plays the run");
                egui::ScrollArea::vertical()
                    .max_height(60.0)
                    .show(ui, |ui| {
                        for i in 0..20 {
                            ui.label(format!("coefficient {i}: {:.3}", 0.1 * f64::from(i)));
                        }
                    });
            });
        }
    }

    fn harness(with_painter: bool) -> Harness<'static, Widgets> {
        let mut harness = Harness::builder()
            .with_size(egui::vec2(320.0, 240.0))
            .renderer(WgpuTestRenderer::with_render_options(
                crate::app::renderer_options(),
            ))
            .build_eframe(move |cc| {
                if with_painter && let Some(render_state) = &cc.wgpu_render_state {
                    install(&cc.egui_ctx, render_state, 1);
                }
                Widgets {
                    rudder_deg: 20.0,
                    fixed: true,
                }
            });
        harness.run();
        harness
    }

    #[test]
    fn the_painter_draws_what_egui_wgpu_draws() {
        let mut theirs = harness(false);
        let mut ours = harness(true);
        // Every shape the painter hands on is a paint callback: it drew all meshes.
        let shapes = &ours.output().shapes;
        let callbacks = shapes
            .iter()
            .filter(|s| matches!(s.shape, egui::Shape::Callback(_)))
            .count();
        assert!(
            callbacks >= 1 && callbacks == shapes.len(),
            "{callbacks} of {}",
            shapes.len()
        );
        assert!(
            (theirs.output().shapes.iter()).all(|s| !matches!(s.shape, egui::Shape::Callback(_)))
        );

        let theirs = theirs.render().unwrap_or_else(|e| panic!("{e}"));
        let ours = ours.render().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(theirs.dimensions(), ours.dimensions());
        let differing = theirs
            .pixels()
            .zip(ours.pixels())
            .filter(|(a, b)| a.0.iter().zip(b.0).any(|(x, y)| x.abs_diff(y) > 2))
            .count();
        assert_eq!(differing, 0, "pixels that differ by more than 2 of 255");
        // The picture is not blank: the text's anti-aliased edges give many shades.
        let shades: HashSet<[u8; 4]> = ours.pixels().map(|p| p.0).collect();
        assert!(shades.len() > 50, "{} shades", shades.len());
    }

    #[test]
    fn scissor_rectangles_stay_on_the_screen() {
        let rect = |x0, y0, x1, y1| Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1));
        assert_eq!(
            scissor_px(rect(10.0, 20.0, 110.0, 70.0), 1.5, [800, 600]),
            Some([15, 30, 150, 75])
        );
        assert_eq!(
            scissor_px(rect(-50.0, -10.0, 900.0, 30.0), 1.0, [800, 600]),
            Some([0, 0, 800, 30])
        );
        assert_eq!(
            scissor_px(rect(900.0, 0.0, 950.0, 30.0), 1.0, [800, 600]),
            None
        );
        assert_eq!(scissor_px(Rect::NOTHING, 1.0, [800, 600]), None);
    }
}

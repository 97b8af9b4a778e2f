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
//! user texture) is handed back to egui_wgpu as a mesh shape. The GPU side (pipeline,
//! texture copies, buffers) is in `resources.rs`.

use std::collections::HashSet;
use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use eframe::egui::{self, ClippedPrimitive, FullOutput, Rect, TextureId, epaint};
use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, RenderState, ScreenDescriptor};
use eframe::wgpu;

mod resources;
#[cfg(test)]
mod tests;

use resources::PainterResources;

/// Who draws egui's widgets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WidgetPainter {
    /// This painter: for CPU rasterizers (lavapipe, llvmpipe, WARP), where egui_wgpu's
    /// shader costs milliseconds a frame.
    Own,
    /// egui_wgpu's painter, unchanged: on every hardware adapter, where its shader
    /// costs nothing worth saving and upstream's path is the tested one.
    EguiWgpu,
}

impl WidgetPainter {
    /// The painter for an adapter of this type (wgpu's `AdapterInfo::device_type`).
    pub fn for_device(device_type: wgpu::DeviceType) -> Self {
        match device_type {
            wgpu::DeviceType::Cpu => WidgetPainter::Own,
            wgpu::DeviceType::DiscreteGpu
            | wgpu::DeviceType::IntegratedGpu
            | wgpu::DeviceType::VirtualGpu
            | wgpu::DeviceType::Other => WidgetPainter::EguiWgpu,
        }
    }
}

/// Draws egui's meshes in this window from now on, on a CPU rasterizer
/// ([`WidgetPainter::for_device`]); returns who draws them. Windows with an sRGB
/// target are left to egui_wgpu, whose shader converts the colours for them.
pub fn install(
    ctx: &egui::Context,
    render_state: &RenderState,
    sample_count: u32,
) -> WidgetPainter {
    let device_type = render_state.adapter.get_info().device_type;
    if render_state.target_format.is_srgb()
        || WidgetPainter::for_device(device_type) == WidgetPainter::EguiWgpu
    {
        return WidgetPainter::EguiWgpu;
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
    WidgetPainter::Own
}

/// One frame's texture changes, as egui sent them.
struct TextureChanges {
    /// Each texture's changes in order.
    pub(super) set: Vec<(TextureId, epaint::ImageDelta)>,
    /// Textures to drop once the frame is drawn.
    pub(super) free: Vec<TextureId>,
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
        let buffers = &resources.buffers;
        let (Some(vertices), Some(indices)) = (&buffers.vertices, &buffers.indices) else {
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

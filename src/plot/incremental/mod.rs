//! A picture kept on the GPU from frame to frame, for figures that move (a playback
//! playing, a live session running): each frame redraws, at full quality (4x MSAA,
//! curves flattened to 0.05 px, as exports), only the rectangles whose items changed,
//! and tessellates only the items that are new.
//!
//! Why this gives the pixels of a whole redraw: the multisampled canvas is kept
//! between frames. A frame fills each changed rectangle with the background (a quad
//! on whole pixels covers exactly their samples) and draws over it every triangle
//! that touches a changed rectangle, in the scene's order: each sample of a
//! rectangle so gets the background and every triangle that covers it. Only the
//! rectangles are then resolved (each pixel the mean of its samples) into the
//! picture shown. Outside them nothing changed: the damage is the tiles under every
//! triangle that came or went, and reordered items redraw everything. Triangles
//! drawn for a rectangle may spill past it onto samples of the canvas that are not
//! resolved this frame; those are filled afresh before they are next resolved, since
//! a pixel is resolved only in a frame that redraws it. A whole redraw takes the
//! same path (cleared, everything drawn, every pixel resolved), so a kept frame
//! equals a fresh one; and an export's (`tests.rs` checks both).
//!
//! The text is not in the canvas: as an export does, each frame draws it at one sample
//! over the picture shown once its rectangles are resolved, the glyphs that touch a
//! rectangle scissored to it, the rectangles first cut so that none shares a pixel
//! with another (a pixel's text is blended once, over its fresh resolve).
//!
//! What it saves on a software rasterizer: no clear or resolve of the whole canvas,
//! nothing rasterized outside the rectangles' bounds (a scissor), and opaque items
//! drawn without blending (a blend reads and mixes every sample it covers).

use std::sync::Arc;

mod damage;
mod resolve;
#[cfg(test)]
mod tests;

use damage::{Change, Picture, PxRect};
use resolve::Resolve;

use super::gpu::{GpuMesh, PlotPipeline, Shading};
use super::mesh::{GlyphQuad, Mesh, Vertex};
use super::pipelines::over_picture;
use super::scene::Scene;
use super::tessellate::Tessellator;

/// The format drawn to unless told otherwise: 8-bit, no sRGB conversion, as the
/// offscreen renderer's.
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// What the last [`IncrementalTarget::draw`] redrew.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Redraw {
    /// The whole picture (first frame, new size, reordered items, most of it changed).
    pub full: bool,
    /// Rectangles copied into the picture (1 for a whole redraw).
    pub rects: usize,
    /// Pixels copied.
    pub area_px: u64,
    /// Triangles drawn.
    pub triangles: usize,
}

struct Targets {
    size: (u32, u32),
    /// The picture at the pipeline's sample count, kept between frames: current
    /// wherever it was last resolved (or, at one sample, copied) from.
    canvas: wgpu::Texture,
    canvas_view: wgpu::TextureView,
    /// Reads the canvas for [`Resolve`]; None at one sample (rectangles are copied).
    resolve_from: Option<wgpu::BindGroup>,
    /// The picture shown, kept between frames.
    shown: wgpu::Texture,
    shown_view: wgpu::TextureView,
}

/// The kept picture, its textures and its tessellations.
pub struct IncrementalTarget {
    pipeline: PlotPipeline,
    resolve: Resolve,
    targets: Option<Targets>,
    gpu: Option<GpuMesh>,
    picture: Option<Picture>,
    tessellator: Tessellator,
    last: Redraw,
}

impl IncrementalTarget {
    /// `sample_count` 4 for the plots' anti-aliasing (1 where the adapter cannot);
    /// `format` that of the textures, 8-bit and not sRGB ([`FORMAT`] or its BGRA
    /// twin, which the window that shows them may want).
    pub fn new(device: &wgpu::Device, sample_count: u32, format: wgpu::TextureFormat) -> Self {
        Self {
            pipeline: PlotPipeline::new(device, format, sample_count).with_opaque(device),
            resolve: Resolve::new(device, format, sample_count),
            targets: None,
            gpu: None,
            picture: None,
            tessellator: Tessellator::default(),
            last: Redraw::default(),
        }
    }

    /// The texture that holds the picture (one sample), once drawn.
    pub fn texture(&self) -> Option<&wgpu::Texture> {
        self.targets.as_ref().map(|t| &t.shown)
    }

    pub fn view(&self) -> Option<&wgpu::TextureView> {
        self.targets.as_ref().map(|t| &t.shown_view)
    }

    /// What the last draw redrew.
    pub fn last_redraw(&self) -> Redraw {
        self.last
    }

    /// Brings the picture up to `scene`. True when the texture was made anew (a new
    /// size): whoever shows it needs its new view. Nothing is drawn for a scene larger
    /// than the device allows (the texture is then dropped).
    pub fn draw(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, scene: &Scene) -> bool {
        let size = (scene.width_px.max(1), scene.height_px.max(1));
        let max = device.limits().max_texture_dimension_2d;
        if size.0 > max || size.1 > max {
            self.targets = None;
            self.picture = None;
            return false;
        }
        let resized = self.targets.as_ref().is_none_or(|t| t.size != size);
        if resized {
            self.targets = Some(Targets::new(
                device,
                size,
                (self.pipeline.target_format(), self.pipeline.sample_count()),
                &self.resolve,
            ));
            self.picture = None;
        }
        let (picture, change) = damage::update(self.picture.as_ref(), scene, &mut self.tessellator);
        // A translucent background cannot be laid over the old picture: redraw all.
        let full = change == Change::Full || scene.background.a != u8::MAX;
        let rects = match change {
            Change::Rects(rects) if !full => rects,
            _ => vec![PxRect {
                x0: 0,
                y0: 0,
                x1: size.0,
                y1: size.1,
            }],
        };
        let frame = frame_mesh(&picture, &rects, full, scene.background.to_f32());
        self.picture = Some(picture);
        self.last = Redraw {
            full,
            rects: rects.len(),
            area_px: rects.iter().map(PxRect::area).sum(),
            triangles: frame.indices.len() / 3,
        };
        if rects.is_empty() {
            return resized;
        }
        let mesh = Mesh {
            width_px: size.0,
            height_px: size.1,
            background: scene.background.to_f32(),
            vertices: frame.vertices,
            indices: frame.indices,
            glyphs: frame.glyphs,
            // Drawn run by run below, each with its own shading.
            text_index_count: 0,
            skipped_shapes: 0,
        };
        match &mut self.gpu {
            Some(gpu) => gpu.update(device, queue, &mesh),
            None => self.gpu = Some(self.pipeline.upload(device, queue, &mesh)),
        }
        let (Some(targets), Some(gpu)) = (&self.targets, &self.gpu) else {
            return resized;
        };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("quadrant plot"),
        });
        {
            let [r, g, b, a] = mesh.background.map(f64::from);
            let load = if full {
                wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a })
            } else {
                wgpu::LoadOp::Load
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("quadrant plot"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &targets.canvas_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load,
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            // Rasterize no further than the changed rectangles reach (what a
            // scissor lets through beyond its edge is never resolved this frame).
            let bounds = bounding(&rects);
            pass.set_scissor_rect(
                bounds.x0,
                bounds.y0,
                bounds.x1 - bounds.x0,
                bounds.y1 - bounds.y0,
            );
            for (indices, shading) in &frame.runs {
                self.pipeline
                    .draw_run(&mut pass, gpu, indices.clone(), *shading);
            }
        }
        match &targets.resolve_from {
            Some(canvas) => self.resolve.record(
                device,
                &mut encoder,
                canvas,
                &targets.shown_view,
                size,
                &rects,
            ),
            None => copy_rects(&mut encoder, &targets.canvas, &targets.shown, &rects),
        }
        if !frame.text_runs.is_empty() {
            let mut pass = over_picture(&mut encoder, "quadrant plot text", &targets.shown_view);
            for (indices, r) in &frame.text_runs {
                pass.set_scissor_rect(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
                self.pipeline
                    .draw_run(&mut pass, gpu, indices.clone(), Shading::Glyphs);
            }
        }
        queue.submit([encoder.finish()]);
        resized
    }
}

impl Targets {
    fn new(
        device: &wgpu::Device,
        size: (u32, u32),
        (format, samples): (wgpu::TextureFormat, u32),
        resolve: &Resolve,
    ) -> Self {
        let texture = |samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some("quadrant plot"),
                size: wgpu::Extent3d {
                    width: size.0,
                    height: size.1,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let view = |t: &wgpu::Texture| t.create_view(&wgpu::TextureViewDescriptor::default());
        let read = if samples > 1 {
            wgpu::TextureUsages::TEXTURE_BINDING
        } else {
            wgpu::TextureUsages::COPY_SRC
        };
        let canvas = texture(samples, wgpu::TextureUsages::RENDER_ATTACHMENT | read);
        let canvas_view = view(&canvas);
        let shown = texture(
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_DST
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        Self {
            size,
            resolve_from: (samples > 1).then(|| resolve.bind_group(device, &canvas_view)),
            canvas_view,
            canvas,
            shown_view: view(&shown),
            shown,
        }
    }
}

/// The smallest rectangle holding all of `rects` (not empty).
fn bounding(rects: &[PxRect]) -> PxRect {
    let mut all = PxRect {
        x0: u32::MAX,
        y0: u32::MAX,
        x1: 0,
        y1: 0,
    };
    for r in rects {
        all = PxRect {
            x0: all.x0.min(r.x0),
            y0: all.y0.min(r.y0),
            x1: all.x1.max(r.x1),
            y1: all.y1.max(r.y1),
        };
    }
    all
}

/// Copies `rects` of the one-sample canvas into the picture shown.
fn copy_rects(
    encoder: &mut wgpu::CommandEncoder,
    canvas: &wgpu::Texture,
    shown: &wgpu::Texture,
    rects: &[PxRect],
) {
    for rect in rects {
        let origin = wgpu::Origin3d {
            x: rect.x0,
            y: rect.y0,
            z: 0,
        };
        encoder.copy_texture_to_texture(
            wgpu::TexelCopyTextureInfo {
                origin,
                ..canvas.as_image_copy()
            },
            wgpu::TexelCopyTextureInfo {
                origin,
                ..shown.as_image_copy()
            },
            wgpu::Extent3d {
                width: rect.x1 - rect.x0,
                height: rect.y1 - rect.y0,
                depth_or_array_layers: 1,
            },
        );
    }
}

/// One frame's triangles: the background over each rectangle (but for a whole
/// redraw, which clears), then each triangle that touches a rectangle, in the
/// scene's order, its item's vertices once.
struct FrameMesh {
    vertices: Vec<Vertex>,
    indices: Vec<u32>,
    glyphs: Vec<GlyphQuad>,
    /// Successive ranges of `indices`, the shapes', each with its shading.
    runs: Vec<(std::ops::Range<u32>, Shading)>,
    /// Then the text's, each with the rectangle it is drawn in.
    text_runs: Vec<(std::ops::Range<u32>, PxRect)>,
}

impl FrameMesh {
    /// Takes the indices added since the last run into a run of `shading` (the last
    /// run, where it is of the same kind).
    fn run(&mut self, shading: Shading) {
        let end = self.indices.len() as u32;
        match self.runs.last_mut() {
            Some((range, same)) if *same == shading => range.end = end,
            _ => {
                let start = self.runs.last().map_or(0, |(r, _)| r.end);
                if start < end {
                    self.runs.push((start..end, shading));
                }
            }
        }
    }
}

/// The triangles to draw for `rects`: of every item that touches one, each triangle
/// whose box (a pixel wider each way) touches one; every triangle for a whole redraw.
/// Items whose vertices are all opaque go in runs drawn without blending; the text
/// comes last, a run for each rectangle it is drawn in.
fn frame_mesh(picture: &Picture, rects: &[PxRect], full: bool, background: [f32; 4]) -> FrameMesh {
    let mut frame = FrameMesh {
        vertices: Vec::new(),
        indices: Vec::new(),
        glyphs: Vec::new(),
        runs: Vec::new(),
        text_runs: Vec::new(),
    };
    if !full {
        for r in rects {
            let base = frame.vertices.len() as u32;
            let (x0, y0, x1, y1) = (r.x0 as f32, r.y0 as f32, r.x1 as f32, r.y1 as f32);
            frame.vertices.extend(
                [[x0, y0], [x1, y0], [x1, y1], [x0, y1]].map(|p| Vertex::solid(p, background)),
            );
            frame.indices.extend([0, 1, 2, 0, 2, 3].map(|i| base + i));
        }
        // The background is opaque here (a translucent one redraws everything).
        frame.run(Shading::Opaque);
    }
    for kept in &picture.items {
        let Some(bounds) = &kept.mesh.bounds else {
            continue;
        };
        if kept.mesh.shading == Shading::Glyphs {
            continue;
        }
        let under: Vec<&PxRect> = rects.iter().filter(|r| r.touches(bounds)).collect();
        if under.is_empty() {
            continue;
        }
        let mesh = &kept.mesh.mesh;
        let base = frame.vertices.len() as u32;
        frame.vertices.extend_from_slice(&mesh.vertices);
        let whole = full || under.iter().any(|r| r.contains(bounds));
        for triangle in mesh.indices.chunks_exact(3) {
            if !whole {
                let mut b = [f32::MAX, f32::MAX, f32::MIN, f32::MIN];
                for &i in triangle {
                    if let Some(v) = mesh.vertices.get(i as usize) {
                        let [x, y] = v.position_px;
                        b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
                    }
                }
                let b = [b[0] - 1.0, b[1] - 1.0, b[2] + 1.0, b[3] + 1.0];
                if !under.iter().any(|r| r.touches(&b)) {
                    continue;
                }
            }
            frame
                .indices
                .extend(triangle.iter().map(|i| i.saturating_add(base)));
        }
        frame.run(kept.mesh.shading);
    }
    // The text, rectangle by rectangle, each drawn scissored to its rectangle: over
    // rectangles that share no pixel, so that no pixel's text is blended twice.
    let mut text_base: Vec<Option<u32>> = vec![None; picture.items.len()];
    for rect in &damage::disjoint(rects) {
        let start = frame.indices.len() as u32;
        for (kept, base) in picture.items.iter().zip(&mut text_base) {
            let mesh = &kept.mesh;
            if mesh.shading != Shading::Glyphs || !mesh.bounds.is_some_and(|b| rect.touches(&b)) {
                continue;
            }
            let base = *base.get_or_insert_with(|| {
                let base = frame.vertices.len() as u32;
                frame.vertices.extend_from_slice(&mesh.mesh.vertices);
                frame
                    .glyphs
                    .extend(mesh.mesh.glyphs.iter().map(|g| GlyphQuad {
                        first_vertex: g.first_vertex.saturating_add(base),
                        bitmap: Arc::clone(&g.bitmap),
                    }));
                base
            });
            (frame.indices).extend(mesh.mesh.indices.iter().map(|i| i.saturating_add(base)));
        }
        let end = frame.indices.len() as u32;
        if start < end {
            frame.text_runs.push((start..end, *rect));
        }
    }
    frame
}

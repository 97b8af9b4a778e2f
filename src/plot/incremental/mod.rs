//! A picture kept on the GPU from frame to frame, for figures that move (a playback
//! playing, a live session running): each frame redraws, at full quality (4x MSAA,
//! curves flattened to 0.05 px, as exports), only the rectangles whose items changed,
//! and tessellates only the items that are new.
//!
//! Why this gives the pixels of a whole redraw: a frame draws, on a cleared scratch
//! target, every triangle that touches a changed rectangle, in the scene's order
//! (each pixel of a rectangle so gets the background and every triangle that covers
//! it), and copies only the rectangles into the picture shown. Outside them nothing
//! changed: the damage is the tiles under every triangle that came or went, and
//! reordered items redraw everything. No scissor is used: lavapipe's multisampled
//! scissor lets samples of the row above a rectangle through.

mod damage;
#[cfg(test)]
mod tests;

use damage::{Change, Picture, PxRect};

use super::gpu::{GpuMesh, PlotPipeline};
use super::mesh::{Mesh, Vertex};
use super::scene::Scene;
use super::tessellate::Tessellator;

/// The format drawn to: 8-bit, no sRGB conversion, as the offscreen renderer's.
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
    /// The multisampled texture a frame is drawn into; None at one sample.
    msaa: Option<wgpu::TextureView>,
    /// The frame, resolved: the changed rectangles are copied from it.
    scratch: wgpu::Texture,
    scratch_view: wgpu::TextureView,
    /// The picture shown, kept between frames.
    shown: wgpu::Texture,
    shown_view: wgpu::TextureView,
}

/// The kept picture, its textures and its tessellations.
pub struct IncrementalTarget {
    pipeline: PlotPipeline,
    targets: Option<Targets>,
    gpu: Option<GpuMesh>,
    picture: Option<Picture>,
    tessellator: Tessellator,
    last: Redraw,
}

impl IncrementalTarget {
    /// `sample_count` 4 for the plots' anti-aliasing (1 where the adapter cannot).
    pub fn new(device: &wgpu::Device, sample_count: u32) -> Self {
        Self {
            pipeline: PlotPipeline::new(device, FORMAT, sample_count),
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
            self.targets = Some(Targets::new(device, size, self.pipeline.sample_count()));
            self.picture = None;
        }
        let (picture, change) = damage::update(self.picture.as_ref(), scene, &mut self.tessellator);
        let full = change == Change::Full;
        let rects = match change {
            Change::Full => vec![PxRect {
                x0: 0,
                y0: 0,
                x1: size.0,
                y1: size.1,
            }],
            Change::Rects(rects) => rects,
        };
        let frame = frame_mesh(&picture, &rects, full);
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
            let (view, resolve_target, store) = match &targets.msaa {
                Some(msaa) => (msaa, Some(&targets.scratch_view), wgpu::StoreOp::Discard),
                None => (&targets.scratch_view, None, wgpu::StoreOp::Store),
            };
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
            self.pipeline.draw(&mut pass, gpu);
        }
        for rect in &rects {
            let origin = wgpu::Origin3d {
                x: rect.x0,
                y: rect.y0,
                z: 0,
            };
            encoder.copy_texture_to_texture(
                wgpu::TexelCopyTextureInfo {
                    origin,
                    ..targets.scratch.as_image_copy()
                },
                wgpu::TexelCopyTextureInfo {
                    origin,
                    ..targets.shown.as_image_copy()
                },
                wgpu::Extent3d {
                    width: rect.x1 - rect.x0,
                    height: rect.y1 - rect.y0,
                    depth_or_array_layers: 1,
                },
            );
        }
        queue.submit([encoder.finish()]);
        resized
    }
}

impl Targets {
    fn new(device: &wgpu::Device, size: (u32, u32), samples: u32) -> Self {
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
                format: FORMAT,
                usage,
                view_formats: &[],
            })
        };
        let view = |t: &wgpu::Texture| t.create_view(&wgpu::TextureViewDescriptor::default());
        let msaa =
            (samples > 1).then(|| view(&texture(samples, wgpu::TextureUsages::RENDER_ATTACHMENT)));
        let scratch = texture(
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let shown = texture(
            1,
            wgpu::TextureUsages::COPY_DST
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        Self {
            size,
            msaa,
            scratch_view: view(&scratch),
            scratch,
            shown_view: view(&shown),
            shown,
        }
    }
}

/// One frame's triangles: each triangle that touches a rectangle, in the scene's
/// order, its item's vertices once.
struct FrameMesh {
    vertices: Vec<Vertex>,
    indices: Vec<u32>,
}

/// The triangles to draw for `rects`: of every item that touches one, each triangle
/// whose box (a pixel wider each way) touches one; every triangle for a whole redraw.
fn frame_mesh(picture: &Picture, rects: &[PxRect], full: bool) -> FrameMesh {
    let mut frame = FrameMesh {
        vertices: Vec::new(),
        indices: Vec::new(),
    };
    for kept in &picture.items {
        let Some(bounds) = &kept.mesh.bounds else {
            continue;
        };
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
    }
    frame
}

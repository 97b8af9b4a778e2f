//! The glyph bitmaps a mesh's text needs, on the GPU: one texture of coverage bytes
//! the plot shader reads, its glyphs packed by etagere. Each [`super::gpu::GpuMesh`]
//! keeps its own; a glyph is copied in the first time a mesh draws it.

use std::collections::HashMap;

use etagere::{AtlasAllocator, size2};

use super::glyphs::{GlyphBitmap, GlyphKey};
use super::mesh::{GlyphQuad, Vertex};

/// Side of a new atlas; it doubles (up to the device's limit) when one
/// mesh's glyphs do not fit.
const FIRST_SIDE_PX: u32 = 512;

/// Space left between glyphs, so that no texel of one is read for another.
const GAP_PX: i32 = 1;

pub struct GlyphAtlas {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    packer: AtlasAllocator,
    placed: HashMap<GlyphKey, [u32; 2]>,
}

impl GlyphAtlas {
    pub fn new(device: &wgpu::Device) -> Self {
        let side_px = FIRST_SIDE_PX.min(device.limits().max_texture_dimension_2d);
        let (texture, view) = texture(device, side_px);
        Self {
            texture,
            view,
            packer: packer(side_px),
            placed: HashMap::new(),
        }
    }

    pub fn view(&self) -> &wgpu::TextureView {
        &self.view
    }

    /// Moves each quad's texels (its bitmap's own, from 0) to where its bitmap lies in
    /// the atlas, copying in the bitmaps not there yet. True when the texture was made
    /// anew (its view changed). A quad whose glyph cannot be placed even in the largest
    /// atlas gets the texel (-1, -1) and draws as nothing.
    pub fn place(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        vertices: &mut [Vertex],
        quads: &[GlyphQuad],
    ) -> bool {
        if quads.is_empty() {
            return false;
        }
        let max_side = device.limits().max_texture_dimension_2d;
        let mut renewed = false;
        let mut cleared = false;
        let origins = loop {
            if let Some(origins) = self.origins(queue, quads) {
                break origins;
            }
            // Full of other meshes' glyphs: start again at this size once, then grow.
            if !cleared {
                self.clear();
                cleared = true;
                continue;
            }
            let side = self.texture.width();
            if side >= max_side {
                break quads
                    .iter()
                    .map(|q| self.origin(queue, &q.bitmap))
                    .collect();
            }
            let side = (side * 2).min(max_side);
            (self.texture, self.view) = texture(device, side);
            self.clear();
            renewed = true;
        };
        for (quad, origin) in quads.iter().zip(origins) {
            let first = quad.first_vertex as usize;
            let Some(corners) = vertices.get_mut(first..first + 4) else {
                continue;
            };
            for v in corners {
                v.texel = match origin {
                    Some(o) => [v.texel[0] + o[0] as f32, v.texel[1] + o[1] as f32],
                    None => [-1.0, -1.0],
                };
            }
        }
        renewed
    }

    fn clear(&mut self) {
        self.packer = packer(self.texture.width());
        self.placed.clear();
    }

    /// Where each quad's bitmap lies, placing those not yet in; None when one does not
    /// fit.
    fn origins(
        &mut self,
        queue: &wgpu::Queue,
        quads: &[GlyphQuad],
    ) -> Option<Vec<Option<[u32; 2]>>> {
        quads
            .iter()
            .map(|quad| self.origin(queue, &quad.bitmap).map(Some))
            .collect()
    }

    fn origin(&mut self, queue: &wgpu::Queue, bitmap: &GlyphBitmap) -> Option<[u32; 2]> {
        if let Some(origin) = self.placed.get(&bitmap.key) {
            return Some(*origin);
        }
        let (w, h) = (bitmap.width as i32, bitmap.height as i32);
        let slot = self.packer.allocate(size2(w + GAP_PX, h + GAP_PX))?;
        let min = slot.rectangle.min;
        let origin = [u32::try_from(min.x).ok()?, u32::try_from(min.y).ok()?];
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &self.texture,
                mip_level: 0,
                origin: wgpu::Origin3d {
                    x: origin[0],
                    y: origin[1],
                    z: 0,
                },
                aspect: wgpu::TextureAspect::All,
            },
            &bitmap.coverage,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(bitmap.width),
                rows_per_image: Some(bitmap.height),
            },
            wgpu::Extent3d {
                width: bitmap.width,
                height: bitmap.height,
                depth_or_array_layers: 1,
            },
        );
        self.placed.insert(bitmap.key, origin);
        Some(origin)
    }
}

fn packer(side_px: u32) -> AtlasAllocator {
    let side = i32::try_from(side_px).unwrap_or(i32::MAX);
    AtlasAllocator::new(size2(side, side))
}

fn texture(device: &wgpu::Device, side_px: u32) -> (wgpu::Texture, wgpu::TextureView) {
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("plot glyphs"),
        size: wgpu::Extent3d {
            width: side_px,
            height: side_px,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::R8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    (texture, view)
}

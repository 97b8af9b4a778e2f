//! The tessellated form of a figure: coloured triangles in pixel coordinates, ready for
//! the GPU (or any rasterizer).

use bytemuck::{Pod, Zeroable};

/// One vertex: position in pixels (origin top left, y down) and a straight-alpha
/// colour in sRGB gamma space (blended as egui and SVG viewers do).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    pub position_px: [f32; 2],
    pub color: [f32; 4],
}

/// Triangles (three indices each) over `vertices`, for a canvas of the given size.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    pub width_px: u32,
    pub height_px: u32,
    pub background: [f32; 4],
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
}

impl Mesh {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}

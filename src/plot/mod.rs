//! The plot engine: figures described in data coordinates ([`figure`]), laid out into
//! pixel-space scenes ([`layout`], [`scene`]), tessellated with lyon into triangle
//! meshes ([`tessellate`]) drawn by wgpu ([`gpu`], [`offscreen`]), and written as SVG
//! ([`svg`]) from the same scene. Depends on the core, never the reverse.

pub mod color;
pub mod figure;
pub mod figures;
pub mod mesh;
pub mod scene;

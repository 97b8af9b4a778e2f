//! The plot engine: figures described in data coordinates ([`figure`]), laid out into
//! pixel-space scenes ([`layout`], [`scene`]), tessellated with lyon into triangle
//! meshes ([`tessellate`], text as [`glyphs`] bitmaps) drawn by wgpu, and written as SVG ([`svg`]) from the same
//! scene. Depends on the core, never the reverse.

pub mod animation;
pub mod atlas;
pub mod clip;
pub mod color;
pub mod dash;
pub mod export;
pub mod figure;
pub mod figures;
pub mod film_palette;
pub mod font;
pub mod glyphs;
pub mod gpu;
pub mod incremental;
pub mod layout;
pub mod mesh;
pub mod offscreen;
pub mod pipelines;
pub mod png_export;
pub mod scene;
pub mod simplify;
pub mod svg;
pub mod tessellate;
pub mod ticks;

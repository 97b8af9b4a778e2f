//! A figure laid out at a size: drawing primitives in pixels (origin top left, y down).
//! The tessellator turns it into a mesh for the GPU, and the SVG writer into vector
//! graphics with real text; both read the same scene.

use super::color::Color;
use super::figure::Dash;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// A polyline stroked with butt caps (round caps for dots) and round joins.
    Stroke {
        points: Vec<[f64; 2]>,
        closed: bool,
        color: Color,
        width_px: f64,
        dash: Dash,
    },
    /// A filled simple polygon.
    Fill { points: Vec<[f64; 2]>, color: Color },
    /// A line of text whose baseline starts (or centres, or ends) at `position`,
    /// rotated by `rotation_deg` clockwise about it.
    Text {
        text: String,
        position: [f64; 2],
        size_px: f64,
        anchor: Anchor,
        rotation_deg: f64,
        color: Color,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub width_px: u32,
    pub height_px: u32,
    pub background: Color,
    pub items: Vec<Item>,
}

impl Scene {
    /// Every text item's string, in drawing order.
    pub fn texts(&self) -> Vec<&str> {
        self.items
            .iter()
            .filter_map(|item| match item {
                Item::Text { text, .. } => Some(text.as_str()),
                _ => None,
            })
            .collect()
    }
}

//! SVG export of a [`Scene`]: vector strokes with the same dash patterns, filled
//! polygons, and real text (selectable and searchable in a report).

use super::dash::dash_lengths_px;
use super::figure::Dash;
use super::font::SVG_FONT_FAMILY;
use super::scene::{Anchor, Item, Scene};

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\t' => {}
            c => out.push(c),
        }
    }
    out
}

/// A coordinate with two decimals: a hundredth of a pixel is invisible at any zoom a
/// report needs, and keeps files small.
fn number(value: f64) -> String {
    let text = format!("{value:.2}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".into()
    } else {
        text.to_string()
    }
}

fn points(points: &[[f64; 2]]) -> String {
    points
        .iter()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .map(|p| format!("{},{}", number(p[0]), number(p[1])))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The whole scene as an SVG document.
pub fn to_svg(scene: &Scene) -> String {
    let (w, h) = (scene.width_px, scene.height_px);
    let mut out = String::new();
    out.push_str(r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    out.push('\n');
    out.push_str(&format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    ));
    out.push('\n');
    out.push_str(&format!(
        r#"<rect width="{w}" height="{h}" fill="{}"/>"#,
        scene.background.hex()
    ));
    out.push('\n');
    // Text over every shape, as the raster outputs draw it (see Mesh::text_index_count).
    let is_text = |item: &&Item| matches!(item, Item::Text { .. });
    let shapes = scene.items.iter().filter(|i| !is_text(i));
    for item in shapes.chain(scene.items.iter().filter(is_text)) {
        match item {
            Item::Stroke {
                points: pts,
                closed,
                color,
                width_px,
                dash,
            } => {
                let element = if *closed { "polygon" } else { "polyline" };
                let lengths = dash_lengths_px(dash.pattern(), *width_px);
                let dasharray = if lengths.is_empty() {
                    String::new()
                } else {
                    let list: Vec<String> = lengths.iter().map(|l| number(*l)).collect();
                    format!(r#" stroke-dasharray="{}""#, list.join(","))
                };
                let cap = if *dash == Dash::Dotted {
                    "round"
                } else {
                    "butt"
                };
                out.push_str(&format!(r#"<{element} points="{}" fill="none" stroke="{}" stroke-opacity="{}" stroke-width="{}" stroke-linejoin="round" stroke-linecap="{cap}"{dasharray}/>"#,
                    points(pts),
                    color.hex(),
                    number(color.opacity()),
                    number(*width_px)));
                out.push('\n');
            }
            Item::Fill { points: pts, color } => {
                out.push_str(&format!(
                    r#"<polygon points="{}" fill="{}" fill-opacity="{}" fill-rule="evenodd"/>"#,
                    points(pts),
                    color.hex(),
                    number(color.opacity())
                ));
                out.push('\n');
            }
            Item::Text {
                text,
                position,
                size_px,
                anchor,
                rotation_deg,
                color,
            } => {
                let anchor = match anchor {
                    Anchor::Start => "start",
                    Anchor::Middle => "middle",
                    Anchor::End => "end",
                };
                let (x, y) = (number(position[0]), number(position[1]));
                let rotate = if *rotation_deg == 0.0 {
                    String::new()
                } else {
                    format!(r#" transform="rotate({} {x} {y})""#, number(*rotation_deg))
                };
                out.push_str(&format!(r#"<text x="{x}" y="{y}" font-family="{SVG_FONT_FAMILY}" font-size="{}" text-anchor="{anchor}" fill="{}"{rotate}>{}</text>"#,
                    number(*size_px),
                    color.hex(),
                    escape(text)));
                out.push('\n');
            }
        }
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::color::Color;

    #[test]
    fn a_scene_becomes_well_formed_svg_with_real_text() {
        let scene = Scene {
            width_px: 200,
            height_px: 100,
            background: Color::WHITE,
            items: vec![
                Item::Stroke {
                    points: vec![[0.0, 0.0], [10.5, 20.25]],
                    closed: false,
                    color: Color::BLACK,
                    width_px: 2.0,
                    dash: Dash::DashDot,
                },
                Item::Fill {
                    points: vec![[1.0, 1.0], [5.0, 1.0], [5.0, 5.0]],
                    color: Color::series(0).with_alpha(128),
                },
                Item::Text {
                    text: "N' <total> & β".into(),
                    position: [50.0, 60.0],
                    size_px: 13.0,
                    anchor: Anchor::End,
                    rotation_deg: -90.0,
                    color: Color::AXIS,
                },
            ],
        };
        let svg = to_svg(&scene);
        let document = roxmltree::Document::parse(&svg).unwrap();
        let root = document.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        assert_eq!(root.attribute("viewBox"), Some("0 0 200 100"));
        let text = root.descendants().find(|n| n.has_tag_name("text")).unwrap();
        assert_eq!(text.text(), Some("N' <total> & β"));
        assert_eq!(text.attribute("transform"), Some("rotate(-90 50 60)"));
        let line = root
            .descendants()
            .find(|n| n.has_tag_name("polyline"))
            .unwrap();
        assert_eq!(line.attribute("points"), Some("0,0 10.5,20.25"));
        assert_eq!(line.attribute("stroke-dasharray"), Some("16,6,3,6"));
        let fill = root
            .descendants()
            .find(|n| n.has_tag_name("polygon"))
            .unwrap();
        assert_eq!(fill.attribute("fill-opacity"), Some("0.5"));
    }

    #[test]
    fn text_is_written_over_the_shapes_whatever_their_order() {
        let label = Item::Text {
            text: "x0 (m)".into(),
            position: [10.0, 20.0],
            size_px: 13.0,
            anchor: Anchor::Start,
            rotation_deg: 0.0,
            color: Color::AXIS,
        };
        let patch = Item::Fill {
            points: vec![[0.0, 0.0], [50.0, 0.0], [50.0, 30.0]],
            color: Color::series(1),
        };
        let svg = to_svg(&Scene {
            width_px: 60,
            height_px: 40,
            background: Color::WHITE,
            items: vec![label, patch],
        });
        let (Some(text), Some(polygon)) = (svg.find("<text"), svg.find("<polygon")) else {
            panic!("{svg}");
        };
        assert!(polygon < text, "{svg}");
    }
}

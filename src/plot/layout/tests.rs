use super::*;
use crate::plot::clip::Rect;
use crate::plot::figure::{Axis, Label, Series};

fn sine_figure() -> Figure {
    let mut panel = Panel::new("sine", Axis::new("t (s)"), Axis::new("y (m)"));
    panel.series.push(Series {
        label: "sin".into(),
        points: (0..=100)
            .map(|i| [i as f64, (i as f64 / 10.0).sin()])
            .collect(),
        style: LineStyle::solid(Color::series(0)),
    });
    Figure::new("test", 1, vec![panel])
}

#[test]
fn data_maps_into_the_plot_rectangle() {
    let layout = layout(&sine_figure(), 1200, 800);
    let p = layout.panels[0];
    assert_eq!(p.x_range, [0.0, 100.0]);
    assert_eq!(p.y_range, [-1.0, 1.0]);
    assert_eq!(p.to_px([0.0, -1.0]), [p.rect.left, p.rect.bottom]);
    let back = p.to_data(p.to_px([37.0, 0.25]));
    assert!((back[0] - 37.0).abs() < 1e-9 && (back[1] - 0.25).abs() < 1e-9);
    // Axis labels and tick labels are real text items.
    let texts = layout.scene.texts();
    for expected in ["test", "sine", "t (s)", "y (m)", "sin", "-0.4", "100"] {
        assert!(
            texts.contains(&expected),
            "{expected} missing from {texts:?}"
        );
    }
}

#[test]
fn equal_scale_gives_square_data_units() {
    let mut figure = sine_figure();
    figure.panels[0].equal_scale = true;
    let p = layout(&figure, 1200, 800).panels[0];
    let per_px_x = (p.x_range[1] - p.x_range[0]) / p.rect.width();
    let per_px_y = (p.y_range[1] - p.y_range[0]) / p.rect.height();
    assert!((per_px_x - per_px_y).abs() < 1e-12);
}

#[test]
fn sizes_scale_with_the_canvas() {
    let small = layout(&sine_figure(), 1200, 800);
    let large = layout(&sine_figure(), 3000, 2000);
    let size = |l: &Layout| {
        l.scene.items.iter().find_map(|i| match i {
            Item::Text { size_px, .. } => Some(*size_px),
            _ => None,
        })
    };
    assert_eq!(
        size(&large).zip(size(&small)).map(|(a, b)| a / b),
        Some(2.5)
    );
}

/// Where the scene's text `wanted` was placed.
fn text_position(layout: &Layout, wanted: &str) -> Option<[f64; 2]> {
    layout.scene.items.iter().find_map(|i| match i {
        Item::Text { text, position, .. } if text == wanted => Some(*position),
        _ => None,
    })
}

#[test]
fn labels_stay_inside_the_panel_and_do_not_cover_each_other() {
    let mut figure = sine_figure();
    let panel = &mut figure.panels[0];
    // Two long labels at the same point near the right edge.
    for text in ["first label at the edge", "second label at the edge"] {
        panel.labels.push(Label {
            at: [99.0, 0.0],
            text: text.into(),
        });
    }
    let placed = layout(&figure, 1200, 800);
    let p = placed.panels[0];
    let first = text_position(&placed, "first label at the edge").unwrap();
    let second = text_position(&placed, "second label at the edge").unwrap();
    let m = Metrics::new(Sizing::export(1200, 800, 1.0));
    let width = text_width("second label at the edge", m.tick_px);
    // Moved left so as to end inside the frame, and the second a line lower.
    assert!(first[0] + text_width("first label at the edge", m.tick_px) <= p.rect.right);
    assert!(second[0] + width <= p.rect.right);
    assert!(first[0] < p.to_px([99.0, 0.0])[0]);
    assert!((second[1] - first[1] - 1.35 * m.tick_px).abs() < 1e-9);
}

#[test]
fn a_legend_below_takes_room_under_the_panel_instead_of_covering_it() {
    let mut figure = sine_figure();
    let inside = layout(&figure, 1200, 800);
    figure.panels[0].legend = LegendPosition::Below;
    let below = layout(&figure, 1200, 800);
    let (r_inside, r_below) = (inside.panels[0].rect, below.panels[0].rect);
    let legend = text_position(&below, "sin").unwrap();
    assert!(r_below.bottom < r_inside.bottom);
    // Under the frame and the x axis's label, at the frame's left.
    let axis_label = text_position(&below, "t (s)").unwrap();
    assert!(legend[1] > axis_label[1]);
    assert!(legend[0] > r_below.left && legend[0] < r_below.left + 100.0);
}

/// The smallest text size of a layout.
fn smallest_text_px(layout: &Layout) -> f64 {
    layout
        .scene
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Text { size_px, .. } => Some(*size_px),
            _ => None,
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn export_text_is_at_least_11_px_at_800x450_alone_or_side_by_side_and_scales_on() {
    let one = layout_export(&[sine_figure()], 800, 450, 1.0);
    assert!((smallest_text_px(&one) - MIN_EXPORT_TEXT_PX).abs() < 1e-9);
    // Two figures share the canvas (the film's ship and forces): the text is the
    // canvas's, not the 400 px share's (4.3 px before).
    let two = layout_export(&[sine_figure(), sine_figure()], 800, 450, 1.0);
    assert!((smallest_text_px(&two) - MIN_EXPORT_TEXT_PX).abs() < 1e-9);
    // Larger canvases grow the text with them; --font-scale multiplies it.
    let large = layout_export(&[sine_figure()], 2400, 1600, 1.0);
    assert!((smallest_text_px(&large) - 26.0).abs() < 1e-9);
    let scaled = layout_export(&[sine_figure()], 800, 450, 1.5);
    assert!((smallest_text_px(&scaled) - 16.5).abs() < 1e-9);
    // The lines still follow the canvas: the frame is 1.2 px at 1200x800.
    let frame_width = |l: &Layout| {
        l.scene.items.iter().find_map(|i| match i {
            Item::Stroke {
                width_px, closed, ..
            } if *closed => Some(*width_px),
            _ => None,
        })
    };
    let frame = frame_width(&one).unwrap_or(0.0);
    assert!((frame - 1.2 * 450.0 / 800.0).abs() < 1e-12, "{frame}");
    // On screen the text stays at the display's scale, however small the panel.
    let screen = layout_scaled(&sine_figure(), 300, 200, Some(1.0));
    assert!((smallest_text_px(&screen) - 13.0).abs() < 1e-9);
}

/// The legend's frame: the filled box drawn just before the legend's first label.
fn legend_box(layout: &Layout, first_label: &str) -> Rect {
    let items = &layout.scene.items;
    let at = items
        .iter()
        .position(|i| matches!(i, Item::Text { text, .. } if text == first_label))
        .unwrap();
    items[..at]
        .iter()
        .rev()
        .find_map(|i| match i {
            Item::Fill { points, .. } if points.len() == 4 => Some(Rect {
                left: points[0][0],
                top: points[0][1],
                right: points[2][0],
                bottom: points[2][1],
            }),
            _ => None,
        })
        .unwrap()
}

#[test]
fn a_legend_moves_to_a_free_corner_and_outside_where_every_corner_has_data() {
    // A rising line fills the bottom left and the top right: the legend asked for the
    // top right goes to the top left.
    let mut figure = sine_figure();
    figure.panels[0].series[0].points = (0..=100).map(|i| [i as f64, i as f64]).collect();
    let placed = layout(&figure, 1200, 800);
    let (p, legend) = (placed.panels[0], legend_box(&placed, "sin"));
    assert!(
        legend.left < p.rect.left + 0.5 * p.rect.width(),
        "{legend:?}"
    );
    assert!(
        legend.top < p.rect.top + 0.5 * p.rect.height(),
        "{legend:?}"
    );
    // A time cursor across the top left does not count: the legend stays there.
    figure.panels[0].series.push(Series {
        label: String::new(),
        points: vec![[10.0, 0.0], [10.0, 100.0]],
        style: LineStyle::solid(Color::AXIS),
    });
    assert_eq!(legend_box(&layout(&figure, 1200, 800), "sin"), legend);
    // Data in every corner: outside, right of the frame, and the frame narrower.
    let mut crowded = sine_figure();
    crowded.panels[0].series[0].points = vec![[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]];
    let before = layout(&sine_figure(), 1200, 800).panels[0].rect;
    let placed = layout(&crowded, 1200, 800);
    let (p, legend) = (placed.panels[0], legend_box(&placed, "sin"));
    assert!(legend.left > p.rect.right, "{legend:?} {:?}", p.rect);
    assert!(legend.right <= 1200.0);
    assert!(p.rect.right < before.right);
}

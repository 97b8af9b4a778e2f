use super::*;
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

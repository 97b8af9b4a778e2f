use super::*;
use crate::plot::figure::{Axis, Series};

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

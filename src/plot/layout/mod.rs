//! Layout: a [`Figure`] placed on a canvas of a given size, producing the [`Scene`] that
//! both the GPU and the SVG writer draw. Text sizes and line widths scale with the
//! canvas, so a figure reads the same at 1200x800 and at 3000x2000.

use super::clip::{Rect, clip_polygon, clip_polyline};
use super::color::Color;
use super::figure::{Dash, Figure, LegendPosition, LineStyle, Panel};
use super::font::font;
use super::scene::{Anchor, Item, Scene};
use super::simplify::{TOLERANCE_PX as SIMPLIFY_TOLERANCE_PX, simplify_runs};
use super::ticks::{Ticks, fit_range, format_tick, ticks, ticks_every};

/// The size at which text and line sizes are as specified.
pub const REFERENCE_SIZE_PX: [f64; 2] = [1200.0, 800.0];

/// Where a panel landed: its plot rectangle and the data ranges it maps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PanelLayout {
    pub rect: Rect,
    pub x_range: [f64; 2],
    pub y_range: [f64; 2],
}

impl PanelLayout {
    /// Data coordinates to pixels.
    pub fn to_px(&self, p: [f64; 2]) -> [f64; 2] {
        let [x0, x1] = self.x_range;
        let [y0, y1] = self.y_range;
        let r = &self.rect;
        [
            r.left + (p[0] - x0) / (x1 - x0) * r.width(),
            r.bottom - (p[1] - y0) / (y1 - y0) * r.height(),
        ]
    }

    /// Pixels to data coordinates (for a pointer readout).
    pub fn to_data(&self, px: [f64; 2]) -> [f64; 2] {
        let [x0, x1] = self.x_range;
        let [y0, y1] = self.y_range;
        let r = &self.rect;
        [
            x0 + (px[0] - r.left) / r.width() * (x1 - x0),
            y0 + (r.bottom - px[1]) / r.height() * (y1 - y0),
        ]
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub scene: Scene,
    pub panels: Vec<PanelLayout>,
}

impl Layout {
    /// The figures' items on a white canvas of the given size.
    fn on_white(width_px: u32, height_px: u32, items: Vec<Item>, panels: Vec<PanelLayout>) -> Self {
        Self {
            scene: Scene {
                width_px: width_px.max(1),
                height_px: height_px.max(1),
                background: Color::WHITE,
                items,
            },
            panels,
        }
    }
}

/// Sizes in pixels at the canvas's scale.
struct Metrics {
    scale: f64,
    title_px: f64,
    panel_title_px: f64,
    label_px: f64,
    tick_px: f64,
}

impl Metrics {
    /// Sizes for a canvas: `scale` if given (on screen: the display's pixels per point),
    /// else the canvas's size against the reference size (exports).
    fn new(width: f64, height: f64, scale: Option<f64>) -> Self {
        let fitted = (width / REFERENCE_SIZE_PX[0]).min(height / REFERENCE_SIZE_PX[1]);
        let scale = scale.unwrap_or(fitted).max(0.05);
        Self {
            scale,
            title_px: 20.0 * scale,
            panel_title_px: 16.0 * scale,
            label_px: 15.0 * scale,
            tick_px: 13.0 * scale,
        }
    }
}

fn text_width(text: &str, size_px: f64) -> f64 {
    font().map_or(0.55 * size_px * text.chars().count() as f64, |f| {
        f.text_width(text, size_px)
    })
}

/// `size_px`, or smaller if the text would be wider than `width_px` (a title over a
/// narrow panel).
fn fitting_size(text: &str, size_px: f64, width_px: f64) -> f64 {
    let natural = text_width(text, size_px);
    if natural > width_px && natural > 0.0 {
        size_px * width_px / natural
    } else {
        size_px
    }
}

fn text(
    items: &mut Vec<Item>,
    text: &str,
    position: [f64; 2],
    size_px: f64,
    anchor: Anchor,
    rotation_deg: f64,
) {
    if text.is_empty() {
        return;
    }
    items.push(Item::Text {
        text: text.to_string(),
        position,
        size_px,
        anchor,
        rotation_deg,
        color: Color::AXIS,
    });
}

fn stroke(
    items: &mut Vec<Item>,
    points: Vec<[f64; 2]>,
    closed: bool,
    color: Color,
    width_px: f64,
    dash: Dash,
) {
    items.push(Item::Stroke {
        points,
        closed,
        color,
        width_px,
        dash,
    });
}

/// Strokes the parts of a pixel-space polyline inside `rect` in `style` (scaled by `s`).
fn stroke_clipped(
    items: &mut Vec<Item>,
    points: &[[f64; 2]],
    rect: &Rect,
    style: &LineStyle,
    s: f64,
) {
    for piece in clip_polyline(points, rect) {
        stroke(
            items,
            piece,
            false,
            style.color,
            style.width * s,
            style.dash,
        );
    }
}

/// The data bounds of a panel's content: ([xmin, xmax], [ymin, ymax]).
fn data_bounds(panel: &Panel) -> ([f64; 2], [f64; 2]) {
    let mut x = [f64::INFINITY, f64::NEG_INFINITY];
    let mut y = [f64::INFINITY, f64::NEG_INFINITY];
    let mut add = |p: &[f64; 2]| {
        if p[0].is_finite() && p[1].is_finite() {
            x = [x[0].min(p[0]), x[1].max(p[0])];
            y = [y[0].min(p[1]), y[1].max(p[1])];
        }
    };
    panel
        .series
        .iter()
        .flat_map(|s| &s.points)
        .for_each(&mut add);
    panel
        .shapes
        .iter()
        .flat_map(|s| &s.points)
        .for_each(&mut add);
    panel
        .arrows
        .iter()
        .flat_map(|a| [&a.from, &a.to])
        .for_each(&mut add);
    for (level, _) in &panel.reference_lines {
        if level.is_finite() {
            y = [y[0].min(*level), y[1].max(*level)];
        }
    }
    (x, y)
}

fn range_or_fit(fixed: Option<[f64; 2]>, bounds: [f64; 2], target: usize) -> [f64; 2] {
    match fixed {
        Some([a, b]) if a.is_finite() && b.is_finite() && a != b => [a, b],
        _ => fit_range(bounds[0], bounds[1], target),
    }
}

/// Widens one range so that a data unit spans the same pixels on both axes.
fn equalize(x: &mut [f64; 2], y: &mut [f64; 2], rect: &Rect) {
    let per_px = ((x[1] - x[0]) / rect.width()).max((y[1] - y[0]) / rect.height());
    let widen = |r: &mut [f64; 2], px: f64| {
        let middle = 0.5 * (r[0] + r[1]);
        *r = [middle - 0.5 * per_px * px, middle + 0.5 * per_px * px];
    };
    widen(x, rect.width());
    widen(y, rect.height());
}

/// Lays out `figure` on a `width_px` x `height_px` canvas, text and lines scaled with it.
pub fn layout(figure: &Figure, width_px: u32, height_px: u32) -> Layout {
    layout_scaled(figure, width_px, height_px, None)
}

/// [`layout`] with a fixed size scale for text and lines (1 = the reference sizes), as
/// a window needs: its text should not shrink with the panel.
pub fn layout_scaled(figure: &Figure, width_px: u32, height_px: u32, scale: Option<f64>) -> Layout {
    let (width, height) = (f64::from(width_px.max(1)), f64::from(height_px.max(1)));
    let m = Metrics::new(width, height, scale);
    let s = m.scale;
    let mut items = Vec::new();
    let title_height = if figure.title.is_empty() {
        0.0
    } else {
        2.0 * m.title_px
    };
    text(
        &mut items,
        &figure.title,
        [0.5 * width, 1.4 * m.title_px],
        fitting_size(&figure.title, m.title_px, 0.96 * width),
        Anchor::Middle,
        0.0,
    );

    let columns = figure.columns.max(1);
    let rows = figure.rows().max(1);
    let cell_width = width / columns as f64;
    let cell_height = (height - title_height) / rows as f64;
    // A single column of panels over the same x quantity shares its x axis: one range,
    // and tick labels only under the bottom panel (the stacked time histories).
    let shared_x = columns == 1
        && figure.panels.len() > 1
        && figure
            .panels
            .windows(2)
            .all(|w| w[0].x.label == w[1].x.label);
    let shared_range = shared_x.then(|| {
        let bounds = figure
            .panels
            .iter()
            .map(|p| data_bounds(p).0)
            .fold([f64::INFINITY, f64::NEG_INFINITY], |a, b| {
                [a[0].min(b[0]), a[1].max(b[1])]
            });
        range_or_fit(figure.panels[0].x.range, bounds, 10)
    });

    let mut panels = Vec::new();
    for (index, panel) in figure.panels.iter().enumerate() {
        let (row, column) = (index / columns, index % columns);
        let last_row = row + 1 == rows || (shared_x && index + 1 == figure.panels.len());
        let show_x_labels = !shared_x || last_row;
        let top_margin = if panel.title.is_empty() {
            10.0 * s
        } else {
            2.0 * m.panel_title_px
        };
        let bottom_margin = if show_x_labels {
            2.0 * m.tick_px + 2.2 * m.label_px
        } else {
            8.0 * s
        };
        let cell_left = column as f64 * cell_width;
        let cell_top = title_height + row as f64 * cell_height;
        // Room for the y tick labels: numbers, or the widest category name.
        let y_labels_width = panel
            .y
            .categories
            .iter()
            .map(|(_, name)| text_width(name, m.tick_px) + 1.0 * m.tick_px)
            .fold(6.5 * m.tick_px, f64::max);
        let rect = Rect {
            left: cell_left + y_labels_width + 1.6 * m.label_px,
            top: cell_top + top_margin,
            right: cell_left + cell_width - 18.0 * s,
            bottom: cell_top + cell_height - bottom_margin,
        };
        if rect.width() <= 1.0 || rect.height() <= 1.0 {
            continue;
        }
        let (x_bounds, y_bounds) = data_bounds(panel);
        let x_target = ((rect.width() / (110.0 * s)) as usize).clamp(2, 12);
        let y_target = ((rect.height() / (55.0 * s)) as usize).clamp(2, 10);
        let mut x_range =
            shared_range.unwrap_or_else(|| range_or_fit(panel.x.range, x_bounds, x_target));
        let mut y_range = range_or_fit(panel.y.range, y_bounds, y_target);
        if panel.equal_scale {
            equalize(&mut x_range, &mut y_range, &rect);
        }
        let placed = PanelLayout {
            rect,
            x_range,
            y_range,
        };
        draw_panel(
            &mut items,
            panel,
            &placed,
            &m,
            show_x_labels,
            (x_target, y_target),
        );
        panels.push(placed);
    }
    Layout::on_white(width_px, height_px, items, panels)
}

/// Several figures side by side on one canvas, each in an equal share of the width
/// (a run's trajectory beside its time histories).
pub fn layout_row(figures: &[Figure], width_px: u32, height_px: u32) -> Layout {
    layout_row_scaled(figures, width_px, height_px, None)
}

/// [`layout_row`] with a fixed size scale, as [`layout_scaled`].
pub fn layout_row_scaled(
    figures: &[Figure],
    width_px: u32,
    height_px: u32,
    scale: Option<f64>,
) -> Layout {
    let count = figures.len().max(1) as u32;
    let share = (width_px / count).max(1);
    let mut items = Vec::new();
    let mut panels = Vec::new();
    for (i, figure) in figures.iter().enumerate() {
        let offset = f64::from(share) * i as f64;
        let part = layout_scaled(figure, share, height_px, scale);
        let shift = |p: &mut [f64; 2]| p[0] += offset;
        for mut item in part.scene.items {
            match &mut item {
                Item::Stroke { points, .. } | Item::Fill { points, .. } => {
                    points.iter_mut().for_each(shift)
                }
                Item::Text { position, .. } => shift(position),
            }
            items.push(item);
        }
        panels.extend(part.panels.into_iter().map(|mut p| {
            p.rect.left += offset;
            p.rect.right += offset;
            p
        }));
    }
    Layout::on_white(width_px, height_px, items, panels)
}

fn draw_panel(
    items: &mut Vec<Item>,
    panel: &Panel,
    placed: &PanelLayout,
    m: &Metrics,
    show_x_labels: bool,
    targets: (usize, usize),
) {
    let s = m.scale;
    let r = placed.rect;
    let axis_ticks =
        |axis: &super::figure::Axis, range: [f64; 2], target: usize| match axis.tick_step {
            Some(step) => ticks_every(range[0], range[1], step, target),
            None => ticks(range[0], range[1], target),
        };
    let x_ticks = axis_ticks(&panel.x, placed.x_range, targets.0);
    let y_ticks = if panel.y.categories.is_empty() {
        axis_ticks(&panel.y, placed.y_range, targets.1)
    } else {
        let values = panel.y.categories.iter().map(|(v, _)| *v).collect();
        Ticks {
            values,
            step: 1.0,
            decimals: 0,
        }
    };
    // The y tick labels: the categories' names, or the tick values.
    let y_labels: Vec<(f64, String)> = if panel.y.categories.is_empty() {
        y_ticks
            .values
            .iter()
            .map(|&v| (v, format_tick(v, y_ticks.decimals)))
            .collect()
    } else {
        panel.y.categories.clone()
    };
    let grid = |items: &mut Vec<Item>, ticks: &Ticks, vertical: bool| {
        for &v in &ticks.values {
            let (a, b) = if vertical {
                let x = placed.to_px([v, 0.0])[0];
                ([x, r.top], [x, r.bottom])
            } else {
                let y = placed.to_px([0.0, v])[1];
                ([r.left, y], [r.right, y])
            };
            stroke(items, vec![a, b], false, Color::GRID, 1.0 * s, Dash::Solid);
        }
    };
    grid(items, &x_ticks, true);
    grid(items, &y_ticks, false);

    for (level, style) in &panel.reference_lines {
        let a = placed.to_px([placed.x_range[0], *level]);
        let b = placed.to_px([placed.x_range[1], *level]);
        stroke_clipped(items, &[a, b], &r, style, s);
    }
    for shape in &panel.shapes {
        let px: Vec<[f64; 2]> = shape.points.iter().map(|p| placed.to_px(*p)).collect();
        let clipped = clip_polygon(&px, &r);
        if clipped.len() >= 3 {
            items.push(Item::Fill {
                points: clipped,
                color: shape.fill,
            });
        }
        if let Some(outline) = &shape.outline {
            let mut closed = px.clone();
            closed.extend(px.first().copied());
            stroke_clipped(items, &closed, &r, outline, s);
        }
    }
    for series in &panel.series {
        let px: Vec<[f64; 2]> = series.points.iter().map(|p| placed.to_px(*p)).collect();
        for run in simplify_runs(&px, SIMPLIFY_TOLERANCE_PX) {
            stroke_clipped(items, &run, &r, &series.style, s);
        }
    }
    for arrow in &panel.arrows {
        draw_arrow(items, placed, arrow.from, arrow.to, &arrow.style, s);
        let tail = placed.to_px(arrow.from);
        text(
            items,
            &arrow.label,
            [tail[0] + 4.0 * s, tail[1] - 4.0 * s],
            m.tick_px,
            Anchor::Start,
            0.0,
        );
    }

    // Frame, tick marks and labels.
    stroke(items, r.corners(), true, Color::AXIS, 1.2 * s, Dash::Solid);
    let tick_length = 5.0 * s;
    for &v in &x_ticks.values {
        let x = placed.to_px([v, 0.0])[0];
        stroke(
            items,
            vec![[x, r.bottom], [x, r.bottom - tick_length]],
            false,
            Color::AXIS,
            1.2 * s,
            Dash::Solid,
        );
        if show_x_labels {
            let label = format_tick(v, x_ticks.decimals);
            text(
                items,
                &label,
                [x, r.bottom + 1.3 * m.tick_px],
                m.tick_px,
                Anchor::Middle,
                0.0,
            );
        }
    }
    let mut widest = 0.0f64;
    for (v, label) in &y_labels {
        let y = placed.to_px([0.0, *v])[1];
        stroke(
            items,
            vec![[r.left, y], [r.left + tick_length, y]],
            false,
            Color::AXIS,
            1.2 * s,
            Dash::Solid,
        );
        widest = widest.max(text_width(label, m.tick_px));
        text(
            items,
            label,
            [r.left - 0.5 * m.tick_px, y + 0.35 * m.tick_px],
            m.tick_px,
            Anchor::End,
            0.0,
        );
    }
    if show_x_labels {
        let position = [
            0.5 * (r.left + r.right),
            r.bottom + 1.4 * m.tick_px + 1.5 * m.label_px,
        ];
        text(
            items,
            &panel.x.label,
            position,
            m.label_px,
            Anchor::Middle,
            0.0,
        );
    }
    let y_label_x = r.left - 0.5 * m.tick_px - widest - 0.6 * m.label_px;
    text(
        items,
        &panel.y.label,
        [y_label_x, 0.5 * (r.top + r.bottom)],
        m.label_px,
        Anchor::Middle,
        -90.0,
    );
    text(
        items,
        &panel.title,
        [0.5 * (r.left + r.right), r.top - 0.6 * m.panel_title_px],
        fitting_size(&panel.title, m.panel_title_px, r.width()),
        Anchor::Middle,
        0.0,
    );
    draw_legend(items, panel, &r, m);
}

fn draw_arrow(
    items: &mut Vec<Item>,
    placed: &PanelLayout,
    from: [f64; 2],
    to: [f64; 2],
    style: &LineStyle,
    s: f64,
) {
    let (a, b) = (placed.to_px(from), placed.to_px(to));
    let length = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
    if length.is_nan() || length <= 0.0 {
        return;
    }
    let direction = [(b[0] - a[0]) / length, (b[1] - a[1]) / length];
    let head = (10.0 * s).min(0.5 * length);
    let base = [b[0] - direction[0] * head, b[1] - direction[1] * head];
    let normal = [-direction[1] * 0.4 * head, direction[0] * 0.4 * head];
    stroke_clipped(items, &[a, base], &placed.rect, style, s);
    let head = vec![
        b,
        [base[0] + normal[0], base[1] + normal[1]],
        [base[0] - normal[0], base[1] - normal[1]],
    ];
    let clipped = clip_polygon(&head, &placed.rect);
    if clipped.len() >= 3 {
        items.push(Item::Fill {
            points: clipped,
            color: style.color,
        });
    }
}

fn draw_legend(items: &mut Vec<Item>, panel: &Panel, r: &Rect, m: &Metrics) {
    let entries: Vec<_> = panel
        .series
        .iter()
        .filter(|s| !s.label.is_empty())
        .collect();
    if entries.is_empty() || panel.legend == LegendPosition::None {
        return;
    }
    let s = m.scale;
    let row = 1.5 * m.tick_px;
    let sample = 32.0 * s;
    let pad = 8.0 * s;
    let widest = entries
        .iter()
        .map(|e| text_width(&e.label, m.tick_px))
        .fold(0.0, f64::max);
    let width = pad + sample + pad + widest + pad;
    let height = pad + row * entries.len() as f64 + 0.3 * pad;
    let inset = 10.0 * s;
    let left = match panel.legend {
        LegendPosition::TopLeft | LegendPosition::BottomLeft => r.left + inset,
        _ => r.right - inset - width,
    };
    let top = match panel.legend {
        LegendPosition::BottomLeft | LegendPosition::BottomRight => r.bottom - inset - height,
        _ => r.top + inset,
    };
    let frame = Rect {
        left,
        top,
        right: left + width,
        bottom: top + height,
    };
    items.push(Item::Fill {
        points: frame.corners(),
        color: Color::WHITE.with_alpha(235),
    });
    stroke(
        items,
        frame.corners(),
        true,
        Color::rgb(170, 170, 170),
        1.0 * s,
        Dash::Solid,
    );
    for (i, entry) in entries.iter().enumerate() {
        let baseline = top + pad + row * i as f64 + 0.75 * m.tick_px;
        let middle = baseline - 0.35 * m.tick_px;
        let style = entry.style;
        stroke(
            items,
            vec![[left + pad, middle], [left + pad + sample, middle]],
            false,
            style.color,
            style.width * s,
            style.dash,
        );
        text(
            items,
            &entry.label,
            [left + 2.0 * pad + sample, baseline],
            m.tick_px,
            Anchor::Start,
            0.0,
        );
    }
}

#[cfg(test)]
mod tests {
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
}

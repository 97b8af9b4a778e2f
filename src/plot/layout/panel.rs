//! Drawing one laid-out panel: frame, grid, ticks, series, shapes and annotations, in
//! pixel space (its legend: `legend.rs`).

use super::{Metrics, PanelLayout, X_CATEGORY_SLANT_DEG, stroke, stroke_clipped, text, text_width};
use crate::plot::clip::{Rect, clip_polygon};
use crate::plot::color::Color;
use crate::plot::figure::{Axis, Dash, LineStyle, Panel};
use crate::plot::scene::{Anchor, Item};
use crate::plot::simplify::{TOLERANCE_PX as SIMPLIFY_TOLERANCE_PX, simplify_runs};
use crate::plot::ticks::{Ticks, finer_step, format_tick, ticks, ticks_every};

pub(super) fn draw_panel(
    items: &mut Vec<Item>,
    panel: &Panel,
    placed: &PanelLayout,
    m: &Metrics,
    show_x_labels: bool,
    targets: (usize, usize),
) {
    let s = m.scale;
    let r = placed.rect;
    let axis_ticks = |axis: &Axis, range: [f64; 2], target: usize| match axis.tick_step {
        Some(step) => ticks_every(range[0], range[1], step, target),
        None => ticks(range[0], range[1], target),
    };
    let x_ticks = if panel.x.categories.is_empty() {
        axis_ticks(&panel.x, placed.x_range, targets.0)
    } else {
        Ticks {
            values: panel.x.categories.iter().map(|(v, _)| *v).collect(),
            step: 1.0,
            decimals: 0,
        }
    };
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
    let (x_ticks, y_ticks) = square_ticks(panel, placed, targets, x_ticks, y_ticks);
    // The y tick labels: the categories' names, or the tick values.
    let y_labels: Vec<(f64, String)> = if panel.y.categories.is_empty() {
        // Numbers two text heights apart at least: a low panel labels every other
        // tick, or fewer.
        let spacing = (placed.to_px([0.0, y_ticks.step])[1] - placed.to_px([0.0, 0.0])[1]).abs();
        let labelled = labelled_ticks(&y_ticks, spacing, 2.0 * m.tick_px);
        y_ticks
            .values
            .iter()
            .zip(labelled)
            .map(|(&v, labelled)| match labelled {
                true => (v, format_tick(v, y_ticks.decimals)),
                false => (v, String::new()),
            })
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
        // Baseline clear of a level arrow's head (4 px either side of its line).
        text(
            items,
            &arrow.label,
            [tail[0] + 4.0 * s, tail[1] - 7.0 * s],
            m.tick_px,
            Anchor::Start,
            0.0,
        );
    }

    draw_cell_texts(items, panel, placed, m);
    super::labels::draw_labels(items, panel, placed, m);
    draw_notes(items, &panel.notes, &r, m);

    // Frame, tick marks and labels.
    stroke(items, r.corners(), true, Color::AXIS, 1.2 * s, Dash::Solid);
    let tick_length = 5.0 * s;
    draw_x_ticks(items, panel, placed, &x_ticks, show_x_labels, m);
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
        if label.is_empty() {
            continue;
        }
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
    draw_panel_title(items, &panel.title, &r, m);
}

/// The title over the frame `r`, its last line's baseline 0.6 title heights above it.
fn draw_panel_title(items: &mut Vec<Item>, title: &str, r: &Rect, m: &Metrics) {
    let (lines, size) = super::panel_title_lines(title, m, r.width());
    for (i, line) in lines.iter().enumerate() {
        let above = 1.2 * size * (lines.len() - 1 - i) as f64;
        text(
            items,
            line,
            [
                0.5 * (r.left + r.right),
                r.top - 0.6 * m.panel_title_px - above,
            ],
            size,
            Anchor::Middle,
            0.0,
        );
    }
}

/// Equal scales where an axis got fewer than three ticks (the narrow axis of a tall
/// track): one step on both axes, the finer, so that the grid is square; where that
/// still leaves fewer than three (large text on a small export), the next finer steps.
fn square_ticks(
    panel: &Panel,
    placed: &PanelLayout,
    targets: (usize, usize),
    x_ticks: Ticks,
    y_ticks: Ticks,
) -> (Ticks, Ticks) {
    if !(panel.equal_scale
        && x_ticks.values.len().min(y_ticks.values.len()) < 3
        && panel.x.tick_step.is_none()
        && panel.y.tick_step.is_none()
        && panel.x.categories.is_empty()
        && panel.y.categories.is_empty())
    {
        return (x_ticks, y_ticks);
    }
    let both = |step: f64| {
        (
            ticks_every(placed.x_range[0], placed.x_range[1], step, targets.0),
            ticks_every(placed.y_range[0], placed.y_range[1], step, targets.1),
        )
    };
    let mut step = x_ticks.step.min(y_ticks.step);
    let mut pair = both(step);
    for _ in 0..2 {
        if pair.0.values.len().min(pair.1.values.len()) >= 3 {
            break;
        }
        step = finer_step(step);
        pair = both(step);
    }
    pair
}

/// The x axis's tick marks, and its numbers or its slanted category names.
fn draw_x_ticks(
    items: &mut Vec<Item>,
    panel: &Panel,
    placed: &PanelLayout,
    x_ticks: &Ticks,
    show_x_labels: bool,
    m: &Metrics,
) {
    let (r, s) = (placed.rect, m.scale);
    let tick_length = 5.0 * s;
    let spacing = (placed.to_px([x_ticks.step, 0.0])[0] - placed.to_px([0.0, 0.0])[0]).abs();
    let widest = x_ticks
        .values
        .iter()
        .map(|&v| text_width(&format_tick(v, x_ticks.decimals), m.tick_px))
        .fold(0.0, f64::max);
    // Half a character between neighbouring numbers.
    let labelled = labelled_ticks(x_ticks, spacing, widest + 0.5 * m.tick_px);
    for (&v, labelled) in x_ticks.values.iter().zip(labelled) {
        let x = placed.to_px([v, 0.0])[0];
        stroke(
            items,
            vec![[x, r.bottom], [x, r.bottom - tick_length]],
            false,
            Color::AXIS,
            1.2 * s,
            Dash::Solid,
        );
        if show_x_labels && panel.x.categories.is_empty() && labelled {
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
    if show_x_labels && panel.x.upright_categories {
        for (v, name) in &panel.x.categories {
            let x = placed.to_px([*v, 0.0])[0];
            text(
                items,
                name,
                [x, r.bottom + 1.3 * m.tick_px],
                m.tick_px,
                Anchor::Middle,
                0.0,
            );
        }
    } else if show_x_labels {
        // Category names end under their tick, slanted down to the left.
        for (v, name) in &panel.x.categories {
            let x = placed.to_px([*v, 0.0])[0];
            text(
                items,
                name,
                [x + 0.3 * m.tick_px, r.bottom + 1.0 * m.tick_px],
                m.tick_px,
                Anchor::End,
                -X_CATEGORY_SLANT_DEG,
            );
        }
    }
}

/// Which ticks get a number: all where neighbouring numbers are `needed` pixels
/// apart at `spacing`, else every k-th, k the least stride that fits, starting from
/// the tick that labels the most (0 where that is a tie).
fn labelled_ticks(ticks: &Ticks, spacing: f64, needed: f64) -> Vec<bool> {
    let count = ticks.values.len();
    if !(spacing > 0.0 && spacing.is_finite()) || spacing >= needed || count == 0 {
        return vec![true; count];
    }
    let stride = ((needed / spacing).ceil() as usize).clamp(1, count.max(1));
    let index_of = |v: f64| (v / ticks.step).round() as i64;
    let labels_from = |offset: i64| {
        ticks
            .values
            .iter()
            .map(|&v| (index_of(v) - offset).rem_euclid(stride as i64) == 0)
            .collect::<Vec<bool>>()
    };
    let labelled = |flags: &Vec<bool>| flags.iter().filter(|f| **f).count();
    (1..stride as i64)
        .map(labels_from)
        .fold(labels_from(0), |best, candidate| {
            if labelled(&candidate) > labelled(&best) {
                candidate
            } else {
                best
            }
        })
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
    // Half the arrow at most, but never under 7 px (the whole arrow, if shorter):
    // a short force's sense still reads.
    let head = (10.0 * s).min((0.5 * length).max((7.0 * s).min(length)));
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

/// Texts centred in their rectangles, each where it fits inside with a margin.
fn draw_cell_texts(items: &mut Vec<Item>, panel: &Panel, placed: &PanelLayout, m: &Metrics) {
    // A little below the ticks' size: a heat map's rows are often just that high.
    let size_px = 0.85 * m.tick_px;
    for cell in &panel.cell_texts {
        let [cx, cy] = cell.centre;
        let [hw, hh] = [0.5 * cell.size[0], 0.5 * cell.size[1]];
        let a = placed.to_px([cx - hw, cy - hh]);
        let b = placed.to_px([cx + hw, cy + hh]);
        let (width_px, height_px) = ((b[0] - a[0]).abs(), (b[1] - a[1]).abs());
        let margin = 2.0 * m.scale;
        if text_width(&cell.text, size_px) + 2.0 * margin > width_px
            || 1.1 * size_px + margin > height_px
        {
            continue;
        }
        let centre = placed.to_px(cell.centre);
        let r = &placed.rect;
        if !(centre[0] >= r.left
            && centre[0] <= r.right
            && centre[1] >= r.top
            && centre[1] <= r.bottom)
        {
            continue;
        }
        items.push(Item::Text {
            text: cell.text.clone(),
            // The baseline a third of the text's size below the middle centres it.
            position: [centre[0], centre[1] + 0.35 * size_px],
            size_px,
            anchor: Anchor::Middle,
            rotation_deg: 0.0,
            color: cell.color,
        });
    }
}

/// Lines of text on a translucent white box at the top left of the panel: one column
/// while they fit the panel's height, else as many columns of whole lines as it takes
/// (the playback's readout in a short panel).
fn draw_notes(items: &mut Vec<Item>, notes: &[String], r: &Rect, m: &Metrics) {
    if notes.is_empty() {
        return;
    }
    let row = 1.35 * m.tick_px;
    let pad = 6.0 * m.text;
    let gap = 1.2 * m.tick_px;
    let (left, top) = (r.left + pad, r.top + pad);
    let rows_fit = ((r.height() - 3.0 * pad) / row).floor().max(1.0) as usize;
    let rows = rows_fit.min(notes.len());
    let columns: Vec<&[String]> = notes.chunks(rows).collect();
    let widths: Vec<f64> = columns
        .iter()
        .map(|c| {
            c.iter()
                .map(|n| text_width(n, m.tick_px))
                .fold(0.0, f64::max)
        })
        .collect();
    let total = widths.iter().sum::<f64>() + gap * (widths.len() - 1) as f64;
    let (right, bottom) = (
        (left + 2.0 * pad + total).min(r.right),
        (top + 2.0 * pad + row * rows as f64).min(r.bottom),
    );
    items.push(Item::Fill {
        points: vec![[left, top], [right, top], [right, bottom], [left, bottom]],
        color: Color::WHITE.with_alpha(215),
    });
    let mut x = left + pad;
    for (column, width) in columns.iter().zip(&widths) {
        for (i, note) in column.iter().enumerate() {
            let baseline = top + pad + row * (i as f64 + 0.8);
            text(items, note, [x, baseline], m.tick_px, Anchor::Start, 0.0);
        }
        x += width + gap;
    }
}

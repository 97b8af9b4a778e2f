//! Clipping of polylines and polygons to a panel's plot rectangle, in pixels.

/// An axis-aligned rectangle [left, top] - [right, bottom] (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
}

impl Rect {
    pub fn width(&self) -> f64 {
        self.right - self.left
    }

    pub fn height(&self) -> f64 {
        self.bottom - self.top
    }

    pub fn corners(&self) -> Vec<[f64; 2]> {
        vec![
            [self.left, self.top],
            [self.right, self.top],
            [self.right, self.bottom],
            [self.left, self.bottom],
        ]
    }
}

/// The visible part of segment a-b (Liang-Barsky), or None.
fn clip_segment(a: [f64; 2], b: [f64; 2], r: &Rect) -> Option<([f64; 2], [f64; 2])> {
    let d = [b[0] - a[0], b[1] - a[1]];
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-d[0], a[0] - r.left),
        (d[0], r.right - a[0]),
        (-d[1], a[1] - r.top),
        (d[1], r.bottom - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then(|| {
        (
            [a[0] + t0 * d[0], a[1] + t0 * d[1]],
            [a[0] + t1 * d[0], a[1] + t1 * d[1]],
        )
    })
}

/// The pieces of a polyline inside `rect`; non-finite points break the line.
pub fn clip_polyline(points: &[[f64; 2]], rect: &Rect) -> Vec<Vec<[f64; 2]>> {
    let mut pieces = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    let finite = |p: &[f64; 2]| p[0].is_finite() && p[1].is_finite();
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let visible = if finite(&a) && finite(&b) {
            clip_segment(a, b, rect)
        } else {
            None
        };
        match visible {
            Some((start, end)) => {
                if current.last() != Some(&start) {
                    if current.len() >= 2 {
                        pieces.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(start);
                }
                current.push(end);
                // Leaving the rectangle ends the piece.
                if end != b {
                    pieces.push(std::mem::take(&mut current));
                }
            }
            None => {
                if current.len() >= 2 {
                    pieces.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() >= 2 {
        pieces.push(current);
    }
    pieces
}

/// A polygon clipped to `rect` (Sutherland-Hodgman); may be empty.
pub fn clip_polygon(points: &[[f64; 2]], rect: &Rect) -> Vec<[f64; 2]> {
    type Inside = fn(&[f64; 2], &Rect) -> bool;
    type Cross = fn([f64; 2], [f64; 2], &Rect) -> [f64; 2];
    let edges: [(Inside, Cross); 4] = [
        (
            |p, r| p[0] >= r.left,
            |a, b, r| {
                [
                    r.left,
                    a[1] + (b[1] - a[1]) * (r.left - a[0]) / (b[0] - a[0]),
                ]
            },
        ),
        (
            |p, r| p[0] <= r.right,
            |a, b, r| {
                [
                    r.right,
                    a[1] + (b[1] - a[1]) * (r.right - a[0]) / (b[0] - a[0]),
                ]
            },
        ),
        (
            |p, r| p[1] >= r.top,
            |a, b, r| [a[0] + (b[0] - a[0]) * (r.top - a[1]) / (b[1] - a[1]), r.top],
        ),
        (
            |p, r| p[1] <= r.bottom,
            |a, b, r| {
                [
                    a[0] + (b[0] - a[0]) * (r.bottom - a[1]) / (b[1] - a[1]),
                    r.bottom,
                ]
            },
        ),
    ];
    let mut output: Vec<[f64; 2]> = points
        .iter()
        .copied()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .collect();
    for (inside, cross) in edges {
        let input = std::mem::take(&mut output);
        let Some(&last) = input.last() else {
            break;
        };
        let mut previous = last;
        for &point in &input {
            match (inside(&point, rect), inside(&previous, rect)) {
                (true, true) => output.push(point),
                (true, false) => {
                    output.push(cross(previous, point, rect));
                    output.push(point);
                }
                (false, true) => output.push(cross(previous, point, rect)),
                (false, false) => {}
            }
            previous = point;
        }
    }
    output
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: Rect = Rect {
        left: 0.0,
        top: 0.0,
        right: 10.0,
        bottom: 10.0,
    };

    #[test]
    fn polyline_leaving_and_reentering() {
        let pieces = clip_polyline(&[[5.0, 5.0], [15.0, 5.0], [15.0, 8.0], [5.0, 8.0]], &R);
        assert_eq!(
            pieces,
            vec![vec![[5.0, 5.0], [10.0, 5.0]], vec![[10.0, 8.0], [5.0, 8.0]]]
        );
        let broken = clip_polyline(
            &[
                [1.0, 1.0],
                [2.0, 2.0],
                [f64::NAN, 0.0],
                [3.0, 3.0],
                [4.0, 4.0],
            ],
            &R,
        );
        assert_eq!(broken.len(), 2);
        assert!(clip_polyline(&[[20.0, 20.0], [30.0, 30.0]], &R).is_empty());
    }

    #[test]
    fn polygon_clipped_to_the_rectangle() {
        let clipped = clip_polygon(&[[-5.0, 5.0], [5.0, -5.0], [15.0, 5.0], [5.0, 15.0]], &R);
        assert_eq!(clipped.len(), 8);
        assert!(
            clipped
                .iter()
                .all(|p| (0.0..=10.0).contains(&p[0]) && (0.0..=10.0).contains(&p[1]))
        );
        assert!(clip_polygon(&[[20.0, 20.0], [30.0, 20.0], [30.0, 30.0]], &R).is_empty());
    }
}

//! Polyline simplification in pixel space (Ramer-Douglas-Peucker): a long simulation
//! gives tens of thousands of points where a few per pixel of curve suffice. Dropping
//! points that lie within a fraction of a pixel of the kept line changes no pixel but
//! saves most of the tessellation and rasterization.

/// Points may move by at most this much (in pixels) off the drawn line.
pub const TOLERANCE_PX: f64 = 0.2;

fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let length2 = d[0] * d[0] + d[1] * d[1];
    let t = if length2 > 0.0 {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / length2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = [a[0] + t * d[0], a[1] + t * d[1]];
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt()
}

/// The points of `points` needed to draw it within `tolerance` pixels, in order. The
/// polyline must be finite (split it at non-finite points first).
pub fn simplify(points: &[[f64; 2]], tolerance: f64) -> Vec<[f64; 2]> {
    if points.len() <= 2 {
        return points.to_vec();
    }
    let mut keep = vec![false; points.len()];
    keep[0] = true;
    keep[points.len() - 1] = true;
    // An explicit stack: deep recursion on long tracks would risk the thread's stack.
    let mut stack = vec![(0, points.len() - 1)];
    while let Some((first, last)) = stack.pop() {
        let (a, b) = (points[first], points[last]);
        let mut farthest = (0.0, first);
        for (i, p) in points.iter().enumerate().take(last).skip(first + 1) {
            let d = distance_to_segment(*p, a, b);
            if d > farthest.0 {
                farthest = (d, i);
            }
        }
        if farthest.0 > tolerance {
            keep[farthest.1] = true;
            stack.push((first, farthest.1));
            stack.push((farthest.1, last));
        }
    }
    points
        .iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(p, _)| *p)
        .collect()
}

/// Splits a polyline at non-finite points and simplifies each finite run.
pub fn simplify_runs(points: &[[f64; 2]], tolerance: f64) -> Vec<Vec<[f64; 2]>> {
    points
        .split(|p| !(p[0].is_finite() && p[1].is_finite()))
        .filter(|run| run.len() >= 2)
        .map(|run| simplify(run, tolerance))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_dense_line_keeps_its_ends() {
        let line: Vec<[f64; 2]> = (0..1000)
            .map(|i| [i as f64 * 0.1, 5.0 + i as f64 * 0.05])
            .collect();
        assert_eq!(simplify(&line, 0.2), vec![[0.0, 5.0], [99.9, 54.95]]);
    }

    #[test]
    fn a_dense_sine_stays_within_tolerance_with_far_fewer_points() {
        let sine: Vec<[f64; 2]> = (0..100_000)
            .map(|i| {
                let x = i as f64 * 0.012;
                [
                    x,
                    400.0 + 320.0 * (x / 1200.0 * 20.0 * std::f64::consts::TAU).sin(),
                ]
            })
            .collect();
        let kept = simplify(&sine, TOLERANCE_PX);
        assert!(kept.len() < 10_000, "{} points kept", kept.len());
        // Every dropped point lies within the tolerance of the kept polyline.
        let mut segment = 0;
        for p in sine.iter().step_by(7) {
            while segment + 1 < kept.len() - 1 && kept[segment + 1][0] < p[0] {
                segment += 1;
            }
            let d = distance_to_segment(*p, kept[segment], kept[segment + 1]);
            assert!(d <= TOLERANCE_PX + 1e-9, "{d} at {p:?}");
        }
    }

    #[test]
    fn non_finite_points_split_runs() {
        let runs = simplify_runs(
            &[
                [0.0, 0.0],
                [1.0, 1.0],
                [f64::NAN, 0.0],
                [2.0, 2.0],
                [3.0, 3.0],
                [4.0, 4.0],
            ],
            0.2,
        );
        assert_eq!(
            runs,
            vec![vec![[0.0, 0.0], [1.0, 1.0]], vec![[2.0, 2.0], [4.0, 4.0]]]
        );
    }
}

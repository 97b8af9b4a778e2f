//! Dash patterns: a polyline split into its "on" pieces, so that the stroker draws each
//! dash with proper caps and joins (dashes run around corners).

/// The on/off lengths in pixels of `pattern` (in multiples of the line width).
pub fn dash_lengths_px(pattern: &[f64], width_px: f64) -> Vec<f64> {
    let unit = width_px.max(1.0);
    pattern.iter().map(|p| p * unit).collect()
}

/// The "on" pieces of a polyline under a repeating on/off pattern that starts "on"
/// at the first point. An empty or non-positive pattern returns the line whole.
pub fn split_dashes(points: &[[f64; 2]], lengths: &[f64]) -> Vec<Vec<[f64; 2]>> {
    let total: f64 = lengths.iter().sum();
    let valid = total > 0.0 && lengths.iter().all(|l| *l >= 0.0);
    if lengths.is_empty() || !valid {
        return vec![points.to_vec()];
    }
    let mut pieces = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    let mut index = 0;
    let mut left = lengths[0];
    let mut on = true;
    if let Some(first) = points.first() {
        current.push(*first);
    }
    for pair in points.windows(2) {
        let (mut a, b) = (pair[0], pair[1]);
        let mut segment = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        while segment > left {
            // The pattern changes inside this segment.
            let t = left / segment;
            let cut = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            if on {
                current.push(cut);
                pieces.push(std::mem::take(&mut current));
            } else {
                current.push(cut);
            }
            segment -= left;
            a = cut;
            on = !on;
            index = (index + 1) % lengths.len();
            left = lengths[index];
            if !on {
                current.clear();
            }
        }
        left -= segment;
        if on {
            current.push(b);
        }
    }
    if on && current.len() >= 2 {
        pieces.push(current);
    }
    pieces.retain(|p| p.len() >= 2);
    pieces
}

#[cfg(test)]
mod tests {
    use super::*;

    fn length(piece: &[[f64; 2]]) -> f64 {
        piece
            .windows(2)
            .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
            .sum()
    }

    #[test]
    fn straight_line_dashes() {
        let pieces = split_dashes(&[[0.0, 0.0], [100.0, 0.0]], &[10.0, 5.0]);
        // 0-10, 15-25, ..., 90-100: seven dashes.
        assert_eq!(pieces.len(), 7);
        assert!(pieces.iter().all(|p| (length(p) - 10.0).abs() < 1e-9));
        assert_eq!(pieces[1][0], [15.0, 0.0]);
    }

    #[test]
    fn dashes_run_around_corners() {
        let pieces = split_dashes(&[[0.0, 0.0], [6.0, 0.0], [6.0, 6.0]], &[10.0, 100.0]);
        assert_eq!(pieces.len(), 1);
        assert_eq!(pieces[0], vec![[0.0, 0.0], [6.0, 0.0], [6.0, 4.0]]);
    }

    #[test]
    fn dash_dot_pattern_and_solid_fallback() {
        let pieces = split_dashes(&[[0.0, 0.0], [30.0, 0.0]], &[8.0, 3.0, 1.5, 3.0]);
        let lengths: Vec<f64> = pieces.iter().map(|p| length(p)).collect();
        assert!((lengths[0] - 8.0).abs() < 1e-9 && (lengths[1] - 1.5).abs() < 1e-9);
        assert!((pieces[1][0][0] - 11.0).abs() < 1e-9);
        assert_eq!(split_dashes(&[[0.0, 0.0], [1.0, 1.0]], &[]).len(), 1);
        assert_eq!(dash_lengths_px(&[9.0, 4.0], 2.0), vec![18.0, 8.0]);
    }
}

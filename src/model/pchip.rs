//! Shape-preserving piecewise cubic Hermite interpolation (PCHIP) of tabulated data:
//! Fritsch and Carlson (1980), "Monotone piecewise cubic interpolation", SIAM J.
//! Numer. Anal. 17(2), with the interior slopes of Fritsch and Butland (1984), "A
//! method for constructing local monotone piecewise cubic interpolants", SIAM J. Sci.
//! Stat. Comput. 5(2): the weighted harmonic mean of the neighbouring secants, or zero
//! where the data turn. Each slope lies between 0 and 3 times the smaller secant beside
//! it (with its sign), inside Fritsch and Carlson's monotonicity region, so on every
//! interval the cubic stays between its two points and has no extremum inside.

/// How the slope at a table end is chosen: from the symmetry of the tabulated
/// function about that end where it has one, else from the data alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndSlope {
    /// Even about the end, f(x0 - h) = f(x0 + h): the mirrored neighbour turns the
    /// data, so the slope is 0.
    Even,
    /// Odd about the end through f(x0) = 0, f(x0 - h) = -f(x0 + h): the mirrored
    /// secant equals the first one, and their harmonic mean is that secant.
    Odd,
    /// No symmetry: the three-point one-sided difference, set to 0 where its sign
    /// differs from the end secant's and limited to 3 times that secant where the
    /// data turn at the next point (Moler 2004, Numerical Computing with MATLAB,
    /// Sect. 3.4, the end conditions of `pchip`).
    OneSided,
}

/// dy/dx at every point of the table (x strictly increasing, as the ship file's
/// validation demands). Fewer than two points give zero slopes.
pub fn slopes(x: &[f64], y: &[f64], start: EndSlope, end: EndSlope) -> Vec<f64> {
    let n = x.len().min(y.len());
    let mut d = vec![0.0; n];
    if n < 2 {
        return d;
    }
    let h: Vec<f64> = x.windows(2).take(n - 1).map(|w| w[1] - w[0]).collect();
    let secant: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
    for k in 1..n - 1 {
        d[k] = interior(h[k - 1], h[k], secant[k - 1], secant[k]);
    }
    d[0] = end_slope(start, &h, &secant);
    let reversed_h: Vec<f64> = h.iter().rev().copied().collect();
    // Seen from the last point looking back, secants keep their sign: the one-sided
    // formula is symmetric under x -> -x with y kept, applied to the reversed table.
    let reversed_secant: Vec<f64> = secant.iter().rev().copied().collect();
    d[n - 1] = end_slope(end, &reversed_h, &reversed_secant);
    d
}

/// Fritsch and Butland (1984): 0 where the secants differ in sign or one is 0, else
/// S1 S2 / (a S2 + (1 - a) S1) with a = (1 + h2 / (h1 + h2)) / 3.
fn interior(h1: f64, h2: f64, s1: f64, s2: f64) -> f64 {
    if s1 * s2 <= 0.0 {
        return 0.0;
    }
    let a = (1.0 + h2 / (h1 + h2)) / 3.0;
    s1 * s2 / (a * s2 + (1.0 - a) * s1)
}

/// The slope at the end whose interval widths and secants are listed from that end.
fn end_slope(kind: EndSlope, h: &[f64], secant: &[f64]) -> f64 {
    match kind {
        EndSlope::Even => 0.0,
        EndSlope::Odd => secant[0],
        EndSlope::OneSided => {
            let s0 = secant[0];
            let (Some(&h1), Some(&s1)) = (h.get(1), secant.get(1)) else {
                return s0;
            };
            let h0 = h[0];
            let d = ((2.0 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
            if d * s0 <= 0.0 {
                0.0
            } else if s0 * s1 < 0.0 && d.abs() > 3.0 * s0.abs() {
                3.0 * s0
            } else {
                d
            }
        }
    }
}

/// The cubic Hermite on [x0, x0 + h] with values y0, y1 and slopes d0, d1 at
/// fraction t in [0, 1].
#[inline]
pub fn hermite(t: f64, h: f64, y0: f64, y1: f64, d0: f64, d1: f64) -> f64 {
    let s = 1.0 - t;
    let h00 = (1.0 + 2.0 * t) * s * s;
    let h10 = t * s * s;
    let h01 = t * t * (3.0 - 2.0 * t);
    let h11 = -t * t * s;
    h00 * y0 + h01 * y1 + h * (h10 * d0 + h11 * d1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Table 3's angles in degrees and both columns.
    const ANGLES: [f64; 6] = [0.0, 15.0, 30.0, 45.0, 50.0, 90.0];
    const LIFT: [f64; 6] = [0.0, 0.2401, 0.4539, 0.5789, 0.296, 0.0329];
    const DRAG: [f64; 6] = [0.0, 0.0428, 0.1875, 0.425, 0.3057, 0.5096];

    #[test]
    fn interior_slope_is_the_weighted_harmonic_mean() {
        // Equal widths: 2 S1 S2 / (S1 + S2).
        assert!((interior(1.0, 1.0, 1.0, 3.0) - 1.5).abs() < 1e-15);
        assert_eq!(interior(1.0, 1.0, 1.0, -3.0), 0.0);
        assert_eq!(interior(1.0, 1.0, 0.0, 3.0), 0.0);
        // Unequal widths (15 deg then 5 deg, as at Table 3's 45 deg point): the
        // secant of the wider interval weighs less, a = (1 + 5/20)/3.
        let a = (1.0 + 5.0 / 20.0) / 3.0;
        let expected = 2.0 * 4.0 / (a * 4.0 + (1.0 - a) * 2.0);
        assert!((interior(15.0, 5.0, 2.0, 4.0) - expected).abs() < 1e-15);
    }

    #[test]
    fn table_3_slopes_worked_by_hand() {
        let d = slopes(&ANGLES, &LIFT, EndSlope::Odd, EndSlope::OneSided);
        // Odd at 0: the first secant, 0.2401 / 15 per degree.
        assert!((d[0] - 0.2401 / 15.0).abs() < 1e-15);
        // 15 deg, equal widths: the harmonic mean of 0.016007 and 0.014253.
        let (s1, s2) = (0.2401 / 15.0, (0.4539 - 0.2401) / 15.0);
        assert!((d[1] - 2.0 * s1 * s2 / (s1 + s2)).abs() < 1e-15);
        // The lift peak at 45 deg and the stall's turn: flat there.
        assert_eq!(d[3], 0.0);
        // At 90 deg the one-sided difference has the wrong sign: 0.
        assert_eq!(d[5], 0.0);
        let d = slopes(&ANGLES, &DRAG, EndSlope::Even, EndSlope::Even);
        assert_eq!((d[0], d[3], d[4], d[5]), (0.0, 0.0, 0.0, 0.0));
        assert!(d[1] > 0.0 && d[2] > 0.0);
    }

    #[test]
    fn one_sided_end_is_limited_where_the_data_turn() {
        // Secants 1 then -10 over equal widths: the formula gives 6.5, over 3 x 1.
        let x = [0.0, 1.0, 2.0];
        let d = slopes(
            &x,
            &[0.0, 1.0, -9.0],
            EndSlope::OneSided,
            EndSlope::OneSided,
        );
        assert_eq!(d[0], 3.0);
        // Secants 1 then 3: (3 x 1 - 3) / 2 = 0 (the sign test, not the limiter).
        let d = slopes(&x, &[0.0, 1.0, 4.0], EndSlope::OneSided, EndSlope::OneSided);
        assert_eq!(d[0], 0.0);
        // The last point mirrors the first: secants, read backwards, 3 then 1.
        assert!((d[2] - (3.0 * 3.0 - 1.0) / 2.0).abs() < 1e-15);
        // Two points: the secant.
        let d = slopes(
            &[0.0, 2.0],
            &[1.0, 5.0],
            EndSlope::OneSided,
            EndSlope::OneSided,
        );
        assert_eq!(d, vec![2.0, 2.0]);
        assert_eq!(
            slopes(&[0.0], &[1.0], EndSlope::Even, EndSlope::Even),
            vec![0.0]
        );
    }

    #[test]
    fn hermite_meets_its_ends_and_their_slopes() {
        let (h, y0, y1, d0, d1) = (2.0, 1.0, 3.0, 0.5, -0.25);
        assert!((hermite(0.0, h, y0, y1, d0, d1) - y0).abs() < 1e-15);
        assert!((hermite(1.0, h, y0, y1, d0, d1) - y1).abs() < 1e-15);
        let e = 1e-6;
        let slope = |t: f64| {
            (hermite(t + e, h, y0, y1, d0, d1) - hermite(t - e, h, y0, y1, d0, d1)) / (2.0 * e * h)
        };
        assert!((slope(0.0) - d0).abs() < 1e-8);
        assert!((slope(1.0) - d1).abs() < 1e-8);
    }
}

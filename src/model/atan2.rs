//! A fast four-quadrant arctangent for the force model's hot path (the rudder's drift
//! angle beta_R of Eq. (50)), within about one unit in the last place of `f64::atan2`.
//!
//! The ratio of the smaller to the larger of |y|, |x| lies in [0, 1]; above tan(pi/8) it
//! is mapped to (r - 1)/(r + 1) around pi/4, formed from y and x with one division.
//! On |u| <= tan(pi/8), atan(u) = u + u s P(s) with s = u^2, where P is a degree-10
//! Chebyshev fit of (atan(u)/u - 1)/s (its error, 5e-17, is far below the rounding).

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

const TAN_PI_8: f64 = 0.414_213_562_373_095_03;

/// P(s) = sum c_k s^k, fitted on 0 <= s <= tan^2(pi/8).
const P: [f64; 11] = [
    -0.333_333_333_333_333_3,
    0.199_999_999_999_955_2,
    -0.142_857_142_846_665_42,
    0.111_111_110_152_563_61,
    -0.090_909_045_781_239_03,
    0.076_921_831_908_260_87,
    -0.066_645_114_473_819_48,
    0.058_581_489_128_022_1,
    -0.050_854_497_379_402_6,
    0.039_231_658_295_587_19,
    -0.019_176_887_119_062_26,
];

/// atan2(y, x) in [-pi, pi], with the signs and special cases of `f64::atan2`.
pub fn atan2(y: f64, x: f64) -> f64 {
    if !(x.is_finite() && y.is_finite()) || (x == 0.0 && y == 0.0) {
        return y.atan2(x);
    }
    let (ax, ay) = (x.abs(), y.abs());
    let (small, large) = if ay > ax { (ax, ay) } else { (ay, ax) };
    let (u, base) = if small > TAN_PI_8 * large {
        ((small - large) / (small + large), FRAC_PI_4)
    } else {
        (small / large, 0.0)
    };
    let s = u * u;
    // Estrin's scheme: short dependency chains instead of one long Horner chain.
    let s2 = s * s;
    let s4 = s2 * s2;
    let s8 = s4 * s4;
    let low = (P[0] + P[1] * s) + (P[2] + P[3] * s) * s2;
    let middle = (P[4] + P[5] * s) + (P[6] + P[7] * s) * s2;
    let high = (P[8] + P[9] * s) + P[10] * s2;
    let polynomial = low + middle * s4 + high * s8;
    let mut angle = base + (u + u * s * polynomial);
    if ay > ax {
        angle = FRAC_PI_2 - angle;
    }
    if x < 0.0 {
        angle = PI - angle;
    }
    angle.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Units in the last place between a and b.
    fn ulps(a: f64, b: f64) -> f64 {
        let unit = (f64::EPSILON * b.abs()).max(f64::MIN_POSITIVE);
        (a - b).abs() / unit
    }

    #[test]
    fn agrees_with_the_standard_library_to_about_one_ulp() {
        let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst: f64 = 0.0;
        for _ in 0..1_000_000 {
            // Magnitudes over twelve decades and every sign.
            let y = (next() - 0.5) * 10f64.powf(12.0 * next() - 6.0);
            let x = (next() - 0.5) * 10f64.powf(12.0 * next() - 6.0);
            worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
        }
        assert!(worst <= 2.0, "{worst} ulps");
    }

    #[test]
    fn quadrants_axes_and_special_cases() {
        let cases = [
            (0.0, 1.0),
            (-0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (1.0, 1.0),
            (1.0, -1.0),
            (-1.0, -1.0),
            (TAN_PI_8, 1.0),
            (1e-300, 1.0),
            (1.0, 1e-300),
            (0.0, 0.0),
            (0.0, -0.0),
            (f64::INFINITY, 1.0),
            (1.0, f64::NEG_INFINITY),
        ];
        for (y, x) in cases {
            let (ours, std) = (atan2(y, x), y.atan2(x));
            assert!(ulps(ours, std) <= 1.0, "atan2({y}, {x}): {ours} vs {std}");
            assert_eq!(
                ours.is_sign_negative(),
                std.is_sign_negative(),
                "({y}, {x})"
            );
        }
        assert!(atan2(f64::NAN, 1.0).is_nan());
    }
}

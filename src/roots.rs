//! Bracketed root finding (Illinois variant of regula falsi): robust like bisection,
//! superlinear near a simple root.

/// A root of `f` in [a, b], where f(a) and f(b) differ in sign; None if they do not.
/// Stops when the bracket is narrower than `tolerance` or f is exactly zero.
pub fn find_root(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, tolerance: f64) -> Option<f64> {
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (f(a), f(b));
    if !(fa.is_finite() && fb.is_finite()) || fa * fb > 0.0 {
        return None;
    }
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    let mut side = 0;
    for _ in 0..200 {
        let c = (a * fb - b * fa) / (fb - fa);
        let c = if c.is_finite() && c > a.min(b) && c < a.max(b) {
            c
        } else {
            0.5 * (a + b)
        };
        let fc = f(c);
        if !fc.is_finite() {
            return None;
        }
        if fc == 0.0 || (b - a).abs() < tolerance {
            return Some(c);
        }
        if fc * fb < 0.0 {
            a = b;
            fa = fb;
            side = 0;
        } else {
            // The same end stayed twice: halve its weight (Illinois).
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        b = c;
        fb = fc;
    }
    Some(0.5 * (a + b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_and_rejects_bad_brackets() {
        let root = find_root(|x| x * x - 2.0, 0.0, 3.0, 1e-13).unwrap_or(f64::NAN);
        assert!((root - 2f64.sqrt()).abs() < 1e-12);
        let root = find_root(|x| (x - 1.0).powi(3), -5.0, 2.0, 1e-12).unwrap_or(f64::NAN);
        assert!((root - 1.0).abs() < 1e-4);
        assert_eq!(find_root(|x| x * x + 1.0, -1.0, 1.0, 1e-9), None);
    }
}

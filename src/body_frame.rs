//! Body axes to earth axes as drawn: Eqs. (1)-(2) as one affine map (glam), from body
//! coordinates (x forward, y to starboard, origin at midship) to the drawing's
//! coordinates [y0, x0] (y0 to the right, x0 up, as in the paper's trajectory figures).

use glam::{DAffine2, DMat2, DVec2};

/// The map placing midship at (x0, y0) with heading psi (positive to starboard).
///
/// A body point (x, y) lands at y0 + x sin(psi) + y cos(psi) to the right and
/// x0 + x cos(psi) - y sin(psi) up: Eqs. (1)-(2) with the drawing's axes swapped, so
/// the map is a rotation followed by a reflection (determinant -1).
pub fn body_to_drawing(x0_m: f64, y0_m: f64, psi_rad: f64) -> DAffine2 {
    let (sin, cos) = psi_rad.sin_cos();
    DAffine2::from_mat2_translation(
        DMat2::from_cols(DVec2::new(sin, cos), DVec2::new(cos, -sin)),
        DVec2::new(y0_m, x0_m),
    )
}

/// A body-axes point [x, y] placed by `frame`, as a drawing point.
pub fn place(frame: &DAffine2, body: [f64; 2]) -> [f64; 2] {
    frame.transform_point2(DVec2::from_array(body)).to_array()
}

/// A body-axes vector [x, y] turned by `frame` (no translation).
pub fn turn(frame: &DAffine2, body: [f64; 2]) -> [f64; 2] {
    frame.transform_vector2(DVec2::from_array(body)).to_array()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn heading_zero_points_the_bow_up_and_starboard_right() {
        let frame = body_to_drawing(100.0, 50.0, 0.0);
        assert_eq!(place(&frame, [10.0, 0.0]), [50.0, 110.0]);
        assert_eq!(place(&frame, [0.0, 5.0]), [55.0, 100.0]);
        assert_eq!(turn(&frame, [1.0, 0.0]), [0.0, 1.0]);
    }

    #[test]
    fn heading_90_points_the_bow_right_and_starboard_down() {
        let frame = body_to_drawing(0.0, 0.0, FRAC_PI_2);
        let bow = place(&frame, [10.0, 0.0]);
        assert!((bow[0] - 10.0).abs() < 1e-12 && bow[1].abs() < 1e-12);
        let starboard = place(&frame, [0.0, 5.0]);
        assert!(starboard[0].abs() < 1e-12 && (starboard[1] + 5.0).abs() < 1e-12);
        assert!((frame.matrix2.determinant() + 1.0).abs() < 1e-12);
    }
}

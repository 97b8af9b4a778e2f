//! Where a mechanism's force acts on the centreline: its centre of action
//! x = N / Y from midship (a force Y at x has the moment N = x Y about midship, the
//! reference point of Eqs. (12)-(14)).

use crate::model::Force3;

/// A point farther than this many ship lengths from midship is no point to draw:
/// the mechanism is then shown as a pure moment (a couple).
pub const COUPLE_LENGTHS: f64 = 10.0;

/// Where an arrow for a force goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ActionPoint {
    /// x = N / Y lies on the hull (|x| <= L/2).
    OnHull { x_m: f64 },
    /// x = N / Y lies beyond the bow or stern; the arrow is drawn at that end.
    BeyondHull { x_m: f64, drawn_at_m: f64 },
    /// No side force to speak of (|N| >= 10 L |Y|): the moment N as a curved arrow,
    /// any force X along the centreline at midship.
    Couple,
    /// Neither side force nor moment (resistance): X along the centreline at midship.
    AxialOnly,
}

impl ActionPoint {
    /// Where along the centreline the arrow is drawn, from midship.
    pub fn drawn_x_m(self) -> f64 {
        match self {
            ActionPoint::OnHull { x_m } => x_m,
            ActionPoint::BeyondHull { drawn_at_m, .. } => drawn_at_m,
            ActionPoint::Couple | ActionPoint::AxialOnly => 0.0,
        }
    }

    /// The true centre of action N / Y, where there is one.
    pub fn x_m(self) -> Option<f64> {
        match self {
            ActionPoint::OnHull { x_m } | ActionPoint::BeyondHull { x_m, .. } => Some(x_m),
            ActionPoint::Couple | ActionPoint::AxialOnly => None,
        }
    }
}

/// The centre of action of `force` on a hull of length `length_m`.
pub fn centre_of_action(force: Force3, length_m: f64) -> ActionPoint {
    let (y, n) = (force.y_n, force.n_n_m);
    if y == 0.0 && n == 0.0 {
        return ActionPoint::AxialOnly;
    }
    if n.abs() >= COUPLE_LENGTHS * length_m * y.abs() {
        return ActionPoint::Couple;
    }
    let x_m = n / y;
    let half = 0.5 * length_m;
    if x_m.abs() <= half {
        ActionPoint::OnHull { x_m }
    } else {
        ActionPoint::BeyondHull {
            x_m,
            drawn_at_m: half.copysign(x_m),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rules_for_on_beyond_and_without_side_force() {
        let l = 290.0;
        assert_eq!(
            centre_of_action(Force3::new(1.0, 1000.0, 100_000.0), l),
            ActionPoint::OnHull { x_m: 100.0 }
        );
        assert_eq!(
            centre_of_action(Force3::new(0.0, -1000.0, 200_000.0), l),
            ActionPoint::BeyondHull {
                x_m: -200.0,
                drawn_at_m: -145.0
            }
        );
        // 10 L = 2900 m: a point farther out is a couple.
        assert_eq!(
            centre_of_action(Force3::new(0.0, 1.0, 2900.0), l),
            ActionPoint::Couple
        );
        assert_eq!(
            centre_of_action(Force3::new(0.0, 1.0, 2899.0), l).x_m(),
            Some(2899.0)
        );
        assert_eq!(
            centre_of_action(Force3::new(0.0, 0.0, 5.0), l),
            ActionPoint::Couple
        );
        assert_eq!(
            centre_of_action(Force3::new(-7.0, 0.0, 0.0), l),
            ActionPoint::AxialOnly
        );
        assert_eq!(ActionPoint::Couple.drawn_x_m(), 0.0);
    }
}

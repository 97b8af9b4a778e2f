//! Where a mechanism's force acts on the centreline: its centre of action
//! x = N / Y from midship (a force Y at x has the moment N = x Y about midship, the
//! reference point of Eqs. (12)-(14)).
//!
//! x = N / Y means something only where Y does: with next to no side force (a
//! straight run's first seconds) the quotient of two small numbers can land anywhere
//! (x = -176 m at t = 0 of a zigzag). So a centre is given only to a side force worth
//! drawing, [`Significance`], judged against the largest force of the run drawn.

use crate::model::Force3;
use crate::simulation::history::History;

use super::instant::MechanismForces;

/// A point farther than this many ship lengths from midship is no point to draw:
/// the mechanism is then shown as a pure moment (a couple).
pub const COUPLE_LENGTHS: f64 = 10.0;

/// A side force (a moment) is worth drawing from this fraction of the run's largest
/// force |(X, Y)| (largest moment |N|) on: its arrow is then at least this fraction
/// of the longest arrow.
pub const SIGNIFICANT_FRACTION: f64 = 0.05;

/// The smallest side force that gets a centre of action and the smallest moment that
/// is drawn as a couple.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Significance {
    pub side_force_n: f64,
    pub moment_n_m: f64,
}

impl Significance {
    /// Every nonzero side force and moment counts (the bare rule x = N / Y).
    pub const ALL: Significance = Significance {
        side_force_n: 0.0,
        moment_n_m: 0.0,
    };

    /// [`SIGNIFICANT_FRACTION`] of the largest force and moment.
    pub fn of_largest(largest: LargestForces) -> Self {
        Self {
            side_force_n: SIGNIFICANT_FRACTION * largest.force_n,
            moment_n_m: SIGNIFICANT_FRACTION * largest.moment_n_m,
        }
    }
}

/// The largest |(X, Y)| and |N| of any mechanism or the total.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LargestForces {
    pub force_n: f64,
    pub moment_n_m: f64,
}

impl LargestForces {
    /// Over every sample of a history (non-finite values left out).
    pub fn of_history(history: &History) -> Self {
        history
            .samples
            .iter()
            .map(|s| Self::of_forces(&MechanismForces::of_sample(s)))
            .fold(Self::default(), Self::max)
    }

    /// Over the mechanisms and the total of one instant.
    pub fn of_forces(forces: &MechanismForces) -> Self {
        let finite_max = |a: f64, b: f64| if b.is_finite() { a.max(b) } else { a };
        forces
            .0
            .iter()
            .chain([&forces.total()])
            .fold(Self::default(), |m, f| Self {
                force_n: finite_max(m.force_n, f.x_n.hypot(f.y_n)),
                moment_n_m: finite_max(m.moment_n_m, f.n_n_m.abs()),
            })
    }

    /// The larger of each.
    pub fn max(self, other: Self) -> Self {
        Self {
            force_n: self.force_n.max(other.force_n),
            moment_n_m: self.moment_n_m.max(other.moment_n_m),
        }
    }
}

/// Where an arrow for a force goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ActionPoint {
    /// x = N / Y lies on the hull (|x| <= L/2).
    OnHull { x_m: f64 },
    /// x = N / Y lies beyond the bow or stern; the arrow is drawn at that end.
    BeyondHull { x_m: f64, drawn_at_m: f64 },
    /// No side force worth a centre (or |N| >= 10 L |Y|), and a moment worth drawing:
    /// the moment N as a curved arrow, the force (X, Y) at midship.
    Couple,
    /// Neither a side force nor a moment worth drawing (resistance; a straight run):
    /// the force at midship, no centre and no couple.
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

/// The centre of action of `force` on a hull of length `length_m`: a side force of at
/// least `significance.side_force_n` (and nonzero) acts at x = N / Y; otherwise a
/// moment of at least `significance.moment_n_m` (and nonzero) is a couple.
pub fn centre_of_action(force: Force3, length_m: f64, significance: Significance) -> ActionPoint {
    let (y, n) = (force.y_n, force.n_n_m);
    let worth = |value: f64, least: f64| value != 0.0 && value.abs() >= least;
    let side = worth(y, significance.side_force_n);
    let moment = worth(n, significance.moment_n_m);
    if !side || n.abs() >= COUPLE_LENGTHS * length_m * y.abs() {
        return if moment {
            ActionPoint::Couple
        } else {
            ActionPoint::AxialOnly
        };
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
        let all = Significance::ALL;
        assert_eq!(
            centre_of_action(Force3::new(1.0, 1000.0, 100_000.0), l, all),
            ActionPoint::OnHull { x_m: 100.0 }
        );
        assert_eq!(
            centre_of_action(Force3::new(0.0, -1000.0, 200_000.0), l, all),
            ActionPoint::BeyondHull {
                x_m: -200.0,
                drawn_at_m: -145.0
            }
        );
        // 10 L = 2900 m: a point farther out is a couple.
        assert_eq!(
            centre_of_action(Force3::new(0.0, 1.0, 2900.0), l, all),
            ActionPoint::Couple
        );
        assert_eq!(
            centre_of_action(Force3::new(0.0, 1.0, 2899.0), l, all).x_m(),
            Some(2899.0)
        );
        assert_eq!(
            centre_of_action(Force3::new(0.0, 0.0, 5.0), l, all),
            ActionPoint::Couple
        );
        assert_eq!(
            centre_of_action(Force3::new(-7.0, 0.0, 0.0), l, all),
            ActionPoint::AxialOnly
        );
        assert_eq!(ActionPoint::Couple.drawn_x_m(), 0.0);
    }

    #[test]
    fn a_side_force_too_small_to_draw_gets_no_centre() {
        let l = 290.0;
        // A run whose largest force is 2 MN and largest moment 300 MN m: side forces
        // from 100 kN and moments from 15 MN m on count.
        let significance = Significance::of_largest(LargestForces {
            force_n: 2e6,
            moment_n_m: 3e8,
        });
        assert_eq!(significance.side_force_n, 1e5);
        assert_eq!(significance.moment_n_m, 1.5e7);
        // Y = 2 kN, N = -352 kN m: x = N / Y would be -176 m, a point the size of the
        // force does not support; the moment is too small for a couple too.
        let start = Force3::new(-5e5, 2e3, -3.52e5);
        assert_eq!(
            centre_of_action(start, l, Significance::ALL).x_m(),
            Some(-176.0)
        );
        assert_eq!(
            centre_of_action(start, l, significance),
            ActionPoint::AxialOnly
        );
        // The same small side force under a moment worth drawing: a couple.
        assert_eq!(
            centre_of_action(Force3::new(0.0, 2e3, 4e7), l, significance),
            ActionPoint::Couple
        );
        // From 100 kN on the side force has its centre.
        assert_eq!(
            centre_of_action(Force3::new(0.0, 1e5, -1e7), l, significance),
            ActionPoint::OnHull { x_m: -100.0 }
        );
        assert_eq!(
            centre_of_action(Force3::new(0.0, 0.99e5, -1e7), l, significance),
            ActionPoint::AxialOnly
        );
    }
}

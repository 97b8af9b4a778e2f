//! Rudder forces with hull and propeller interaction, Eqs. (47)-(57).

use super::atan2::atan2;
use super::pchip::{self, EndSlope};
use super::{Force3, Velocity};
use crate::units::sign_or_plus;
use std::f64::consts::PI;

/// How Table 3 is read between its points (Sect. 2.2.7: the rudder's coefficients
/// "must be approximated by multiple piecewise analytical functions or simple tabular
/// interpolation").
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum TableReading {
    /// Straight lines between the points.
    #[default]
    Linear,
    /// The shape-preserving piecewise cubic of [`super::pchip`] (Fritsch and Carlson
    /// 1980): smooth where the points are, flat at the stall's peak, never outside
    /// the range of an interval's two points.
    Pchip,
}

/// Lift and drag coefficients C_LR0, C_DR0 at u_p/ubar_R = 0 (Table 3), tabulated
/// for 0..90 deg and extended by symmetry to all effective angles. The cubic's
/// slopes are computed once here, so the fields are private: they could not go stale.
#[derive(Debug, Clone, PartialEq)]
pub struct RudderTable {
    delta_e_rad: Vec<f64>,
    lift: Vec<f64>,
    drag: Vec<f64>,
    reading: TableReading,
    /// d C_LR0 / d delta_e and d C_DR0 / d delta_e at the points (per radian), for
    /// [`TableReading::Pchip`]; empty for the linear reading.
    lift_slopes: Vec<f64>,
    drag_slopes: Vec<f64>,
}

impl RudderTable {
    /// The table of (delta_e, C_LR0, C_DR0) points, angles increasing from 0 to
    /// 90 deg, read as `reading` says. The cubic's end slopes come from the table's
    /// symmetries: lift is odd through 0 at 0 deg and drag even about 0 and 90 deg;
    /// at 90 deg the mirrored lift jumps sign, so its slope there uses the data only.
    pub fn new(
        delta_e_rad: Vec<f64>,
        lift: Vec<f64>,
        drag: Vec<f64>,
        reading: TableReading,
    ) -> Self {
        let (lift_slopes, drag_slopes) = match reading {
            TableReading::Linear => (Vec::new(), Vec::new()),
            TableReading::Pchip => (
                pchip::slopes(&delta_e_rad, &lift, EndSlope::Odd, EndSlope::OneSided),
                pchip::slopes(&delta_e_rad, &drag, EndSlope::Even, EndSlope::Even),
            ),
        };
        Self {
            delta_e_rad,
            lift,
            drag,
            reading,
            lift_slopes,
            drag_slopes,
        }
    }

    /// The same points read another way.
    pub fn with_reading(&self, reading: TableReading) -> Self {
        Self::new(
            self.delta_e_rad.clone(),
            self.lift.clone(),
            self.drag.clone(),
            reading,
        )
    }

    /// The table's angles delta_e, radians.
    pub fn angles_rad(&self) -> &[f64] {
        &self.delta_e_rad
    }

    /// C_LR0 at the table's angles.
    pub fn lift(&self) -> &[f64] {
        &self.lift
    }

    /// C_DR0 at the table's angles.
    pub fn drag(&self) -> &[f64] {
        &self.drag
    }

    pub fn reading(&self) -> TableReading {
        self.reading
    }

    /// (C_LR0, C_DR0) at delta_e in (-pi, pi]. Lift is odd and drag even in delta_e;
    /// for flow from astern (|delta_e| > 90 deg) the table is mirrored:
    /// C_L(d) = -C_L(180 deg - d), C_D(d) = C_D(180 deg - d).
    #[inline]
    pub fn coefficients(&self, delta_e_rad: f64) -> (f64, f64) {
        let magnitude = delta_e_rad.abs().min(PI);
        let (angle, lift_sign) = if magnitude <= 0.5 * PI {
            (magnitude, 1.0)
        } else {
            (PI - magnitude, -1.0)
        };
        let (lift, drag) = self.interpolate(angle);
        (lift * lift_sign * sign_or_plus(delta_e_rad), drag)
    }

    /// The table read between its points, held constant beyond its ends.
    fn interpolate(&self, angle_rad: f64) -> (f64, f64) {
        let points = &self.delta_e_rad;
        let n = points.len().min(self.lift.len()).min(self.drag.len());
        if n == 0 {
            return (0.0, 0.0);
        }
        let last = n - 1;
        if angle_rad <= points[0] {
            return (self.lift[0], self.drag[0]);
        }
        if angle_rad >= points[last] {
            return (self.lift[last], self.drag[last]);
        }
        // A forward scan: the table is short, and successive calls land in the same
        // interval, so the branches predict well.
        let upper = points[..n]
            .iter()
            .position(|&p| p > angle_rad)
            .unwrap_or(last)
            .min(last);
        let lower = upper - 1;
        let width = points[upper] - points[lower];
        let fraction = (angle_rad - points[lower]) / width;
        match self.reading {
            TableReading::Linear => {
                let lerp =
                    |values: &[f64]| values[lower] + fraction * (values[upper] - values[lower]);
                (lerp(&self.lift), lerp(&self.drag))
            }
            TableReading::Pchip => {
                let cubic = |values: &[f64], slopes: &[f64]| {
                    pchip::hermite(
                        fraction,
                        width,
                        values[lower],
                        values[upper],
                        slopes[lower],
                        slopes[upper],
                    )
                };
                (
                    cubic(&self.lift, &self.lift_slopes),
                    cubic(&self.drag, &self.drag_slopes),
                )
            }
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Rudder {
    pub area_m2: f64,
    pub chord_m: f64,
    pub in_slipstream: bool,
    /// Longitudinal position x_R (negative aft of midship).
    pub x_r_m: f64,
    pub k_hr: f64,
    pub k_pr: f64,
    pub k_lr: f64,
    pub k_dr: f64,
    pub k_nr: f64,
    pub table: RudderTable,
}

/// What the propeller hands to the rudder: its inflow, thrust and size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PropellerWash {
    pub inflow_m_s: f64,
    pub thrust_n: f64,
    pub diameter_m: f64,
    pub disk_area_m2: f64,
}

/// The flow at the rudder and the forces it makes at one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RudderState {
    /// ubar_R of Eq. (54).
    pub mean_axial_speed_m_s: f64,
    /// v_R of Eq. (47).
    pub transverse_speed_m_s: f64,
    /// delta_e = delta + beta_R, wrapped to (-pi, pi].
    pub effective_angle_rad: f64,
    /// u_p / ubar_R clamped to [0, 1], the factor of Eqs. (55)-(57).
    pub slipstream_ratio: f64,
    pub lift_coefficient: f64,
    pub drag_coefficient: f64,
    pub force: Force3,
}

impl Rudder {
    /// X_R, Y_R, N_R of Eqs. (47)-(57) at rudder angle delta (positive to port).
    #[inline]
    pub fn evaluate(
        &self,
        velocity: Velocity,
        rudder_angle_rad: f64,
        rudder_wake_fraction: f64,
        wash: PropellerWash,
        water_density_kg_m3: f64,
    ) -> RudderState {
        let Velocity {
            u_m_s: u,
            v_m_s: v,
            r_rad_s: r,
        } = velocity;
        let s = sign_or_plus(u);
        let u_p = wash.inflow_m_s;
        // Eq. (47): hull-rectified flow at the rudder outside the slipstream.
        let u_r = (1.0 - rudder_wake_fraction) * u;
        let v_r = (v + r * self.x_r_m) * self.k_hr;
        // Eqs. (51)-(53): slipstream speed and contracted diameter at the rudder.
        // The divisions by constants become products with reciprocals that do not wait
        // for the thrust: they are off the evaluation's longest chain of operations.
        let thrust_factor = s * 2.0 / (water_density_kg_m3 * wash.disk_area_m2);
        let per_area = 1.0 / self.area_m2;
        let loading = u_p * u_p + thrust_factor * wash.thrust_n;
        let induced_far = s * loading.max(0.0).sqrt() - u_p;
        let u_rp = u_p + ((self.k_pr - 0.5) * s + 0.5) * induced_far;
        let slipstream_diameter = if u_rp == 0.0 {
            wash.diameter_m
        } else {
            wash.diameter_m * ((u_p + 0.5 * induced_far) / u_rp).max(0.0).sqrt()
        };
        let slipstream_area = if self.in_slipstream {
            self.area_m2.min(slipstream_diameter * self.chord_m)
        } else {
            0.0
        };
        // Eq. (54): area-weighted mean of u|u| over the rudder.
        let mean_square = (slipstream_area * u_rp * u_rp.abs()
            + (self.area_m2 - slipstream_area) * u_r * u_r.abs())
            * per_area;
        let ubar_r = sign_or_plus(mean_square) * mean_square.abs().sqrt();
        let beta_r = atan2(-v_r, ubar_r);
        let effective_angle = wrap_angle(rudder_angle_rad + beta_r);
        let ratio = if ubar_r == 0.0 {
            if u_p != 0.0 { 1.0 } else { 0.0 }
        } else {
            (u_p / ubar_r).clamp(0.0, 1.0)
        };
        // Eqs. (55)-(56).
        let (lift0, drag0) = self.table.coefficients(effective_angle);
        let lift = (1.0 + self.k_lr * ratio) * lift0;
        let drag = (1.0 + self.k_dr * ratio) * drag0;
        // Eqs. (48)-(49) and (57).
        let speed_squared = ubar_r * ubar_r + v_r * v_r;
        let dynamic = 0.5 * water_density_kg_m3 * self.area_m2 * speed_squared;
        // sin beta_R and cos beta_R from the sides of the flow triangle; without flow
        // the forces vanish whatever the pair.
        let (sin_b, cos_b) = if speed_squared > 0.0 {
            let speed = speed_squared.sqrt();
            (-v_r / speed, ubar_r / speed)
        } else {
            (0.0, 1.0)
        };
        let x = dynamic * (lift * sin_b - drag * cos_b);
        let y = dynamic * (lift * cos_b + drag * sin_b);
        let n = (1.0 - self.k_nr * ratio) * y * self.x_r_m;
        RudderState {
            mean_axial_speed_m_s: ubar_r,
            transverse_speed_m_s: v_r,
            effective_angle_rad: effective_angle,
            slipstream_ratio: ratio,
            lift_coefficient: lift,
            drag_coefficient: drag,
            force: Force3::new(x, y, n),
        }
    }
}

/// Wraps an angle to (-pi, pi].
pub fn wrap_angle(angle_rad: f64) -> f64 {
    let shifted = angle_rad + PI;
    // The remainder is the identity on [0, 2 pi), where nearly every call lands.
    let reduced = if (0.0..2.0 * PI).contains(&shifted) {
        shifted
    } else {
        shifted.rem_euclid(2.0 * PI)
    };
    let wrapped = reduced - PI;
    if wrapped <= -PI {
        wrapped + 2.0 * PI
    } else {
        wrapped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ANGLES_DEG: [f64; 6] = [0.0, 15.0, 30.0, 45.0, 50.0, 90.0];
    const LIFT: [f64; 6] = [0.0, 0.2401, 0.4539, 0.5789, 0.296, 0.0329];
    const DRAG: [f64; 6] = [0.0, 0.0428, 0.1875, 0.425, 0.3057, 0.5096];

    /// Table 3 of the paper, read as `reading` says.
    fn table_read(reading: TableReading) -> RudderTable {
        RudderTable::new(
            ANGLES_DEG.iter().map(|d| d.to_radians()).collect(),
            LIFT.to_vec(),
            DRAG.to_vec(),
            reading,
        )
    }

    fn table() -> RudderTable {
        table_read(TableReading::Linear)
    }

    /// Both columns at `steps` + 1 angles across each interval of the table, ends
    /// included: (interval index, lift, drag) per sample.
    fn sampled(t: &RudderTable, steps: usize) -> Vec<(usize, f64, f64)> {
        let mut out = Vec::new();
        for (k, pair) in ANGLES_DEG.windows(2).enumerate() {
            for i in 0..=steps {
                let deg = pair[0] + (pair[1] - pair[0]) * i as f64 / steps as f64;
                let (lift, drag) = t.coefficients(deg.to_radians());
                out.push((k, lift, drag));
            }
        }
        out
    }

    #[test]
    fn the_cubic_reading_passes_through_every_point() {
        let t = table_read(TableReading::Pchip);
        for ((deg, lift), drag) in ANGLES_DEG.iter().zip(LIFT).zip(DRAG) {
            let (l, d) = t.coefficients(deg.to_radians());
            assert!((l - lift).abs() < 1e-14, "C_LR0({deg}) = {l}, not {lift}");
            assert!((d - drag).abs() < 1e-14, "C_DR0({deg}) = {d}, not {drag}");
        }
    }

    #[test]
    fn the_cubic_reading_is_monotone_with_no_extremum_inside_an_interval() {
        let t = table_read(TableReading::Pchip);
        let samples = sampled(&t, 400);
        for column in [0usize, 1] {
            let (values, name) = if column == 0 {
                (&LIFT, "C_LR0")
            } else {
                (&DRAG, "C_DR0")
            };
            for (k, pair) in values.windows(2).enumerate() {
                let direction = (pair[1] - pair[0]).signum();
                let curve: Vec<f64> = samples
                    .iter()
                    .filter(|s| s.0 == k)
                    .map(|s| if column == 0 { s.1 } else { s.2 })
                    .collect();
                // Monotone in the data's direction: no step goes back, so no
                // extremum lies inside and the curve stays between the two points.
                for step in curve.windows(2) {
                    assert!(
                        (step[1] - step[0]) * direction >= -1e-15,
                        "{name} turns inside {}..{} deg",
                        ANGLES_DEG[k],
                        ANGLES_DEG[k + 1]
                    );
                }
                let (low, high) = (pair[0].min(pair[1]), pair[0].max(pair[1]));
                assert!(curve.iter().all(|&v| v >= low - 1e-15 && v <= high + 1e-15));
            }
        }
    }

    #[test]
    fn the_cubic_reading_bends_as_the_points_do() {
        // The lift points are concave up to the peak, the drag points convex: the
        // cubic lies above the chord for lift and below it for drag between 0 and
        // 30 deg; at 5 deg the drag is less than half the straight line's.
        let linear = table();
        let cubic = table_read(TableReading::Pchip);
        for deg in [5.0f64, 10.0, 20.0, 25.0] {
            let (l_lin, d_lin) = linear.coefficients(deg.to_radians());
            let (l_cub, d_cub) = cubic.coefficients(deg.to_radians());
            assert!(l_cub > l_lin && d_cub < d_lin, "at {deg} deg");
        }
        let (_, d5) = cubic.coefficients(5f64.to_radians());
        let (_, d5_linear) = linear.coefficients(5f64.to_radians());
        assert!(d5 < 0.5 * d5_linear, "C_DR0(5) = {d5} against {d5_linear}");
    }

    #[test]
    fn the_cubic_reading_keeps_the_symmetries() {
        let t = table_read(TableReading::Pchip);
        let at = |deg: f64| t.coefficients(deg.to_radians());
        let (l, d) = at(22.5);
        assert_eq!(at(-22.5), (-l, d));
        let (l160, d160) = at(160.0);
        let (l20, d20) = at(20.0);
        assert!((l160 + l20).abs() < 1e-12 && (d160 - d20).abs() < 1e-12);
        // Lift odd and drag even through 0 deg with no kink: one slope either side.
        let e = 1e-7f64;
        let (l_plus, d_plus) = at(e.to_degrees());
        assert!((l_plus / e - 0.2401 / 15f64.to_radians()).abs() < 1e-5);
        assert!(d_plus / e < 1e-5);
        assert_eq!(t.with_reading(TableReading::Linear), table());
    }

    fn rudder() -> Rudder {
        Rudder {
            area_m2: 73.5,
            chord_m: 7.15,
            in_slipstream: true,
            x_r_m: -145.0,
            k_hr: 1.0,
            k_pr: 0.87,
            k_lr: 5.3,
            k_dr: 2.5,
            k_nr: 0.12,
            table: table(),
        }
    }

    #[test]
    fn table_symmetries() {
        let t = table();
        let at = |deg: f64| t.coefficients(deg.to_radians());
        let (l, d) = at(22.5);
        assert!((l - 0.5 * (0.2401 + 0.4539)).abs() < 1e-12);
        assert!((d - 0.5 * (0.0428 + 0.1875)).abs() < 1e-12);
        assert_eq!(at(-22.5), (-l, d));
        // Flow from astern: mirrored about 90 deg with the lift reversed.
        let (l160, d160) = at(160.0);
        let (l20, d20) = at(20.0);
        assert!((l160 + l20).abs() < 1e-12 && (d160 - d20).abs() < 1e-12);
        let (lm160, _) = at(-160.0);
        assert!((lm160 - l20).abs() < 1e-12);
        assert!((at(180.0).0).abs() < 1e-12);
    }

    #[test]
    fn wrap_angle_range() {
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.3) - 0.3).abs() < 1e-12);
    }

    #[test]
    fn straight_ahead_slipstream_worked_by_hand() {
        // u = 5 m/s, w_R = 0.37, u_p = 3.15, thrust 1 MN, delta = 10 deg to port.
        let r = rudder();
        let area0 = 0.25 * PI * 7.91 * 7.91;
        let wash = PropellerWash {
            inflow_m_s: 3.15,
            thrust_n: 1.0e6,
            diameter_m: 7.91,
            disk_area_m2: area0,
        };
        let velocity = Velocity {
            u_m_s: 5.0,
            v_m_s: 0.0,
            r_rad_s: 0.0,
        };
        let state = r.evaluate(velocity, 10f64.to_radians(), 0.37, wash, 1025.0);
        let ua = (3.15f64 * 3.15 + 2.0e6 / (1025.0 * area0)).sqrt() - 3.15;
        let urp = 3.15 + 0.87 * ua;
        let drp = 7.91 * ((3.15 + 0.5 * ua) / urp).sqrt();
        let arp = (drp * 7.15).min(73.5);
        let s = (arp * urp * urp + (73.5 - arp) * 3.15 * 3.15) / 73.5;
        let ubar = s.sqrt();
        assert!((state.mean_axial_speed_m_s - ubar).abs() < 1e-12);
        let ratio = 3.15 / ubar;
        assert!((state.slipstream_ratio - ratio).abs() < 1e-12);
        let cl0 = 0.2401 * 10.0 / 15.0;
        let cd0 = 0.0428 * 10.0 / 15.0;
        let q = 0.5 * 1025.0 * 73.5 * s;
        assert!((state.force.y_n - q * (1.0 + 5.3 * ratio) * cl0).abs() < 1e-6);
        assert!((state.force.x_n + q * (1.0 + 2.5 * ratio) * cd0).abs() < 1e-6);
        let n = (1.0 - 0.12 * ratio) * state.force.y_n * -145.0;
        assert!((state.force.n_n_m - n).abs() < 1e-4);
        // Rudder to port pushes the stern to starboard: a yaw moment to port.
        assert!(state.force.n_n_m < 0.0);
    }

    #[test]
    fn outside_the_slipstream_only_hull_wake_counts() {
        let mut r = rudder();
        r.in_slipstream = false;
        let wash = PropellerWash {
            inflow_m_s: 3.15,
            thrust_n: 1.0e6,
            diameter_m: 7.91,
            disk_area_m2: 49.1,
        };
        let velocity = Velocity {
            u_m_s: 5.0,
            v_m_s: 0.0,
            r_rad_s: 0.0,
        };
        let state = r.evaluate(velocity, 0.0, 0.37, wash, 1025.0);
        assert!((state.mean_axial_speed_m_s - 3.15).abs() < 1e-12);
    }
}

//! The ship at an instant, in the drawing's earth axes: its outline to scale, the
//! rudder at its executed angle, the velocity over ground with the drift angle, and
//! the pivot point. Each is a plain function of an instant so that other views (a
//! live conning display) can draw the same ship.

use glam::{DAffine2, DVec2};

use crate::body_frame::{body_to_drawing, place, turn};
use crate::model::motion::ShipState;
use crate::playback::{Instant, pivot_point_m};
use crate::plot::color::Color;
use crate::plot::figure::{Arrow, Axis, Dash, Label, LineStyle, Series, Shape};
use crate::plot::figures::HullOutline;
use crate::plot::figures::style::INK;
use crate::units::{m_s_to_knots, rad_to_deg};

/// The velocity arrow shows how far the ship goes in this time.
pub const VELOCITY_ARROW_S: f64 = 30.0;
/// The rudder is drawn this fraction of Lpp long (longer than its chord, so that its
/// angle reads at the scale of the whole hull).
pub const RUDDER_DRAWN_LENGTHS: f64 = 0.08;
/// The colour of the velocity arrow.
pub const VELOCITY: Color = Color::rgb(0, 110, 60);

/// The body-to-drawing map of a state (Eqs. (1)-(2)).
pub fn frame_of(state: &ShipState) -> DAffine2 {
    body_to_drawing(state.x0_m, state.y0_m, state.psi_rad)
}

/// The axes of a close-up of the ship, north-up: metres east and north of midship,
/// `half_m` each way.
pub fn close_up_axes(half_m: f64) -> (Axis, Axis) {
    (
        Axis::with_range("east of midship (m)", -half_m, half_m),
        Axis::with_range("north of midship (m)", -half_m, half_m),
    )
}

/// Earth points (y0, x0) in a drawing's axes.
pub fn mapped(view: &DAffine2, points: impl Iterator<Item = [f64; 2]>) -> Vec<[f64; 2]> {
    points
        .map(|p| view.transform_point2(DVec2::from(p)).to_array())
        .collect()
}

/// The map from earth axes to a close-up's drawing: midship at the origin, north up.
/// Why not the earth's axes around the ship: their grid and numbers would slide under
/// a moving ship, redrawn every frame of a playback or live session, and the numbers
/// are the chart's and the trajectory's to give; the close-up gives the scale.
pub fn close_up_view(state: &ShipState) -> DAffine2 {
    DAffine2::from_translation(-DVec2::new(state.y0_m, state.x0_m))
}

/// The hull outline placed at the instant.
pub fn hull_shape(outline: &HullOutline, frame: &DAffine2, fill: Color, edge: Color) -> Shape {
    Shape {
        points: outline
            .body_polygon()
            .into_iter()
            .map(|p| place(frame, p))
            .collect(),
        fill,
        outline: Some(LineStyle {
            width: 1.2,
            ..LineStyle::solid(edge)
        }),
    }
}

/// The rudder blade from its stock at x_R to the trailing edge, turned by the
/// executed angle (positive to port: the trailing edge then lies to port, y < 0).
pub fn rudder_series(x_r_m: f64, length_m: f64, rudder_angle_rad: f64, frame: &DAffine2) -> Series {
    let blade = RUDDER_DRAWN_LENGTHS * length_m;
    let (sin, cos) = rudder_angle_rad.sin_cos();
    let stock = [x_r_m, 0.0];
    let trailing = [x_r_m - blade * cos, -blade * sin];
    Series {
        label: String::new(),
        points: vec![place(frame, stock), place(frame, trailing)],
        style: LineStyle {
            color: INK,
            width: 4.5,
            dash: Dash::Solid,
        },
    }
}

/// The velocity over ground from midship, [`VELOCITY_ARROW_S`] of travel long, with
/// U and the drift angle beta = atan2(-v, u) written at its head.
pub fn velocity_arrow(state: &ShipState, frame: &DAffine2) -> (Arrow, Label) {
    let from = place(frame, [0.0, 0.0]);
    let d = turn(
        frame,
        [
            state.u_m_s * VELOCITY_ARROW_S,
            state.v_m_s * VELOCITY_ARROW_S,
        ],
    );
    let to = [from[0] + d[0], from[1] + d[1]];
    let arrow = Arrow {
        from,
        to,
        style: LineStyle {
            color: VELOCITY,
            width: 2.0,
            dash: Dash::Solid,
        },
        label: String::new(),
    };
    let label = Label {
        at: to,
        text: format!(
            "U {:.1} kn, beta {:.1} deg",
            m_s_to_knots(state.speed_m_s()),
            rad_to_deg(state.drift_angle_rad())
        ),
    };
    (arrow, label)
}

/// The pivot point x_p = -v / r as a small diamond on the centreline, while it lies
/// within one ship length of midship, and its label; None otherwise.
pub fn pivot_marker(instant: &Instant, length_m: f64, frame: &DAffine2) -> Option<(Shape, Label)> {
    let x_p = pivot_point_m(&instant.state).filter(|x| x.abs() <= length_m)?;
    let h = 0.025 * length_m;
    let body = [[x_p + h, 0.0], [x_p, h], [x_p - h, 0.0], [x_p, -h]];
    let shape = Shape {
        points: body.iter().map(|p| place(frame, *p)).collect(),
        fill: Color::rgb(255, 215, 0),
        outline: Some(LineStyle {
            width: 1.2,
            ..LineStyle::solid(INK)
        }),
    };
    // At the marker: the layout sets the text beside the hull, with a leader.
    let label = Label {
        at: place(frame, [x_p, 0.0]),
        text: format!("pivot point {x_p:.0} m"),
    };
    Some((shape, label))
}

//! The standard trials (docs/trials.md): the set of maneuvers of the IMO Standards for
//! Ship Manoeuvrability (MSC.137(76)) run in parallel, with the direct spiral and the
//! pull-out, and the verdict on each criterion.
//!
//! The set: 35 deg turning circles to starboard and to port (or the gear's largest
//! angle, if smaller), 10 deg initial turning to both sides, 10/10 and 20/20 zigzags
//! starboard-first and port-first, the crash stop, a 25 deg direct spiral and a 20 deg
//! pull-out. The crash stop reverses the turbine's steam, so it runs in the steam
//! condition (CSRS) whatever the others run in.

pub mod criteria;
pub mod json;

use rayon::prelude::*;
use thiserror::Error;

use crate::characteristics::Characteristics;
use crate::characteristics::crashback::CrashbackCharacteristics;
use crate::characteristics::initial_turning::InitialTurningCharacteristics;
use crate::characteristics::pullout::PulloutResult;
use crate::characteristics::spiral::SpiralResult;
use crate::characteristics::turning::TurningCharacteristics;
use crate::characteristics::zigzag::ZigzagCharacteristics;
use crate::condition::{Condition, EngineControl};
use crate::maneuver::crashback::Crashback;
use crate::maneuver::initial_turning::InitialTurning;
use crate::maneuver::pullout::Pullout;
use crate::maneuver::spiral::Spiral;
use crate::maneuver::turning::Turning;
use crate::maneuver::zigzag::Zigzag;
use crate::maneuver::{Maneuver, ManeuverError, ManeuverRun, RunSetup, simulate};
use crate::model::ship::Ship;
use crate::simulation::history::Component;
pub use criteria::{Criterion, Side, Verdict};

/// The standard's turning-circle rudder angle.
pub const TURNING_RUDDER_DEG: f64 = 35.0;
pub const INITIAL_TURNING_RUDDER_DEG: f64 = 10.0;
pub const SPIRAL_MAX_RUDDER_DEG: f64 = 25.0;
pub const PULLOUT_RUDDER_DEG: f64 = 20.0;
/// The heading changes at which the poster gives the turn's time and speed.
pub const POSTER_HEADINGS_DEG: [f64; 4] = [90.0, 180.0, 270.0, 360.0];

#[derive(Debug, Error, Clone, PartialEq)]
pub enum TrialsError {
    #[error("the trials need a test speed above 0 kn")]
    NoSpeed,
    #[error("the {trial} failed: {source}")]
    Run {
        trial: &'static str,
        source: ManeuverError,
    },
}

/// One maneuver of the set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Trial {
    TurningStarboard,
    TurningPort,
    InitialTurningStarboard,
    InitialTurningPort,
    Zigzag10Starboard,
    Zigzag10Port,
    Zigzag20Starboard,
    Zigzag20Port,
    CrashStop,
    Spiral,
    Pullout,
}

impl Trial {
    pub const ALL: [Trial; 11] = [
        Trial::Spiral,
        Trial::Pullout,
        Trial::TurningStarboard,
        Trial::TurningPort,
        Trial::CrashStop,
        Trial::Zigzag10Starboard,
        Trial::Zigzag10Port,
        Trial::Zigzag20Starboard,
        Trial::Zigzag20Port,
        Trial::InitialTurningStarboard,
        Trial::InitialTurningPort,
    ];

    /// The trials a criterion judges: [`Trial::ALL`] without the spiral and the
    /// pull-out, which have none (what a study of the trials runs, [`run_trial_set`]).
    pub const CRITERIA: [Trial; 9] = [
        Trial::TurningStarboard,
        Trial::TurningPort,
        Trial::CrashStop,
        Trial::Zigzag10Starboard,
        Trial::Zigzag10Port,
        Trial::Zigzag20Starboard,
        Trial::Zigzag20Port,
        Trial::InitialTurningStarboard,
        Trial::InitialTurningPort,
    ];

    pub fn title(self) -> &'static str {
        match self {
            Trial::TurningStarboard => "turning circle to starboard",
            Trial::TurningPort => "turning circle to port",
            Trial::InitialTurningStarboard => "initial turning to starboard",
            Trial::InitialTurningPort => "initial turning to port",
            Trial::Zigzag10Starboard => "10/10 zigzag, starboard first",
            Trial::Zigzag10Port => "10/10 zigzag, port first",
            Trial::Zigzag20Starboard => "20/20 zigzag, starboard first",
            Trial::Zigzag20Port => "20/20 zigzag, port first",
            Trial::CrashStop => "crash stop",
            Trial::Spiral => "direct spiral",
            Trial::Pullout => "pull-out",
        }
    }

    /// The maneuver; rudder angles positive to port, capped at the gear's limit.
    pub fn maneuver(self, max_rudder_rad: f64) -> Maneuver {
        let deg = |d: f64| d.to_radians().min(max_rudder_rad);
        let zigzag = |d: f64, port_first| {
            Maneuver::Zigzag(Zigzag {
                rudder_angle_rad: deg(d),
                heading_switch_rad: d.to_radians(),
                port_first,
            })
        };
        let initial = |sign: f64| {
            Maneuver::InitialTurning(InitialTurning {
                rudder_angle_rad: sign * deg(INITIAL_TURNING_RUDDER_DEG),
                heading_change_rad: INITIAL_TURNING_RUDDER_DEG.to_radians(),
            })
        };
        match self {
            Trial::TurningStarboard => Maneuver::Turning(Turning {
                rudder_angle_rad: -deg(TURNING_RUDDER_DEG),
            }),
            Trial::TurningPort => Maneuver::Turning(Turning {
                rudder_angle_rad: deg(TURNING_RUDDER_DEG),
            }),
            Trial::InitialTurningStarboard => initial(-1.0),
            Trial::InitialTurningPort => initial(1.0),
            Trial::Zigzag10Starboard => zigzag(10.0, false),
            Trial::Zigzag10Port => zigzag(10.0, true),
            Trial::Zigzag20Starboard => zigzag(20.0, false),
            Trial::Zigzag20Port => zigzag(20.0, true),
            Trial::CrashStop => Maneuver::Crashback(Crashback {
                rudder_angle_rad: 0.0,
            }),
            Trial::Spiral => Maneuver::Spiral(Spiral {
                max_rudder_angle_rad: deg(SPIRAL_MAX_RUDDER_DEG),
            }),
            Trial::Pullout => Maneuver::Pullout(Pullout {
                rudder_angle_rad: deg(PULLOUT_RUDDER_DEG),
            }),
        }
    }
}

/// The time and speed of a turn when the heading has changed by a poster's angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadingMark {
    pub heading_change_deg: f64,
    pub time_s: f64,
    pub speed_m_s: f64,
}

/// Everything the trials found.
#[derive(Debug, Clone)]
pub struct TrialsReport {
    pub ship_name: String,
    pub condition: Condition,
    /// The crash stop's condition (CSRS: it needs the turbine's steam).
    pub crash_stop_condition: Condition,
    pub speed_m_s: f64,
    pub length_m: f64,
    pub l_over_v_s: f64,
    pub verdicts: Vec<Verdict>,
    pub spiral: SpiralResult,
    pub pullout: PulloutResult,
    /// Every run, in the order of the set run ([`Trial::ALL`] for [`run_trials`]).
    pub runs: Vec<(Trial, ManeuverRun)>,
    /// The trials that failed (a ship that stops making way, a run out of budget), in
    /// the set's order: their criteria have no value and fail, the rest stand.
    pub failures: Vec<(Trial, ManeuverError)>,
}

impl TrialsReport {
    pub fn run(&self, trial: Trial) -> Option<&ManeuverRun> {
        self.runs.iter().find(|(t, _)| *t == trial).map(|(_, r)| r)
    }

    /// Why `trial` failed, if it did.
    pub fn failure(&self, trial: Trial) -> Option<&ManeuverError> {
        self.failures
            .iter()
            .find(|(t, _)| *t == trial)
            .map(|(_, e)| e)
    }

    /// The first failed trial as an error ([`TrialsError::Run`]), if any.
    pub fn first_failure(&self) -> Option<TrialsError> {
        self.failures
            .first()
            .map(|(trial, source)| TrialsError::Run {
                trial: trial.title(),
                source: source.clone(),
            })
    }

    /// Every criterion holds.
    pub fn pass(&self) -> bool {
        self.verdicts.iter().all(|v| v.pass)
    }

    pub fn verdict(&self, criterion: Criterion) -> Option<&Verdict> {
        self.verdicts.iter().find(|v| v.criterion == criterion)
    }

    pub fn turning(&self, side: Side) -> Option<TurningCharacteristics> {
        let trial = match side {
            Side::Port => Trial::TurningPort,
            _ => Trial::TurningStarboard,
        };
        match Characteristics::of(self.run(trial)?) {
            Characteristics::Turning(t) => Some(t),
            _ => None,
        }
    }

    pub fn crash_stop(&self) -> Option<CrashbackCharacteristics> {
        match Characteristics::of(self.run(Trial::CrashStop)?) {
            Characteristics::Crashback(c) => Some(c),
            _ => None,
        }
    }

    pub fn initial_turning(&self, side: Side) -> Option<InitialTurningCharacteristics> {
        let trial = match side {
            Side::Port => Trial::InitialTurningPort,
            _ => Trial::InitialTurningStarboard,
        };
        match Characteristics::of(self.run(trial)?) {
            Characteristics::InitialTurning(t) => Some(t),
            _ => None,
        }
    }

    /// The poster's times and speeds of the turn to `side`.
    pub fn heading_marks(&self, side: Side) -> Vec<HeadingMark> {
        let (trial, sign) = match side {
            Side::Port => (Trial::TurningPort, -1.0),
            _ => (Trial::TurningStarboard, 1.0),
        };
        let Some(run) = self.run(trial) else {
            return Vec::new();
        };
        let h = &run.history;
        POSTER_HEADINGS_DEG
            .iter()
            .filter_map(|&deg| {
                let t = h.crossing(Component::Psi, sign * deg.to_radians(), 0.0)?;
                let speed = h
                    .value_at(Component::U, t)?
                    .hypot(h.value_at(Component::V, t)?);
                Some(HeadingMark {
                    heading_change_deg: deg,
                    time_s: t,
                    speed_m_s: speed,
                })
            })
            .collect()
    }
}

fn zigzag_of(run: Option<&ManeuverRun>) -> Option<ZigzagCharacteristics> {
    match Characteristics::of(run?) {
        Characteristics::Zigzag(z) => Some(z),
        _ => None,
    }
}

/// Runs the whole set in parallel at `speed_m_s` and judges it.
pub fn run_trials(
    ship: &Ship,
    condition: Condition,
    speed_m_s: f64,
) -> Result<TrialsReport, TrialsError> {
    run_trial_set(ship, condition, speed_m_s, &Trial::ALL)
}

/// Runs the trials of `set` in parallel at `speed_m_s` and judges every criterion on
/// them. A criterion whose trials are not in the set, or failed, has no value and
/// fails; the spiral and pull-out results stay empty unless the set has them. A trial
/// that fails is kept in [`TrialsReport::failures`] and the rest go on; only when
/// every trial fails is the first failure the error. With [`Trial::CRITERIA`] it is
/// the MSC.137 verdict without the spiral and pull-out.
pub fn run_trial_set(
    ship: &Ship,
    condition: Condition,
    speed_m_s: f64,
    set: &[Trial],
) -> Result<TrialsReport, TrialsError> {
    if !(speed_m_s > 0.0 && speed_m_s.is_finite()) {
        return Err(TrialsError::NoSpeed);
    }
    let max_rudder = ship.steering_gear.max_angle_rad;
    let crash_stop_condition = match condition.engine_control() {
        EngineControl::ConstantSteam => condition,
        EngineControl::ConstantRate => Condition::Csrs,
    };
    let results = set
        .par_iter()
        .map(|&trial| {
            let run_condition = match trial {
                Trial::CrashStop => crash_stop_condition,
                _ => condition,
            };
            let mut setup = RunSetup::new(ship, run_condition, trial.maneuver(max_rudder));
            setup.approach_speed_m_s = speed_m_s;
            (trial, simulate(ship, &setup))
        })
        // In the set's order, not the order they finish, so that the report and its
        // messages are the same on every run.
        .collect::<Vec<_>>();
    let (runs, failures): (Vec<_>, Vec<_>) = results.into_iter().partition(|(_, r)| r.is_ok());
    let runs: Vec<(Trial, ManeuverRun)> = runs
        .into_iter()
        .filter_map(|(t, r)| r.ok().map(|r| (t, r)))
        .collect();
    let failures: Vec<(Trial, ManeuverError)> = failures
        .into_iter()
        .filter_map(|(t, r)| r.err().map(|e| (t, e)))
        .collect();
    if runs.is_empty()
        && let Some((trial, source)) = failures.first().cloned()
    {
        return Err(TrialsError::Run {
            trial: trial.title(),
            source,
        });
    }
    let length_m = ship.hull.length_m;
    let mut report = TrialsReport {
        ship_name: ship.name.clone(),
        condition,
        crash_stop_condition,
        speed_m_s,
        length_m,
        l_over_v_s: length_m / speed_m_s,
        verdicts: Vec::new(),
        spiral: SpiralResult::default(),
        pullout: PulloutResult::default(),
        runs,
        failures,
    };
    if let Some(Characteristics::Spiral(s)) = report.run(Trial::Spiral).map(Characteristics::of) {
        report.spiral = s;
    }
    if let Some(Characteristics::Pullout(p)) = report.run(Trial::Pullout).map(Characteristics::of) {
        report.pullout = p;
    }
    report.verdicts = judge(&report);
    Ok(report)
}

fn judge(report: &TrialsReport) -> Vec<Verdict> {
    let l = report.length_m;
    let in_lengths = |d: Option<f64>| d.map(|d| d.abs() / l);
    let sides = [Side::Starboard, Side::Port];
    let turning = |f: fn(&TurningCharacteristics) -> Option<f64>| {
        sides
            .iter()
            .map(|&s| (s, in_lengths(report.turning(s).and_then(|t| f(&t)))))
            .collect::<Vec<_>>()
    };
    let zigzag = |starboard: Trial, port: Trial, f: fn(&ZigzagCharacteristics) -> Option<f64>| {
        [(Side::Starboard, starboard), (Side::Port, port)]
            .iter()
            .map(|&(s, t)| {
                let value = zigzag_of(report.run(t)).and_then(|z| f(&z));
                (s, value.map(f64::to_degrees))
            })
            .collect::<Vec<_>>()
    };
    Criterion::ALL
        .iter()
        .map(|&criterion| {
            let by_side = match criterion {
                Criterion::Advance => turning(|t| t.advance_m),
                Criterion::TacticalDiameter => turning(|t| t.tactical_diameter_m),
                Criterion::InitialTurningReach => sides
                    .iter()
                    .map(|&s| {
                        (
                            s,
                            in_lengths(report.initial_turning(s).and_then(|t| t.track_m)),
                        )
                    })
                    .collect(),
                Criterion::Zigzag10FirstOvershoot => {
                    zigzag(Trial::Zigzag10Starboard, Trial::Zigzag10Port, |z| {
                        z.overshoot1_rad
                    })
                }
                Criterion::Zigzag10SecondOvershoot => {
                    zigzag(Trial::Zigzag10Starboard, Trial::Zigzag10Port, |z| {
                        z.overshoot2_rad
                    })
                }
                Criterion::Zigzag20FirstOvershoot => {
                    zigzag(Trial::Zigzag20Starboard, Trial::Zigzag20Port, |z| {
                        z.overshoot1_rad
                    })
                }
                Criterion::StoppingTrackReach => vec![(
                    Side::Ahead,
                    in_lengths(report.crash_stop().and_then(|c| c.track_reach_m)),
                )],
            };
            Verdict::judge(criterion, report.l_over_v_s, by_side)
        })
        .collect()
}

//! `quadrant plot`: one of the paper's figures, or runs overlaid, as PNG and SVG.

use std::path::PathBuf;

use super::{ManeuverArg, ShipArgs, parse_condition, parse_maneuver};
use quadrant::condition::Condition;
use quadrant::maneuver::{ManeuverRun, RunSetup, simulate};
use quadrant::plot::export::{parse_size, write_figures};
use quadrant::plot::figures::{Extent, FigureName, LabelledRun, build};

#[derive(Debug, clap::Args)]
pub struct PlotArgs {
    /// fig5, fig6, fig7, fig8, fig9, fig10, rudder-table, trajectory, timeseries or
    /// force-history.
    #[arg(long, value_name = "NAME", value_parser = |s: &str| s.parse::<FigureName>())]
    figure: FigureName,
    #[command(flatten)]
    ship: ShipArgs,
    /// Condition of the runs: cprm, cprs or csrs (default csrs).
    #[arg(long, value_parser = parse_condition)]
    condition: Option<Condition>,
    /// A run to draw (trajectory, timeseries, force-history); repeat to overlay
    /// several (force-history: a column each).
    #[arg(long, value_name = "SPEC", value_parser = parse_maneuver)]
    maneuver: Vec<ManeuverArg>,
    /// Fixed duration of every run in seconds (e.g. to compare a turn with crashbacks).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    duration: Option<f64>,
    /// Draw every run whole; by default up to 720 deg of heading change.
    #[arg(long = "whole-run")]
    whole_run: bool,
    /// Write the figure as PNG.
    #[arg(long, value_name = "FILE")]
    png: PathBuf,
    /// Also write it as SVG.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Canvas size in pixels.
    #[arg(long, value_name = "WxH", default_value = "1200x800", value_parser = parse_size)]
    size: (u32, u32),
}

/// The extent `--whole-run` selects.
pub(super) fn extent(whole_run: bool) -> Extent {
    if whole_run {
        Extent::WholeRun
    } else {
        Extent::default()
    }
}

/// A legend label for a run: the maneuver as the command line wrote it.
pub fn run_label(spec: &str, run: &ManeuverRun) -> String {
    format!("{spec} ({})", run.setup.condition)
}

pub fn run(args: PlotArgs) -> Result<String, String> {
    let ship = args.ship.load()?;
    if args.figure.uses_runs() && args.maneuver.is_empty() {
        return Err(format!(
            "figure {} draws runs: give at least one --maneuver, e.g. --maneuver turning:-35",
            args.figure
        ));
    }
    let condition = args.condition.unwrap_or(Condition::Csrs);
    let mut runs = Vec::new();
    for arg in &args.maneuver {
        let mut setup = RunSetup::new(&ship, condition, arg.maneuver.clone());
        setup.approach_speed_m_s = args.ship.approach_speed_m_s(&ship);
        setup.duration_s = super::check_duration(args.duration)?;
        let run = simulate(&ship, &setup).map_err(|e| format!("{}: {e}", arg.spec))?;
        runs.push(run);
    }
    let labelled: Vec<LabelledRun> = runs
        .iter()
        .zip(&args.maneuver)
        .map(|(run, arg)| {
            LabelledRun::new(run_label(&arg.spec, run), run).with_extent(extent(args.whole_run))
        })
        .collect();
    let figure = build(args.figure, &ship, &labelled);
    write_figures(&[figure], args.size, Some(&args.png), args.svg.as_deref())
        .map_err(|e| e.to_string())?;
    Ok(String::new())
}

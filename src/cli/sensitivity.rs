//! `quadrant sensitivity`: every coefficient moved by -p % and +p %, each perturbed
//! ship simulated, and the elasticity of the maneuver's characteristics reported: the
//! ranking of one characteristic (a table, CSV, tornado chart), or with `--all` the
//! matrix of every characteristic (a table, CSV, JSON, heat map). With `--trials`
//! instead of `--maneuver` the characteristics are the margins of the MSC.137
//! criteria. Ctrl-C stops the sweep cleanly.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

use super::sensitivity_output::{matrix_csv, matrix_table, sweep_csv, sweep_table};
use super::{ManeuverArg, ShipArgs, parse_condition, parse_maneuver, subject_of};
use quadrant::sensitivity::json::matrix_json;
use quadrant::sensitivity::{
    DEFAULT_PERCENT, PERCENT_RANGE, SensitivityError, SweepSetup, run_sweep, sweep,
};

#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("what").required(true).args(["characteristic", "all"])))]
#[command(group(clap::ArgGroup::new("subject").required(true).args(["maneuver", "trials"])))]
pub struct SensitivityArgs {
    #[command(flatten)]
    ship: ShipArgs,
    /// Simulation condition: cprm, cprs or csrs.
    #[arg(long, value_parser = parse_condition)]
    condition: quadrant::condition::Condition,
    /// zigzag:DELTA/PSI, turning:DELTA or crashback:DELTA (degrees; negative rudder is
    /// starboard).
    #[arg(long, value_name = "SPEC", value_parser = parse_maneuver)]
    maneuver: Option<ManeuverArg>,
    /// Sweep the MSC.137 trials instead of a maneuver (the set of `quadrant trials`
    /// without spiral and pull-out, at the approach speed): the characteristics are
    /// the criteria's margins, limit - value (positive passes), e.g.
    /// tactical_diameter_over_L_margin.
    #[arg(long)]
    trials: bool,
    /// The characteristic to rank by, by its `run --json` name (tactical_diameter_m,
    /// alpha_01_deg, head_reach_m, ...) or in words ("tactical diameter"); with
    /// --trials a margin's name or its criterion's (tactical_diameter_over_L).
    #[arg(long, value_name = "NAME")]
    characteristic: Option<String>,
    /// Every characteristic of the maneuver at once: the matrix of elasticities.
    #[arg(long)]
    all: bool,
    /// Each coefficient is moved by -P % and +P % (0 < P < 100).
    #[arg(long, value_name = "P", default_value_t = DEFAULT_PERCENT, value_parser = parse_percent, allow_hyphen_values = true)]
    percent: f64,
    /// Also sweep the main dimensions (L_pp, B, C_B, the drafts, LCB, k_zz), which
    /// change the ship rather than its hydrodynamics.
    #[arg(long)]
    dimensions: bool,
    /// Write one row per coefficient to this CSV file (`-`: standard output).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Print JSON instead of the table (with --all).
    #[arg(long, requires = "all")]
    json: bool,
    /// Draw the tornado chart (or with --all the heat map) as PNG (needs the `plot`
    /// feature).
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// ... and as SVG.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Rows in the chart (1 to 200): the coefficients with the largest effects.
    #[cfg(feature = "plot")]
    #[arg(long, value_name = "N", default_value_t = 20, value_parser = clap::value_parser!(u16).range(1..=200))]
    bars: u16,
    /// Canvas size of the chart in pixels, 64 to 8192 a side.
    #[cfg(feature = "plot")]
    #[arg(long, value_name = "WxH", default_value = "1200x800", value_parser = quadrant::plot::export::parse_size)]
    size: (u32, u32),
}

fn parse_percent(text: &str) -> Result<f64, String> {
    let (lo, hi) = PERCENT_RANGE;
    match text.trim().parse::<f64>() {
        Ok(p) if p > lo && p < hi => Ok(p),
        _ => Err(format!(
            "`{text}` is not a percentage above {lo} and below {hi}"
        )),
    }
}

/// Set by Ctrl-C: the sweep starts no further run and the command stops.
static CANCEL: AtomicBool = AtomicBool::new(false);

pub fn run(args: SensitivityArgs) -> Result<String, String> {
    if !cfg!(feature = "plot") && (args.png.is_some() || args.svg.is_some()) {
        return Err(
            "this build has no plot engine: --png and --svg need the `plot` feature \
             (build with --features plot)"
                .to_string(),
        );
    }
    let mut outputs = super::outputs_reading(args.ship.ship.as_deref(), &args.maneuver);
    if args.json {
        outputs.text_to_stdout("--json")?;
    }
    let csv_output = outputs.plan("--csv", args.csv.as_deref())?;
    let png_output = outputs.plan("--png", args.png.as_deref())?;
    let svg_output = outputs.plan("--svg", args.svg.as_deref())?;
    #[cfg(not(feature = "plot"))]
    let _unused = (png_output, svg_output);
    let file = args.ship.load_file()?;
    let (subject, spec) = subject_of(args.maneuver.as_ref(), &file);
    let setup = SweepSetup {
        percent: args.percent,
        include_dimensions: args.dimensions,
        ..SweepSetup::new(args.condition, subject)
    };
    ctrlc::set_handler(|| CANCEL.store(true, Ordering::Relaxed))
        .map_err(|e| format!("cannot catch Ctrl-C: {e}"))?;
    let bar = super::progress_bar("sensitivity");
    let progress = |_: usize, total: usize| {
        bar.set_length(total as u64);
        bar.inc(1);
    };
    let context = format!("{}, {}, {spec}", file.name, args.condition);
    let failed = |e: SensitivityError| match e {
        SensitivityError::Cancelled => "interrupted: the sweep stopped at Ctrl-C".to_string(),
        other => format!("{spec}: {other}"),
    };
    match &args.characteristic {
        Some(name) if !args.all => {
            let result = sweep(&file, &setup, name, &progress, &CANCEL);
            bar.finish_and_clear();
            let result = result.map_err(failed)?;
            if let Some(output) = csv_output {
                outputs.set(output, sweep_csv(&result)?);
            }
            #[cfg(feature = "plot")]
            if png_output.is_some() || svg_output.is_some() {
                let figure = quadrant::plot::figures::tornado::figure(
                    &result,
                    &context,
                    usize::from(args.bars),
                );
                super::figure_outputs(&mut outputs, &[figure], args.size, png_output, svg_output)?;
            }
            outputs.commit(sweep_table(&result, &context))
        }
        _ => {
            let runs = run_sweep(&file, &setup, &progress, &CANCEL);
            bar.finish_and_clear();
            let matrix = runs.map_err(failed)?.matrix();
            if let Some(output) = csv_output {
                outputs.set(output, matrix_csv(&matrix)?);
            }
            #[cfg(feature = "plot")]
            if png_output.is_some() || svg_output.is_some() {
                let figure = quadrant::plot::figures::heat_map::figure(
                    &matrix,
                    &context,
                    usize::from(args.bars),
                );
                super::figure_outputs(&mut outputs, &[figure], args.size, png_output, svg_output)?;
            }
            let text = if args.json {
                super::to_json(&matrix_json(&matrix))?
            } else {
                matrix_table(&matrix, &context)
            };
            outputs.commit(text)
        }
    }
}

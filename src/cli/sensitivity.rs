//! `quadrant sensitivity`: every coefficient moved by -p % and +p %, ranked by its
//! effect on one characteristic of a maneuver; a table on stdout, optionally a CSV row
//! per coefficient and the tornado chart as PNG and SVG.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};

use super::{ManeuverArg, ShipArgs, parse_condition, parse_maneuver};
use quadrant::atomic_write::write_atomically;
use quadrant::sensitivity::{DEFAULT_PERCENT, PERCENT_RANGE, Sweep, SweepSpec, sweep};

#[derive(Debug, clap::Args)]
pub struct SensitivityArgs {
    #[command(flatten)]
    ship: ShipArgs,
    /// Simulation condition: cprm, cprs or csrs.
    #[arg(long, value_parser = parse_condition)]
    condition: quadrant::condition::Condition,
    /// zigzag:DELTA/PSI, turning:DELTA or crashback:DELTA (degrees; negative rudder is
    /// starboard).
    #[arg(long, value_name = "SPEC", value_parser = parse_maneuver)]
    maneuver: ManeuverArg,
    /// The characteristic, by its `run --json` name (tactical_diameter_m,
    /// alpha_01_deg, head_reach_m, ...) or in words ("tactical diameter").
    #[arg(long, value_name = "NAME")]
    characteristic: String,
    /// Each coefficient is moved by -P % and +P % (0 < P < 100).
    #[arg(long, value_name = "P", default_value_t = DEFAULT_PERCENT, value_parser = parse_percent, allow_hyphen_values = true)]
    percent: f64,
    /// Write one row per coefficient to this CSV file.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Draw the tornado chart as PNG (needs the `plot` feature).
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// ... and as SVG.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Bars in the chart: the coefficients with the largest effects.
    #[cfg(feature = "plot")]
    #[arg(long, value_name = "N", default_value_t = 20, value_parser = clap::value_parser!(u16).range(1..=200))]
    bars: u16,
    /// Canvas size of the chart in pixels.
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

pub fn run(args: SensitivityArgs) -> Result<String, String> {
    if !cfg!(feature = "plot") && (args.png.is_some() || args.svg.is_some()) {
        return Err(
            "this build has no plot engine: --png and --svg need the `plot` feature \
             (build with --features plot)"
                .to_string(),
        );
    }
    let file = args.ship.load_file()?;
    let spec = SweepSpec {
        condition: args.condition,
        maneuver: args.maneuver.maneuver.clone(),
        characteristic: args.characteristic.clone(),
        percent: args.percent,
    };
    let bar = progress_bar();
    let result = sweep(&file, &spec, &|_, total| {
        bar.set_length(total as u64);
        bar.inc(1);
    });
    bar.finish_and_clear();
    let result = result.map_err(|e| format!("{}: {e}", args.maneuver.spec))?;
    let context = format!(
        "{}, {}, {}",
        result.ship_name, result.condition, args.maneuver.spec
    );
    if let Some(path) = &args.csv {
        write_csv(&result, path)?;
    }
    #[cfg(feature = "plot")]
    if args.png.is_some() || args.svg.is_some() {
        let figure =
            quadrant::plot::figures::tornado::figure(&result, &context, usize::from(args.bars));
        quadrant::plot::export::write_figures(
            &[figure],
            args.size,
            args.png.as_deref(),
            args.svg.as_deref(),
        )
        .map_err(|e| e.to_string())?;
    }
    Ok(table(&result, &context))
}

/// A bar on stderr while the runs go, hidden when stderr is not a terminal.
fn progress_bar() -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(0);
    if let Ok(style) =
        ProgressStyle::with_template("sensitivity {bar:40} {pos}/{len} runs, {elapsed}")
    {
        bar.set_style(style);
    }
    bar
}

/// A number for the table and the CSV; empty where there is none.
fn cell(value: Option<f64>) -> String {
    value.map_or(String::new(), |v| v.to_string())
}

fn write_csv(result: &Sweep, path: &Path) -> Result<(), String> {
    let name = result.characteristic;
    let mut writer = csv::Writer::from_writer(Vec::new());
    let header = [
        "key".to_string(),
        "symbol".to_string(),
        "group".to_string(),
        "base_value".to_string(),
        "value_minus".to_string(),
        "value_plus".to_string(),
        format!("{name}_minus"),
        format!("{name}_plus"),
        "change_minus_percent".to_string(),
        "change_plus_percent".to_string(),
        "error".to_string(),
    ];
    let format_error = |e: csv::Error| format!("cannot format the CSV: {e}");
    writer.write_record(&header).map_err(format_error)?;
    for row in &result.rows {
        writer
            .write_record([
                row.key.clone(),
                row.symbol.clone(),
                row.group.title().to_string(),
                row.base_value.to_string(),
                row.minus.coefficient_value.to_string(),
                row.plus.coefficient_value.to_string(),
                cell(row.minus.characteristic.as_ref().ok().copied()),
                cell(row.plus.characteristic.as_ref().ok().copied()),
                cell(row.minus.change_percent(result.base)),
                cell(row.plus.change_percent(result.base)),
                row.error(result.percent).unwrap_or_default(),
            ])
            .map_err(format_error)?;
    }
    let bytes = writer
        .into_inner()
        .map_err(|e| format!("cannot format the CSV: {e}"))?;
    write_atomically(path, &bytes).map_err(|e| format!("{}: cannot write: {e}", path.display()))
}

/// Every row, largest effect first, with the change of the characteristic in %.
fn table(result: &Sweep, context: &str) -> String {
    let p = result.percent;
    let mut out = String::new();
    out.push_str(&format!(
        "{context}: {} = {:.4} unperturbed; each coefficient moved by -{p} % and +{p} %",
        result.characteristic.label(),
        result.base
    ));
    out.push('\n');
    out.push_str(&format!(
        "  {:<22} {:<26} {:>12} {:>12}",
        "coefficient",
        "group",
        format!("at -{p} %"),
        format!("at +{p} %")
    ));
    out.push('\n');
    let change = |value: Option<f64>| value.map_or("-".to_string(), |v| format!("{v:+.3} %"));
    for row in &result.rows {
        out.push_str(&format!(
            "  {:<22} {:<26} {:>12} {:>12}",
            row.symbol,
            row.group.title(),
            change(row.minus.change_percent(result.base)),
            change(row.plus.change_percent(result.base))
        ));
        if let Some(error) = row.error(p) {
            out.push_str(&format!("  ({error})"));
        }
        out.push('\n');
    }
    out
}

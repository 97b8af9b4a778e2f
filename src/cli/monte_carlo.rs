//! `quadrant montecarlo`: every coefficient of the chosen groups drawn around its file
//! value, each draw simulated, and the spread of every characteristic (mean, 5, 50 and
//! 95 %), the rank correlation of each coefficient with each characteristic, the
//! samples as CSV, and the tracks' envelope with histograms as a figure. With
//! `--trials` each sample runs the MSC.137 set, the characteristics are the criteria's
//! margins, and the probability of passing each criterion is reported. The same seed
//! gives byte-identical output.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

use super::{ManeuverArg, ShipArgs, parse_condition, parse_maneuver, subject_of};
use quadrant::characteristics::Characteristic;
use quadrant::coefficients::Group;
use quadrant::monte_carlo::statistics::PassRate;
use quadrant::monte_carlo::{
    Distribution, MonteCarlo, MonteCarloError, MonteCarloSetup, SPREAD_RANGE, monte_carlo,
};

#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("subject").required(true).args(["maneuver", "trials"])))]
pub struct MonteCarloArgs {
    #[command(flatten)]
    ship: ShipArgs,
    /// Simulation condition: cprm, cprs or csrs.
    #[arg(long, value_parser = parse_condition)]
    condition: quadrant::condition::Condition,
    /// zigzag:DELTA/PSI, turning:DELTA or crashback:DELTA (degrees).
    #[arg(long, value_name = "SPEC", value_parser = parse_maneuver)]
    maneuver: Option<ManeuverArg>,
    /// Run the MSC.137 trials on each sample instead of a maneuver (the set of
    /// `quadrant trials` without spiral and pull-out, at the approach speed): the
    /// probability of passing each criterion, and the criteria's margins as the
    /// characteristics.
    #[arg(long)]
    trials: bool,
    /// Number of drawn ships, 1 to 100 000.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=100_000))]
    samples: u32,
    /// Sigma (normal) or half-width (uniform), in % of each value (0 to 50).
    #[arg(long, value_name = "P", value_parser = parse_spread, allow_hyphen_values = true)]
    spread: f64,
    /// normal or uniform.
    #[arg(long, value_name = "D", default_value = "normal", value_parser = parse_distribution)]
    distribution: Distribution,
    /// The groups drawn, comma-separated: ideal_fluid, hull_lifting, cross_flow,
    /// resistance, wake, propeller, rudder, steering_gear, turbine, dimensions,
    /// approach. Default: all but dimensions and approach.
    #[arg(long, value_name = "G,...", value_parser = parse_groups)]
    groups: Option<Groups>,
    /// Seed of the draws.
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// A characteristic to draw as a histogram (repeatable; by `run --json` name, with
    /// --trials a margin's or its criterion's name). Default: the first two of the
    /// maneuver (with --trials: the margins of advance and tactical diameter).
    #[arg(long, value_name = "NAME")]
    histogram: Vec<String>,
    /// One row per sample: its drawn coefficients and its characteristics (`-`:
    /// standard output).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Print JSON instead of the table.
    #[arg(long)]
    json: bool,
    /// The tracks' envelope and the histograms as PNG (needs the `plot` feature).
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// ... and as SVG.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Canvas size of the figure in pixels, 64 to 8192 a side.
    #[cfg(feature = "plot")]
    #[arg(long, value_name = "WxH", default_value = "1800x700", value_parser = quadrant::plot::export::parse_size)]
    size: (u32, u32),
}

#[derive(Debug, Clone)]
struct Groups(Vec<Group>);

fn parse_spread(text: &str) -> Result<f64, String> {
    let (lo, hi) = SPREAD_RANGE;
    match text.trim().parse::<f64>() {
        Ok(p) if (lo..=hi).contains(&p) => Ok(p),
        _ => Err(format!("`{text}` is not a percentage from {lo} to {hi}")),
    }
}

fn parse_distribution(text: &str) -> Result<Distribution, String> {
    match text.trim() {
        "normal" => Ok(Distribution::Normal),
        "uniform" => Ok(Distribution::Uniform),
        other => Err(format!(
            "`{other}` is not a distribution; valid: normal, uniform"
        )),
    }
}

fn parse_groups(text: &str) -> Result<Groups, String> {
    text.split(',')
        .map(|name| {
            Group::from_key(name).ok_or_else(|| {
                let valid: Vec<&str> = Group::ALL.iter().map(|g| g.key()).collect();
                format!(
                    "`{}` is not a group; valid: {}",
                    name.trim(),
                    valid.join(", ")
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Groups)
}

static CANCEL: AtomicBool = AtomicBool::new(false);

pub fn run(args: MonteCarloArgs) -> Result<String, String> {
    if !cfg!(feature = "plot") && (args.png.is_some() || args.svg.is_some()) {
        return Err(
            "this build has no plot engine: --png and --svg need the `plot` feature".into(),
        );
    }
    let mut outputs = super::outputs_reading(args.ship.ship.as_deref(), &args.maneuver);
    if args.json {
        outputs.text_to_stdout("--json")?;
    }
    let csv_output = outputs.plan("--csv", args.csv.as_deref())?;
    let png_output = outputs.plan("--png", args.png.as_deref())?;
    let svg_output = outputs.plan("--svg", args.svg.as_deref())?;
    let file = args.ship.load_file()?;
    let (subject, spec) = subject_of(args.maneuver.as_ref(), &file);
    let setup = MonteCarloSetup {
        condition: args.condition,
        subject,
        samples: args.samples as usize,
        spread_percent: args.spread,
        distribution: args.distribution,
        groups: args
            .groups
            .clone()
            .map_or_else(MonteCarloSetup::default_groups, |g| g.0),
        seed: args.seed,
    };
    let offered = setup.subject.characteristics();
    let histograms: Vec<Characteristic> = if args.histogram.is_empty() {
        offered.iter().take(2).copied().collect()
    } else {
        args.histogram
            .iter()
            .map(|name| {
                quadrant::sensitivity::resolve_characteristic(&setup.subject, name)
                    .map_err(|e| format!("--histogram: {e}"))
            })
            .collect::<Result<_, _>>()?
    };
    ctrlc::set_handler(|| CANCEL.store(true, Ordering::Relaxed))
        .map_err(|e| format!("cannot catch Ctrl-C: {e}"))?;
    let bar = super::progress_bar("montecarlo");
    let study = monte_carlo(
        &file,
        &setup,
        &|_, total| {
            bar.set_length(total as u64);
            bar.inc(1);
        },
        &CANCEL,
    );
    bar.finish_and_clear();
    let study = study.map_err(|e| match e {
        MonteCarloError::Cancelled => "interrupted: the study stopped at Ctrl-C".to_string(),
        other => format!("{spec}: {other}"),
    })?;
    let context = format!("{}, {}, {spec}", file.name, args.condition);
    if let Some(output) = csv_output {
        outputs.set(output, samples_csv(&study)?);
    }
    #[cfg(feature = "plot")]
    if png_output.is_some() || svg_output.is_some() {
        let figure = quadrant::plot::figures::monte_carlo::figure(&study, &histograms, &context);
        super::figure_outputs(
            &mut outputs,
            &[figure],
            args.size,
            1.0,
            png_output,
            svg_output,
        )?;
    }
    #[cfg(not(feature = "plot"))]
    let _unused = (&histograms, png_output, svg_output);
    let text = if args.json {
        super::to_json(&json(&study))?
    } else {
        table(&study, &context)
    };
    outputs.commit(text)
}

fn cell(value: Option<f64>) -> String {
    value.map_or(String::new(), |v| v.to_string())
}

/// One row per sample: its index, redraws, drawn values, characteristics and error.
fn samples_csv(study: &MonteCarlo) -> Result<Vec<u8>, String> {
    let format_error = |e: csv::Error| format!("cannot format the CSV: {e}");
    let mut writer = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["sample".to_string(), "redraws".to_string()];
    header.extend(study.coefficients.iter().map(|c| c.key.clone()));
    header.extend(study.characteristics.iter().map(|c| c.key().to_string()));
    for criterion in &study.criteria {
        header.push(criterion.name().to_string());
        header.push(format!("{}_pass", criterion.name()));
    }
    header.push("error".into());
    writer.write_record(&header).map_err(format_error)?;
    for (index, sample) in study.samples.iter().enumerate() {
        let mut row = vec![index.to_string(), sample.redraws.to_string()];
        row.extend(sample.values.iter().map(f64::to_string));
        match &sample.outcome {
            Ok(outcome) => {
                row.extend(outcome.characteristics.iter().map(|v| cell(*v)));
                for judged in &outcome.criteria {
                    row.push(cell(judged.value));
                    row.push(judged.pass.to_string());
                }
                row.push(String::new());
            }
            Err(e) => {
                row.extend(study.characteristics.iter().map(|_| String::new()));
                row.extend(
                    study
                        .criteria
                        .iter()
                        .flat_map(|_| [String::new(), String::new()]),
                );
                row.push(e.to_string());
            }
        }
        writer.write_record(&row).map_err(format_error)?;
    }
    writer
        .into_inner()
        .map_err(|e| format!("cannot format the CSV: {e}"))
}

/// The strongest rank correlations of each characteristic, at most this many.
const STRONGEST: usize = 5;

fn table(study: &MonteCarlo, context: &str) -> String {
    let setup = &study.setup;
    let failed = study.samples.iter().filter(|s| s.outcome.is_err()).count();
    let mut out = format!(
        "{context}: {} samples of {} coefficients ({:?}, {} %, seed {}); {} redraws rejected by validation; {failed} samples failed\n",
        study.samples.len(),
        study.coefficients.len(),
        setup.distribution,
        setup.spread_percent,
        setup.seed,
        study.redraws()
    );
    // As wide as the longest label (a margin's or a pull-out's), at least 42.
    let width = study
        .characteristics
        .iter()
        .map(|c| c.label().chars().count())
        .fold(42, usize::max);
    out += &format!(
        "  {:<width$} {:>11} {:>11} {:>11} {:>11} {:>11} {:>7}\n",
        "characteristic", "file values", "mean", "5 %", "50 %", "95 %", "reached"
    );
    let correlations = study.rank_correlations();
    for (k, spread) in study.spreads().iter().enumerate() {
        let c = study.characteristics[k];
        let Some(s) = spread else {
            out += &format!("  {:<width$} no sample reaches it\n", c.label());
            continue;
        };
        out += &format!(
            "  {:<width$} {:>11} {:>11.4} {:>11.4} {:>11.4} {:>11.4} {:>7}\n",
            c.label(),
            s.nominal.map_or("-".to_string(), |v| format!("{v:.4}")),
            s.mean,
            s.p5,
            s.p50,
            s.p95,
            s.count
        );
        let mut strongest: Vec<(usize, f64)> = correlations
            .iter()
            .enumerate()
            .filter_map(|(i, row)| Some((i, row[k]?)))
            .collect();
        strongest.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        let named: Vec<String> = strongest
            .iter()
            .take(STRONGEST)
            .map(|(i, rho)| format!("{} {rho:+.2}", study.coefficients[*i].symbol))
            .collect();
        if !named.is_empty() {
            out += &format!("      rank correlation: {}\n", named.join(", "));
        }
    }
    out += &pass_table(&study.pass_rates());
    out
}

/// "P(pass) 0.97 (97/100)"; "-" if no sample was judged.
fn probability_text(rate: &PassRate) -> String {
    rate.probability().map_or("-".to_string(), |p| {
        format!("P(pass) {p:.2} ({}/{})", rate.passed, rate.judged)
    })
}

/// Each criterion's value (file values, mean, 5, 50, 95 %), its limit and the
/// probability of passing it; nothing for a maneuver's study.
fn pass_table(rates: &[PassRate]) -> String {
    if rates.is_empty() {
        return String::new();
    }
    let mut out = format!(
        "  MSC.137 criteria over the samples\n  {:<30} {:>4} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}  probability of passing\n",
        "criterion", "unit", "file", "mean", "5 %", "50 %", "95 %", "limit"
    );
    for rate in rates {
        let c = rate.criterion;
        let file = rate
            .nominal
            .and_then(|n| n.value)
            .map_or("-".to_string(), |v| format!("{v:.3}"));
        let limit = rate
            .nominal
            .map_or("-".to_string(), |n| format!("{:.3}", n.limit));
        let spread = rate.value.map_or(
            format!("{:>9} {:>9} {:>9} {:>9}", "-", "-", "-", "-"),
            |p| {
                format!(
                    "{:>9.3} {:>9.3} {:>9.3} {:>9.3}",
                    p.mean, p.p5, p.p50, p.p95
                )
            },
        );
        out += &format!(
            "  {:<30} {:>4} {file:>9} {spread} {limit:>9}  {}\n",
            c.name(),
            c.unit(),
            probability_text(rate)
        );
    }
    out
}

fn pass_json(rate: &PassRate) -> serde_json::Value {
    let number = |v: Option<f64>| v.map_or(serde_json::Value::Null, serde_json::Value::from);
    let c = rate.criterion;
    serde_json::json!({
        "name": c.name(),
        "unit": c.unit(),
        "nominal": number(rate.nominal.and_then(|n| n.value)),
        "limit": number(rate.nominal.map(|n| n.limit)),
        "nominal_pass": rate.nominal.map(|n| n.pass),
        "reached": rate.value.map_or(0, |p| p.count),
        "mean": number(rate.value.map(|p| p.mean)),
        "p5": number(rate.value.map(|p| p.p5)),
        "p50": number(rate.value.map(|p| p.p50)),
        "p95": number(rate.value.map(|p| p.p95)),
        "passed": rate.passed,
        "judged": rate.judged,
        "p_pass": number(rate.probability()),
    })
}

fn json(study: &MonteCarlo) -> serde_json::Value {
    let correlations = study.rank_correlations();
    let characteristics: Vec<serde_json::Value> = study
        .spreads()
        .iter()
        .enumerate()
        .map(|(k, spread)| {
            let c = study.characteristics[k];
            let rank_correlation: serde_json::Map<String, serde_json::Value> = study
                .coefficients
                .iter()
                .zip(&correlations)
                .map(|(coefficient, row)| {
                    (
                        coefficient.key.clone(),
                        row[k].map_or(serde_json::Value::Null, serde_json::Value::from),
                    )
                })
                .collect();
            match spread {
                Some(s) => serde_json::json!({
                    "key": c.key(), "nominal": s.nominal, "reached": s.count,
                    "mean": s.mean, "p5": s.p5, "p50": s.p50, "p95": s.p95,
                    "rank_correlation": rank_correlation,
                }),
                None => serde_json::json!({"key": c.key(), "reached": 0}),
            }
        })
        .collect();
    let mut value = serde_json::json!({
        "samples": study.samples.len(),
        "spread_percent": study.setup.spread_percent,
        "distribution": format!("{:?}", study.setup.distribution).to_lowercase(),
        "seed": study.setup.seed,
        "redraws": study.redraws(),
        "failed": study.samples.iter().filter(|s| s.outcome.is_err()).count(),
        "coefficients": study.coefficients.iter().map(|c| c.key.clone()).collect::<Vec<_>>(),
        "characteristics": characteristics,
    });
    let rates = study.pass_rates();
    if !rates.is_empty()
        && let Some(object) = value.as_object_mut()
    {
        object.insert(
            "criteria".into(),
            rates.iter().map(pass_json).collect::<Vec<_>>().into(),
        );
    }
    value
}

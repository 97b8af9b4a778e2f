//! What a first-time user trips over (issue 16): the headless start, unbounded runs,
//! orders files without a duration, error messages naming hidden files, CSV sampling.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test code: a panic is the test failing"
)]

use std::path::Path;

mod cli_support;

use cli_support::{one_line_error, output};

#[cfg(feature = "app")]
#[test]
fn without_a_display_the_app_says_so_in_one_line() {
    for args in [&["gui"][..], &[][..]] {
        let out = cli_support::quadrant()
            .args(args)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(
            stderr.starts_with("error: no display found"),
            "{args:?}: {stderr}"
        );
        assert!(stderr.contains("quadrant validate"), "{stderr}");
        assert!(!stderr.contains(".rs"), "{stderr}");
        assert!(!stderr.contains("cargo"), "{stderr}");
    }
}

#[cfg(feature = "plot")]
#[test]
fn a_failed_write_names_only_the_file_asked_for() {
    let dir = tempfile::tempdir().unwrap();
    let stderr = one_line_error(
        &["plot", "--figure", "fig5", "--png", "missing-dir/x.png"],
        Some(dir.path()),
        "missing-dir/x.png",
    );
    assert!(!stderr.contains(".tmp"), "{stderr}");
    assert_eq!(stderr.matches("x.png").count(), 1, "{stderr}");
    assert!(!dir.path().join("missing-dir").exists());
}

#[test]
fn an_orders_file_may_leave_the_duration_to_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let orders = dir.path().join("turn.toml");
    std::fs::write(&orders, "[[order]]\ntime_s = 0.0\nhelm_deg = -35.0\n").unwrap();
    let spec = format!("orders:{}", orders.display());
    let args = ["run", "--condition", "cprm", "--maneuver", &spec];
    // With --duration the file needs no duration_s: the run ends there.
    let mut with = args.to_vec();
    with.extend(["--duration", "120", "--json"]);
    let (code, stdout, stderr) = output(&with);
    assert_eq!(code, 0, "{stderr}");
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(json["t_s"].as_f64(), Some(120.0));
    // Without either, one line that names the file and both ways out.
    let stderr = one_line_error(&args, None, "gives no duration_s");
    assert!(stderr.contains("turn.toml"), "{stderr}");
    assert!(stderr.contains("--duration"), "{stderr}");
    // A file's duration is the default, and --duration overrides it.
    std::fs::write(
        &orders,
        "duration_s = 60.0\n[[order]]\ntime_s = 0.0\nhelm_deg = -35.0\n",
    )
    .unwrap();
    let mut json_args = args.to_vec();
    json_args.push("--json");
    let (code, stdout, _) = output(&json_args);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(json["t_s"].as_f64(), Some(60.0));
}

#[test]
fn a_duration_the_history_cannot_hold_is_refused() {
    let limit = "exceeds the longest run Quadrant records, 100000 s";
    let stderr = one_line_error(
        &[
            "run",
            "--condition",
            "csrs",
            "--maneuver",
            "turning:-35",
            "--duration",
            "1e9",
        ],
        None,
        limit,
    );
    assert!(stderr.contains("--duration 1000000000 s"), "{stderr}");
    #[cfg(feature = "plot")]
    one_line_error(
        &[
            "plot",
            "--figure",
            "trajectory",
            "--maneuver",
            "turning:-35",
            "--duration",
            "1e9",
            "--png",
            "never.png",
        ],
        None,
        limit,
    );
    // The same in an orders file, by file, line and field.
    let dir = tempfile::tempdir().unwrap();
    let orders = dir.path().join("long.toml");
    std::fs::write(
        &orders,
        "# a long one\nduration_s = 1e9\n[[order]]\ntime_s = 0.0\nhelm_deg = -35.0\n",
    )
    .unwrap();
    let spec = format!("orders:{}", orders.display());
    let stderr = one_line_error(
        &["run", "--condition", "cprm", "--maneuver", &spec],
        None,
        limit,
    );
    assert!(stderr.contains("long.toml:2:"), "{stderr}");
    assert!(stderr.contains("duration_s"), "{stderr}");
}

/// The CSV's rows as (header, numbers); an empty cell is NaN.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| {
            r.unwrap()
                .iter()
                .map(|cell| cell.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    (header, rows)
}

#[test]
fn csv_rows_can_be_sampled_at_a_fixed_interval() {
    let dir = tempfile::tempdir().unwrap();
    let [steps, grid, with_events] =
        ["steps.csv", "grid.csv", "events.csv"].map(|n| dir.path().join(n));
    let zigzag = [
        "run",
        "--condition",
        "csrs",
        "--maneuver",
        "zigzag:10/10",
        "--csv",
    ];
    let run = |path: &Path, extra: &[&str]| {
        let mut args = zigzag.to_vec();
        args.push(path.to_str().unwrap());
        args.extend(extra);
        let (code, _, stderr) = output(&args);
        assert_eq!(code, 0, "{stderr}");
        read_csv(path)
    };
    let (header, step_rows) = run(&steps, &[]);
    let end_s = step_rows.last().unwrap()[0];
    let (grid_header, grid_rows) = run(&grid, &["--sample-s", "1", "--no-events"]);
    assert_eq!(grid_header, header);
    // Rows exactly 1 s apart, from 0 to the last whole second of the run.
    assert_eq!(grid_rows.len(), end_s.floor() as usize + 1, "end {end_s} s");
    for (k, row) in grid_rows.iter().enumerate() {
        assert_eq!(row[0], k as f64);
    }
    assert_ne!(grid_rows.len(), step_rows.len());
    // The values at those instants are the history's interpolant.
    let ship = quadrant::ship::io::bundled_tanker().unwrap();
    let ship = quadrant::model::ship::Ship::from_file(&ship);
    let setup = quadrant::maneuver::RunSetup::new(
        &ship,
        quadrant::condition::Condition::Csrs,
        quadrant::maneuver::Maneuver::parse("zigzag:10/10").unwrap(),
    );
    let history = quadrant::maneuver::simulate(&ship, &setup).unwrap().history;
    use quadrant::simulation::history::Component;
    for t in [37.0, 150.0, 421.0] {
        let row = &grid_rows[t as usize];
        let psi_deg = history.value_at(Component::Psi, t).unwrap().to_degrees();
        let x0_m = history.value_at(Component::X0, t).unwrap();
        assert!(
            (row[3] - psi_deg).abs() < 1e-9,
            "psi at {t} s: {} against {psi_deg}",
            row[3]
        );
        assert!(
            (row[1] - x0_m).abs() < 1e-9 * x0_m.abs().max(1.0),
            "x0 at {t} s"
        );
    }
    // By default the events come as their own rows: the helm reversals at psi = +-10 deg.
    let (_, event_rows) = run(&with_events, &["--sample-s", "1"]);
    let off_grid: Vec<&Vec<f64>> = event_rows.iter().filter(|r| r[0].fract() != 0.0).collect();
    assert_eq!(event_rows.len(), grid_rows.len() + off_grid.len());
    let reversals: Vec<f64> = off_grid
        .iter()
        .filter(|r| (r[3].abs() - 10.0).abs() < 1e-6)
        .map(|r| r[0])
        .collect();
    // Table 4's run ends at the fourth reversal; between them, the four checks, where
    // the rudder reaches its ordered 10 deg (column 8 is delta_deg).
    assert_eq!(reversals.len(), 4, "{reversals:?}");
    assert_eq!(reversals.last(), Some(&end_s));
    let checks = off_grid
        .iter()
        .filter(|r| (r[8].abs() - 10.0).abs() < 1e-9 && (r[3].abs() - 10.0).abs() > 1e-3)
        .count();
    assert_eq!(checks, 4);
    assert_eq!(off_grid.len(), reversals.len() + checks);
    // Too short an interval, or too many rows, is one line naming the flag.
    let mut args = zigzag.to_vec();
    args.extend([with_events.to_str().unwrap(), "--sample-s", "0.001"]);
    one_line_error(
        &args,
        None,
        "--sample-s: the sample interval must be a number of seconds from 0.01",
    );
}

/// The `<text>` elements of an SVG file.
#[cfg(feature = "plot")]
fn svg_texts(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    let document = roxmltree::Document::parse(&text).unwrap();
    document
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(String::from))
        .collect()
}

#[cfg(feature = "plot")]
#[test]
fn long_turns_are_drawn_to_720_deg_unless_the_whole_run_is_asked_for() {
    let dir = tempfile::tempdir().unwrap();
    let [png, svg] = ["t.png", "t.svg"].map(|n| dir.path().join(n));
    let (png, svg) = (png.to_str().unwrap(), svg.to_str().unwrap());
    let base = [
        "plot",
        "--figure",
        "trajectory",
        "--maneuver",
        "turning:-35",
        "--png",
        png,
        "--svg",
        svg,
    ];
    let (code, _, stderr) = output(&base);
    assert_eq!(code, 0, "{stderr}");
    let texts = svg_texts(Path::new(svg));
    let heading = "Trajectories (ship outlines every 90 deg of heading change and at the end)";
    assert!(texts.iter().any(|t| t == heading), "{texts:?}");
    let mut whole = base.to_vec();
    whole.push("--whole-run");
    let (code, _, stderr) = output(&whole);
    assert_eq!(code, 0, "{stderr}");
    let texts = svg_texts(Path::new(svg));
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("Trajectories (ship outlines every")
                && t.ends_with(" s and at the end)")),
        "{texts:?}"
    );
    // The time histories' axis ends near 720 deg's time by default (about 1900 s in
    // this turn), and at the run's end (past 3500 s) with --whole-run.
    let time_axis_end = |extra: &[&str]| -> f64 {
        let mut args = vec![
            "plot",
            "--figure",
            "timeseries",
            "--maneuver",
            "turning:-35",
            "--png",
            png,
            "--svg",
            svg,
        ];
        args.extend(extra);
        let (code, _, stderr) = output(&args);
        assert_eq!(code, 0, "{stderr}");
        svg_texts(Path::new(svg))
            .iter()
            .filter_map(|t| t.parse::<f64>().ok())
            .fold(0.0, f64::max)
    };
    let (short, long) = (time_axis_end(&[]), time_axis_end(&["--whole-run"]));
    assert!(short < long, "{short} {long}");
    // run --png draws the same way; its characteristics come from the whole run.
    let run = |extra: &[&str]| {
        let mut args = vec![
            "run",
            "--condition",
            "csrs",
            "--maneuver",
            "turning:-35",
            "--json",
            "--png",
            png,
        ];
        args.extend(extra);
        let (code, stdout, stderr) = output(&args);
        assert_eq!(code, 0, "{stderr}");
        stdout
    };
    assert_eq!(run(&[]), run(&["--whole-run"]));
}

//! The app's study views driven headlessly with egui_kittest: the sensitivity heat map
//! (a click on a cell shows that characteristic's tornado and selects the coefficient)
//! and the Monte Carlo view (a small study's percentiles are the core's for the same
//! seed; Cancel stops a large one).

use std::sync::atomic::AtomicBool;

use egui_kittest::kittest::Queryable;
use quadrant::app::views::View;
use quadrant::app::views::monte_carlo::format_value;
use quadrant::app::views::sensitivity::Chart;
use quadrant::characteristics::Characteristic;
use quadrant::monte_carlo::monte_carlo;

use super::app_harness::{click_at, harness};

#[test]
fn a_click_on_a_heat_map_cell_shows_its_tornado_and_selects_its_coefficient() {
    let mut harness = harness("turning:-35", View::Sensitivity);
    harness.get_by_label("Run sweep").click();
    harness.run_steps(2);
    harness.state_mut().wait_for_sweep();
    harness.run_steps(3);
    let view = harness.state().sensitivity();
    assert_eq!(view.chart, Chart::HeatMap);
    let matrix = view.matrix.clone().unwrap();
    // Every characteristic of the turning circle that the run reaches is a column.
    assert!(
        matrix.characteristics.len() >= 10,
        "{:?}",
        matrix.characteristics
    );
    // The zero coefficients are named, not perturbed.
    harness.get_by_label_contains("Not swept: at 0, with no relative change: C_DR0(0°)");
    let figures = harness.state_mut().current_figures();
    assert!(
        figures[0]
            .title
            .starts_with("Elasticities of every characteristic")
    );

    // k_LR's cell in the tactical diameter's column.
    let row = matrix
        .rows
        .iter()
        .position(|r| r.key == "rudder.k_LR")
        .unwrap();
    let column = matrix
        .characteristics
        .iter()
        .position(|c| *c == Characteristic::TacticalDiameter)
        .unwrap();
    let at = harness
        .state()
        .sensitivity()
        .cell_position(row, column)
        .unwrap();
    click_at(&mut harness, at);
    assert_eq!(harness.state().selected_coefficient(), Some("rudder.k_LR"));
    let view = harness.state().sensitivity();
    assert_eq!(view.chart, Chart::Tornado);
    let sweep = view.sweep.clone().unwrap();
    assert_eq!(sweep.characteristic, Characteristic::TacticalDiameter);
    // The tornado's k_LR row has the heat map cell's elasticity.
    let k_lr = sweep.rows.iter().find(|r| r.key == "rudder.k_LR").unwrap();
    let e = k_lr.elasticity(sweep.base, sweep.percent).unwrap();
    let cell = matrix
        .get("rudder.k_LR", Characteristic::TacticalDiameter)
        .unwrap();
    assert_eq!(e, cell);
    assert!(e < -0.05, "a stronger rudder tightens the turn: E = {e}");
    let figures = harness.state_mut().current_figures();
    assert!(
        figures[0].title.contains("tactical diameter"),
        "{}",
        figures[0].title
    );

    // Back to the heat map: the top row's cell of the advance.
    harness.get_by_label("Heat map").click();
    harness.run_steps(3);
    let advance = matrix
        .characteristics
        .iter()
        .position(|c| *c == Characteristic::Advance)
        .unwrap();
    let at = harness
        .state()
        .sensitivity()
        .cell_position(0, advance)
        .unwrap();
    click_at(&mut harness, at);
    let top = matrix.rows[0].key.as_str();
    assert_eq!(harness.state().selected_coefficient(), Some(top));
    let sweep = harness.state().sensitivity().sweep.clone().unwrap();
    assert_eq!(sweep.characteristic, Characteristic::Advance);
}

#[test]
fn a_small_study_shows_the_cores_percentiles_and_cancel_stops_a_large_one() {
    let mut harness = harness("turning:-35", View::MonteCarlo);
    harness.state_mut().monte_carlo_mut().samples = 20;
    harness.state_mut().monte_carlo_mut().seed = 5;
    harness.get_by_label("Run study").click();
    harness.run_steps(2);
    harness.state_mut().wait_for_study();
    harness.run_steps(3);

    // The same study from the core: the session's ship at its speed, the same seed.
    let app = harness.state();
    let setup = app.monte_carlo().setup(&app.session).unwrap();
    assert_eq!(setup.samples, 20);
    let mut file = app.session.edited.clone();
    file.approach_speed_kn = app.session.speed_kn;
    let core = monte_carlo(&file, &setup, &|_, _| {}, &AtomicBool::new(false)).unwrap();
    let spreads = core.spreads();
    assert_eq!(app.monte_carlo().spreads(), spreads.as_slice());
    let diameter = core
        .characteristics
        .iter()
        .position(|c| *c == Characteristic::TacticalDiameter)
        .unwrap();
    let d = spreads[diameter].unwrap();
    // A drawn ship whose run fails has no characteristics; the rest reach the turn.
    // With each curve drawn by one factor all 20 have a self-propulsion point and
    // complete the turn.
    let failed = core.samples.iter().filter(|s| s.outcome.is_err()).count();
    assert_eq!(failed, 0, "{failed} of 20 failed");
    assert_eq!(d.count, 20 - failed);
    harness.get_by_label_contains(&format!(
        "20 samples of {} coefficients in {} factors",
        core.coefficients.len(),
        core.factors.len()
    ));
    harness.get_by_label_contains(&format!("{} of 20 completed", 20 - failed));
    assert!(d.p5 < d.p50 && d.p50 < d.p95, "{d:?}");
    // Table 5, CSRS -35 deg: 1167 m, inside the 5-95 % band of a 5 % spread.
    assert!(d.p5 < 1167.0 && d.p95 > 1167.0, "{d:?}");
    // The table shows them.
    for value in [d.mean, d.p5, d.p50, d.p95] {
        let text = format_value(value);
        assert!(
            harness.query_all_by_label(&text).count() >= 1,
            "{text} not in the table"
        );
    }
    harness.get_by_label(&Characteristic::TacticalDiameter.label());
    let figures = harness.state_mut().current_figures();
    assert_eq!(
        figures[0].panels.len(),
        3,
        "the envelope and two histograms"
    );
    // The table's switch adds the tactical diameter's histogram, of the samples that
    // reach it.
    harness
        .state_mut()
        .monte_carlo_mut()
        .toggle_histogram(Characteristic::TacticalDiameter);
    let figures = harness.state_mut().current_figures();
    assert_eq!(figures[0].panels.len(), 4);
    assert_eq!(
        figures[0].panels[3].title,
        format!("tactical diameter of {} samples of 20", d.count)
    );

    // A large study, cancelled: it says so and the finished one stays.
    harness.state_mut().monte_carlo_mut().samples = 50_000;
    harness.get_by_label("Run study").click();
    harness.run_steps(1);
    assert!(harness.state().monte_carlo().is_running());
    harness.get_by_label("Cancel").click();
    harness.run_steps(1);
    harness.state_mut().wait_for_study();
    harness.run_steps(2);
    let view = harness.state().monte_carlo();
    assert!(!view.is_running());
    assert_eq!(view.problem(), Some("the study was cancelled"));
    assert_eq!(view.study.as_ref().unwrap().samples.len(), 20);
}

#[test]
fn the_study_views_take_the_trials_margins_and_show_the_probability_of_passing() {
    // Monte Carlo of the trials: the table gives each criterion's P(pass) as the core
    // counts it for the same seed.
    let mut harness = harness("turning:-35", View::MonteCarlo);
    harness.get_by_label("MSC.137 trials").click();
    harness.run_steps(1);
    harness.state_mut().monte_carlo_mut().samples = 6;
    harness.state_mut().monte_carlo_mut().seed = 3;
    harness.get_by_label("Run study").click();
    harness.run_steps(2);
    harness.state_mut().wait_for_study();
    harness.run_steps(3);
    let app = harness.state();
    let setup = app.monte_carlo().setup(&app.session).unwrap();
    assert_eq!(setup.subject, quadrant::study::StudySubject::Trials);
    let mut file = app.session.edited.clone();
    file.approach_speed_kn = app.session.speed_kn;
    let core = monte_carlo(&file, &setup, &|_, _| {}, &AtomicBool::new(false)).unwrap();
    let rates = core.pass_rates();
    assert_eq!(rates.len(), 7);
    harness.get_by_label("P(pass)");
    for rate in &rates {
        let text = format!(
            "{:.2} ({}/{})",
            rate.probability().unwrap(),
            rate.passed,
            rate.judged
        );
        assert!(
            harness.query_all_by_label(&text).count() >= 1,
            "{text} not in the table"
        );
    }
    harness.get_by_label(&Characteristic::TRIALS_MARGINS[1].label());

    // The sensitivity of the trials: every column of the heat map is a margin.
    harness.state_mut().view = View::Sensitivity;
    harness.run_steps(2);
    harness.get_by_label("MSC.137 trials").click();
    harness.state_mut().sensitivity_mut().percent = 10.0;
    harness.run_steps(1);
    harness.get_by_label("Run sweep").click();
    harness.run_steps(2);
    harness.state_mut().wait_for_sweep();
    harness.run_steps(3);
    let matrix = harness.state().sensitivity().matrix.clone().unwrap();
    assert_eq!(
        matrix.characteristics,
        Characteristic::TRIALS_MARGINS.to_vec()
    );
    // A stronger rudder tightens the turn: the tactical diameter's margin grows.
    let e = matrix
        .get("rudder.k_LR", Characteristic::TRIALS_MARGINS[1])
        .unwrap();
    assert!(e > 0.5, "E = {e}");
}

//! Speed of the core: one force evaluation, a 600 s zigzag, a turning circle to steady
//! state, the whole validation set, and parsing orders files of 1000 and 10 000 orders
//! (linear in their length). Run: cargo bench --bench simulation

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, OrderSchedule, RunSetup, simulate};
use quadrant::model::Velocity;
use quadrant::model::forces::{ForceInputs, evaluate};
use quadrant::model::ship::{Scale, Ship};
use quadrant::ship::io::bundled_tanker;
use quadrant::validate::{ReferenceTables, validate};

fn tanker() -> Ship {
    Ship::from_file(&bundled_tanker().unwrap_or_else(|e| panic!("{e}")))
}

fn benches(c: &mut Criterion) {
    let ship = tanker();
    let inputs = ForceInputs {
        velocity: Velocity {
            u_m_s: 6.0,
            v_m_s: -0.8,
            r_rad_s: 0.004,
        },
        shaft_rate_rps: 1.4,
        rudder_angle_rad: -0.35,
    };
    c.bench_function("force evaluation", |b| {
        b.iter(|| evaluate(black_box(&ship), Scale::Ship, black_box(&inputs)))
    });

    let zigzag = match Maneuver::parse("zigzag:20/20") {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    let mut setup = RunSetup::new(&ship, Condition::Csrs, zigzag);
    setup.duration_s = Some(600.0);
    c.bench_function("zigzag 20/20, 600 s", |b| {
        b.iter(|| simulate(&ship, black_box(&setup)))
    });

    let turn = match Maneuver::parse("turning:-35") {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    let setup = RunSetup::new(&ship, Condition::Csrs, turn);
    c.bench_function("turning circle -35 deg to steady state", |b| {
        b.iter(|| simulate(&ship, black_box(&setup)))
    });

    let mut group = c.benchmark_group("validate");
    group.sample_size(10);
    group.bench_function("Tables 4 and 5", |b| {
        b.iter(|| validate(&ship, &ReferenceTables::default()))
    });
    group.finish();

    let mut group = c.benchmark_group("orders file");
    group.sample_size(10);
    for count in [1000, 10_000] {
        let mut text = String::from("duration_s = 90000.0\n");
        for i in 0..count {
            let helm = if i % 2 == 0 { 10.0 } else { -10.0 };
            text.push_str(&format!(
                "[[order]]\ntime_s = {}.0\nhelm_deg = {helm:?}\n",
                5 * i
            ));
        }
        group.bench_function(format!("{count} orders"), |b| {
            b.iter(|| OrderSchedule::parse(black_box(&text), "orders.toml"))
        });
    }
    group.finish();
}

criterion_group!(simulation, benches);
criterion_main!(simulation);

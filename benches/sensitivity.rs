//! Speed of a full coefficient sensitivity sweep (the base run and two perturbed runs
//! per swept coefficient, on rayon's pool), CSRS, +-10 %: the tactical diameter of the
//! 35 deg turning circle and the first overshoot of the 20/20 zigzag, and the matrix
//! of every characteristic of the turning circle (`sensitivity --all`, target 0.5 s).
//! Run: cargo bench --no-default-features --bench sensitivity

use std::hint::black_box;
use std::sync::atomic::AtomicBool;

use criterion::{Criterion, criterion_group, criterion_main};
use quadrant::condition::Condition;
use quadrant::maneuver::Maneuver;
use quadrant::sensitivity::{SweepSetup, run_sweep, sweep};
use quadrant::ship::io::parse_ship_file;

fn setup(maneuver: &str) -> SweepSetup {
    match Maneuver::parse(maneuver) {
        Ok(m) => SweepSetup::new(Condition::Csrs, m),
        Err(e) => panic!("{e}"),
    }
}

fn benches(c: &mut Criterion) {
    let text = include_str!("../ships/tanker.toml");
    let file = match parse_ship_file(text, "ships/tanker.toml") {
        Ok(file) => file,
        Err(e) => panic!("{e}"),
    };
    let go = AtomicBool::new(false);
    let mut group = c.benchmark_group("sensitivity sweep");
    group.sample_size(10);
    for (maneuver, characteristic) in [
        ("turning:-35", "tactical_diameter_m"),
        ("zigzag:20/20", "alpha_01_deg"),
    ] {
        let spec = setup(maneuver);
        group.bench_function(format!("{maneuver} {characteristic}"), |b| {
            b.iter(|| {
                sweep(
                    black_box(&file),
                    black_box(&spec),
                    characteristic,
                    &|_, _| {},
                    &go,
                )
            })
        });
    }
    let turning = setup("turning:-35");
    group.bench_function("turning:-35 --all (matrix)", |b| {
        b.iter(|| {
            run_sweep(black_box(&file), black_box(&turning), &|_, _| {}, &go).map(|r| r.matrix())
        })
    });
    group.finish();
}

criterion_group!(sensitivity, benches);
criterion_main!(sensitivity);

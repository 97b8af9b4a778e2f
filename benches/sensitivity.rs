//! Speed of a full coefficient sensitivity sweep (the base run and two perturbed runs
//! per coefficient, on rayon's pool): the tactical diameter of the 35 deg turning
//! circle and the first overshoot of the 20/20 zigzag, CSRS, +-10 %.
//! Run: cargo bench --no-default-features --bench sensitivity

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use quadrant::condition::Condition;
use quadrant::maneuver::Maneuver;
use quadrant::sensitivity::{SweepSpec, sweep};
use quadrant::ship::io::parse_ship_file;

fn benches(c: &mut Criterion) {
    let text = include_str!("../ships/tanker.toml");
    let file = match parse_ship_file(text, "ships/tanker.toml") {
        Ok(file) => file,
        Err(e) => panic!("{e}"),
    };
    let mut group = c.benchmark_group("sensitivity sweep");
    group.sample_size(10);
    for (maneuver, characteristic) in [
        ("turning:-35", "tactical_diameter_m"),
        ("zigzag:20/20", "alpha_01_deg"),
    ] {
        let spec = SweepSpec {
            condition: Condition::Csrs,
            maneuver: match Maneuver::parse(maneuver) {
                Ok(m) => m,
                Err(e) => panic!("{e}"),
            },
            characteristic: characteristic.to_string(),
            percent: 10.0,
        };
        group.bench_function(format!("{maneuver} {characteristic}"), |b| {
            b.iter(|| sweep(black_box(&file), black_box(&spec), &|_, _| {}))
        });
    }
    group.finish();
}

criterion_group!(sensitivity, benches);
criterion_main!(sensitivity);

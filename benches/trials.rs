//! Speed of the standard trials: the whole MSC.137 set with the spiral and the pull-out
//! (eleven runs in parallel on rayon's pool), for the tanker at 15 kn. Target: 150 ms
//! on 2 cores. Run: cargo bench --bench trials

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use quadrant::condition::Condition;
use quadrant::model::ship::Ship;
use quadrant::ship::io::parse_ship_file;
use quadrant::trials::run_trials;

fn tanker() -> Ship {
    let text = include_str!("../ships/tanker.toml");
    match parse_ship_file(text, "ships/tanker.toml") {
        Ok(file) => Ship::from_file(&file),
        Err(e) => panic!("{e}"),
    }
}

fn benches(c: &mut Criterion) {
    let ship = tanker();
    let speed = ship.approach_speed_m_s;
    c.bench_function("trials: the whole set", |b| {
        b.iter(
            || match run_trials(black_box(&ship), Condition::Csrs, speed) {
                Ok(report) => report.verdicts.len(),
                Err(e) => panic!("{e}"),
            },
        )
    });
}

criterion_group! {
    name = trials;
    config = Criterion::default().sample_size(20);
    targets = benches
}
criterion_main!(trials);

//! `quadrant animate` of the 20/20 zigzag (CSRS) at 10 frames per second, x30, 800x600:
//! 212 frames rendered offscreen (lavapipe on a machine without a GPU), quantized and
//! encoded as GIF; the run itself is simulated once, outside the measurement.
//! Target: 10 s on 2 cores. Run: cargo bench --bench animate

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use quadrant::condition::Condition;
use quadrant::maneuver::{Maneuver, RunSetup, simulate};
use quadrant::model::ship::Ship;
use quadrant::plot::animation::{AnimationSpec, gif_bytes};
use quadrant::plot::figures::LabelledRun;
use quadrant::ship::io::bundled_tanker;

fn animate(c: &mut Criterion) {
    let ship = Ship::from_file(&bundled_tanker().unwrap_or_else(|e| panic!("{e}")));
    let maneuver = Maneuver::parse("zigzag:20/20").unwrap_or_else(|e| panic!("{e}"));
    let run = simulate(&ship, &RunSetup::new(&ship, Condition::Csrs, maneuver))
        .unwrap_or_else(|e| panic!("{e}"));
    let labelled = LabelledRun::new("zigzag:20/20 (CSRS)", &run);
    let spec = AnimationSpec {
        size: (800, 600),
        fps: 10.0,
        speedup: 30.0,
        from_s: 0.0,
        to_s: None,
        font_scale: 1.0,
    };
    let mut group = c.benchmark_group("animate");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(60));
    group.bench_function("zigzag 20/20, 10 fps, x30, 800x600", |b| {
        b.iter(|| {
            let bytes = gif_bytes(&ship, &labelled, None, &spec, |_, _| {})
                .unwrap_or_else(|e| panic!("{e}"));
            black_box(bytes.len())
        })
    });
    group.finish();
}

criterion_group!(benches, animate);
criterion_main!(benches);

//! Criterion timing of envelope points: one point (one Hooke–Jeeves search of 2 × 150
//! evaluations on the small Bosporus scenario, northbound, Table 2's moderate condition) and a
//! small grid sweep of 9 points on the current rayon pool (points per second = 9 / time).
//!
//! `cargo bench -p envelope`

use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let path = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/envelope_small.toml"
    ));
    let env = envelope::load::load(path).expect("test envelope");
    let line = env.lines()[0];
    let mut g = c.benchmark_group("envelope");
    g.sample_size(10);
    g.bench_function("point_hj_2x150", |b| {
        b.iter(|| black_box(env.point(&line, 20.0).expect("point")))
    });
    let mut grid = env.clone();
    grid.bisection = false;
    g.bench_function("grid_9_points", |b| {
        b.iter(|| black_box(grid.run().expect("sweep")))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

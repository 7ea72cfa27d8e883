//! Scenario-level benchmarks: one cost evaluation of the Bosporus passage (KVLCC2, 540 s,
//! dt = 2 s, 18 held rudder orders); one evaluation through the prefix-state cache when only
//! the last order changed; one Hooke–Jeeves run (lattice, from the pilot schedule,
//! sequential) with the plain objective and with the prefix-state cache
//! (`passage::optim::StagedCache`); one portfolio search of the first case; the whole default
//! matrix of scenarios/bosporus.toml (7 cases, portfolio) on pools of 1 and 2 threads, and its
//! six Table 2 cases on 2 threads.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use passage::Scenario;

fn bench(c: &mut Criterion) {
    let sc = Scenario::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/bosporus.toml"
    )))
    .expect("bundled scenario");
    let case = &sc.cases[0];
    let passage = sc.passage(case);
    let orders = passage.pilot_start(5.0, 35.0);
    c.bench_function("passage_cost_evaluation", |b| {
        b.iter(|| passage.cost(black_box(&orders)))
    });
    // One evaluation through the prefix cache when only the last held order changed (what a
    // coordinate search mostly asks): the first 17 of 18 stages resume from the cache.
    {
        let cache = passage::optim::StagedCache::new(&passage, 8);
        let mut a = orders.clone();
        let last = a.len() - 1;
        let x0 = a[last];
        let mut k = 0u64;
        c.bench_function("passage_cost_evaluation_prefix_cached_last_stage", |b| {
            b.iter(|| {
                // A new last order every call (never a whole-point hit), the same prefix.
                k += 1;
                a[last] = x0 + 1e-3 * (k % 10_000) as f64;
                cache.cost(black_box(&a))
            })
        });
    }
    let n = passage.orders();
    let bounds = passage::optim::Bounds::uniform(n, -35.0, 35.0).expect("bounds");
    let hj = passage::optim::HookeJeeves {
        initial_step: 10.0,
        lattice: Some(5.0),
        max_evals: 2000,
        parallel: false,
        ..passage::optim::HookeJeeves::default()
    };
    let mut g = c.benchmark_group("hooke_jeeves_run");
    g.sample_size(20);
    g.bench_function("plain", |b| {
        b.iter(|| hj.minimize(|x: &[f64]| passage.cost(x), &orders, Some(&bounds)))
    });
    g.bench_function("prefix_cached", |b| {
        b.iter(|| {
            let cache = passage::optim::StagedCache::new(&passage, 64);
            hj.minimize(|x: &[f64]| cache.cost(x), &orders, Some(&bounds))
        })
    });
    g.finish();
    // One portfolio search of the first case (sequentially inside, as one row of the matrix).
    let mut g = c.benchmark_group("search");
    g.sample_size(10);
    g.bench_function("portfolio_case0", |b| {
        b.iter(|| {
            sc.run_case(case, passage::MethodKind::Portfolio)
                .expect("case")
        })
    });
    g.finish();
    // The default matrix on a pool of 1 and of 2 threads (results are bit-identical; the ratio
    // of the two times is the parallel efficiency), and the six cases of seed 000's Table 2
    // (the matrix without the fixed-distance case) on 2 threads: the search issue's target
    // is 30 s wall on 2 cores.
    let mut six = sc.clone();
    six.cases
        .retain(|c| c.name != "N-extreme-35-fixed-distance");
    assert_eq!(six.cases.len(), 6, "the six Table 2 cases");
    let mut g = c.benchmark_group("matrix");
    g.sample_size(10);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool");
        g.bench_function(format!("bosporus_default_matrix_{threads}_threads"), |b| {
            b.iter(|| pool.install(|| sc.run().expect("matrix")))
        });
        if threads == 2 {
            g.bench_function("bosporus_six_cases_2_threads", |b| {
                b.iter(|| pool.install(|| six.run().expect("six cases")))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

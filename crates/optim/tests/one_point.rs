//! A lattice with one point per dimension (bounds narrower than one spacing) is a valid,
//! degenerate search space: every lattice method returns that point, never panics.
use optim::{Bounds, HookeJeeves};

#[test]
fn hooke_jeeves_on_a_one_point_lattice_returns_the_point() {
    let b = Bounds::uniform(3, -2.5, 2.5).unwrap();
    let hj = HookeJeeves {
        lattice: Some(5.0),
        initial_step: 10.0,
        max_evals: 100,
        ..HookeJeeves::default()
    };
    let r = hj
        .minimize(
            |x: &[f64]| x.iter().map(|v| v * v).sum(),
            &[1.0, -1.0, 2.0],
            Some(&b),
        )
        .unwrap();
    assert_eq!(r.x, vec![0.0, 0.0, 0.0]);
    assert_eq!(r.f, 0.0);
}

#[test]
fn the_portfolio_on_a_one_point_lattice_returns_the_point() {
    let b = Bounds::uniform(3, -2.5, 2.5).unwrap();
    let pf = optim::Portfolio {
        lattice: 5.0,
        hj_initial_step: 10.0,
        max_evals: 200,
        random_starts: 2,
        cma_runs: 1,
        ..optim::Portfolio::default()
    };
    let starts = [optim::Start {
        label: "x0".into(),
        x: vec![1.0, -1.0, 2.0],
    }];
    let r = pf
        .minimize(|x: &[f64]| x.iter().map(|v| v * v).sum(), &starts, &b)
        .unwrap();
    assert_eq!(r.x, vec![0.0, 0.0, 0.0]);
    assert_eq!(r.f, 0.0);
}

//! The jump of the cage torque of cases/regression/acbb-35mm-tp2275-outer-land.toml at
//! 72 000 rpm (power minimisation, outer-land cage, 667 N thrust): the Filippov sliding state on
//! the race-control geometry (`solve_uncoupled`, docs/model.md §8.4), and the coupled solve that
//! starts from it (with the default split 24 × 20 it fails: its coupling alternates between
//! braked branches at 0.17–0.18 ω_i, 40 iterations; timed as the cost of that answer).
use criterion::{Criterion, criterion_group, criterion_main};
use raceway_case::sweep::SweepCase;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/regression/acbb-35mm-tp2275-outer-land.toml");
    let case = SweepCase::read(&path)
        .expect("readable")
        .case_with(&[("operating.inner_speed_rpm", 72_000.0)])
        .expect("valid case");
    let p = case.quasi_dynamic().cloned().expect("quasi-dynamic");
    let uncoupled = p.solve_uncoupled(&case.solver);
    assert!(uncoupled.sliding_state.is_some(), "{:?}", uncoupled.status);
    c.bench_function(
        "quasi_dynamic/tp2275-outer-land-72000rpm_sliding_state_uncoupled",
        |b| b.iter(|| p.solve_uncoupled(&case.solver)),
    );
    let coupled = p.solve(&case.solver);
    assert!(
        coupled.status.converged() || coupled.status.message.contains("coupling did not converge"),
        "{:?}",
        coupled.status
    );
    c.bench_function("quasi_dynamic/tp2275-outer-land-72000rpm_coupled", |b| {
        b.iter(|| p.solve(&case.solver))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(10));
    targets = bench
}
criterion_main!(benches);

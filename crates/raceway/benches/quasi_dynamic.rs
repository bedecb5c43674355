//! One quasi-dynamic operating point of the 20-ball 4PCBB-1234 at 10 000 rpm:
//! combined load F_x = 10 kN, F_y = 5 kN (every ball solved), power minimisation and
//! equilibrium; and pure axial load (balls share one kinematic solve). Mobil Jet II at 120 °C,
//! inner-ring-guided cage as in cases/4pcbb-1234.toml.
#[path = "common.rs"]
mod common;

use common::{four_point_1234, speeds_10000_rpm, table1_lubrication};
use criterion::{Criterion, criterion_group, criterion_main};
use raceway::cage::{Cage, CageGuidance, JournalModel, ShortJournal};
use raceway::quasi_dynamic::KinematicHypothesis;
use raceway::quasi_dynamic::{QuasiDynamicOptions, QuasiDynamicProblem};
use raceway::{LoadCase, ModelOptions, QuasiStaticProblem, SolverOptions};

fn problem(loads: [f64; 5], hypothesis: KinematicHypothesis) -> QuasiDynamicProblem {
    let speeds = speeds_10000_rpm();
    let lubrication = table1_lubrication();
    let qs = QuasiStaticProblem::new(
        four_point_1234(),
        speeds,
        LoadCase::loads(loads),
        ModelOptions::default(),
    )
    .expect("problem")
    .with_lubrication(lubrication);
    let journal =
        ShortJournal::new(137.6e-3, 137.9e-3, 6e-3, JournalModel::Ocvirk).expect("journal");
    let cage = Cage::new(
        CageGuidance::InnerRing,
        Some(journal),
        0.3e-3,
        0.05,
        0.25,
        19.05e-3,
    )
    .expect("cage");
    let options = QuasiDynamicOptions {
        hypothesis,
        ..QuasiDynamicOptions::default()
    };
    QuasiDynamicProblem::new(qs, cage, options).expect("quasi-dynamic problem")
}

fn bench(c: &mut Criterion) {
    let solver = SolverOptions::default();
    let cases = [
        (
            "quasi_dynamic/4pcbb-1234_combined_power_minimisation",
            [10_000.0, 5_000.0, 0.0, 0.0, 0.0],
            KinematicHypothesis::PowerMinimisation,
        ),
        (
            "quasi_dynamic/4pcbb-1234_combined_equilibrium",
            [10_000.0, 5_000.0, 0.0, 0.0, 0.0],
            KinematicHypothesis::Equilibrium,
        ),
        (
            "quasi_dynamic/4pcbb-1234_axial_power_minimisation",
            [10_000.0, 0.0, 0.0, 0.0, 0.0],
            KinematicHypothesis::PowerMinimisation,
        ),
    ];
    for (name, loads, hypothesis) in cases {
        let p = problem(loads, hypothesis);
        let s = p.solve(&solver);
        assert!(s.status.converged(), "{name} converges: {:?}", s.status);
        c.bench_function(name, |b| b.iter(|| p.solve(&solver)));
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(10));
    targets = bench
}
criterion_main!(benches);

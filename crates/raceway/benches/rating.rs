//! Ratings of a solved load distribution (docs/model.md §13): ISO 281 C, C₀, C_u, P, L₁₀,
//! ISO/TS 16281 L₁₀r, κ, a_ISO, static safety and truncation margin of the paper's 4PCBB-1234
//! (Z = 20, four contacts per ball, combined load at 10 000 rpm, Mobil Jet II); and the
//! operating clearance of a mounted 6206-like bearing (fits, temperatures, speed).
use criterion::{Criterion, criterion_group, criterion_main};
#[path = "common.rs"]
mod common;

use common::{four_point_1234, speeds_10000_rpm, table1_lubrication};
use raceway::clearance::{self, BearingDimensions, Mounting, Part, Temperatures};
use raceway::rating::{self, RatingOptions};
use raceway::{Bearing, GeometrySpec, LoadCase, Material, ModelOptions, QuasiStaticProblem};
use raceway::{SolverOptions, Speeds};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let speeds = speeds_10000_rpm();
    let lubrication = table1_lubrication();
    let problem = QuasiStaticProblem::new(
        four_point_1234(),
        speeds,
        LoadCase::loads([10_000.0, 5_000.0, 0.0, 500.0, 0.0]),
        ModelOptions::default(),
    )
    .expect("valid problem")
    .with_lubrication(lubrication);
    let solution = problem.solve(&SolverOptions::default());
    assert!(solution.status.converged(), "{:?}", solution.status);
    let options = RatingOptions::default();
    let r = rating::rate(&problem, &solution, &options).expect("rated");
    assert!(r.reference.life.is_some() && r.kappa.is_some());
    c.bench_function("rating/4pcbb-1234_combined_10000rpm", |b| {
        b.iter(|| black_box(rating::rate(black_box(&problem), &solution, &options)))
    });

    let steel = Material::aisi_52100();
    let spec = GeometrySpec {
        ball_count: 9,
        ball_diameter: 9.525e-3,
        pitch_diameter: 46e-3,
        radial_clearance: 20e-6,
        inner_groove_curvature: 0.52,
        outer_groove_curvature: 0.53,
        ..GeometrySpec::harris_209()
    };
    let bearing = Bearing::new(spec, steel, steel).expect("valid");
    let dims = BearingDimensions::new(&bearing, 30e-3, 62e-3, Some(16e-3)).expect("valid");
    let mounting = Mounting {
        shaft_interference: 12e-6,
        housing_interference: 4e-6,
        housing_outside_diameter: Some(0.11),
        temperatures: Temperatures {
            inner_ring: 343.15,
            outer_ring: 333.15,
            shaft: 343.15,
            housing: 323.15,
            ball: None,
        },
        ..Mounting::free(dims, Part::steel(steel))
    };
    let running = Speeds {
        inner: 3000.0 * std::f64::consts::PI / 30.0,
        outer: 0.0,
    };
    c.bench_function("clearance/6206_fits_temperatures_speed", |b| {
        b.iter(|| {
            black_box(clearance::operating_clearance(
                black_box(&bearing),
                &mounting,
                &running,
            ))
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(50).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);

//! One contact's traction integral at the default quadratures (split 12 × 10 per piece, and the
//! power minimisation's split 24 × 20; Houpert shear,
//! WLF–Yasutomi viscosity with the Mobil Jet II parameters of data/lubricants/mobil-jet-ii.toml,
//! a groove contact of the 4PCBB-1234 with sliding and spin), and one viscosity evaluation.
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
#[path = "common.rs"]
mod common;

use common::mobil_jet_ii;
use raceway::lubricant::Viscosity;
use raceway::traction::integrate::{Derivatives, FilmSensitivity, integrate_with};
use raceway::traction::{ContactPatch, FilmState, Quadrature, SurfaceVelocities, integrate};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let oil = mobil_jet_ii();
    let patch = ContactPatch {
        ball_centre: Vector3::new(0.0, 0.0745, 0.0),
        normal: Vector3::new(-0.65, -0.76, 0.0).normalize(),
        transverse_semi_axis: 1.46e-3,
        rolling_semi_axis: 0.19e-3,
        max_pressure: 1.3e9,
        deformed_radius: 2.0 * 0.525 * 19.05e-3 / (2.0 * 0.525 + 1.0),
        ball_radius: 19.05e-3 / 2.0,
        transverse_limits: (-1.0, 1.0),
    };
    let motion = SurfaceVelocities {
        ball: Vector3::new(-3900.0, 2100.0, 0.0),
        race: 570.0,
    };
    let film = FilmState {
        central_thickness: 0.32e-6,
        temperature: 393.15,
        fluid_share: 0.99,
        shear_heating: false,
    };
    for (name, quadrature) in [
        ("traction/contact_split_12x10", Quadrature::DEFAULT),
        ("traction/contact_split_24x20", Quadrature::split(24, 20)),
        ("traction/contact_split_10x8", Quadrature::split(10, 8)),
        ("traction/contact_tensor_10x8", Quadrature::tensor(10, 8)),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| {
                integrate(
                    black_box(&patch),
                    black_box(&motion),
                    &film,
                    &oil,
                    quadrature,
                )
            })
        });
    }
    let sensitivity = FilmSensitivity::default();
    let second = Derivatives::Second {
        moment_axis: Vector3::new(-0.88, 0.47, 0.0),
        force_axis: Vector3::z(),
    };
    for (name, derivatives, quadrature) in [
        (
            "traction/contact_split_12x10_first",
            Derivatives::First,
            Quadrature::DEFAULT,
        ),
        (
            "traction/contact_split_12x10_second",
            second,
            Quadrature::DEFAULT,
        ),
        (
            "traction/contact_split_24x20_second",
            second,
            Quadrature::split(24, 20),
        ),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| {
                integrate_with(
                    black_box(&patch),
                    black_box(&motion),
                    &film,
                    Some(&sensitivity),
                    &oil,
                    quadrature,
                    derivatives,
                    None,
                )
            })
        });
    }
    c.bench_function("lubricant/wlf_yasutomi_viscosity", |b| {
        b.iter(|| oil.viscosity.viscosity(black_box(0.8e9), black_box(393.15)))
    });
    // The data-sheet oil of examples/lubricants/mobil-jet-ii-data-sheet.toml (Walther + Roelands).
    let sheet = raceway::lubricant::DataSheet::new(
        27.6e-6,
        5.1e-6,
        10.0e-9,
        372.15,
        raceway::lubricant::Density::new(1003.5, 288.15, 7.5e-4).expect("density"),
    )
    .expect("data-sheet oil");
    c.bench_function("lubricant/data_sheet_viscosity", |b| {
        b.iter(|| sheet.viscosity(black_box(0.8e9), black_box(393.15)))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(50).measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);

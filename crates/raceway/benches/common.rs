//! Shared bench inputs: the paper's 4PCBB-1234 (no lands: with the 137.6 mm inner land of the
//! paper case file the ball at 90° of a combined load rides over the shoulder) and Mobil Jet
//! II with the parameters of data/lubricants/mobil-jet-ii.toml.
#![allow(dead_code)]

use raceway::cage::{Cage, CageGuidance, JournalModel, ShortJournal};
use raceway::film::{Lubrication, ThermalReduction};
use raceway::lubricant::{Density, Houpert, Lubricant, ShearModel, ViscosityModel, WlfYasutomi};
use raceway::quasi_dynamic::{KinematicHypothesis, QuasiDynamicOptions, QuasiDynamicProblem};
use raceway::{
    Bearing, GeometrySpec, LoadCase, Material, ModelOptions, QuasiStaticProblem, Speeds,
};

pub fn four_point_1234() -> Bearing {
    let steel = Material::aisi_52100();
    let spec = GeometrySpec {
        ball_count: 20,
        ball_diameter: 19.05e-3,
        pitch_diameter: 149e-3,
        radial_clearance: 150e-6,
        inner_groove_curvature: 0.525,
        outer_groove_curvature: 0.51,
        inner_shim_angle: 20f64.to_radians(),
        outer_shim_angle: 30f64.to_radians(),
        inner_land_diameter: None,
        outer_land_diameter: None,
        azimuth_offset: 0.0,
        land_sides: raceway::geometry::LandSides::default(),
        nominal_contact_angle: None,
    };
    Bearing::new(spec, steel, steel).expect("valid bearing")
}

pub fn mobil_jet_ii() -> Lubricant {
    let viscosity = WlfYasutomi::mobil_jet_ii();
    let density = Density::new(1003.5, 288.15, 7.5e-4).expect("density");
    let shear = ShearModel::Houpert(Houpert::new(4e6, 2e6, 0.07).expect("shear"));
    Lubricant::new(
        "mobil-jet-ii",
        ViscosityModel::WlfYasutomi(viscosity),
        density,
        0.14,
        2000.0,
        shear,
        0.1,
    )
    .expect("lubricant")
}

/// The paper's operating point of the 4PCBB-1234 benches: inner ring at 10 000 rpm.
pub fn speeds_10000_rpm() -> Speeds {
    Speeds {
        inner: 10_000.0 * std::f64::consts::PI / 30.0,
        outer: 0.0,
    }
}

/// Table 1 lubrication: Mobil Jet II at 120 °C, 3 l/h, RMS roughness 0.15/0.05 µm, Gupta's
/// inlet shear heating.
pub fn table1_lubrication() -> Lubrication {
    Lubrication::new(
        mobil_jet_ii(),
        393.15,
        3.0 / 3.6e6,
        0.15e-6,
        0.05e-6,
        ThermalReduction::Gupta,
    )
    .expect("lubrication")
}

/// One quasi-dynamic operating point of the 4PCBB-1234 at 10 000 rpm under `loads`
/// (F_x, F_y, F_z, M_y, M_z), Table 1 lubrication and the inner-ring-guided cage of
/// cases/4pcbb-1234.toml, solved under `hypothesis`.
pub fn quasi_dynamic_1234(loads: [f64; 5], hypothesis: KinematicHypothesis) -> QuasiDynamicProblem {
    let qs = QuasiStaticProblem::new(
        four_point_1234(),
        speeds_10000_rpm(),
        LoadCase::loads(loads),
        ModelOptions::default(),
    )
    .expect("problem")
    .with_lubrication(table1_lubrication());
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
    QuasiDynamicProblem::new(qs, cage, QuasiDynamicOptions::for_hypothesis(hypothesis))
        .expect("quasi-dynamic problem")
}

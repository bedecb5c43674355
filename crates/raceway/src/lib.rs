//! # Raceway
//!
//! Quasi-static and quasi-dynamic analysis of ball bearings with 2, 3 or 4 contact points:
//! deep-groove, angular-contact, three-point (split outer ring) and four-point-contact (both
//! rings split, "gothic arch") bearings. The model is described in `docs/model.md` of the
//! repository; section numbers (§) below refer to it.
//!
//! ## Conventions (docs/model.md §1)
//! - SI units everywhere: m, N, Pa, rad, rad/s, kg, K. Case files and reports convert at the
//!   edge (the `raceway-case` crate).
//! - Bearing axis x; radial plane y–z. Ball j sits at azimuth ψ_j = 2πj/Z + Δψ, measured from +y
//!   towards +z. In a ball's meridian plane: x axial, r radial outward, e_t = e_x × e_r.
//! - The outer ring is the fixed reference; the inner ring has five displacements
//!   q = (δx, δy, δz, γy, γz) and carries the external loads (F_x, F_y, F_z, M_y, M_z), moments
//!   about the bearing centre, M_y = Σ(z F_x − x F_z), M_z = Σ(x F_y − y F_x).
//! - Contacts 1, 2 are on the inner ring, 3, 4 on the outer ring; 1–3 is the diagonal pair that
//!   carries F_x > 0, 2–4 carries F_x < 0. Single-arc raceways have contacts 1 and 3 only.
//! - Contact angles are reported positive. Speeds are about +x.
//!
//! ## Example: the Stribeck load distribution of Harris's 209 bearing
//!
//! Build a bearing, load it, solve, read a contact. With zero clearance the most loaded ball of
//! a radially loaded deep-groove bearing carries Q_max ≈ 4.37 F_r/Z (Stribeck; Harris &
//! Kotzalas 2007 §7.2; 4.386 for Z = 9 discrete balls).
//!
//! ```
//! use raceway::{
//!     Bearing, GeometrySpec, LoadCase, Material, ModelOptions, QuasiStaticProblem,
//!     SolverOptions, Speeds,
//! };
//! # fn main() -> raceway::Result<()> {
//! let steel = Material::aisi_52100();
//! let spec = GeometrySpec { radial_clearance: 0.0, ..GeometrySpec::harris_209() };
//! let bearing = Bearing::new(spec, steel, steel)?;
//! let radial = 5_000.0; // N, on the inner ring along +y (ball 0 sits at +y)
//! let problem = QuasiStaticProblem::new(
//!     bearing,
//!     Speeds::default(), // at rest
//!     LoadCase::loads([0.0, radial, 0.0, 0.0, 0.0]),
//!     ModelOptions::default(),
//! )?;
//! let solution = problem.solve(&SolverOptions::default());
//! solution.ensure_converged()?;
//! let contact = &solution.balls[0].contacts[0]; // ball 0, inner contact 1
//! let stribeck = 9.0 * contact.load / radial;
//! assert!((stribeck / 4.386 - 1.0).abs() < 0.01, "{stribeck}");
//! // p_max = 3Q/(2πab); by hand with Hamrock–Brewe's κ ≈ 9.4, ℰ ≈ 1.019: a ≈ 2.09 mm,
//! // b ≈ 0.22 mm, p_max ≈ 2.5 GPa.
//! let p_max = 1.5 * contact.load / (std::f64::consts::PI * contact.semi_major * contact.semi_minor);
//! assert!((contact.max_pressure / p_max - 1.0).abs() < 1e-12);
//! assert!((contact.max_pressure / 2.5e9 - 1.0).abs() < 0.04, "{}", contact.max_pressure);
//! # Ok(())
//! # }
//! ```
//!
//! ## Layers (dependencies run downwards only)
//! - [`numerics`]: dual numbers, root finders, solver outcomes.
//! - [`geometry`]: the bearing, its raceway arcs, clearance and lands.
//! - [`contact`]: the Hertz point contact, ellipse truncation, race-control kinematics.
//! - [`lubricant`] (viscosity and shear laws) → [`film`] (EHL film of a contact, supply).
//! - [`traction`]: tangential forces of one contact (shear integrals, rolling forces, drag).
//! - [`quasi_static`]: the 5-DOF load distribution and stiffness.
//! - [`cage`] and [`quasi_dynamic`]: ball and cage kinematics from the tangential forces,
//!   coupled with the load distribution.
//! - [`heat_balance`]: the steady thermal network of rings, balls and oil; the quasi-dynamic
//!   analysis solves it with the kinematics when asked.
//! - [`analysis`]: one entry point for either analysis.

// The crate's own name in its unit tests, which share the benches' inputs (benches/common.rs).
#[cfg(test)]
extern crate self as raceway;

pub mod analysis;
pub mod cage;
pub mod clearance;
pub mod contact;
pub mod error;
pub mod film;
pub mod geometry;
pub mod heat_balance;
pub mod lubricant;
pub mod numerics;
pub mod quasi_dynamic;
pub mod quasi_static;
pub mod rating;
pub mod traction;

pub use analysis::{Analysis, AnalysisSolution};
pub use contact::hertz::HertzModel;
pub use contact::race_control::RaceControl;
pub use error::{Allowed, Error, Param, Result};
pub use geometry::{Bearing, GeometrySpec, Material};
pub use numerics::{Outcome, Termination};
pub use quasi_static::{
    DofControl, LoadCase, ModelOptions, QuasiStaticProblem, QuasiStaticSolution, SolverOptions,
    Speeds,
};

//! Quasi-static model of a ball bearing in 5 degrees of freedom (docs/model.md §4; Jones 1960,
//! J. Basic Eng. 82:309–320; Harris & Kotzalas 2007 vol. 2 ch. 3; Leblanc & Nélias 2008,
//! Tribol. Trans. 51:372).
//!
//! Unknowns: the inner-ring displacement q = (δx, δy, δz, γy, γz) (the outer ring is the fixed
//! reference) and, per ball j, its centre (X_j, R_j) in its meridian plane. Equations: every
//! ball's force balance in its meridian plane (contact forces Q_k = K_n,k δ_k^{3/2}, centrifugal
//! force m(d_m/2)ω_c², gyroscopic friction of race control) and the inner ring's five force and
//! moment balances, F_ext + Σ (contact forces on the ring) = 0. Each ring DOF is load- or
//! displacement-controlled ([`DofControl`]).
//!
//! Solution: Newton–Raphson on the whole system with the exact Jacobian (forward-mode
//! differentiation of the per-ball equations, [`crate::numerics::dual`]); each ball's 2×2 block is
//! eliminated (Schur complement), so one iteration costs O(Z) plus one 5×5 solve. Unknowns are
//! scaled to µm and mrad, the step is capped and a backtracking line search on the squared
//! residual keeps it globally convergent; if Newton fails from the geometric start, the loads,
//! imposed displacements and speeds are ramped up in steps (continuation). Convergence: every
//! force residual (moments divided by d_m/2) ≤ tolerance × load scale, the load scale being the
//! largest of the external loads, contact loads and centrifugal forces (at least 1 mN). The converged Schur
//! complement is the stiffness matrix K = ∂F_ext/∂q.

pub(crate) mod ball;
mod continuation;
mod nested;
mod newton;
mod pseudo_transient;
mod seating;
mod solution;
mod start;
mod system;

pub use crate::contact::truncation::Truncation;
pub use ball::{ImposedBall, MAX_CONTACTS, friction_force};
pub use solution::{BallResult, ContactResult};

use crate::contact::hertz::HertzModel;
use crate::contact::race_control::RaceControl;
use crate::error::{Allowed, Param, Result, check, check_with};
use crate::film::Lubrication;
use crate::geometry::Bearing;
pub use crate::numerics::{Outcome, Termination};

/// Number of ring degrees of freedom.
pub const DOF_COUNT: usize = 5;

/// The ring DOFs in order: axial, radial y, radial z, tilt about y, tilt about z.
pub const DOF_NAMES: [&str; DOF_COUNT] = ["axial", "radial_y", "radial_z", "tilt_y", "tilt_z"];

/// How one ring DOF is driven.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DofControl {
    /// External load on the inner ring \[N\] or moment [N m]; the displacement is unknown.
    Load(f64),
    /// Imposed displacement \[m\] or tilt \[rad\]; the reaction is computed.
    Displacement(f64),
}

/// The five ring DOFs' controls (order of [`DOF_NAMES`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadCase {
    /// Control of each DOF.
    pub dofs: [DofControl; DOF_COUNT],
}

impl LoadCase {
    /// All DOFs load-controlled: (F_x, F_y, F_z \[N\], M_y, M_z [N m]) on the inner ring.
    pub fn loads(loads: [f64; DOF_COUNT]) -> Self {
        Self {
            dofs: loads.map(DofControl::Load),
        }
    }

    /// The same case with DOF `i` displacement-controlled.
    pub fn with_displacement(mut self, i: usize, value: f64) -> Self {
        self.dofs[i] = DofControl::Displacement(value);
        self
    }
}

/// Ring speeds about +x [rad/s].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Speeds {
    /// Inner ring ω_i.
    pub inner: f64,
    /// Outer ring ω_e.
    pub outer: f64,
}

impl Speeds {
    /// The faster ring's speed max(|ω_i|, |ω_e|) [rad/s].
    pub fn fastest(&self) -> f64 {
        self.inner.abs().max(self.outer.abs())
    }

    /// Whether either ring turns.
    pub fn any_rotation(&self) -> bool {
        self.inner != 0.0 || self.outer != 0.0
    }

    fn scaled(self, factor: f64) -> Self {
        Self {
            inner: self.inner * factor,
            outer: self.outer * factor,
        }
    }
}

/// Switches of the quasi-static model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelOptions {
    /// Include the centrifugal force m(d_m/2)ω_c².
    pub centrifugal: bool,
    /// Include the gyroscopic moment reacted by race-control friction.
    pub gyroscopic: bool,
    /// Which race controls the ball (docs/model.md §4.1).
    pub race_control: RaceControl,
    /// Hertz solution.
    pub hertz: HertzModel,
    /// Coulomb limit μ_g of the gyroscopic friction per contact (see `ball.rs`). Default 0.3.
    pub gyroscopic_friction_limit: f64,
}

impl Default for ModelOptions {
    fn default() -> Self {
        Self {
            centrifugal: true,
            gyroscopic: true,
            race_control: RaceControl::Outer,
            hertz: HertzModel::Exact,
            gyroscopic_friction_limit: 0.3,
        }
    }
}

/// Options of the Newton solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverOptions {
    /// Relative force tolerance (of the load scale). Default 1e-9.
    pub tolerance: f64,
    /// Newton iterations per attempt. Default 60.
    pub max_iterations: usize,
    /// Continuation steps tried when Newton fails from the geometric start (0: none). Default 6.
    pub load_steps: usize,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-9,
            max_iterations: 60,
            load_steps: 6,
        }
    }
}

impl SolverOptions {
    /// Validated options: 1e-15 ≤ tolerance < 1, 1 to 10 000 iterations per attempt, at most
    /// 1000 continuation steps (a solve is bounded in time).
    pub fn new(tolerance: f64, max_iterations: usize, load_steps: usize) -> Result<Self> {
        check(
            Param::SolverTolerance,
            tolerance,
            Allowed::half_open(1e-15, 1.0),
        )?;
        check(
            Param::SolverMaxIterations,
            max_iterations as f64,
            Allowed::closed(1.0, 10_000.0),
        )?;
        check(
            Param::SolverLoadSteps,
            load_steps as f64,
            Allowed::closed(0.0, 1000.0),
        )?;
        Ok(Self {
            tolerance,
            max_iterations,
            load_steps,
        })
    }
}

/// The result of a quasi-static solve.
#[derive(Clone, Debug)]
pub struct QuasiStaticSolution {
    /// How the Newton solve ended: residual = the largest force residual \[N\] (moments divided
    /// by d_m/2), tolerance = the absolute tolerance it was compared with \[N\].
    pub status: Outcome,
    /// Inner-ring displacement q = (δx, δy, δz \[m\], γy, γz \[rad\]).
    pub ring_displacement: [f64; DOF_COUNT],
    /// External loads on the inner ring in equilibrium (F_x, F_y, F_z \[N\], M_y, M_z [N m]):
    /// the applied loads for load-controlled DOFs, the reactions for imposed ones.
    pub reaction: [f64; DOF_COUNT],
    /// K = ∂F_ext/∂q, rows/columns (x, y, z, tilt y, tilt z) [N/m, N/rad, N m/m, N m/rad].
    pub stiffness: [[f64; DOF_COUNT]; DOF_COUNT],
    /// Cage speed [rad/s]: mean of the balls' race-control orbital speeds (0 at rest).
    pub cage_speed: f64,
    /// Every ball.
    pub balls: Vec<BallResult>,
    /// The regularising outward force applied to every ball \[N\].
    pub regularising_force: f64,
    /// Validity warnings (static capacity, truncation, ridge crossing).
    pub diagnostics: Vec<String>,
    /// Ball centres (X, R) \[m\] for warm starts.
    pub ball_centres: Vec<[f64; 2]>,
}

impl QuasiStaticSolution {
    /// The solution, or an error when it did not converge.
    pub fn ensure_converged(&self) -> Result<&Self> {
        self.status.ensure_converged("quasi-static Newton")?;
        Ok(self)
    }
}

/// A bearing, its speeds and loads, and the model switches: validated by
/// [`QuasiStaticProblem::new`] and the `with_*` methods, read through accessors.
#[derive(Clone, Debug)]
pub struct QuasiStaticProblem {
    bearing: Bearing,
    speeds: Speeds,
    load_case: LoadCase,
    options: ModelOptions,
    lubrication: Option<Lubrication>,
    tangential: Option<TangentialLoading>,
}

/// The quasi-dynamic kinematics as the quasi-static equilibrium sees them (docs/model.md §8.5).
#[derive(Clone, Debug, PartialEq)]
pub struct TangentialLoading {
    /// Cage speed ω_c [rad/s].
    pub cage_speed: f64,
    /// Per ball, in ball order.
    pub balls: Vec<ImposedBall>,
}

/// Largest external load accepted \[N\] (moments: \[N m\]).
const MAX_LOAD: f64 = 1e12;

/// Largest ring speed accepted [rad/s] (10⁶ rpm, far above any ball bearing).
const MAX_SPEED: f64 = 1e6 * std::f64::consts::PI / 30.0;

/// The checks of [`QuasiStaticProblem::new`]: finite speeds below 10⁶ rpm, finite loads,
/// small imposed displacements, a gyroscopic friction limit in [0, 1].
fn validate(
    bearing: &Bearing,
    speeds: &Speeds,
    load_case: &LoadCase,
    options: &ModelOptions,
) -> Result<()> {
    check(
        Param::InnerSpeed,
        speeds.inner,
        Allowed::open(-MAX_SPEED, MAX_SPEED),
    )?;
    check(
        Param::OuterSpeed,
        speeds.outer,
        Allowed::open(-MAX_SPEED, MAX_SPEED),
    )?;
    const LOAD_NAMES: [Param; DOF_COUNT] = [
        Param::AxialLoad,
        Param::RadialYLoad,
        Param::RadialZLoad,
        Param::MomentY,
        Param::MomentZ,
    ];
    const DISPLACEMENT_NAMES: [Param; DOF_COUNT] = [
        Param::AxialDisplacement,
        Param::RadialYDisplacement,
        Param::RadialZDisplacement,
        Param::TiltY,
        Param::TiltZ,
    ];
    let d = bearing.ball_diameter();
    for (i, control) in load_case.dofs.iter().enumerate() {
        match *control {
            DofControl::Load(f) => {
                // Up to 10¹² N (N m): five orders of magnitude above the largest slewing
                // rings, and far from where the contact arithmetic would overflow.
                check_with(
                    LOAD_NAMES[i],
                    f,
                    Allowed::closed(-MAX_LOAD, MAX_LOAD),
                    "no bearing carries more",
                )?;
            }
            DofControl::Displacement(x) => {
                // Imposed motions beyond a tenth of the ball (or 0.1 rad) are not small.
                let limit = if i < 3 { 0.1 * d } else { 0.1 };
                check_with(
                    DISPLACEMENT_NAMES[i],
                    x,
                    Allowed::open(-limit, limit),
                    "imposed displacements must be small compared with the ball",
                )?;
            }
        }
    }
    check(
        Param::GyroscopicFrictionLimit,
        options.gyroscopic_friction_limit,
        Allowed::closed(0.0, 1.0),
    )?;
    Ok(())
}

impl QuasiStaticProblem {
    /// Validates speeds, loads, imposed displacements and model switches.
    pub fn new(
        bearing: Bearing,
        speeds: Speeds,
        load_case: LoadCase,
        options: ModelOptions,
    ) -> Result<Self> {
        validate(&bearing, &speeds, &load_case, &options)?;
        Ok(Self {
            bearing,
            speeds,
            load_case,
            options,
            lubrication: None,
            tangential: None,
        })
    }

    /// The bearing.
    pub fn bearing(&self) -> &Bearing {
        &self.bearing
    }

    /// Ring speeds.
    pub fn speeds(&self) -> Speeds {
        self.speeds
    }

    /// Loads and imposed displacements.
    pub fn load_case(&self) -> &LoadCase {
        &self.load_case
    }

    /// Model switches.
    pub fn options(&self) -> &ModelOptions {
        &self.options
    }

    /// Lubrication (films are reported when present).
    pub fn lubrication(&self) -> Option<&Lubrication> {
        self.lubrication.as_ref()
    }

    /// Tangential loading from the quasi-dynamic kinematics (None: race control).
    pub fn tangential(&self) -> Option<&TangentialLoading> {
        self.tangential.as_ref()
    }

    /// The same problem on another bearing with as many balls (validated; a mounted bearing at
    /// another operating clearance, say).
    pub fn with_bearing(mut self, bearing: Bearing) -> Result<Self> {
        if bearing.ball_count() != self.bearing.ball_count() {
            return Err(crate::Error::Inconsistent {
                name: Param::BallCount,
                reason: format!(
                    "{} balls instead of the problem's {}",
                    bearing.ball_count(),
                    self.bearing.ball_count()
                ),
            });
        }
        validate(&bearing, &self.speeds, &self.load_case, &self.options)?;
        self.bearing = bearing;
        Ok(self)
    }

    /// The same problem at other ring speeds (validated).
    pub fn with_speeds(mut self, speeds: Speeds) -> Result<Self> {
        validate(&self.bearing, &speeds, &self.load_case, &self.options)?;
        self.speeds = speeds;
        Ok(self)
    }

    /// The same problem under another load case (validated).
    pub fn with_load_case(mut self, load_case: LoadCase) -> Result<Self> {
        validate(&self.bearing, &self.speeds, &load_case, &self.options)?;
        self.load_case = load_case;
        Ok(self)
    }

    /// The same problem with other model switches (validated).
    pub fn with_options(mut self, options: ModelOptions) -> Result<Self> {
        validate(&self.bearing, &self.speeds, &self.load_case, &options)?;
        self.options = options;
        Ok(self)
    }

    /// The same problem with lubrication: every loaded contact then reports its film.
    pub fn with_lubrication(mut self, lubrication: Lubrication) -> Self {
        self.lubrication = Some(lubrication);
        self
    }

    /// The same problem with the tangential loading of the quasi-dynamic kinematics (one entry
    /// per ball, finite values) in place of race control.
    pub fn with_tangential_loading(mut self, loading: TangentialLoading) -> Result<Self> {
        if loading.balls.len() != self.bearing.ball_count() {
            return Err(crate::Error::Inconsistent {
                name: Param::TangentialLoading,
                reason: format!(
                    "{} balls given for a bearing of {}",
                    loading.balls.len(),
                    self.bearing.ball_count()
                ),
            });
        }
        check(
            Param::CageSpeed,
            loading.cage_speed,
            Allowed::open(-MAX_SPEED, MAX_SPEED),
        )?;
        for b in &loading.balls {
            for &x in b.traction_coefficients.iter().flatten().chain(&b.force) {
                check(Param::TangentialLoading, x, Allowed::finite())?;
            }
        }
        self.tangential = Some(loading);
        Ok(self)
    }

    /// The largest external load, moments divided by d_m/2 \[N\].
    pub fn external_load_scale(&self) -> f64 {
        let arm = self.bearing.pitch_diameter() / 2.0;
        self.load_case
            .dofs
            .iter()
            .enumerate()
            .map(|(i, c)| match *c {
                DofControl::Load(f) if i >= 3 => f.abs() / arm,
                DofControl::Load(f) => f.abs(),
                DofControl::Displacement(_) => 0.0,
            })
            .fold(0.0, f64::max)
    }

    /// The regularising outward force on every ball: 10⁻¹⁰ × max(load scale, 1 N).
    ///
    /// At rest an unloaded ball has no defined position; this force seats it on its outer
    /// raceway (docs/model.md §4, "a tiny outward force") and keeps its 2×2 block regular. It is a
    /// tenth of the default tolerance: it changes no reported load, and a ball that carries
    /// nothing else (touching the inner ring with vanishing load, say) is in equilibrium
    /// within tolerance wherever it rests.
    pub fn regularising_force(&self) -> f64 {
        1e-10 * self.external_load_scale().max(1.0)
    }

    /// Solves from the geometric start.
    pub fn solve(&self, options: &SolverOptions) -> QuasiStaticSolution {
        continuation::solve(self, options, None)
    }

    /// Solves starting from a previous solution (e.g. the neighbouring point of a sweep).
    pub fn solve_from(
        &self,
        options: &SolverOptions,
        previous: &QuasiStaticSolution,
    ) -> QuasiStaticSolution {
        let start = system::State {
            q: previous.ring_displacement,
            balls: previous.ball_centres.clone(),
        };
        let start = (start.balls.len() == self.bearing.ball_count()).then_some(start);
        continuation::solve(self, options, start)
    }
}

//! The quasi-dynamic analysis (docs/model.md §8): ball and cage kinematics from the tangential
//! forces of every contact, coupled with the quasi-static equilibrium.
//!
//! One operating point:
//! 1. the quasi-static solution with race control gives the loads, geometry and the
//!    pure-rolling cage speed ω_c,pr (the reference of the skidding 1 − ω_c/ω_c,pr);
//! 2. at a trial cage speed every ball is solved under the [`KinematicHypothesis`]
//!    ([`hypothesis`]); the cage torque balance (eq. 14, exact form)
//!    Σ_j e_x·(p_j × F_cage,j) + T_land = 0, with F_cage,j the pocket force F_CBC e_t and the
//!    reaction of the pocket friction at the pocket point p_j, and T_land the land friction
//!    μF (D_r/2) sign(ω_guide − ω_c) of the short journal under the resultant F_cCR of the
//!    pocket forces (eqs. 7–13; the resultant is taken from the forces themselves rather than
//!    the paper's approximation with the angle u), is solved for ω_c by secant steps started at
//!    ω_c,pr and Illinois once bracketed, within the ring speeds; where T jumps across zero
//!    and no state balances it, the cage chatters across the jump and the result is the time
//!    mean of the two states (a Filippov sliding state, `SlidingState`);
//! 3. the quasi-static equilibrium is solved again with the centrifugal force of ω_c and the
//!    meridian-plane tangential forces of every contact and pocket
//!    ([`crate::quasi_static::TangentialLoading`]); steps 2–3 repeat until the contact loads
//!    (relative to the largest) and ω_c change by less than the coupling tolerance.
//!
//! Balls whose quasi-static state is identical (pure axial load, say) share one kinematic
//! solve: the same inputs give the same outputs. The others are solved in parallel (rayon).
//!
//! Energy (docs/model.md §8.6): the drive power −(T_i ω_i + T_e ω_e), with the ring torques summed
//! from the tangential forces on the rings, equals the dissipation of every interaction
//! (traction, hydrodynamic rolling, pocket friction, land, drag) plus the power of the ball
//! moments that the hypothesis leaves unbalanced, ω_c e_x·ΣM_j (zero under equilibrium, the
//! gyroscopic residual of power minimisation): `energy_balance_error` is the relative mismatch.

pub mod ball_forces;
mod cage_balance;
mod coupling;
mod heat_coupling;
pub mod hypothesis;
mod solution;

pub use ball_forces::{BallForceModel, BallForces, ContactForces, TribologyOptions};
pub use hypothesis::{BallKinematics, BallStart, KinematicHypothesis, PocketRegime};

pub use heat_coupling::{HeatBalanceState, heat_sources, network_input};
pub use solution::{BallSolution, CageState, PowerLoss, QuasiDynamicSolution, SlidingState};

use crate::cage::Cage;
use crate::error::{Error, Param, Result};
use crate::film::{Lubrication, OilTemperatures};
use crate::heat_balance::HeatBalance;
use crate::quasi_static::{QuasiStaticProblem, QuasiStaticSolution, SolverOptions};

/// Options of the quasi-dynamic analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuasiDynamicOptions {
    /// Kinematic hypothesis.
    pub hypothesis: KinematicHypothesis,
    /// Traction, load sharing, quadrature, drag (the pocket friction comes from the cage).
    pub tribology: TribologyOptions,
    /// Relative change of contact loads and ω_c that ends the coupling. Default 1e-4 (the
    /// power-minimising kinematics are resolved to ~10⁻⁵ in the loads they feed back: tighter
    /// values meet their noise).
    pub coupling_tolerance: f64,
    /// Coupling iterations. Default 40.
    pub max_coupling_iterations: usize,
    /// Power minimisation: coupled states one operating point may leave for one of lower power
    /// found on their own geometry, before the least-power one left is reported, flagged
    /// (docs/model.md §8.5). Default 4.
    pub max_state_switches: usize,
}

impl Default for QuasiDynamicOptions {
    /// Power minimisation (the paper's) with its converged rule.
    fn default() -> Self {
        Self::for_hypothesis(KinematicHypothesis::PowerMinimisation)
    }
}

impl QuasiDynamicOptions {
    /// The defaults under `hypothesis`, with the contact rule that converges its states
    /// ([`KinematicHypothesis::converged_quadrature`]).
    pub fn for_hypothesis(hypothesis: KinematicHypothesis) -> Self {
        Self {
            hypothesis,
            tribology: TribologyOptions {
                quadrature: hypothesis.converged_quadrature(),
                ..TribologyOptions::default()
            },
            coupling_tolerance: 1e-4,
            max_coupling_iterations: 40,
            max_state_switches: 4,
        }
    }

    /// These options under `hypothesis`. A rule that is the current hypothesis' converged one
    /// becomes the new hypothesis' (each converges its own states, docs/model.md §7.2); a rule
    /// set otherwise stays.
    pub fn with_hypothesis(mut self, hypothesis: KinematicHypothesis) -> Self {
        if self.tribology.quadrature == self.hypothesis.converged_quadrature() {
            self.tribology.quadrature = hypothesis.converged_quadrature();
        }
        self.hypothesis = hypothesis;
        self
    }
}

/// A quasi-dynamic operating point: the quasi-static problem (with its lubrication), the cage
/// and the options; validated by [`QuasiDynamicProblem::new`], read through accessors.
#[derive(Clone, Debug)]
pub struct QuasiDynamicProblem {
    quasi_static: QuasiStaticProblem,
    /// The quasi-static problem's lubrication, which `new` requires.
    lubrication: Lubrication,
    cage: Cage,
    options: QuasiDynamicOptions,
    /// Where the tribology takes the lubricant (the inlet temperature everywhere unless a heat
    /// balance sets them).
    temperatures: OilTemperatures,
    /// The steady heat balance solved with the kinematics (docs/model.md §14), if any.
    heat_balance: Option<HeatBalance>,
    /// The mounting whose operating clearance follows the heat balance's temperatures, with the
    /// unmounted bearing (docs/model.md §14.4), if any.
    thermal_clearance: Option<Box<ThermalClearance>>,
}

/// The operating clearance recomputed from the heat balance's temperatures at every pass: the
/// unmounted bearing and its mounting (fits, parts, expansions; its temperatures are replaced
/// by the network's).
#[derive(Clone, Debug)]
pub struct ThermalClearance {
    /// The bearing with its unmounted clearance.
    pub nominal: crate::Bearing,
    /// How it is mounted.
    pub mounting: crate::clearance::Mounting,
}

impl QuasiDynamicProblem {
    /// Validates: the problem needs lubrication and a rotating ring; the cage's guiding land
    /// must lie between the rings.
    pub fn new(
        quasi_static: QuasiStaticProblem,
        cage: Cage,
        options: QuasiDynamicOptions,
    ) -> Result<Self> {
        let Some(lubrication) = quasi_static.lubrication().cloned() else {
            return Err(Error::Inconsistent {
                name: Param::Lubricant,
                reason: "the quasi-dynamic analysis needs a lubricant (traction, film, drag)"
                    .into(),
            });
        };
        if !quasi_static.speeds().any_rotation() {
            return Err(Error::Inconsistent {
                name: Param::InnerSpeed,
                reason: "the quasi-dynamic analysis needs a rotating ring".into(),
            });
        }
        crate::error::check(
            Param::CouplingTolerance,
            options.coupling_tolerance,
            crate::Allowed::open(1e-14, 0.1),
        )?;
        let mut options = options;
        options.tribology.pocket_friction = cage.pocket_friction;
        Ok(Self {
            temperatures: OilTemperatures::uniform(lubrication.inlet_temperature),
            quasi_static,
            lubrication,
            cage,
            options,
            heat_balance: None,
            thermal_clearance: None,
        })
    }

    /// The quasi-static problem it couples with.
    pub fn quasi_static(&self) -> &QuasiStaticProblem {
        &self.quasi_static
    }

    /// The lubrication.
    pub fn lubrication(&self) -> &Lubrication {
        &self.lubrication
    }

    /// The cage.
    pub fn cage(&self) -> &Cage {
        &self.cage
    }

    /// The options (the pocket friction taken from the cage).
    pub fn options(&self) -> &QuasiDynamicOptions {
        &self.options
    }

    /// The temperatures at which the tribology takes the lubricant.
    pub fn oil_temperatures(&self) -> &OilTemperatures {
        &self.temperatures
    }

    /// The steady heat balance, if the analysis solves one.
    pub fn heat_balance(&self) -> Option<&HeatBalance> {
        self.heat_balance.as_ref()
    }

    /// The same analysis of another quasi-static problem (validated as by `new`; the heat
    /// balance and its clearance feedback are kept).
    pub fn with_quasi_static(self, quasi_static: QuasiStaticProblem) -> Result<Self> {
        let (heat_balance, clearance) = (self.heat_balance, self.thermal_clearance);
        let p = Self::new(quasi_static, self.cage, self.options)?;
        p.keeping(heat_balance, clearance)
    }

    /// The same analysis with other options (validated as by `new`; the heat balance and its
    /// clearance feedback are kept).
    pub fn with_options(self, options: QuasiDynamicOptions) -> Result<Self> {
        let (heat_balance, clearance) = (self.heat_balance, self.thermal_clearance);
        let p = Self::new(self.quasi_static, self.cage, options)?;
        p.keeping(heat_balance, clearance)
    }

    fn keeping(
        self,
        heat_balance: Option<HeatBalance>,
        clearance: Option<Box<ThermalClearance>>,
    ) -> Result<Self> {
        let p = match heat_balance {
            Some(h) => self.with_heat_balance(h)?,
            None => self,
        };
        Ok(Self {
            thermal_clearance: clearance,
            ..p
        })
    }

    /// The operating-clearance feedback of the heat balance, if any.
    pub fn thermal_clearance(&self) -> Option<&ThermalClearance> {
        self.thermal_clearance.as_deref()
    }

    /// The same analysis with the operating clearance recomputed at every pass of the heat
    /// balance from its temperatures (docs/model.md §14.4): `nominal` is the unmounted bearing
    /// (the problem's has as many balls), `mounting` its fits, parts and expansions. Needs a
    /// heat balance (set it first).
    pub fn with_thermal_clearance(
        self,
        nominal: crate::Bearing,
        mounting: crate::clearance::Mounting,
    ) -> Result<Self> {
        if self.heat_balance.is_none() {
            return Err(Error::Inconsistent {
                name: Param::RingExpansion,
                reason: "the clearance follows the temperatures of a heat balance: none is set"
                    .into(),
            });
        }
        if nominal.ball_count() != self.quasi_static.bearing().ball_count() {
            return Err(Error::Inconsistent {
                name: Param::BallCount,
                reason: "the unmounted bearing has another number of balls".into(),
            });
        }
        Ok(Self {
            thermal_clearance: Some(Box::new(ThermalClearance {
                nominal,
                mounting: mounting.validated()?,
            })),
            ..self
        })
    }

    /// The same analysis at fixed lubricant temperatures (validated: 173–673 K), without a heat
    /// balance.
    pub fn with_oil_temperatures(self, temperatures: OilTemperatures) -> Result<Self> {
        for t in [
            temperatures.inner_contact,
            temperatures.outer_contact,
            temperatures.cavity,
        ] {
            crate::error::check(
                Param::InletTemperature,
                t,
                crate::film::supply::TEMPERATURE_RANGE,
            )?;
        }
        Ok(Self {
            temperatures,
            heat_balance: None,
            thermal_clearance: None,
            ..self
        })
    }

    /// The same analysis with the steady heat balance solved with the kinematics (docs/model.md
    /// §14). An error when the heat has no way out (no oil flow and both seats adiabatic).
    pub fn with_heat_balance(self, heat_balance: HeatBalance) -> Result<Self> {
        let spec = heat_balance.spec();
        if self.lubrication.oil_flow <= 0.0 && spec.shaft.is_none() && spec.housing.is_none() {
            return Err(Error::Inconsistent {
                name: Param::OilFlow,
                reason: "the heat balance needs a way out for the heat: an oil flow, or a shaft \
                         or housing temperature"
                    .into(),
            });
        }
        Ok(Self {
            heat_balance: Some(heat_balance),
            ..self
        })
    }

    /// Solves from the quasi-static start (a first pass with the hypothesis' coarser
    /// [`KinematicHypothesis::search_quadrature`] supplies the start of the problem's own rule;
    /// docs/model.md §8.5).
    pub fn solve(&self, solver: &SolverOptions) -> QuasiDynamicSolution {
        match &self.heat_balance {
            Some(h) => self.solve_with_heat_balance(solver, None, h),
            None => self.solve_with(solver, None),
        }
    }

    /// Solves from the quasi-static start with the problem's own rule only, without the first
    /// pass of [`Self::solve`] (the reference that pass is checked against).
    pub fn solve_single_pass(&self, solver: &SolverOptions) -> QuasiDynamicSolution {
        self.solve_coupled(solver, coupling::Continuation::Cold)
    }

    /// Solves starting from a previous operating point (a sweep's neighbour).
    pub fn solve_from(
        &self,
        solver: &SolverOptions,
        previous: &QuasiDynamicSolution,
    ) -> QuasiDynamicSolution {
        match &self.heat_balance {
            Some(h) => self.solve_with_heat_balance(solver, Some(previous), h),
            None => self.solve_with(solver, Some(previous)),
        }
    }

    /// Continues `previous` with the problem's own rule only, without the search pass that
    /// [`Self::solve_from`] runs under power minimisation (docs/model.md §8.5): how a state
    /// moves with the rule or the operating point, not which state a search from it finds.
    /// Isothermal, like [`Self::solve_single_pass`].
    pub fn continue_single_pass(
        &self,
        solver: &SolverOptions,
        previous: &QuasiDynamicSolution,
    ) -> QuasiDynamicSolution {
        self.solve_coupled(solver, coupling::Continuation::Neighbour(previous))
    }

    /// The tribology of every ball of a quasi-static state: the forces on each ball as
    /// functions of its angular velocity and the cage speed, with their derivatives.
    pub fn ball_models<'a>(&'a self, qs: &QuasiStaticSolution) -> Vec<BallForceModel<'a>> {
        let lubrication = &self.lubrication;
        let speeds = (
            self.quasi_static.speeds().inner,
            self.quasi_static.speeds().outer,
        );
        // Power minimisation steers by the Hessians of the force and moment: their principal
        // values at the pole lines (docs/model.md §7.2).
        let mut tribology = self.options.tribology;
        if self.options.hypothesis == KinematicHypothesis::PowerMinimisation {
            tribology.quadrature = tribology.quadrature.with_principal_values(true);
        }
        qs.balls
            .iter()
            .map(|b| {
                BallForceModel::new(
                    self.quasi_static.bearing(),
                    b,
                    speeds,
                    lubrication,
                    self.temperatures,
                    tribology,
                )
            })
            .collect()
    }
}

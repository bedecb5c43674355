//! The quasi-dynamic solve coupled with the steady heat balance (docs/model.md §14.4).
//!
//! Each pass solves the kinematics with the lubricant taken at the current temperatures (the
//! contact inlets at the mean of the ball and ring temperatures, the cavity mixture and the
//! cage land at the oil temperature), distributes the dissipation of the solution over the
//! nodes ([`heat_sources`]), solves the thermal network and compares its temperatures with
//! those the pass used. Below the tolerance every equation holds on the reported state: the
//! quasi-dynamic balances (their own checks), the four node balances, and the temperatures the
//! tribology used are those the network gives for the heat that tribology dissipates. The
//! next pass starts from the previous solution (a warm start) with the new temperatures,
//! stepped by Aitken's dynamic relaxation.

use super::{QuasiDynamicProblem, QuasiDynamicSolution};
use crate::clearance::{OperatingClearance, Temperatures, operating_clearance};
use crate::film::OilTemperatures;
use crate::film::supply::TEMPERATURE_RANGE;
use crate::geometry::Ring;
use crate::heat_balance::convection::{Medium, OilProperties};
use crate::heat_balance::{
    HeatBalance, HeatSources, NetworkInput, NetworkSolution, NodeTemperatures, SurfaceMedium,
    constriction_shape_factor,
};
use crate::numerics::{Outcome, Termination};
use crate::quasi_static::SolverOptions;
use crate::traction::drag::parker_oil_fraction;
use nalgebra::Vector4;

/// The heat balance of a solved point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeatBalanceState {
    /// Whether the temperatures the reported tribology used agree with the network's to the
    /// tolerance (and the kinematics converged).
    pub converged: bool,
    /// Passes run (quasi-dynamic solve + network each).
    pub passes: usize,
    /// Largest change of a node temperature in the last pass \[K\].
    pub temperature_change: f64,
    /// The lubricant temperatures the reported kinematics, films and losses used.
    pub oil_temperatures: OilTemperatures,
    /// Heat per node from the reported solution.
    pub sources: HeatSources,
    /// The network solved with those sources.
    pub network: NetworkSolution,
    /// The operating clearance the reported state was solved with, recomputed from the
    /// temperatures (None without clearance feedback).
    pub operating_clearance: Option<OperatingClearance>,
}

/// How the dissipation of a solution enters the nodes: each contact's (traction, asperity,
/// hydrodynamic rolling) split between ball and ring by Blok's partition
/// ([`HeatBalance::ball_share`]), the pocket friction half to the ball and half to the cavity
/// (the cage is lumped with the oil), the ball drag and the cage land to the oil. The sum is
/// the solution's total loss.
pub fn heat_sources(
    problem: &QuasiDynamicProblem,
    solution: &QuasiDynamicSolution,
    heat_balance: &HeatBalance,
) -> HeatSources {
    let bearing = problem.quasi_static.bearing();
    let (rho_b, rho_r) = (
        bearing.ball_material().density,
        bearing.ring_material().density,
    );
    let mut q = HeatSources::default();
    for (balls, weight) in solution.ball_states() {
        for ball in balls {
            for c in &ball.contacts {
                let p = weight * c.power();
                let u_ball = c.rolling_speed + 0.5 * c.film.sliding_speed;
                let u_race = c.rolling_speed - 0.5 * c.film.sliding_speed;
                let share = heat_balance.ball_share(rho_b, rho_r, u_ball, u_race);
                q.balls_w += share * p;
                match c.ring {
                    Ring::Inner => q.inner_ring_w += (1.0 - share) * p,
                    Ring::Outer => q.outer_ring_w += (1.0 - share) * p,
                }
            }
            q.balls_w += 0.5 * weight * ball.power.pocket_w;
            q.oil_w += weight * (0.5 * ball.power.pocket_w + ball.power.drag_w);
        }
    }
    q.oil_w += solution.power.land_w;
    q
}

/// The network's input for a solution at node temperatures `at` (the mixture's properties
/// are taken at the oil node's).
pub fn network_input(
    problem: &QuasiDynamicProblem,
    solution: &QuasiDynamicSolution,
    heat_balance: &HeatBalance,
    at: &NodeTemperatures,
) -> NetworkInput {
    let bearing = problem.quasi_static.bearing();
    let spec = bearing.spec();
    let (d_m, d) = (bearing.pitch_diameter(), bearing.ball_diameter());
    let speeds = problem.quasi_static.speeds();
    let mut shape = [0.0; 2];
    for c in solution.quasi_static.balls.iter().flat_map(|b| &b.contacts) {
        if c.load > 0.0 {
            shape[usize::from(c.ring == Ring::Outer)] +=
                constriction_shape_factor(c.semi_major, c.semi_minor);
        }
    }
    let inner_face = spec.inner_land_diameter.unwrap_or(d_m - d);
    let outer_face = spec.outer_land_diameter.unwrap_or(d_m + d);
    let omega_c = solution.cage_speed;
    let lubrication = &problem.lubrication;
    let oil = &lubrication.lubricant;
    let fraction = match heat_balance.spec().medium {
        SurfaceMedium::Oil => 1.0,
        SurfaceMedium::Mixture => parker_oil_fraction(
            lubrication.oil_flow,
            speeds.fastest(),
            d_m,
            problem.options.tribology.oil_fraction_unit,
        ),
    };
    let state = lubrication.state_at(at.oil);
    let medium = Medium::mixture(
        fraction,
        &OilProperties {
            density: state.density,
            viscosity: state.viscosity,
            conductivity: state.conductivity,
            specific_heat: oil.specific_heat,
        },
        at.oil,
    );
    NetworkInput {
        sources: heat_sources(problem, solution, heat_balance),
        inner_contact_shape_sum: shape[0],
        outer_contact_shape_sum: shape[1],
        inner_face_diameter: inner_face,
        outer_face_diameter: outer_face,
        inner_face_speed: (speeds.inner - omega_c).abs() * inner_face / 2.0,
        outer_face_speed: (speeds.outer - omega_c).abs() * outer_face / 2.0,
        ball_count: bearing.ball_count(),
        ball_diameter: d,
        ball_surface_speed: solution
            .ball_states()
            .iter()
            .map(|(balls, share)| {
                let sum: f64 = balls.iter().map(|b| b.angular_speed * d / 2.0).sum();
                share * sum / balls.len().max(1) as f64
            })
            .sum(),
        medium,
        capacity_rate: lubrication.oil_flow * lubrication.inlet_state().density * oil.specific_heat,
        inlet_temperature: lubrication.inlet_temperature,
    }
}

impl QuasiDynamicProblem {
    /// The kinematics and the heat balance solved together (module documentation).
    pub(super) fn solve_with_heat_balance(
        &self,
        solver: &SolverOptions,
        previous: Option<&QuasiDynamicSolution>,
        heat_balance: &HeatBalance,
    ) -> QuasiDynamicSolution {
        let spec = heat_balance.spec();
        let inlet = self.lubrication.inlet_temperature;
        let mut used = previous
            .and_then(|p| p.heat_balance)
            .map_or(NodeTemperatures::uniform(inlet), |h| h.network.temperatures);
        let mut last: Option<QuasiDynamicSolution> = previous.cloned();
        // Aitken's dynamic relaxation of the fixed point (Irons & Tuck 1969; Küttler & Wall 2008,
        // eq. 44): ω_k = −ω_{k−1} r_{k−1}·(r_k − r_{k−1}) / |r_k − r_{k−1}|², with r = T_network −
        // T_used; it damps an oscillation (ω < 1) and lengthens the steps of a slow monotone
        // approach (ω > 1: the clearance feedback of a thermally preloaded bearing).
        let mut relaxation = 1.0;
        let mut last_residual: Option<Vector4<f64>> = None;
        for pass in 1..=spec.max_iterations {
            let (isothermal, clearance) = match self.at_temperatures(&used, heat_balance) {
                Ok(p) => p,
                Err(e) => {
                    let message = format!(
                        "pass {pass} of the heat balance: the operating clearance at \
                         {:.1}/{:.1}/{:.1} K (inner ring/outer ring/balls): {e}",
                        used.inner_ring, used.outer_ring, used.balls
                    );
                    let solution = last.unwrap_or_else(|| self.solve_with(solver, None));
                    return fail(solution, Termination::Inadmissible, pass, message);
                }
            };
            let mut solution = isothermal.solve_with(solver, last.as_ref());
            if !solution.status.converged() && last.is_some() {
                // A warm start from the previous pass that fails is tried cold (as a sweep
                // retries a point), the new geometry or oil having moved the state too far.
                let cold = isothermal.solve_with(solver, None);
                if cold.status.converged() {
                    solution = cold;
                }
            }
            if !solution.status.converged() {
                solution.status.message = format!(
                    "the kinematics failed in pass {pass} of the heat balance (lubricant at \
                     {:.1}/{:.1}/{:.1} K inner/outer contacts/cavity): {}",
                    used.oil_temperatures().inner_contact,
                    used.oil_temperatures().outer_contact,
                    used.oil_temperatures().cavity,
                    solution.status.message
                );
                return solution;
            }
            let input = network_input(&isothermal, &solution, heat_balance, &used);
            let network = match heat_balance.solve_network(&input) {
                Ok(n) => n,
                Err(e) => return fail(solution, Termination::Inadmissible, pass, e.to_string()),
            };
            let solved = network.temperatures;
            let change = solved.max_difference(&used);
            let state = HeatBalanceState {
                converged: false,
                passes: pass,
                temperature_change: change,
                oil_temperatures: used.oil_temperatures(),
                sources: input.sources,
                network,
                operating_clearance: clearance,
            };
            solution.heat_balance = Some(state);
            let range = [
                solved.inner_ring,
                solved.outer_ring,
                solved.balls,
                solved.oil,
            ];
            // The lubricant models' range, as the inlet temperature's.
            if range.iter().any(|t| !TEMPERATURE_RANGE.contains(*t)) {
                let g = &network.conductances;
                let message = format!(
                    "the heat balance gives {:.1}/{:.1}/{:.1}/{:.1} K (inner ring/outer ring/\
                     balls/oil), outside the lubricant's range {TEMPERATURE_RANGE} K, for \
                     {:.1} W dissipated with the lubricant at {:.1}/{:.1}/{:.1} K (inner/outer \
                     contacts/cavity) and {:.3} W/K to carry it away (oil flow {:.3}, shaft \
                     {:.3}, housing {:.3}): no steady state in the lubricant's range (too little \
                     cooling, or a thermal runaway where hotter oil dissipates more)",
                    solved.inner_ring,
                    solved.outer_ring,
                    solved.balls,
                    solved.oil,
                    input.sources.total(),
                    used.oil_temperatures().inner_contact,
                    used.oil_temperatures().outer_contact,
                    used.oil_temperatures().cavity,
                    g.oil_flow_w_k + g.shaft_w_k + g.housing_w_k,
                    g.oil_flow_w_k,
                    g.shaft_w_k,
                    g.housing_w_k,
                ) + &preload_note(clearance.as_ref());
                return fail(solution, Termination::Inadmissible, pass, message);
            }
            if change <= spec.tolerance {
                if let Some(h) = solution.heat_balance.as_mut() {
                    h.converged = true;
                }
                return solution;
            }
            let residual = solved.to_vector() - used.to_vector();
            if let Some(previous) = last_residual {
                let difference = residual - previous;
                let norm = difference.norm_squared();
                if norm > 0.0 {
                    relaxation = (-relaxation * previous.dot(&difference) / norm)
                        .clamp(MIN_RELAXATION, MAX_RELAXATION);
                }
            }
            last_residual = Some(residual);
            used = relaxed_step(&used, &residual, relaxation);
            last = Some(solution);
        }
        // Every pass ran (at least one: validated), the last is in `last`.
        let passes = spec.max_iterations;
        let Some(solution) = last else {
            return self.solve_with(solver, None);
        };
        let change = solution
            .heat_balance
            .map_or(f64::NAN, |h| h.temperature_change);
        let message = format!(
            "the heat balance did not converge after {passes} passes: the node temperatures \
             still change by {change:.3} K (tolerance {} K)",
            spec.tolerance
        ) + &preload_note(
            solution
                .heat_balance
                .and_then(|h| h.operating_clearance)
                .as_ref(),
        );
        fail(solution, Termination::MaxIterations, passes, message)
    }
}

impl QuasiDynamicProblem {
    /// The problem of one pass: the lubricant at the temperatures `t` and, with clearance
    /// feedback, the bearing at the operating clearance of its mounting at those temperatures
    /// (rings and balls at their nodes' temperatures; the shaft and the housing at their seats'
    /// temperatures, or at their ring's when the seat is adiabatic: no heat flows there).
    fn at_temperatures(
        &self,
        t: &NodeTemperatures,
        heat_balance: &HeatBalance,
    ) -> crate::Result<(Self, Option<OperatingClearance>)> {
        let mut problem = Self {
            temperatures: t.oil_temperatures(),
            heat_balance: None,
            thermal_clearance: None,
            ..self.clone()
        };
        let Some(feedback) = &self.thermal_clearance else {
            return Ok((problem, None));
        };
        let spec = heat_balance.spec();
        let mut mounting = feedback.mounting;
        mounting.temperatures = Temperatures {
            inner_ring: t.inner_ring,
            outer_ring: t.outer_ring,
            shaft: spec.shaft.map_or(t.inner_ring, |s| s.temperature),
            housing: spec.housing.map_or(t.outer_ring, |s| s.temperature),
            ball: Some(t.balls),
        };
        let nominal = &feedback.nominal;
        let clearance = operating_clearance(nominal, &mounting, &self.quasi_static.speeds())?;
        problem.quasi_static = problem
            .quasi_static
            .with_bearing(nominal.at_clearance(clearance.operating)?)?;
        Ok((problem, Some(clearance)))
    }
}

/// "; the operating clearance has come to … µm" when the clearance follows the temperatures and
/// they have closed it by more than a micrometre (the thermal preload of a bearing whose inner
/// ring runs hotter).
fn preload_note(clearance: Option<&OperatingClearance>) -> String {
    match clearance {
        Some(c) if c.thermal < -1e-6 => format!(
            "; the operating clearance has come to {:.1} µm, {:+.1} µm of it from the \
             temperatures (a hotter inner ring closes the clearance, the preload heats the \
             bearing more)",
            c.operating * 1e6,
            c.thermal * 1e6
        ),
        _ => String::new(),
    }
}

/// `from + ω residual`, with ω shortened so that no temperature leaves the lubricant's range (an
/// extrapolated temperature the oil models do not cover): it stays 1 K inside.
fn relaxed_step(from: &NodeTemperatures, residual: &Vector4<f64>, omega: f64) -> NodeTemperatures {
    let start = from.to_vector();
    let lo = TEMPERATURE_RANGE.min.unwrap_or(f64::NEG_INFINITY) + 1.0;
    let hi = TEMPERATURE_RANGE.max.unwrap_or(f64::INFINITY) - 1.0;
    let mut omega = omega;
    for k in 0..4 {
        let target = start[k] + omega * residual[k];
        if target > hi && residual[k] > 0.0 {
            omega = omega.min((hi - start[k]) / residual[k]);
        } else if target < lo && residual[k] < 0.0 {
            omega = omega.min((lo - start[k]) / residual[k]);
        }
    }
    NodeTemperatures::from_vector(&(start + residual * omega.max(0.0)))
}

/// Bounds of Aitken's relaxation factor: a step never shorter than a tenth of the fixed-point
/// update nor longer than four of them.
const MIN_RELAXATION: f64 = 0.1;
/// See [`MIN_RELAXATION`].
const MAX_RELAXATION: f64 = 4.0;

/// The solution marked as failed by the heat balance.
fn fail(
    mut solution: QuasiDynamicSolution,
    reason: Termination,
    pass: usize,
    message: String,
) -> QuasiDynamicSolution {
    let change = solution
        .heat_balance
        .map_or(f64::NAN, |h| h.temperature_change);
    let tolerance = solution.status.tolerance;
    solution.status = Outcome::failed(reason, pass, change, tolerance, message);
    solution
}

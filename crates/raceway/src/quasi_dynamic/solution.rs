//! The quasi-dynamic solution: kinematics, forces, power losses, torques and the energy balance.

use super::QuasiDynamicProblem;
use super::ball_forces::{BallForceModel, ContactForces};
use super::cage_balance::{CAGE_TOLERANCE, CageEvaluation, time_mean};
use super::hypothesis::{BallKinematics, KinematicHypothesis, PocketRegime};
use crate::cage::CageGuidance;
use crate::numerics::{Outcome, Termination};
use crate::quasi_static::{MAX_CONTACTS, QuasiStaticSolution, TangentialLoading};
use nalgebra::Vector3;

/// Largest relative energy-balance mismatch of a converged solution: the balance closes to
/// ω_c T/losses with the cage torque residual T ≤ 10⁻⁶ of the pocket torques, and the
/// pocket torques carry a few times the losses.
pub const ENERGY_TOLERANCE: f64 = 1e-5;

/// Power losses by kind \[W\].
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct PowerLoss {
    /// Viscous shear of the films ∬τ|v_s| dA.
    pub sliding_w: f64,
    /// Asperity friction.
    pub asperity_w: f64,
    /// Hydrodynamic rolling (F_R, F_H).
    pub rolling_w: f64,
    /// Ball–pocket friction.
    pub pocket_w: f64,
    /// Air–oil drag on the balls.
    pub drag_w: f64,
    /// Cage–land journal.
    pub land_w: f64,
}

impl PowerLoss {
    /// Their sum.
    pub fn total(&self) -> f64 {
        self.sliding_w
            + self.asperity_w
            + self.rolling_w
            + self.pocket_w
            + self.drag_w
            + self.land_w
    }

    /// Every loss times `w`.
    fn scale(&mut self, w: f64) {
        for x in [
            &mut self.sliding_w,
            &mut self.asperity_w,
            &mut self.rolling_w,
            &mut self.pocket_w,
            &mut self.drag_w,
            &mut self.land_w,
        ] {
            *x *= w;
        }
    }

    fn add(&mut self, other: &Self) {
        self.sliding_w += other.sliding_w;
        self.asperity_w += other.asperity_w;
        self.rolling_w += other.rolling_w;
        self.pocket_w += other.pocket_w;
        self.drag_w += other.drag_w;
        self.land_w += other.land_w;
    }
}

/// The cage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CageState {
    /// Guidance.
    pub guidance: CageGuidance,
    /// Resultant pocket force F_cCR on the land \[N\].
    pub land_force: f64,
    /// Its (y, z) components \[N\].
    pub land_force_components: [f64; 2],
    /// Sommerfeld number (∞ unloaded or ball guided).
    pub sommerfeld: f64,
    /// Eccentricity ratio ε.
    pub eccentricity: f64,
    /// Land friction coefficient μ (∞ unloaded: see `friction_force`).
    pub friction_coefficient: f64,
    /// Land friction force μF \[N\].
    pub friction_force: f64,
    /// Land torque on the cage [N m].
    pub land_torque: f64,
    /// Residual of the cage torque balance (eq. 14), recomputed from the reported ball forces
    /// and land torque [N m]; of a sliding cage, the time mean over its two states
    /// ([`SlidingState`]: the reported balls' own torque is `SlidingState::torque`).
    pub torque_residual: f64,
    /// That residual relative to Σ_j |T_j| + |T_land| (pocket and land torques).
    pub torque_residual_relative: f64,
}

/// One ball.
#[derive(Clone, Debug, PartialEq)]
pub struct BallSolution {
    /// Ball number.
    pub index: usize,
    /// Azimuth \[rad\].
    pub azimuth: f64,
    /// ω_b relative to the cage (x, r, t) [rad/s].
    pub omega: [f64; 3],
    /// |ω_b| [rad/s].
    pub angular_speed: f64,
    /// Pitch β of the rotation axis \[rad\] (as in race control, docs/model.md §1).
    pub pitch_angle: f64,
    /// Yaw β′: the axis (oriented as for β) out of the meridian plane, positive towards +e_t.
    pub yaw_angle: f64,
    /// F_CBC \[N\] (> 0: the ball drives the cage).
    pub cage_force: f64,
    /// F_AL \[N\].
    pub drag_force: f64,
    /// Losses of this ball (contacts, pocket, drag).
    pub power: PowerLoss,
    /// Σ M − J ω_c e_x × ω_b: the moment the hypothesis leaves unbalanced [N m].
    pub unbalanced_moment: [f64; 3],
    /// Residual of the hypothesis relative to Σ Q D/2.
    pub residual: f64,
    /// How the ball sits in its pocket.
    pub pocket: PocketRegime,
    /// Other local minima of the ball's power known at the solution (for continuation).
    pub known: [Option<super::hypothesis::KnownMinimum>; super::hypothesis::KNOWN_MINIMA],
    /// The no-slip orbital speed for this ball's own rotation axis [rad/s] (None for a ball
    /// without an inner and an outer contact): see `rolling_cage_speed`.
    pub rolling_cage_speed: Option<f64>,
    /// Every loaded contact.
    pub contacts: Vec<ContactForces>,
}

/// The quasi-dynamic solution of one operating point.
#[derive(Clone, Debug)]
pub struct QuasiDynamicSolution {
    /// Convergence of the coupling.
    /// How the coupled iteration ended: residual = the last relative change of the contact loads
    /// and the cage speed (NaN when it failed before a first change), tolerance = the coupling
    /// tolerance (infinite from `QuasiDynamicProblem::solve_uncoupled`, which claims no
    /// coupling).
    pub status: Outcome,
    /// The hypothesis used.
    pub hypothesis: KinematicHypothesis,
    /// The final quasi-static state (with the tangential loading of the kinematics).
    pub quasi_static: QuasiStaticSolution,
    /// The race-control quasi-static state (the pure-rolling reference).
    pub race_control: QuasiStaticSolution,
    /// ω_c [rad/s].
    pub cage_speed: f64,
    /// Race-control (pure-rolling) ω_c [rad/s].
    pub pure_rolling_cage_speed: f64,
    /// 1 − ω_c/ω_c,pr (> 0 when the cage lags), against the race-control cage speed.
    pub skidding: f64,
    /// 1 − ω_c/ω_c,roll averaged over the balls with an inner and an outer contact, ω_c,roll
    /// each ball's no-slip orbital speed for its own computed rotation axis
    /// (`rolling_cage_speed`): the slip of the cage against the rolling of its balls.
    pub cage_slip: f64,
    /// The cage.
    pub cage: CageState,
    /// Every ball.
    pub balls: Vec<BallSolution>,
    /// Losses of the bearing.
    pub power: PowerLoss,
    /// Friction torque on the inner ring (positive when it resists the inner ring's rotation
    /// in the +x sense): −T_i, T_i the torque of the bearing on the ring [N m].
    pub friction_torque: f64,
    /// The same on the outer ring [N m].
    pub outer_friction_torque: f64,
    /// Power fed by the rings −(T_i ω_i + T_e ω_e) \[W\].
    pub drive_power: f64,
    /// Σ_j (ω_b + ω_c e_x)·M_j, the power of the net moments on the balls \[W\]: 0 under
    /// equilibrium, ω_c e_x·ΣM_j under power minimisation (eq. 3 balances the ω_b part), and
    /// whatever race control leaves unbalanced.
    pub unbalanced_moment_power: f64,
    /// |drive − losses − unbalanced| / losses, from the ring torques, the dissipation of every
    /// interaction and the unbalanced ball moments only: it closes when the ball and cage
    /// balances hold and the torques, forces and powers are consistent (docs/model.md §8.6).
    pub energy_balance_error: f64,
    /// The tangential loading the final quasi-static state was solved with (None for race
    /// control, a failed point or an uncoupled solve).
    pub tangential_loading: Option<TangentialLoading>,
    /// The steady heat balance (docs/model.md §9), when the problem solves one.
    pub heat_balance: Option<super::HeatBalanceState>,
    /// A cage chattering across a jump of its torque (docs/model.md §8.4): the balls' other
    /// state and its share of time; None for a cage that balances in one state.
    pub sliding_state: Option<SlidingState>,
}

/// Pitch and yaw of ω in the reported convention.
fn axis_angles(omega: &Vector3<f64>) -> (f64, f64) {
    let s = if omega.x <= 0.0 { 1.0 } else { -1.0 };
    let pitch = (s * omega.y).atan2(-s * omega.x);
    let yaw = (-s * omega.z).atan2(omega.x.hypot(omega.y));
    (pitch, yaw)
}

impl QuasiDynamicSolution {
    /// The balls of each state the cage runs in with its share of time: the reported balls,
    /// and those of the other state of a sliding cage ([`SlidingState`]; empty with share 0
    /// for a cage balanced in one state).
    pub fn ball_states(&self) -> [(&[BallSolution], f64); 2] {
        let (other, share) = self
            .sliding_state
            .as_ref()
            .map_or((&[][..], 0.0), |s| (&s.other_balls[..], s.other_share));
        [(&self.balls[..], 1.0 - share), (other, share)]
    }
}

/// The totals of one state of the balls and the cage on a quasi-static geometry.
struct StateTotals {
    balls: Vec<BallSolution>,
    power: PowerLoss,
    /// Torque of the bearing on the inner and outer ring [N m].
    ring_torque: [f64; 2],
    unbalanced_power: f64,
    /// The cage balance recomputed from the reported forces and its scale [N m].
    torque: f64,
    torque_scale: f64,
    cage_slip: f64,
    /// The resultant pocket force on the land (y, z) \[N\], the land's friction force \[N\] and
    /// its torque on the cage [N m].
    land_force: [f64; 2],
    land_friction_force: f64,
    land_torque: f64,
}

impl StateTotals {
    fn of(
        problem: &QuasiDynamicProblem,
        tribology: &[BallForceModel],
        quasi_static: &QuasiStaticSolution,
        evaluation: &CageEvaluation,
    ) -> Self {
        let speeds = problem.quasi_static.speeds();
        let cage_speed = evaluation.cage_speed;
        let mut power = PowerLoss::default();
        let mut ring_torque = [0.0; 2];
        let mut unbalanced_power = 0.0;
        let balls: Vec<BallSolution> = tribology
            .iter()
            .zip(&evaluation.motions)
            .zip(&quasi_static.balls)
            .map(|((ball, motion), result)| {
                let b = ball_dynamics(ball, motion, result.index, result.azimuth, cage_speed);
                power.add(&b.power);
                ring_torque[0] += motion.forces.ring_torque[0];
                ring_torque[1] += motion.forces.ring_torque[1];
                let spin = motion.omega + Vector3::x() * cage_speed;
                unbalanced_power += spin.dot(&motion.forces.total_moment());
                b
            })
            .collect();
        // The land's reaction on its ring, and its loss.
        let guide_speed = match problem.cage.guidance {
            CageGuidance::InnerRing => speeds.inner,
            CageGuidance::OuterRing => speeds.outer,
            CageGuidance::Ball => cage_speed,
        };
        match problem.cage.guidance {
            CageGuidance::InnerRing => ring_torque[0] -= evaluation.land_torque,
            CageGuidance::OuterRing => ring_torque[1] -= evaluation.land_torque,
            CageGuidance::Ball => {}
        }
        let land_radius = problem.cage.journal.map_or(0.0, |j| j.land_diameter / 2.0);
        power.land_w =
            evaluation.land.friction_force * land_radius * (guide_speed - cage_speed).abs();
        // The cage balance recomputed from the reported forces:
        // Σ_j e_x·(p_j × F_on_cage,j) + T_land. Its scale: the torques, and the resolution of
        // the ball solves ([`super::cage_balance::torque_floor`]).
        let mut torque = evaluation.land_torque;
        let mut torque_scale = evaluation.land_torque.abs();
        for (motion, ball) in evaluation.motions.iter().zip(tribology) {
            let f = &motion.forces;
            let on_cage = Vector3::z() * f.cage_force - f.pocket_friction;
            let t = f.pocket_point.cross(&on_cage).x;
            torque += t;
            torque_scale += t.abs() + super::cage_balance::torque_floor(ball);
        }
        let slips: Vec<f64> = balls
            .iter()
            .filter_map(|b| b.rolling_cage_speed)
            .filter(|w| *w != 0.0)
            .map(|w| 1.0 - cage_speed / w)
            .collect();
        let cage_slip = if slips.is_empty() {
            0.0
        } else {
            slips.iter().sum::<f64>() / slips.len() as f64
        };
        Self {
            balls,
            power,
            ring_torque,
            unbalanced_power,
            torque,
            torque_scale,
            cage_slip,
            land_force: evaluation.land_force,
            land_friction_force: evaluation.land.friction_force,
            land_torque: evaluation.land_torque,
        }
    }

    /// The power fed by the rings −(T_i ω_i + T_e ω_e) \[W\].
    fn drive_power(&self, speeds: crate::Speeds) -> f64 {
        -(self.ring_torque[0] * speeds.inner + self.ring_torque[1] * speeds.outer)
    }

    /// |drive − losses − unbalanced moment power − ω_c T| / losses of this state alone at cage
    /// speed `cage_speed` (T its recomputed cage torque).
    fn energy_identity_error(&self, speeds: crate::Speeds, cage_speed: f64) -> f64 {
        let drive = self.drive_power(speeds);
        let losses = self.power.total();
        if losses > 0.0 {
            (drive - losses - self.unbalanced_power - cage_speed * self.torque).abs() / losses
        } else {
            0.0
        }
    }

    /// (1 − s) self + s other (s = `share`), the time mean of a sliding cage's two states (the
    /// balls stay this state's).
    fn mix(&mut self, other: &Self, share: f64) {
        let mut power = other.power;
        power.scale(share);
        self.power.scale(1.0 - share);
        self.power.add(&power);
        let pairs = self
            .ring_torque
            .iter_mut()
            .chain(self.land_force.iter_mut())
            .zip(other.ring_torque.iter().chain(&other.land_force))
            .map(|(a, &b)| (a, b))
            .chain([
                (&mut self.unbalanced_power, other.unbalanced_power),
                (&mut self.torque, other.torque),
                (&mut self.torque_scale, other.torque_scale),
                (&mut self.cage_slip, other.cage_slip),
                (&mut self.land_friction_force, other.land_friction_force),
                (&mut self.land_torque, other.land_torque),
            ]);
        for (a, b) in pairs {
            *a = time_mean(*a, b, share);
        }
    }
}

/// A cage that chatters across a jump of its torque (a Filippov sliding state,
/// docs/model.md §8.4): the balls spend the share `other_share` of the time in the state
/// `other_balls` and the rest in the state reported as the solution's balls; the solution's
/// totals (losses, ring torques, drive power, cage balance, land force, friction and torque,
/// slip) are the time means, the land journal's Sommerfeld number and eccentricity the
/// reported state's. The cage torque of the reported balls alone is `torque`, not zero: only
/// the mean balances (`CageState::torque_residual` is the mean's).
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingState {
    /// The share of time in the other state (≤ 0.5: the reported state is the one of the larger
    /// share).
    pub other_share: f64,
    /// The cage speed at which the other state was solved [rad/s] (the jump lies between it
    /// and the solution's, within 10⁻⁶ of the range of cage speeds).
    pub other_cage_speed: f64,
    /// The cage torque of the reported state and of the other one [N m] (of opposite signs:
    /// the cage is driven back to the jump from both sides).
    pub torque: f64,
    /// See `torque`.
    pub other_torque: f64,
    /// Bearing power of the reported state and of the other one \[W\].
    pub power_w: f64,
    /// See `power_w`.
    pub other_power_w: f64,
    /// Every ball in the other state.
    pub other_balls: Vec<BallSolution>,
}

pub(super) fn assemble(
    problem: &QuasiDynamicProblem,
    quasi_static: QuasiStaticSolution,
    race_control: QuasiStaticSolution,
    evaluation: CageEvaluation,
    tangential_loading: Option<TangentialLoading>,
    pure_rolling: f64,
    status: Outcome,
) -> QuasiDynamicSolution {
    let tribology = problem.ball_models(&quasi_static);
    let speeds = problem.quasi_static.speeds();
    let cage_speed = evaluation.cage_speed;
    let mut totals = StateTotals::of(problem, &tribology, &quasi_static, &evaluation);
    let mut failed_ball = evaluation.failed_ball().map(|j| {
        (
            j,
            evaluation.motions[j].residual,
            evaluation.motions[j].iterations,
        )
    });
    let mut sliding_state = None;
    // Of a sliding cage, also each state's own energy identity: with its cage torque T ≠ 0,
    // drive − losses − unbalanced moment power = ω_c T, the power the state feeds the cage.
    let mut state_energy_error: f64 = 0.0;
    if let Some(sliding) = &evaluation.sliding {
        let other = StateTotals::of(problem, &tribology, &quasi_static, &sliding.other);
        for (t, w) in [
            (&totals, evaluation.cage_speed),
            (&other, sliding.other.cage_speed),
        ] {
            state_energy_error = state_energy_error.max(t.energy_identity_error(speeds, w));
        }
        failed_ball = failed_ball.or_else(|| {
            let m = &sliding.other.motions;
            sliding
                .other
                .failed_ball()
                .map(|j| (j, m[j].residual, m[j].iterations))
        });
        sliding_state = Some(SlidingState {
            other_share: sliding.share,
            other_cage_speed: sliding.other.cage_speed,
            torque: totals.torque,
            other_torque: other.torque,
            power_w: totals.power.total(),
            other_power_w: other.power.total(),
            other_balls: other.balls.clone(),
        });
        totals.mix(&other, sliding.share);
    }
    let land = evaluation.land;
    let land_force = totals.land_force[0].hypot(totals.land_force[1]);
    let (power, ring_torque, unbalanced_power) =
        (totals.power, totals.ring_torque, totals.unbalanced_power);
    let (torque, torque_scale) = (totals.torque, totals.torque_scale);
    let drive_power = totals.drive_power(speeds);
    let losses = power.total();
    let energy_balance_error = if losses > 0.0 {
        ((drive_power - losses - unbalanced_power).abs() / losses).max(state_energy_error)
    } else {
        0.0
    };
    let torque_relative = if torque_scale > 0.0 {
        torque.abs() / torque_scale
    } else {
        0.0
    };
    let status = verify(
        problem,
        status,
        failed_ball,
        torque_relative,
        energy_balance_error,
    );
    QuasiDynamicSolution {
        status,
        hypothesis: problem.options.hypothesis,
        cage_speed,
        pure_rolling_cage_speed: pure_rolling,
        skidding: if pure_rolling != 0.0 {
            1.0 - cage_speed / pure_rolling
        } else {
            0.0
        },
        cage: CageState {
            guidance: problem.cage.guidance,
            land_force,
            land_force_components: totals.land_force,
            sommerfeld: land.sommerfeld,
            eccentricity: land.eccentricity,
            // Of a sliding cage, the mean friction over the mean load (Sommerfeld number and
            // eccentricity stay the reported state's).
            friction_coefficient: match (&evaluation.sliding, land_force) {
                (Some(_), f) if f > 0.0 => totals.land_friction_force / f,
                _ => land.friction_coefficient,
            },
            friction_force: totals.land_friction_force,
            land_torque: totals.land_torque,
            torque_residual: torque,
            torque_residual_relative: torque_relative,
        },
        balls: totals.balls,
        power,
        friction_torque: -ring_torque[0],
        outer_friction_torque: -ring_torque[1],
        drive_power,
        unbalanced_moment_power: unbalanced_power,
        energy_balance_error,
        cage_slip: totals.cage_slip,
        sliding_state,
        tangential_loading,
        quasi_static,
        race_control,
        heat_balance: None,
    }
}

/// A converged status only if every balance holds on the reported state: each ball's
/// hypothesis, the cage torque (eq. 14, recomputed) and the energy balance (from independent
/// quantities). Race control balances neither the balls nor the cage: only its quasi-static
/// state is checked.
fn verify(
    problem: &QuasiDynamicProblem,
    status: Outcome,
    failed_ball: Option<(usize, f64, usize)>,
    torque_relative: f64,
    energy_balance_error: f64,
) -> Outcome {
    if !status.converged() || problem.options.hypothesis == KinematicHypothesis::RaceControl {
        return status;
    }
    let fail = |message: String| {
        Outcome::failed(
            Termination::CageNotConverged,
            status.iterations,
            status.residual,
            status.tolerance,
            message,
        )
    };
    if let Some((j, residual, iterations)) = failed_ball {
        return fail(format!(
            "the kinematics of ball {} do not satisfy the {} (residual {residual:.3e}, {iterations} iterations)",
            j + 1,
            problem.options.hypothesis,
        ));
    }
    if torque_relative.is_nan() || torque_relative > CAGE_TOLERANCE {
        return fail(format!(
            "the cage torque balance does not hold: residual {torque_relative:.3e} of the pocket and land torques (tolerance {CAGE_TOLERANCE:.0e})"
        ));
    }
    if energy_balance_error.is_nan() || energy_balance_error > ENERGY_TOLERANCE {
        return fail(format!(
            "the energy balance does not close: drive power − losses − unbalanced moment power is {energy_balance_error:.3e} of the losses (tolerance {ENERGY_TOLERANCE:.0e})"
        ));
    }
    status
}

/// The no-slip orbital speed of a ball for its own rotation axis (Harris's general relation,
/// Harris & Kotzalas 2007 vol. 2 ch. 3, generalised to the deformed contact geometry): with
/// ê = ω_b/|ω_b| (relative to the cage) and the centres P_i, P_o of the most loaded inner and
/// outer contacts, rolling without slip at both,
/// (g ê × (P_k − b))·e_t = (ω_k − ω_c) r_Pk, k = i, o,
/// is linear in the spin g and the cage speed; its ω_c is the cage speed at which this ball
/// rolls on both rings about its own axis. With the contacts on the ball surface and
/// r_Pk = d_m/2 ∓ (D/2) cos α_k and a stationary outer ring this is Harris's
/// ω_m/ω_i = 1/{1 + [(1 + γ' cos α_o) P_i]/[(1 − γ' cos α_i) P_o]}, γ' = D/d_m,
/// P_j = cos β cos β' cos α_j + sin β sin α_j (Harris & Kotzalas 2007, vol. 2 §3.4; tested
/// below against values of that formula).
pub fn rolling_cage_speed(
    axis: &Vector3<f64>,
    ball_centre: &Vector3<f64>,
    inner: (Vector3<f64>, f64),
    outer: (Vector3<f64>, f64),
) -> Option<f64> {
    let n = axis.norm();
    if n == 0.0 {
        return None;
    }
    let e = axis / n;
    let term = |p: &Vector3<f64>| e.cross(&(p - ball_centre)).z;
    let (a_i, r_i, w_i) = (term(&inner.0), inner.0.y, inner.1);
    let (a_o, r_o, w_o) = (term(&outer.0), outer.0.y, outer.1);
    // a_k g + r_k ω_c = ω_k r_k.
    let det = a_i * r_o - a_o * r_i;
    if det.abs() <= 1e-12 * (a_i.abs() * r_o + a_o.abs() * r_i) {
        return None;
    }
    Some((a_i * w_o * r_o - a_o * w_i * r_i) / det)
}

fn ball_dynamics(
    ball: &BallForceModel,
    motion: &BallKinematics,
    index: usize,
    azimuth: f64,
    cage_speed: f64,
) -> BallSolution {
    let mut details = [None; MAX_CONTACTS];
    let forces = ball.evaluate(&motion.omega, cage_speed, Some(&mut details));
    let contacts: Vec<ContactForces> = details.iter().flatten().copied().collect();
    let mut power = PowerLoss {
        pocket_w: forces.pocket_power,
        drag_w: forces.drag_power,
        ..PowerLoss::default()
    };
    for c in &contacts {
        power.sliding_w += c.traction.viscous_power;
        power.asperity_w += c.traction.asperity_power;
        power.rolling_w += c.rolling_power;
    }
    let (pitch, yaw) = axis_angles(&motion.omega);
    let rolling = ball
        .rolling_contacts()
        .and_then(|(inner, outer)| rolling_cage_speed(&motion.omega, &ball.centre(), inner, outer));
    let unbalanced = forces.total_moment() - ball.gyroscopic_moment(&motion.omega, cage_speed);
    BallSolution {
        index,
        azimuth,
        omega: motion.omega.into(),
        angular_speed: motion.omega.norm(),
        pitch_angle: pitch,
        yaw_angle: yaw,
        cage_force: forces.cage_force,
        drag_force: forces.drag,
        power,
        unbalanced_moment: unbalanced.into(),
        residual: motion.residual,
        pocket: motion.pocket,
        known: motion.known,
        rolling_cage_speed: rolling,
        contacts,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The no-slip cage speed of a ball of D = 7.14 mm on d_m = 46.5 mm (the NASA TP-2275
    /// 35-mm bearing, γ' = 0.15355), outer ring stationary, against Harris's formula
    /// ω_m/ω_i = 1/{1 + [(1 + γ' cos α_o) P_i]/[(1 − γ' cos α_i) P_o]}, P_j = cos(α_j − β)
    /// evaluated by hand: α_i = α_o = 24° gives (1 − γ' cos 24°)/2 = 0.42986 for any pitch;
    /// α_i = 36°, α_o = 12° gives 0.45767 with outer-race control (tan β = sin α_o /
    /// (cos α_o + γ'), β = 10.41°) and 0.39892 with inner-race control (tan β = sin α_i /
    /// (cos α_i − γ'), β = 41.89°).
    #[test]
    fn rolling_cage_speed_is_harris_relation() {
        let (d, dm) = (7.14e-3, 46.5e-3);
        let gamma = d / dm;
        let inner_speed = 1000.0;
        let centre = Vector3::new(0.0, dm / 2.0, 0.0);
        let ratio = |alpha_i: f64, alpha_o: f64, beta: f64| {
            let (ai, ao, b) = (
                alpha_i.to_radians(),
                alpha_o.to_radians(),
                beta.to_radians(),
            );
            let inner = centre + Vector3::new(-ai.sin(), -ai.cos(), 0.0) * (d / 2.0);
            let outer = centre + Vector3::new(ao.sin(), ao.cos(), 0.0) * (d / 2.0);
            // The axis in the axial–radial plane, pitched by β from the bearing axis.
            let axis = Vector3::new(b.cos(), -b.sin(), 0.0) * 3000.0;
            rolling_cage_speed(&axis, &centre, (inner, inner_speed), (outer, 0.0))
                .expect("both contacts")
                / inner_speed
        };
        for beta in [0.0, 10.0, 24.0, 40.0] {
            let r = ratio(24.0, 24.0, beta);
            assert!((r - 0.42986).abs() < 1e-5, "β = {beta}°: {r}");
        }
        let orc = (12f64.to_radians().sin() / (12f64.to_radians().cos() + gamma))
            .atan()
            .to_degrees();
        let irc = (36f64.to_radians().sin() / (36f64.to_radians().cos() - gamma))
            .atan()
            .to_degrees();
        assert!(
            (orc - 10.41).abs() < 0.01 && (irc - 41.89).abs() < 0.01,
            "{orc} {irc}"
        );
        assert!((ratio(36.0, 12.0, orc) - 0.45767).abs() < 1e-5);
        assert!((ratio(36.0, 12.0, irc) - 0.39892).abs() < 1e-5);
    }
}

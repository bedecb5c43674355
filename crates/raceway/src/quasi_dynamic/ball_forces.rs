//! The tangential forces on one ball for a given ball angular velocity ω_b and cage speed ω_c
//! (docs/model.md §7–8.1), with their exact derivatives: what the kinematic hypotheses balance
//! or minimise, and what the cage balance sums.
//!
//! Frame: the ball's meridian frame (e_x, e_r, e_t), origin on the bearing axis, in the cage
//! frame (the ball centre b is fixed, velocities are relative to the cage). For every loaded
//! contact k, from the quasi-static solution (normal n_k, ellipse, p_max, truncation):
//! - the film at the contact centre P_k = b + ρ_k n_k from the entrainment speed
//!   u = ½(u_b + u_r) along e_t, u_b = (ω_b × (P_k − b))·e_t, u_r = (ω_ring − ω_c) r_P
//!   ([`Lubrication::contact_film_of`]), and the fluid share ψ_f(Λ) ([`LoadSharing`]);
//! - the traction (viscous + asperity) force and moment and its power by
//!   [`integrate_with`];
//! - the hydrodynamic rolling force F_R against the rolling direction ŝ = sign(u) e_t at P_k
//!   and the hydrodynamic pressure force F_H = 2F_R along +ŝ through the ball centre (on the race
//!   only F_R acts, so that the fluid's net force vanishes; docs/model.md §7.4).
//!
//! Then the ball-level terms: the air–oil drag F_AL against the orbital motion at the centre
//! ([`drag_force_of`], Parker's mixture), and the cage pocket ([`BallForceModel::pocket`]):
//! its normal force −F_CBC e_t at the pocket point b + σ(D/2)e_t, σ = sign F_CBC,
//! F_CBC = (Σ other forces)·e_t (eq. 4: F_CBC > 0 when the ball drives the cage, pushing the
//! front wall), and the pocket friction μ_RC|F_CBC| against the ball's surface velocity there,
//! σ(D/2) e_t × … = σ(D/2)(ω_r, −ω_x, 0), with its moment about b (eq. 3):
//! M_p = −μ_RC |F_CBC| (D/2) (ω_x, ω_r, 0)/|ω_xr|, the same on either wall, and the power
//! P_p = μ_RC |F_CBC| (D/2)|ω_xr| = −ω_b·M_p.
//!
//! Powers are the dissipation of each interaction in the inertial frame: ∬τ|v_s| dA for
//! traction; for the hydrodynamic force system the negative power of its forces on ball and race,
//! F_R sign(u)[u_b + u_r + 2ω_c (r_P − r_b)] (2F_R|u| in the cage frame, plus the work of the
//! system's couple as the cage turns: Harris's F_R/F_H pair is not moment-free); pocket friction
//! μ_RC|F_CBC||v|; drag F_AL ω_c r_b. With these the energy balance of the bearing closes
//! exactly (see `quasi_dynamic`).
//!
//! ## Derivatives
//! Every function of the kinematics is returned with its gradient and Hessian with respect to
//! x = (ω_x, ω_r, ω_t, ω_c) as a [`Dual2`]: the film, fluid share and rolling force by
//! second-order forward differentiation, the traction integrals by [`integrate_with`]
//! (exact per node, the same quadrature), the pocket terms by differentiating their closed
//! forms. Hessians are those the solvers need: of the power, of ω·M (eq. 3) and of F_CBC.

use crate::film::{
    ContactFilm, ContactFilmOf, Film, FilmContact, LubricantState, Lubrication, OilTemperatures,
};
use crate::geometry::{Bearing, Ring, deformed_surface_radius};
use crate::lubricant::Viscosity;
use crate::numerics::{Dual2, Real};
use crate::quasi_static::{BallResult, MAX_CONTACTS};
use crate::traction::drag::{Mixture, OilFractionUnit, drag_force_of, parker_oil_fraction};
use crate::traction::integrate::{Derivatives, FilmSensitivity, integrate_with};
use crate::traction::rolling::{RollingInput, hydrodynamic_force, rolling_force_of};
use crate::traction::{
    ContactPatch, FilmState, LoadSharing, Quadrature, SurfaceVelocities, TractionResult,
};
use nalgebra::{Matrix4, Vector3, Vector4};
use rayon::prelude::*;

/// A contact point's centre (ball frame) \[m\] and its ring's speed \[rad/s\].
pub type RollingContact = (Vector3<f64>, f64);

/// Smallest central film used for the shear rate [m]: without entrainment (u → 0) the
/// Hamrock–Dowson film vanishes and the shear rate would be infinite; 1 nm keeps it finite,
/// and at that film the asperities carry the load anyway (Λ ≈ 0).
const MINIMUM_FILM: f64 = 1e-9;

/// A function of x = (ω_x, ω_r, ω_t, ω_c) with its gradient and Hessian.
pub type Smooth = Dual2<4>;

/// The tribology of the quasi-dynamic model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TribologyOptions {
    /// Fluid/asperity load sharing.
    pub load_sharing: LoadSharing,
    /// Shear heating of the film (docs/model.md §7.2, optional).
    pub shear_heating: bool,
    /// Quadrature of the traction integrals. Default [`Quadrature::DEFAULT`] (split 12 × 10);
    /// [`super::QuasiDynamicOptions`] defaults to its hypothesis' converged rule
    /// ([`super::KinematicHypothesis::converged_quadrature`]).
    pub quadrature: Quadrature,
    /// Ball–pocket friction coefficient μ_RC.
    pub pocket_friction: f64,
    /// Parker's X as percent or fraction.
    pub oil_fraction_unit: OilFractionUnit,
}

impl Default for TribologyOptions {
    fn default() -> Self {
        Self {
            load_sharing: LoadSharing::Houpert,
            shear_heating: false,
            quadrature: Quadrature::DEFAULT,
            pocket_friction: 0.05,
            oil_fraction_unit: OilFractionUnit::Percent,
        }
    }
}

/// Which derivatives an evaluation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Order {
    /// Values only (the derivative fields are zero).
    Values,
    /// Values and gradients.
    First,
    /// Values, gradients and the Hessians of the power, of ω·M and of F_CBC.
    Second,
}

/// One loaded contact of a ball as the kinematics see it.
#[derive(Clone, Copy, Debug)]
struct ContactSetup {
    id: u8,
    ring: Ring,
    ring_speed: f64,
    patch: ContactPatch,
    centre: Vector3<f64>,
    load: f64,
    rolling_radius: f64,
    transverse_radius: f64,
    ellipticity: f64,
}

/// One ball of a solved quasi-static state, ready for kinematics.
#[derive(Clone, Debug)]
pub struct BallForceModel<'a> {
    contacts: [Option<ContactSetup>; MAX_CONTACTS],
    centre: Vector3<f64>,
    radius: f64,
    inertia: f64,
    effective_modulus: f64,
    lubrication: &'a Lubrication,
    /// The lubricant at the inlet of the inner- and outer-ring contacts.
    states: [LubricantState; 2],
    temperatures: OilTemperatures,
    options: TribologyOptions,
    mixture: Mixture,
}

/// The forces on one ball at (ω_b, ω_c), with the physical pocket.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BallForces {
    /// Contacts (traction, F_R, F_H) and drag on the ball, without the pocket \[N\].
    pub force: Vector3<f64>,
    /// Moment of the contact forces about the ball centre [N m].
    pub moment: Vector3<f64>,
    /// F_CBC (eq. 4) \[N\]: > 0 when the ball drives the cage.
    pub cage_force: f64,
    /// Pocket contact point (meridian frame) \[m\].
    pub pocket_point: Vector3<f64>,
    /// Pocket friction force on the ball (in the meridian plane) \[N\].
    pub pocket_friction: Vector3<f64>,
    /// Its moment about the ball centre [N m].
    pub pocket_moment: Vector3<f64>,
    /// Drag F_AL \[N\] (≥ 0, against the orbital motion).
    pub drag: f64,
    /// Dissipation of the contacts (traction + rolling) and the pocket \[W\] (not the drag).
    pub power: f64,
    /// Drag power F_AL |ω_c| r_b \[W\].
    pub drag_power: f64,
    /// Pocket friction power \[W\].
    pub pocket_power: f64,
    /// Torque of this ball's contacts on the inner and outer ring about e_x [N m].
    pub ring_torque: [f64; 2],
    /// The force of each contact on the ball (traction, F_R, F_H), in arc order \[N\].
    pub contact_force: [Vector3<f64>; MAX_CONTACTS],
}

impl BallForces {
    /// Every moment on the ball about its centre (contacts and pocket) [N m].
    pub fn total_moment(&self) -> Vector3<f64> {
        self.moment + self.pocket_moment
    }
}

/// The smooth functions of one ball without its pocket, with derivatives with respect to x.
#[derive(Clone, Copy, Debug, Default)]
pub struct BallFunctions {
    /// Dissipation of the contacts (traction + hydrodynamic rolling) \[W\].
    pub power: Smooth,
    /// Moment of the contacts about the ball centre [N m] (gradients; no Hessians).
    pub moment: [Smooth; 3],
    /// ω_b·M of the contacts \[W\] (eq. 3 times |ω_b|), with its Hessian at [`Order::Second`].
    pub axial_moment: Smooth,
    /// F_CBC: the e_t force of the contacts and the drag \[N\].
    pub cage_force: Smooth,
}

/// The pocket's contributions for a wall σ (closed forms in F_CBC and ω_b), with derivatives.
#[derive(Clone, Copy, Debug, Default)]
pub struct PocketFunctions {
    /// c = μ_RC (D/2)|ω_xr|, the pocket power per newton of F_CBC [m/s].
    pub slip_friction: Smooth,
    /// Pocket friction power σ F_CBC c \[W\].
    pub power: Smooth,
    /// Its moment on the ball −μ_RC σF_CBC (D/2)(ω_x, ω_r, 0)/|ω_xr| [N m].
    pub moment: [Smooth; 3],
    /// ω_b·M_p = −σ F_CBC c \[W\].
    pub axial_moment: Smooth,
    /// Torque of the ball on the cage about e_x: r_b F_CBC + μ_RC σF_CBC (D/2) ω_x/|ω_xr|
    /// [N m].
    pub cage_torque: Smooth,
    /// Force of the ball on the cage in (e_x, e_r, e_t): (μ F ω_r/|ω_xr|, −μ F ω_x/|ω_xr|, F)
    /// \[N\].
    pub on_cage: [Smooth; 3],
}

/// One contact at (ω_b, ω_c), for reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactForces {
    /// Contact number.
    pub id: u8,
    /// Its ring.
    pub ring: Ring,
    /// Film (entrainment, h_min, h_cen, Φ_t, Λ).
    pub film: ContactFilm,
    /// Fluid share ψ_f.
    pub fluid_share: f64,
    /// Traction integrals.
    pub traction: TractionResult,
    /// F_R \[N\].
    pub rolling_force: f64,
    /// F_H \[N\].
    pub hydrodynamic_force: f64,
    /// Entrainment (rolling) speed u along e_t at the centre, signed [m/s].
    pub rolling_speed: f64,
    /// |v_s| at the contact centre [m/s].
    pub sliding_speed: f64,
    /// Spin (ω_b − (ω_ring − ω_c)e_x)·n [rad/s].
    pub spin: f64,
    /// Power of the hydrodynamic force system \[W\].
    pub rolling_power: f64,
}

impl ContactForces {
    /// Sliding, asperity and rolling dissipation of this contact \[W\].
    pub fn power(&self) -> f64 {
        self.traction.power() + self.rolling_power
    }
}

/// A Dual2 from a value, a gradient and a Hessian.
fn smooth(value: f64, grad: &Vector4<f64>, hess: &Matrix4<f64>) -> Smooth {
    Smooth {
        re: value,
        grad: std::array::from_fn(|k| grad[k]),
        hess: std::array::from_fn(|k| std::array::from_fn(|l| hess[(k, l)])),
    }
}

/// The gradient of a Dual2 as a vector.
pub fn gradient(f: &Smooth) -> Vector4<f64> {
    Vector4::from(f.grad)
}

/// The Hessian of a Dual2 as a matrix.
pub fn hessian(f: &Smooth) -> Matrix4<f64> {
    Matrix4::from_fn(|k, l| f.hess[k][l])
}

impl<'a> BallForceModel<'a> {
    /// The ball `ball` of a quasi-static solution of `bearing` with ring speeds
    /// (`inner_speed`, `outer_speed`) [rad/s].
    pub fn new(
        bearing: &Bearing,
        ball: &BallResult,
        speeds: (f64, f64),
        lubrication: &'a Lubrication,
        temperatures: OilTemperatures,
        options: TribologyOptions,
    ) -> Self {
        let radius = bearing.ball_diameter() / 2.0;
        let centre = Vector3::new(
            ball.axial_position,
            bearing.pitch_diameter() / 2.0 + ball.radial_offset,
            0.0,
        );
        let mut contacts = [None; MAX_CONTACTS];
        for (slot, c) in contacts.iter_mut().zip(&ball.contacts) {
            if c.load <= 0.0 || c.resting {
                continue;
            }
            let Some(arc) = bearing.find_arc(c.id) else {
                continue;
            };
            let normal = Vector3::new(c.normal[0], c.normal[1], 0.0);
            let (across, along) = if c.major_is_transverse {
                (c.semi_major, c.semi_minor)
            } else {
                (c.semi_minor, c.semi_major)
            };
            *slot = Some(ContactSetup {
                id: c.id,
                ring: c.ring,
                ring_speed: match c.ring {
                    Ring::Inner => speeds.0,
                    Ring::Outer => speeds.1,
                },
                patch: ContactPatch {
                    ball_centre: centre,
                    normal,
                    transverse_semi_axis: across,
                    rolling_semi_axis: along,
                    max_pressure: c.max_pressure,
                    deformed_radius: deformed_surface_radius(
                        arc.curvature,
                        bearing.ball_diameter(),
                    ),
                    ball_radius: radius,
                    transverse_limits: c.truncation.transverse_limits,
                },
                centre: centre + normal * c.lever,
                load: c.load,
                rolling_radius: c.rolling_radius,
                transverse_radius: c.transverse_radius,
                ellipticity: c.ellipticity,
            });
        }
        let cavity = lubrication.state_at(temperatures.cavity);
        let fraction = parker_oil_fraction(
            lubrication.oil_flow,
            speeds.0.abs().max(speeds.1.abs()),
            bearing.pitch_diameter(),
            options.oil_fraction_unit,
        );
        Self {
            contacts,
            centre,
            radius,
            inertia: bearing.ball_inertia(),
            effective_modulus: bearing.effective_modulus(),
            lubrication,
            mixture: Mixture::new(
                fraction,
                cavity.density,
                cavity.viscosity,
                temperatures.cavity,
            ),
            states: [
                lubrication.state_at(temperatures.inner_contact),
                lubrication.state_at(temperatures.outer_contact),
            ],
            temperatures,
            options,
        }
    }

    /// The ball centre (x, r, 0) \[m\].
    pub fn centre(&self) -> Vector3<f64> {
        self.centre
    }

    /// J = mD²/10 [kg m²].
    pub fn inertia(&self) -> f64 {
        self.inertia
    }

    /// D/2 \[m\].
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Ball–pocket friction coefficient μ_RC.
    pub fn pocket_friction(&self) -> f64 {
        self.options.pocket_friction
    }

    /// Σ Q_k: the force scale of the ball \[N\].
    pub fn load_scale(&self) -> f64 {
        self.contacts.iter().flatten().map(|c| c.load).sum::<f64>()
    }

    /// Σ Q_k (D/2): the moment scale of the ball [N m].
    pub fn moment_scale(&self) -> f64 {
        self.load_scale() * self.radius
    }

    /// Whether the ball carries any load.
    pub fn is_loaded(&self) -> bool {
        self.contacts.iter().any(Option::is_some)
    }

    /// The centres and ring speeds of the most loaded inner and outer contacts (None unless
    /// the ball has both).
    pub fn rolling_contacts(&self) -> Option<(RollingContact, RollingContact)> {
        let most_loaded = |ring: Ring| {
            self.contacts
                .iter()
                .flatten()
                .filter(|c| c.ring == ring)
                .max_by(|a, b| a.load.total_cmp(&b.load))
                .map(|c| (c.centre, c.ring_speed))
        };
        Some((most_loaded(Ring::Inner)?, most_loaded(Ring::Outer)?))
    }

    /// The air–oil mixture of the cavity.
    pub fn mixture(&self) -> &Mixture {
        &self.mixture
    }

    /// The race-control angular velocity as a start: the quasi-static (ω_x, ω_r), no yaw.
    pub fn start(ball: &BallResult) -> Vector3<f64> {
        Vector3::new(ball.angular_velocity[0], ball.angular_velocity[1], 0.0)
    }

    /// For every loaded contact the angular velocity of "control" by that contact at cage
    /// speed `cage_speed`: no spin and no rolling slip at its centre (Jones's race control
    /// about that contact; starts of the global search of power minimisation).
    pub fn contact_control_starts(&self, cage_speed: f64) -> Vec<Vector3<f64>> {
        let mut out = Vec::new();
        for c in self.contacts.iter().flatten() {
            // ω = ρ t + (Ω − ω_c) e_x with t = e_t × n in the meridian plane: the spin
            // (ω − (Ω − ω_c)e_x)·n vanishes; ρ from (ω × r)·e_t = (Ω − ω_c) r_P.
            let race = c.ring_speed - cage_speed;
            let t = Vector3::z().cross(&c.patch.normal);
            let rel = c.centre - self.centre;
            let along = t.x * rel.y - t.y * rel.x;
            if along.abs() < 1e-12 * rel.norm() {
                continue;
            }
            let rho = (race * c.centre.y - race * rel.y) / along;
            let omega = t * rho + Vector3::x() * race;
            if omega.iter().all(|v| v.is_finite()) && omega.norm() > 0.0 {
                out.push(omega);
            }
        }
        out
    }

    /// The forces at (ω_b, ω_c) with the physical pocket; `details` receives each loaded
    /// contact (in arc order, None for open ones) when given.
    pub fn evaluate(
        &self,
        omega: &Vector3<f64>,
        cage_speed: f64,
        details: Option<&mut [Option<ContactForces>; MAX_CONTACTS]>,
    ) -> BallForces {
        self.evaluate_to(omega, cage_speed, Order::Values, details)
            .0
    }

    /// The forces at (ω_b, ω_c) with the physical pocket, and the smooth functions of the
    /// ball without its pocket with the derivatives of `order`.
    pub fn functions(
        &self,
        omega: &Vector3<f64>,
        cage_speed: f64,
        order: Order,
    ) -> (BallForces, BallFunctions) {
        self.evaluate_to(omega, cage_speed, order, None)
    }

    fn evaluate_to(
        &self,
        omega: &Vector3<f64>,
        cage_speed: f64,
        order: Order,
        mut details: Option<&mut [Option<ContactForces>; MAX_CONTACTS]>,
    ) -> (BallForces, BallFunctions) {
        let mut out = BallForces::default();
        let mut f = BallFunctions::default();
        let speed = omega.norm();
        let axis = if speed > 0.0 {
            omega / speed
        } else {
            Vector3::x()
        };
        // The contact integrals are independent: evaluated in parallel (each ~10³ nodes, far
        // above the cost of a task), then summed in contact order as a serial loop would (the
        // same numbers).
        let mut evaluated: [Option<ContactEvaluation>; MAX_CONTACTS] = Default::default();
        evaluated
            .par_iter_mut()
            .zip(self.contacts.par_iter())
            .for_each(|(slot, setup)| {
                *slot = setup
                    .as_ref()
                    .map(|c| self.contact(c, omega, cage_speed, order, &axis));
            });
        // Σ of the Hessians of ê·M (ê frozen) for ω·M.
        let mut moment_along = Matrix4::zeros();
        for (k, (setup, contact)) in self.contacts.iter().zip(evaluated).enumerate() {
            let (Some(c), Some(contact)) = (setup, contact) else {
                if let Some(d) = details.as_deref_mut() {
                    d[k] = None;
                }
                continue;
            };
            let s = contact.report.rolling_speed.signum();
            let rel = c.centre - self.centre;
            let traction = &contact.integral.values;
            let force = traction.force() + Vector3::z() * (s * contact.report.rolling_force);
            out.force += force;
            out.contact_force[k] = force;
            // F_R against ŝ at P: its moment rel × (−s F_R e_t) = −s F_R (rel_y, −rel_x, 0).
            let lever = Vector3::new(rel.y, -rel.x, 0.0);
            out.moment += traction.moment - lever * (s * contact.report.rolling_force);
            out.power += contact.report.power();
            // On the ring: −(traction) and −F_R ŝ at P; torque about e_x.
            let traction_about_axis = traction.moment.x + self.centre.cross(&traction.force()).x;
            let torque = -traction_about_axis - contact.report.rolling_force * s * c.centre.y;
            out.ring_torque[usize::from(c.ring == Ring::Outer)] += torque;
            // The smooth functions.
            let i = &contact.integral;
            let fr = contact.rolling_force;
            f.power += smooth(traction.power(), &i.d_power, &i.d2_power) + contact.rolling_power;
            for (axis_index, m) in f.moment.iter_mut().enumerate() {
                let row: Vector4<f64> = i.d_moment.row(axis_index).transpose();
                *m += smooth(traction.moment[axis_index], &row, &Matrix4::zeros())
                    - fr * (s * lever[axis_index]);
            }
            let row: Vector4<f64> = i.d_force.row(2).transpose();
            f.cage_force += smooth(traction.force().z, &row, &i.d2_force_along) + fr * s;
            moment_along += i.d2_moment_along - hessian(&fr) * (s * axis.dot(&lever));
            if let Some(d) = details.as_deref_mut() {
                d[k] = Some(contact.report);
            }
        }
        // Drag against the orbital motion.
        let orbit = Smooth::variable(cage_speed, 3) * self.centre.y;
        let drag = drag_force_of(2.0 * self.radius, orbit, &self.mixture);
        out.drag = drag.re;
        out.drag_power = drag.re * orbit.re.abs();
        out.force.z -= drag.re * cage_speed.signum();
        f.cage_force -= drag * cage_speed.signum();
        // ω·M: ∂²/∂x_k∂x_l = ∂M_k/∂x_l + ∂M_l/∂x_k (k, l < 3) + |ω| ∂²(ê·M)/∂x_k∂x_l.
        let m_value = Vector3::new(f.moment[0].re, f.moment[1].re, f.moment[2].re);
        let mut grad = Vector4::zeros();
        let mut hess = moment_along * speed;
        for k in 0..4 {
            for i in 0..3 {
                grad[k] += omega[i] * f.moment[i].grad[k];
                hess[(i, k)] += f.moment[i].grad[k];
                hess[(k, i)] += f.moment[i].grad[k];
            }
            if k < 3 {
                grad[k] += m_value[k];
            }
        }
        if order < Order::Second {
            hess = Matrix4::zeros();
        }
        f.axial_moment = smooth(omega.dot(&m_value), &grad, &hess);
        // The physical pocket.
        let wall = if out.force.z < 0.0 { -1.0 } else { 1.0 };
        let pocket = self.pocket(omega, &f.cage_force, wall);
        out.cage_force = out.force.z;
        out.pocket_point = self.centre + Vector3::z() * (self.radius * wall);
        out.pocket_friction = Vector3::new(-pocket.on_cage[0].re, -pocket.on_cage[1].re, 0.0);
        out.pocket_moment = Vector3::new(
            pocket.moment[0].re,
            pocket.moment[1].re,
            pocket.moment[2].re,
        );
        out.pocket_power = pocket.power.re;
        out.power += out.pocket_power;
        (out, f)
    }

    /// The pocket's contributions on wall `wall` (±1) for the force F_CBC `cage_force` (with
    /// its derivatives) at ω_b = `omega`; on the physical wall (σ = sign F_CBC) they are the
    /// pocket of the model, on the other the smooth continuation of that wall's branch.
    pub fn pocket(&self, omega: &Vector3<f64>, cage_force: &Smooth, wall: f64) -> PocketFunctions {
        let wx = Smooth::variable(omega.x, 0);
        let wr = Smooth::variable(omega.y, 1);
        let slip = (wx * wx + wr * wr).sqrt();
        let mu_r = self.options.pocket_friction * self.radius;
        if slip.re == 0.0 {
            return PocketFunctions {
                cage_torque: *cage_force * self.centre.y,
                on_cage: [Smooth::cst(0.0), Smooth::cst(0.0), *cage_force],
                ..PocketFunctions::default()
            };
        }
        let c = slip * mu_r;
        let signed = *cage_force * wall;
        let power = signed * c;
        let per_slip = signed * (-mu_r) / slip;
        let friction = *cage_force * self.options.pocket_friction / slip;
        PocketFunctions {
            slip_friction: c,
            power,
            moment: [per_slip * wx, per_slip * wr, Smooth::cst(0.0)],
            axial_moment: -power,
            cage_torque: *cage_force * self.centre.y + signed * mu_r * wx / slip,
            on_cage: [friction * wr, -(friction * wx), *cage_force],
        }
    }

    fn contact(
        &self,
        c: &ContactSetup,
        omega: &Vector3<f64>,
        cage_speed: f64,
        order: Order,
        axis: &Vector3<f64>,
    ) -> ContactEvaluation {
        let race = c.ring_speed - cage_speed;
        let motion = SurfaceVelocities { ball: *omega, race };
        let rel = c.centre - self.centre;
        // u_b = (ω × rel)·e_t = ω_x rel_y − ω_r rel_x; u_r = (Ω − ω_c) r_P.
        let ball_speed = Smooth::linear(omega.cross(&rel).z, [rel.y, -rel.x, 0.0, 0.0]);
        let race_speed = Smooth::linear(race * c.centre.y, [0.0, 0.0, 0.0, -c.centre.y]);
        let lubrication = self.lubrication;
        let kinematics = FilmContact {
            ball_speed: ball_speed.re,
            race_speed: race_speed.re,
            load: c.load,
            rx: c.rolling_radius,
            ellipticity: c.ellipticity,
            max_pressure: c.patch.max_pressure,
            effective_modulus: self.effective_modulus,
        };
        let state = &self.states[usize::from(c.ring == Ring::Outer)];
        let film = lubrication.contact_film_of(&kinematics, ball_speed, race_speed, state);
        let fluid_share = self.options.load_sharing.fluid_share_of(film.lambda);
        let thickness = if film.film.central.re >= MINIMUM_FILM {
            film.film.central
        } else {
            Smooth::cst(MINIMUM_FILM)
        };
        let sensitivity = FilmSensitivity {
            d_thickness: gradient(&thickness),
            d2_thickness: hessian(&thickness),
            d_fluid_share: gradient(&fluid_share),
            d2_fluid_share: hessian(&fluid_share),
        };
        let derivatives = match order {
            Order::Values => Derivatives::None,
            Order::First => Derivatives::First,
            Order::Second => Derivatives::Second {
                moment_axis: *axis,
                force_axis: Vector3::z(),
            },
        };
        let integral = integrate_with(
            &c.patch,
            &motion,
            &FilmState {
                central_thickness: thickness.re,
                temperature: self.temperatures.contact(c.ring),
                fluid_share: fluid_share.re,
                shear_heating: self.options.shear_heating,
            },
            Some(&sensitivity),
            &lubrication.lubricant,
            self.options.quadrature,
            derivatives,
            None,
        );
        let rolling = rolling_force_of(
            &RollingInput {
                effective_modulus: self.effective_modulus,
                rx: c.rolling_radius,
                ry: c.transverse_radius,
                material_parameter: film.film.material_parameter,
                speed_parameter: film.film.speed_parameter.re,
                load_parameter: film.film.load_parameter,
                thermal_factor: film.film.thermal_factor.re,
            },
            film.film.speed_parameter,
            film.film.thermal_factor,
        );
        let u = (ball_speed + race_speed) * 0.5;
        // F_R sign(u)[u_b + u_r + 2ω_c(r_P − r_b)].
        let path = ball_speed
            + race_speed
            + Smooth::variable(cage_speed, 3) * (2.0 * (c.centre.y - self.centre.y));
        let rolling_power = rolling * path * u.re.signum();
        ContactEvaluation {
            report: ContactForces {
                id: c.id,
                ring: c.ring,
                film: plain_film(&film, &kinematics),
                fluid_share: fluid_share.re,
                traction: integral.values,
                rolling_force: rolling.re,
                hydrodynamic_force: hydrodynamic_force(rolling.re),
                rolling_speed: u.re,
                sliding_speed: motion.sliding(&self.centre, &c.centre).norm(),
                spin: motion.spin(&c.patch.normal),
                rolling_power: rolling_power.re,
            },
            integral,
            rolling_force: rolling,
            rolling_power,
        }
    }

    /// The gyroscopic moment the precessing spin requires, J ω_c e_x × ω_b [N m].
    pub fn gyroscopic_moment(&self, omega: &Vector3<f64>, cage_speed: f64) -> Vector3<f64> {
        Vector3::x().cross(omega) * (self.inertia * cage_speed)
    }

    /// Oil viscosity η(T_cavity, 0) [Pa s] of the cage journal (the inlet temperature without
    /// a heat balance).
    pub fn cavity_viscosity(&self) -> f64 {
        self.lubrication
            .lubricant
            .viscosity
            .viscosity(0.0, self.temperatures.cavity)
    }
}

/// One contact evaluated: the report and the smooth pieces.
struct ContactEvaluation {
    report: ContactForces,
    integral: crate::traction::integrate::ContactIntegral,
    rolling_force: Smooth,
    rolling_power: Smooth,
}

/// The reported film of a contact from its differentiated film.
fn plain_film(film: &ContactFilmOf<Smooth>, contact: &FilmContact) -> ContactFilm {
    let f = &film.film;
    ContactFilm {
        entrainment_speed: (0.5 * (contact.ball_speed + contact.race_speed)).abs(),
        sliding_speed: contact.ball_speed - contact.race_speed,
        slide_to_roll: film.slide_to_roll.re,
        film: Film {
            minimum: f.minimum.re,
            central: f.central.re,
            thermal_factor: f.thermal_factor.re,
            thermal_loading: f.thermal_loading.re,
            speed_parameter: f.speed_parameter.re,
            material_parameter: f.material_parameter,
            load_parameter: f.load_parameter,
        },
        lambda: film.lambda.re,
    }
}

//! Unit-labelled reports of a solution (the JSON document of `raceway run --json`).
//!
//! Field names carry their units; the structure keeps stable names
//! (`converged`, `iterations`, `residual_n`, `ring_displacement`, `cage_speed_rpm`,
//! `stiffness.matrix`, `balls[].contacts[]`) with more fields added freely.

use crate::Case;
use crate::output::rating::{ClearanceReport, DutyReport, RatingReport, duty_of, rating_of};
use crate::units::{to_celsius, to_deg, to_mm, to_mpa, to_mrad, to_nm, to_per_gpa, to_rpm, to_um};
use raceway::Termination;
use raceway::film::{ContactFilm, Lubrication};
use raceway::geometry::ArcEdge;
use raceway::quasi_dynamic::{KinematicHypothesis, PocketRegime};
use raceway::quasi_dynamic::{PowerLoss, QuasiDynamicSolution};
use raceway::quasi_static::{BallResult, ContactResult, DOF_COUNT};
use raceway::{AnalysisSolution, DofControl, QuasiStaticSolution};
use serde::Serialize;

/// The whole report of one quasi-static operating point.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// Case name.
    pub name: String,
    /// Whether the solution converged and is admissible.
    pub converged: bool,
    /// Termination reason (`converged`, `max-iterations`, `load-not-carried`, ...).
    pub termination: Termination,
    /// Explanation when not converged.
    pub message: String,
    /// Newton iterations.
    pub iterations: usize,
    /// Largest force residual \[N\] (moments divided by d_m/2).
    pub residual_n: f64,
    /// The tolerance it met \[N\].
    pub tolerance_n: f64,
    /// Inner-ring displacement.
    pub ring_displacement: Displacement,
    /// External loads on the inner ring in equilibrium (applied or reactions).
    pub reaction: Loads,
    /// Which DOFs were imposed.
    pub imposed: Vec<&'static str>,
    /// Mean race-control cage speed.
    pub cage_speed_rpm: f64,
    /// ω_c / ω_i (0 when the inner ring is at rest).
    pub cage_speed_ratio: f64,
    /// Stiffness matrix.
    pub stiffness: Stiffness,
    /// Every ball.
    pub balls: Vec<BallReport>,
    /// Validity warnings.
    pub diagnostics: Vec<String>,
    /// Bearing and model summary.
    pub bearing: BearingSummary,
    /// The lubricant at the inlet (null without lubrication).
    pub lubricant: Option<LubricantReport>,
    /// The quasi-dynamic kinematics (null for a quasi-static analysis).
    pub kinematics: Option<KinematicsReport>,
    /// ISO 281 / ISO/TS 16281 / ISO 76 ratings (null when not converged or not ratable).
    pub rating: Option<RatingReport>,
    /// The unmounted and operating clearance.
    pub clearance: ClearanceReport,
    /// Palmgren–Miner lives of the case's `[[duty]]` cycle (null without one).
    pub duty: Option<DutyReport>,
}

/// The bearing-level quasi-dynamic results.
#[derive(Clone, Debug, Serialize)]
pub struct KinematicsReport {
    /// "power-minimisation" | "equilibrium" | "race-control".
    pub hypothesis: KinematicHypothesis,
    /// Whether the coupled iteration converged.
    pub converged: bool,
    /// Why it stopped.
    pub termination: Termination,
    /// Explanation when not converged.
    pub message: String,
    /// Last relative change of loads and cage speed (null: no coupling iteration completed,
    /// the run failed before comparing two states).
    pub coupling_change: Option<f64>,
    /// ω_c/ω_i.
    pub cage_speed_ratio: f64,
    /// Race-control (pure rolling) ω_c/ω_i.
    pub pure_rolling_cage_speed_ratio: f64,
    /// Skidding 100 (1 − ω_c/ω_c,rc) in per cent, against the race-control (quasi-static) cage
    /// speed (> 0: the cage lags).
    pub skidding_percent: f64,
    /// Cage slip 100 (1 − ω_c/ω_c,roll) in per cent, averaged over the balls touching both
    /// rings, ω_c,roll each ball's no-slip orbital speed for its own computed rotation axis
    /// (Harris' general relation; > 0: the cage lags the rolling of its balls).
    pub cage_slip_percent: f64,
    /// Residual of the cage torque balance recomputed from the reported pocket forces and
    /// land torque.
    pub cage_torque_residual_nm: f64,
    /// That residual relative to Σ|pocket torques| + |land torque| (+ the ball solves'
    /// resolution; ≤ 10⁻⁶ when converged).
    pub cage_torque_residual_relative: f64,
    /// Resultant pocket force on the guiding land F_cCR.
    pub cage_land_force_n: f64,
    /// Journal eccentricity ratio ε.
    pub eccentricity: f64,
    /// Land friction coefficient μ = friction force / land load (null below a meaningful land
    /// load: when the load is smaller than the Petroff friction force itself, μ > 1).
    pub cage_land_friction: Option<f64>,
    /// Land friction force μF (finite, Petroff, at zero load).
    pub cage_land_friction_force_n: f64,
    /// Total power loss.
    pub total_power_loss_w: f64,
    /// The losses by kind.
    pub power_losses: PowerLoss,
    /// Friction torque on the inner ring (resisting its rotation).
    pub friction_torque_nm: f64,
    /// The same on the outer ring.
    pub outer_friction_torque_nm: f64,
    /// Power fed by the rings.
    pub drive_power_w: f64,
    /// Power of the ball moments the hypothesis leaves unbalanced.
    pub unbalanced_moment_power_w: f64,
    /// |drive − losses − unbalanced| / losses, from the ring torques, the dissipation of every
    /// interaction and the unbalanced ball moments (no term zero by construction).
    pub energy_balance_error: f64,
    /// Coupling iterations.
    pub coupling_iterations: usize,
    /// The steady heat balance (`[thermal]`; null without one).
    pub heat_balance: Option<HeatBalanceReport>,
    /// A cage chattering across a jump of its torque (a Filippov sliding state, docs/model.md
    /// §8.4; null for a cage that balances in one state): the balls' other state and its share
    /// of time. The balls reported are the state of the larger share; the totals above
    /// (losses, torques, drive power, cage balance, land, slip) are time means.
    pub sliding_state: Option<SlidingStateReport>,
}

/// The other state of a cage chattering across a jump of its torque.
#[derive(Clone, Debug, Serialize)]
pub struct SlidingStateReport {
    /// Share of time the balls spend in the other state, T/(T − T_other) with T the reported
    /// state's cage torque (≤ 0.5).
    pub other_state_time_share: f64,
    /// ω_c/ω_i at which the other state was solved (within 10⁻⁶ of the range of cage speeds
    /// of the reported one: the jump lies between).
    pub other_cage_speed_ratio: f64,
    /// Cage torque of the reported state (pocket and land torques; the time mean vanishes).
    pub cage_torque_nm: f64,
    /// The same for the other state (of the opposite sign).
    pub other_cage_torque_nm: f64,
    /// Bearing power loss of the reported state.
    pub power_loss_w: f64,
    /// The same for the other state.
    pub other_power_loss_w: f64,
    /// Every ball in the other state, in ball order.
    pub other_balls: Vec<SlidingBallReport>,
}

/// One ball in the other state of a sliding cage.
#[derive(Clone, Debug, Serialize)]
pub struct SlidingBallReport {
    /// |ω_b| relative to the cage.
    pub angular_speed_rad_s: f64,
    /// Pitch β of the rotation axis.
    pub pitch_angle_deg: f64,
    /// Yaw β′ of the rotation axis.
    pub yaw_angle_deg: f64,
    /// F_CBC (> 0: the ball drives the cage).
    pub cage_force_n: f64,
    /// "front" | "back" | "floating".
    pub pocket: &'static str,
    /// Losses of this ball.
    pub power_loss_w: f64,
}

/// The report's name of a pocket regime.
fn pocket_name(pocket: PocketRegime) -> &'static str {
    match pocket {
        PocketRegime::Wall(s) if s > 0.0 => "front",
        PocketRegime::Wall(_) => "back",
        PocketRegime::Floating => "floating",
        PocketRegime::Unknown => "unknown",
    }
}

/// The steady heat balance solved with the kinematics (docs/model.md §14).
#[derive(Clone, Debug, Serialize)]
pub struct HeatBalanceReport {
    /// Whether the temperatures the reported tribology used are the network's to the
    /// tolerance.
    pub converged: bool,
    /// Passes (kinematics + network) run.
    pub passes: usize,
    /// Largest change of a node temperature in the last pass.
    pub temperature_change_k: f64,
    /// The fluid of the convection correlations ("oil" | "mixture"), or "given" for one
    /// coefficient.
    pub surface_medium: String,
    /// Inner ring.
    pub inner_ring_temperature_c: f64,
    /// Outer ring.
    pub outer_ring_temperature_c: f64,
    /// Balls.
    pub ball_temperature_c: f64,
    /// Cavity oil = outlet oil.
    pub oil_outlet_temperature_c: f64,
    /// Oil inlet (the supply).
    pub oil_inlet_temperature_c: f64,
    /// The lubricant temperature the inner-ring contacts used (mean of ball and ring).
    pub inner_contact_oil_temperature_c: f64,
    /// The same for the outer-ring contacts.
    pub outer_contact_oil_temperature_c: f64,
    /// Heat into each node.
    pub sources: raceway::heat_balance::HeatSources,
    /// Heat carried away by the oil flow ṁ c_p (T_out − T_in) (the calorimetric heat of a rig
    /// without seat losses).
    pub heat_to_oil_flow_w: f64,
    /// Heat into the shaft.
    pub heat_to_shaft_w: f64,
    /// Heat into the housing.
    pub heat_to_housing_w: f64,
    /// Generated − carried away, recomputed from the temperatures.
    pub balance_residual_w: f64,
    /// The network's conductances.
    pub conductances: raceway::heat_balance::Conductances,
    /// Whether the operating clearance (`clearance`) follows the computed temperatures.
    pub clearance_from_temperatures: bool,
}

/// One ball's kinematics.
#[derive(Clone, Debug, Serialize)]
pub struct BallKinematicsReport {
    /// |ω_b| relative to the cage.
    pub angular_speed_rad_s: f64,
    /// ω_b (x, r, t) relative to the cage.
    pub angular_velocity_rad_s: [f64; 3],
    /// Yaw β′ of the rotation axis.
    pub yaw_angle_deg: f64,
    /// F_CBC (> 0: the ball drives the cage).
    pub cage_force_n: f64,
    /// Air–oil drag F_AL.
    pub drag_force_n: f64,
    /// The ball's losses (contacts, pocket, drag).
    pub power_loss_w: f64,
    /// Σ M − J ω_c e_x × ω_b: what the hypothesis leaves unbalanced (x, r, t).
    pub unbalanced_moment_nm: [f64; 3],
    /// "front" | "back" wall, or "floating".
    pub pocket: &'static str,
    /// The ball's no-slip cage speed ratio ω_c,roll/ω_i for its own rotation axis (null
    /// unless it touches both rings).
    pub rolling_cage_speed_ratio: Option<f64>,
}

/// One contact's tangential forces.
#[derive(Clone, Debug, Serialize)]
pub struct FilmContactReport {
    /// Entrainment speed u along e_t at the centre (signed, cage frame).
    pub rolling_speed_m_s: f64,
    /// |v_s| at the centre.
    pub sliding_speed_m_s: f64,
    /// Spin about the normal.
    pub spin_rad_s: f64,
    /// ω_s/|ω_b|.
    pub spin_to_roll: f64,
    /// |F_L| viscous traction.
    pub traction_n: f64,
    /// |F_A| asperity traction.
    pub asperity_traction_n: f64,
    /// F_R.
    pub rolling_force_n: f64,
    /// F_H.
    pub hydrodynamic_force_n: f64,
    /// Fluid share of the load ψ_f.
    pub fluid_share: f64,
    /// Sliding + asperity + rolling losses.
    pub power_loss_w: f64,
}

/// The lubricant at the inlet temperature.
#[derive(Clone, Debug, Serialize)]
pub struct LubricantReport {
    /// Name.
    pub name: String,
    /// Inlet temperature.
    pub inlet_temperature_c: f64,
    /// η(0, T_in).
    pub inlet_viscosity_pa_s: f64,
    /// α*(T_in).
    pub pressure_viscosity_coefficient_per_gpa: f64,
    /// ρ(T_in).
    pub density_kg_m3: f64,
    /// k_f.
    pub thermal_conductivity_w_mk: f64,
    /// "gupta" | "murch-wilson" | "wilson-sheu" | "none".
    pub thermal_reduction: raceway::film::ThermalReduction,
    /// Composite RMS roughness √(σ_b² + σ_r²).
    pub composite_roughness_um: f64,
}

/// The film of one contact.
#[derive(Clone, Debug, Serialize)]
pub struct FilmReport {
    /// |u| at the contact centre.
    pub entrainment_speed_m_s: f64,
    /// |u_ball − u_race|/|u| at the centre.
    pub slide_to_roll_ratio: f64,
    /// Minimum film thickness (with Φ_t).
    pub h_min_nm: f64,
    /// Central film thickness (with Φ_t).
    pub h_cen_nm: f64,
    /// Φ_t.
    pub thermal_factor: f64,
    /// Λ = h_min/σ.
    pub lambda: f64,
}

/// Inner-ring displacement.
#[derive(Clone, Debug, Serialize)]
pub struct Displacement {
    /// δx.
    pub axial_um: f64,
    /// δy.
    pub radial_y_um: f64,
    /// δz.
    pub radial_z_um: f64,
    /// γy.
    pub tilt_y_mrad: f64,
    /// γz.
    pub tilt_z_mrad: f64,
}

/// Loads on the inner ring.
#[derive(Clone, Debug, Serialize)]
pub struct Loads {
    /// F_x.
    pub axial_n: f64,
    /// F_y.
    pub radial_y_n: f64,
    /// F_z.
    pub radial_z_n: f64,
    /// M_y.
    pub moment_y_nm: f64,
    /// M_z.
    pub moment_z_nm: f64,
}

/// K = ∂F_ext/∂q.
#[derive(Clone, Debug, Serialize)]
pub struct Stiffness {
    /// Row/column order.
    pub order: [&'static str; DOF_COUNT],
    /// Units of the four blocks.
    pub units: &'static str,
    /// 5×5 matrix in SI units.
    pub matrix: [[f64; DOF_COUNT]; DOF_COUNT],
}

/// One ball.
#[derive(Clone, Debug, Serialize)]
pub struct BallReport {
    /// Ball number.
    pub index: usize,
    /// Azimuth ψ.
    pub azimuth_deg: f64,
    /// Ball centre, axial.
    pub axial_position_um: f64,
    /// Ball centre radius minus d_m/2.
    pub radial_offset_um: f64,
    /// Centrifugal force.
    pub centrifugal_force_n: f64,
    /// Gyroscopic moment J ω_c ω_r.
    pub gyroscopic_moment_nm: f64,
    /// Orbital speed (race control).
    pub orbital_speed_rpm: f64,
    /// |ω_b| relative to the cage.
    pub spin_speed_rad_s: f64,
    /// Pitch angle β of the rotation axis.
    pub pitch_angle_deg: f64,
    /// Contacts 1..4 of the geometry.
    pub contacts: Vec<ContactReport>,
    /// Quasi-dynamic kinematics (quasi-dynamic analysis only).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub kinematics: Option<BallKinematicsReport>,
}

/// One contact.
#[derive(Clone, Debug, Serialize)]
pub struct ContactReport {
    /// Contact number.
    pub id: u8,
    /// "inner" | "outer".
    pub ring: raceway::geometry::Ring,
    /// Normal load.
    pub load_n: f64,
    /// Contact angle.
    pub contact_angle_deg: f64,
    /// Deflection (negative: gap of an open contact).
    pub deflection_um: f64,
    /// Semi-major axis.
    pub semi_major_mm: f64,
    /// Semi-minor axis.
    pub semi_minor_mm: f64,
    /// Maximum Hertz pressure.
    pub max_pressure_mpa: f64,
    /// Whether the ellipse crosses a land or ridge.
    pub truncated: bool,
    /// Fraction of the transverse axis off the raceway.
    pub truncation_ratio: f64,
    /// "land" | "ridge" | null.
    pub truncation_edge: Option<ArcEdge>,
    /// The part of the transverse axis on the raceway, as fractions of the semi-axis along
    /// t = e_t × n ([−1, 1] when whole; docs/model.md §3.3).
    pub transverse_limits: [f64; 2],
    /// Unit normal (x, r) from the ball centre to the contact, bearing frame.
    pub normal: [f64; 2],
    /// Ellipticity κ = a/b.
    pub ellipticity: f64,
    /// Equivalent radius in the rolling direction.
    pub rolling_radius_mm: f64,
    /// Equivalent radius across it.
    pub transverse_radius_mm: f64,
    /// Gyroscopic friction force (race control).
    pub gyroscopic_friction_n: f64,
    /// Held only by the regularising force (a resting ball of a bearing at rest).
    pub resting: bool,
    /// Lubricant film (loaded contacts of a lubricated case).
    pub film: Option<FilmReport>,
    /// Tangential forces (quasi-dynamic analysis, loaded contacts).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub kinematics: Option<FilmContactReport>,
}

/// What was analysed.
#[derive(Clone, Debug, Serialize)]
pub struct BearingSummary {
    /// "13", "134", "123", "1234".
    pub contact_layout: String,
    /// Free contact angle of the pair 1–3.
    pub free_contact_angle_deg: f64,
    /// Ball mass.
    pub ball_mass_kg: f64,
    /// Effective modulus E'.
    pub effective_modulus_gpa: f64,
    /// Inner and outer ring speeds.
    pub inner_speed_rpm: f64,
    /// Outer ring speed.
    pub outer_speed_rpm: f64,
    /// Model switches as resolved.
    pub model: String,
    /// The regularising outward force per ball.
    pub regularising_force_n: f64,
}

fn contact_report(c: &ContactResult) -> ContactReport {
    ContactReport {
        id: c.id,
        ring: c.ring,
        load_n: c.load,
        contact_angle_deg: to_deg(c.contact_angle),
        deflection_um: to_um(c.deflection),
        semi_major_mm: to_mm(c.semi_major),
        semi_minor_mm: to_mm(c.semi_minor),
        max_pressure_mpa: to_mpa(c.max_pressure),
        truncated: c.truncation.truncated(),
        truncation_ratio: c.truncation.ratio,
        truncation_edge: c.truncation.edge,
        transverse_limits: [
            c.truncation.transverse_limits.0,
            c.truncation.transverse_limits.1,
        ],
        normal: c.normal,
        ellipticity: c.ellipticity,
        rolling_radius_mm: to_mm(c.rolling_radius),
        transverse_radius_mm: to_mm(c.transverse_radius),
        gyroscopic_friction_n: c.gyroscopic_friction,
        resting: c.resting,
        film: c.film.as_ref().map(film_report),
        kinematics: None,
    }
}

fn film_report(f: &ContactFilm) -> FilmReport {
    FilmReport {
        entrainment_speed_m_s: f.entrainment_speed,
        slide_to_roll_ratio: f.slide_to_roll,
        h_min_nm: to_nm(f.film.minimum),
        h_cen_nm: to_nm(f.film.central),
        thermal_factor: f.film.thermal_factor,
        lambda: f.lambda,
    }
}

fn lubricant_report(l: &Lubrication) -> LubricantReport {
    let state = l.inlet_state();
    LubricantReport {
        name: l.lubricant.name.clone(),
        inlet_temperature_c: to_celsius(l.inlet_temperature),
        inlet_viscosity_pa_s: state.viscosity,
        pressure_viscosity_coefficient_per_gpa: to_per_gpa(state.pressure_viscosity),
        density_kg_m3: state.density,
        thermal_conductivity_w_mk: state.conductivity,
        thermal_reduction: l.thermal_reduction,
        composite_roughness_um: to_um(l.ball_roughness.hypot(l.raceway_roughness)),
    }
}

fn ball_report(b: &BallResult) -> BallReport {
    BallReport {
        index: b.index,
        azimuth_deg: to_deg(b.azimuth),
        axial_position_um: to_um(b.axial_position),
        radial_offset_um: to_um(b.radial_offset),
        centrifugal_force_n: b.centrifugal_force,
        gyroscopic_moment_nm: b.gyroscopic_moment,
        orbital_speed_rpm: to_rpm(b.orbital_speed),
        spin_speed_rad_s: b.spin_speed,
        pitch_angle_deg: to_deg(b.pitch_angle),
        contacts: b.contacts.iter().map(contact_report).collect(),
        kinematics: None,
    }
}

impl Report {
    /// The kinematics that did not converge on a quasi-static state that did (their reason is
    /// then the report's termination; its iterations and residual stay the quasi-static
    /// Newton's).
    pub fn failed_kinematics(&self) -> Option<&KinematicsReport> {
        self.kinematics
            .as_ref()
            .filter(|k| !k.converged && k.termination == self.termination)
    }

    /// The report of `solution`, the solution of `case` (either analysis).
    pub fn of(case: &Case, solution: &AnalysisSolution) -> Self {
        let mut report = match solution {
            AnalysisSolution::QuasiStatic(s) => Self::new(case, s),
            AnalysisSolution::QuasiDynamic(s) => Self::quasi_dynamic(case, s),
        };
        // The duty cycle's operating points are solved here, one case each.
        report.duty = duty_of(case);
        report
    }

    /// The report of a quasi-static `solution` of `case`.
    pub fn new(case: &Case, solution: &QuasiStaticSolution) -> Self {
        let q = &solution.ring_displacement;
        let r = &solution.reaction;
        let p = case.problem();
        let b = &p.bearing();
        let o = &p.options();
        let status = &solution.status;
        let (rating, rating_note) = rating_of(case, solution);
        let mut diagnostics = solution.diagnostics.clone();
        diagnostics.extend(rating_note);
        diagnostics.extend(case.notes.iter().cloned());
        Self {
            name: case.name.clone(),
            converged: status.converged(),
            termination: status.reason,
            message: status.message.clone(),
            iterations: status.iterations,
            residual_n: status.residual,
            tolerance_n: status.tolerance,
            ring_displacement: Displacement {
                axial_um: to_um(q[0]),
                radial_y_um: to_um(q[1]),
                radial_z_um: to_um(q[2]),
                tilt_y_mrad: to_mrad(q[3]),
                tilt_z_mrad: to_mrad(q[4]),
            },
            reaction: Loads {
                axial_n: r[0],
                radial_y_n: r[1],
                radial_z_n: r[2],
                moment_y_nm: r[3],
                moment_z_nm: r[4],
            },
            imposed: p
                .load_case()
                .dofs
                .iter()
                .zip(raceway::quasi_static::DOF_NAMES)
                .filter(|(c, _)| matches!(c, DofControl::Displacement(_)))
                .map(|(_, n)| n)
                .collect(),
            cage_speed_rpm: to_rpm(solution.cage_speed),
            cage_speed_ratio: if p.speeds().inner != 0.0 {
                solution.cage_speed / p.speeds().inner
            } else {
                0.0
            },
            stiffness: Stiffness {
                order: ["x", "y", "z", "tilt_y", "tilt_z"],
                units: "N/m (force/translation), N/rad (force/tilt), N m/m (moment/translation), N m/rad (moment/tilt)",
                matrix: solution.stiffness,
            },
            balls: solution.balls.iter().map(ball_report).collect(),
            diagnostics,
            bearing: BearingSummary {
                contact_layout: b.contact_layout(),
                free_contact_angle_deg: to_deg(b.free_contact_angle()),
                ball_mass_kg: b.ball_mass(),
                effective_modulus_gpa: b.effective_modulus() * 1e-9,
                inner_speed_rpm: to_rpm(p.speeds().inner),
                outer_speed_rpm: to_rpm(p.speeds().outer),
                model: format!(
                    "centrifugal {}, gyroscopic {}, {}, Hertz {}",
                    if o.centrifugal { "on" } else { "off" },
                    if o.gyroscopic { "on" } else { "off" },
                    o.race_control,
                    o.hertz
                ),
                regularising_force_n: solution.regularising_force,
            },
            lubricant: p.lubrication().map(lubricant_report),
            kinematics: None,
            rating,
            clearance: ClearanceReport::of(case),
            duty: None,
        }
    }

    /// The report of a quasi-dynamic solution: the final quasi-static state with the
    /// kinematics, and the films of the actual (not race-control) kinematics.
    pub fn quasi_dynamic(case: &Case, solution: &QuasiDynamicSolution) -> Self {
        let mut report = Self::new(case, &solution.quasi_static);
        let inner = case.problem().speeds().inner;
        let ratio = |w: f64| if inner != 0.0 { w / inner } else { 0.0 };
        report.converged = report.converged && solution.status.converged();
        if report.termination == Termination::Converged && !solution.status.converged() {
            // The quasi-static state is an equilibrium but the analysis failed: its reason,
            // not "converged", is the run's.
            report.termination = solution.status.reason;
        }
        if !solution.status.converged() {
            report.message = solution.status.message.clone();
        }
        report.cage_speed_rpm = to_rpm(solution.cage_speed);
        report.cage_speed_ratio = ratio(solution.cage_speed);
        report
            .bearing
            .model
            .push_str(&format!("; kinematics {}", solution.hypothesis));
        for (b, d) in report.balls.iter_mut().zip(&solution.balls) {
            b.pitch_angle_deg = to_deg(d.pitch_angle);
            b.spin_speed_rad_s = d.angular_speed;
            b.orbital_speed_rpm = to_rpm(solution.cage_speed);
            b.kinematics = Some(BallKinematicsReport {
                angular_speed_rad_s: d.angular_speed,
                angular_velocity_rad_s: d.omega,
                yaw_angle_deg: to_deg(d.yaw_angle),
                cage_force_n: d.cage_force,
                drag_force_n: d.drag_force,
                power_loss_w: d.power.total(),
                unbalanced_moment_nm: d.unbalanced_moment,
                pocket: pocket_name(d.pocket),
                rolling_cage_speed_ratio: d.rolling_cage_speed.map(ratio),
            });
            for c in b.contacts.iter_mut() {
                let Some(k) = d.contacts.iter().find(|k| k.id == c.id) else {
                    continue;
                };
                c.film = Some(film_report(&k.film));
                c.kinematics = Some(FilmContactReport {
                    rolling_speed_m_s: k.rolling_speed,
                    sliding_speed_m_s: k.sliding_speed,
                    spin_rad_s: k.spin,
                    spin_to_roll: if d.angular_speed > 0.0 {
                        k.spin / d.angular_speed
                    } else {
                        0.0
                    },
                    traction_n: k.traction.viscous_force.norm(),
                    asperity_traction_n: k.traction.asperity_force.norm(),
                    rolling_force_n: k.rolling_force,
                    hydrodynamic_force_n: k.hydrodynamic_force,
                    fluid_share: k.fluid_share,
                    power_loss_w: k.power(),
                });
            }
        }
        let cage = &solution.cage;
        report.kinematics = Some(KinematicsReport {
            hypothesis: solution.hypothesis,
            converged: solution.status.converged(),
            termination: solution.status.reason,
            message: solution.status.message.clone(),
            coupling_change: solution
                .status
                .residual
                .is_finite()
                .then_some(solution.status.residual),
            cage_speed_ratio: ratio(solution.cage_speed),
            pure_rolling_cage_speed_ratio: ratio(solution.pure_rolling_cage_speed),
            skidding_percent: 100.0 * solution.skidding,
            cage_slip_percent: 100.0 * solution.cage_slip,
            cage_torque_residual_nm: cage.torque_residual,
            cage_torque_residual_relative: cage.torque_residual_relative,
            cage_land_force_n: cage.land_force,
            eccentricity: cage.eccentricity,
            cage_land_friction: (cage.friction_coefficient.is_finite()
                && cage.land_force >= cage.friction_force.abs()
                && cage.land_force > 0.0)
                .then_some(cage.friction_coefficient),
            cage_land_friction_force_n: cage.friction_force,
            total_power_loss_w: solution.power.total(),
            power_losses: solution.power,
            friction_torque_nm: solution.friction_torque,
            outer_friction_torque_nm: solution.outer_friction_torque,
            drive_power_w: solution.drive_power,
            unbalanced_moment_power_w: solution.unbalanced_moment_power,
            energy_balance_error: solution.energy_balance_error,
            coupling_iterations: solution.status.iterations,
            sliding_state: solution.sliding_state.as_ref().map(|s| SlidingStateReport {
                other_state_time_share: s.other_share,
                other_cage_speed_ratio: ratio(s.other_cage_speed),
                cage_torque_nm: s.torque,
                other_cage_torque_nm: s.other_torque,
                power_loss_w: s.power_w,
                other_power_loss_w: s.other_power_w,
                other_balls: s
                    .other_balls
                    .iter()
                    .map(|b| SlidingBallReport {
                        angular_speed_rad_s: b.angular_speed,
                        pitch_angle_deg: to_deg(b.pitch_angle),
                        yaw_angle_deg: to_deg(b.yaw_angle),
                        cage_force_n: b.cage_force,
                        pocket: pocket_name(b.pocket),
                        power_loss_w: b.power.total(),
                    })
                    .collect(),
            }),
            heat_balance: solution.heat_balance.map(|h| {
                let t = &h.network.temperatures;
                let spec = case
                    .quasi_dynamic()
                    .and_then(|p| p.heat_balance())
                    .map(|b| *b.spec());
                HeatBalanceReport {
                    converged: h.converged,
                    passes: h.passes,
                    temperature_change_k: h.temperature_change,
                    surface_medium: match spec.map(|s| (s.convection, s.medium)) {
                        Some((raceway::heat_balance::SurfaceConvection::Coefficient(_), _)) => {
                            "given".into()
                        }
                        Some((_, m)) => m.to_string(),
                        None => String::new(),
                    },
                    inner_ring_temperature_c: to_celsius(t.inner_ring),
                    outer_ring_temperature_c: to_celsius(t.outer_ring),
                    ball_temperature_c: to_celsius(t.balls),
                    oil_outlet_temperature_c: to_celsius(t.oil),
                    oil_inlet_temperature_c: to_celsius(
                        case.quasi_dynamic()
                            .map_or(f64::NAN, |p| p.lubrication().inlet_temperature),
                    ),
                    inner_contact_oil_temperature_c: to_celsius(h.oil_temperatures.inner_contact),
                    outer_contact_oil_temperature_c: to_celsius(h.oil_temperatures.outer_contact),
                    sources: h.sources,
                    heat_to_oil_flow_w: h.network.to_oil_flow_w,
                    heat_to_shaft_w: h.network.to_shaft_w,
                    heat_to_housing_w: h.network.to_housing_w,
                    balance_residual_w: h.network.balance_residual,
                    conductances: h.network.conductances,
                    clearance_from_temperatures: h.operating_clearance.is_some(),
                }
            }),
        });
        if let (Some(o), Some(f)) = (
            solution.heat_balance.and_then(|h| h.operating_clearance),
            case.quasi_dynamic().and_then(|p| p.thermal_clearance()),
        ) {
            report.clearance.at_computed_temperatures(&o, &f.nominal);
        }
        if solution.status.converged()
            && (solution.cage_slip.abs() > HIGH_CAGE_SLIP
                || solution.skidding.abs() > HIGH_CAGE_SLIP)
        {
            report.diagnostics.push(format!(
                "the kinematics converged on a high-slip state: cage slip {:+.1} % against the balls' own rolling, skidding {:+.1} % (ω_c/ω_i = {:.4} against {:.4} in race control); every balance holds, but such a state is a branch of the {} model rather than a likely operating state: compare kinematics = \"equilibrium\" (docs/model.md §8.4)",
                100.0 * solution.cage_slip,
                100.0 * solution.skidding,
                ratio(solution.cage_speed),
                ratio(solution.pure_rolling_cage_speed),
                solution.hypothesis
            ));
        }
        if let Some(sliding) = &solution.sliding_state {
            report.diagnostics.push(format!(
                "the cage chatters across a jump of its torque (a Filippov sliding state, docs/model.md §8.4): the balls spend {:.1} % of the time in another state (cage torque {:+.3e} N m against {:+.3e} N m of the state reported, bearing power {:.1} W against {:.1} W); the balls reported are the state of the larger share, the totals are time means (kinematics.sliding_state)",
                100.0 * sliding.other_share,
                sliding.other_torque,
                sliding.torque,
                sliding.other_power_w,
                sliding.power_w
            ));
        }
        report
    }
}

/// |cage slip| or |skidding| above which a converged state is flagged (a diagnostic note):
/// 20 %, beyond the slip measured on lubricated ball bearings even at light load and high
/// speed (a few per cent on the NASA rigs, TP-1732 and TP-2275; up to ~10 % in Harris'
/// high-speed skidding tests).
pub const HIGH_CAGE_SLIP: f64 = 0.2;

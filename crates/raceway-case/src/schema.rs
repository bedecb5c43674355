//! The case-file schema: what a TOML case may contain. Units are in the key names; unknown
//! keys are errors (`deny_unknown_fields`).

use serde::Deserialize;

/// A whole case file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// Case name (shown in reports).
    pub name: Option<String>,
    /// Free text.
    pub description: Option<String>,
    /// Bearing geometry.
    pub geometry: GeometrySection,
    /// Materials.
    pub material: MaterialSection,
    /// Ring speeds.
    #[serde(default)]
    pub operating: OperatingSection,
    /// External loads on the inner ring.
    #[serde(default)]
    pub loads: LoadsSection,
    /// Imposed inner-ring displacements (instead of loads).
    #[serde(default)]
    pub displacements: DisplacementsSection,
    /// Model switches.
    #[serde(default)]
    pub model: ModelSection,
    /// Solver settings.
    #[serde(default)]
    pub solver: SolverSection,
    /// Lubricant and its supply (optional: without it no film is computed).
    pub lubricant: Option<LubricantSection>,
    /// Surface roughness (needed with a lubricant).
    pub surface: Option<SurfaceSection>,
    /// The cage (needed by the quasi-dynamic analysis).
    pub cage: Option<CageSection>,
    /// A parametric study of this case (`raceway sweep`).
    pub sweep: Option<SweepSection>,
    /// Boundary dimensions and catalogue ratings (docs/model.md §13).
    pub bearing: Option<BearingSection>,
    /// Rating options (reliability, contamination, viscosity).
    pub rating: Option<RatingSection>,
    /// Shaft and housing fits.
    pub fits: Option<FitsSection>,
    /// Temperatures of the rings, shaft, housing and balls.
    pub temperatures: Option<TemperaturesSection>,
    /// A duty cycle: operating points with their time fractions.
    #[serde(default)]
    pub duty: Vec<DutyEntry>,
    /// The steady heat balance of the quasi-dynamic analysis (docs/model.md §14).
    pub thermal: Option<ThermalSection>,
}

/// `[thermal]`: the steady heat balance solved with the quasi-dynamic kinematics (the ring
/// dimensions come from `[bearing]`). Defaults: AISI 52100 rings and balls, adiabatic seats,
/// surface coefficients from the convection correlations.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThermalSection {
    /// Thermal conductivity of the rings [W/(m K)].
    #[serde(default = "default_steel_conductivity")]
    pub ring_conductivity_w_mk: f64,
    /// Thermal conductivity of the balls [W/(m K)].
    #[serde(default = "default_steel_conductivity")]
    pub ball_conductivity_w_mk: f64,
    /// Specific heat of the rings [J/(kg K)].
    #[serde(default = "default_steel_specific_heat")]
    pub ring_specific_heat_j_kgk: f64,
    /// Specific heat of the balls [J/(kg K)].
    #[serde(default = "default_steel_specific_heat")]
    pub ball_specific_heat_j_kgk: f64,
    /// Temperature of the inner ring's seat on the shaft [°C]; absent: adiabatic.
    pub shaft_temperature_c: Option<f64>,
    /// Temperature of the outer ring's seat in the housing [°C]; absent: adiabatic.
    pub housing_temperature_c: Option<f64>,
    /// Contact conductance of the shaft fit [W/(m² K)].
    #[serde(default = "default_fit_conductance")]
    pub shaft_fit_conductance_w_m2k: f64,
    /// Contact conductance of the housing fit [W/(m² K)].
    #[serde(default = "default_fit_conductance")]
    pub housing_fit_conductance_w_m2k: f64,
    /// The fluid of the convection correlations: "oil" (wetted surfaces) or "mixture" (the
    /// cavity's air–oil mixture).
    #[serde(default)]
    pub surface_medium: raceway::heat_balance::SurfaceMedium,
    /// One heat-transfer coefficient for every wetted surface [W/(m² K)] instead of the
    /// correlations.
    pub surface_heat_transfer_w_m2k: Option<f64>,
    /// Recompute the operating clearance (docs/model.md §13.7) from the computed ring, ball,
    /// shaft and housing temperatures at every pass (their values in `[temperatures]` are then
    /// replaced; fits and expansions are kept).
    #[serde(default = "default_true")]
    pub clearance_from_temperatures: bool,
    /// Largest change of a node temperature that ends the coupled solve \[K\].
    #[serde(default = "default_thermal_tolerance")]
    pub tolerance_k: f64,
    /// Passes of the coupled solve.
    #[serde(default = "default_thermal_passes")]
    pub max_passes: i64,
}

fn default_true() -> bool {
    true
}

fn default_steel_conductivity() -> f64 {
    raceway::heat_balance::HeatBalanceSpec::with_dimensions(1.0, 2.0, 1.0).ring_conductivity
}

fn default_steel_specific_heat() -> f64 {
    raceway::heat_balance::HeatBalanceSpec::with_dimensions(1.0, 2.0, 1.0).ring_specific_heat
}

/// A contact conductance of an interference fit, 5 000 W/(m² K): the middle of the
/// 10³–10⁴ W/(m² K) of steel-on-steel fits (Harris & Kotzalas 2007, vol. 1 ch. 15).
fn default_fit_conductance() -> f64 {
    5000.0
}

fn default_thermal_tolerance() -> f64 {
    raceway::heat_balance::HeatBalanceSpec::with_dimensions(1.0, 2.0, 1.0).tolerance
}

fn default_thermal_passes() -> i64 {
    raceway::heat_balance::HeatBalanceSpec::with_dimensions(1.0, 2.0, 1.0).max_iterations as i64
}

/// `[sweep]`: the axes of a parametric study.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSection {
    /// Axes `key=from:to:n`, first axis fastest.
    pub vary: Vec<String>,
}

/// `[cage]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CageSection {
    /// "inner-ring" | "outer-ring" | "ball".
    #[serde(default)]
    pub guidance: raceway::cage::CageGuidance,
    /// Diameter of the ring land that guides the cage D_r \[mm\].
    pub land_diameter_mm: Option<f64>,
    /// Diametral land clearance D_cage − D_r \[µm\].
    pub land_clearance_um: Option<f64>,
    /// Land (journal) width L_c \[mm\].
    pub land_width_mm: Option<f64>,
    /// Diametral pocket clearance \[mm\].
    pub pocket_clearance_mm: f64,
    /// Ball–pocket friction μ_RC.
    pub pocket_friction: f64,
    /// Cage mass \[kg\].
    pub mass_kg: f64,
    /// "ocvirk" | "paper".
    #[serde(default)]
    pub journal: raceway::cage::JournalModel,
}

/// `[lubricant]`: a shipped oil by `name`, a lubricant file by `file`, or an inline oil by
/// `model = "barus"` with its viscosity and pressure–viscosity coefficient.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LubricantSection {
    /// A shipped lubricant ("mobil-jet-ii", "5p4e").
    pub name: Option<String>,
    /// Path of a lubricant file (relative to the case file).
    pub file: Option<String>,
    /// Inline oil: "barus".
    pub model: Option<String>,
    /// Inline: η₀ at the inlet temperature [Pa·s].
    pub viscosity_pa_s: Option<f64>,
    /// Inline: α [1/GPa].
    pub pressure_viscosity_per_gpa: Option<f64>,
    /// Inline: temperature–viscosity coefficient β of η₀ exp(−β(T − T_in)) [1/K] (default 0).
    pub temperature_viscosity_per_k: Option<f64>,
    /// Inline: density [kg/m³].
    pub density_kg_m3: Option<f64>,
    /// Inline: thermal conductivity [W/(m K)].
    pub thermal_conductivity_w_mk: Option<f64>,
    /// Inline: specific heat [J/(kg K)].
    pub specific_heat_j_kgk: Option<f64>,
    /// Inline: Eyring stress τ₀ \[MPa\].
    pub eyring_stress_mpa: Option<f64>,
    /// Inline: limiting shear stress at zero pressure τ_L0 \[MPa\].
    pub limiting_shear_stress_mpa: Option<f64>,
    /// Inline: pressure coefficient of the limiting shear stress Λ_L.
    pub limiting_shear_coefficient: Option<f64>,
    /// Inline: boundary friction coefficient μ_a.
    pub boundary_friction: Option<f64>,
    /// Oil inlet temperature [°C].
    pub inlet_temperature_c: f64,
    /// Oil flow through the bearing [l/h] (air–oil drag).
    #[serde(default)]
    pub oil_flow_l_per_h: f64,
}

/// `[surface]`: RMS roughnesses.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceSection {
    /// Ball RMS roughness \[µm\].
    pub ball_roughness_um: f64,
    /// Raceway RMS roughness \[µm\].
    pub raceway_roughness_um: f64,
}

/// `[geometry]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometrySection {
    /// Number of balls Z.
    pub ball_count: i64,
    /// Ball diameter D.
    pub ball_diameter_mm: f64,
    /// Pitch diameter d_m.
    pub pitch_diameter_mm: f64,
    /// Total radial play P_d (negative: interference); or `clearance_group`, or (single-arc
    /// rings) derived from `nominal_contact_angle_deg`.
    pub radial_clearance_um: Option<f64>,
    /// ISO 5753-1 clearance group of a deep-groove bearing ("C2", "CN", "C3", "C4", "C5").
    pub clearance_group: Option<String>,
    /// Nominal contact angle α of the ratings; with `gothic_arch`, the shim angles follow from
    /// it; for single-arc rings without a clearance, the clearance follows from it.
    pub nominal_contact_angle_deg: Option<f64>,
    /// Split rings whose shim angles are derived from `nominal_contact_angle_deg`:
    /// "both" | "inner" | "outer".
    pub gothic_arch: Option<raceway::geometry::SplitRings>,
    /// f_i = r_i/D.
    pub inner_groove_curvature: f64,
    /// f_e = r_e/D.
    pub outer_groove_curvature: f64,
    /// Inner shim angle (absent or 0: single arc).
    #[serde(default)]
    pub inner_shim_angle_deg: f64,
    /// Outer shim angle.
    #[serde(default)]
    pub outer_shim_angle_deg: f64,
    /// Inner ring land (shoulder) diameter, both sides.
    pub inner_land_diameter_mm: Option<f64>,
    /// Outer ring land diameter, both sides.
    pub outer_land_diameter_mm: Option<f64>,
    /// Inner ring land diameter on its −x side (overrides the both-sides value there).
    pub inner_land_diameter_minus_x_mm: Option<f64>,
    /// Inner ring land diameter on its +x side.
    pub inner_land_diameter_plus_x_mm: Option<f64>,
    /// Outer ring land diameter on its −x side.
    pub outer_land_diameter_minus_x_mm: Option<f64>,
    /// Outer ring land diameter on its +x side.
    pub outer_land_diameter_plus_x_mm: Option<f64>,
    /// Azimuth of ball 0.
    #[serde(default)]
    pub azimuth_offset_deg: f64,
}

/// Elastic and mass properties of one material.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialProperties {
    /// Young's modulus.
    pub youngs_modulus_gpa: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// Density.
    pub density_kg_m3: f64,
}

/// `[material]`: one material for balls and rings, or `[material.ball]` and
/// `[material.rings]` (either may override the shared one).
#[derive(Clone, Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct MaterialSection {
    /// Shared Young's modulus.
    pub youngs_modulus_gpa: Option<f64>,
    /// Shared Poisson's ratio.
    pub poisson_ratio: Option<f64>,
    /// Shared density.
    pub density_kg_m3: Option<f64>,
    /// Ball material.
    pub ball: Option<MaterialProperties>,
    /// Ring material.
    pub rings: Option<MaterialProperties>,
}

/// `[operating]`.
#[derive(Clone, Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct OperatingSection {
    /// Inner ring speed.
    #[serde(default)]
    pub inner_speed_rpm: f64,
    /// Outer ring speed.
    #[serde(default)]
    pub outer_speed_rpm: f64,
}

/// `[loads]`: on the inner ring; absent keys are 0 unless the DOF is imposed.
#[derive(Clone, Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct LoadsSection {
    /// F_x.
    pub axial_n: Option<f64>,
    /// F_y.
    pub radial_y_n: Option<f64>,
    /// F_z.
    pub radial_z_n: Option<f64>,
    /// M_y.
    pub moment_y_nm: Option<f64>,
    /// M_z.
    pub moment_z_nm: Option<f64>,
}

/// `[displacements]`: imposed DOFs.
#[derive(Clone, Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct DisplacementsSection {
    /// δx.
    pub axial_um: Option<f64>,
    /// δy.
    pub radial_y_um: Option<f64>,
    /// δz.
    pub radial_z_um: Option<f64>,
    /// γy.
    pub tilt_y_mrad: Option<f64>,
    /// γz.
    pub tilt_z_mrad: Option<f64>,
}

/// `[model]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSection {
    /// Centrifugal force on the balls.
    #[serde(default = "yes")]
    pub centrifugal: bool,
    /// Gyroscopic moment (race-control friction).
    #[serde(default = "yes")]
    pub gyroscopic: bool,
    /// "outer" | "inner".
    #[serde(default)]
    pub race_control: raceway::RaceControl,
    /// "exact" | "hamrock-brewe".
    #[serde(default)]
    pub hertz: raceway::HertzModel,
    /// Coulomb limit of the gyroscopic friction per contact.
    #[serde(default = "default_gyroscopic_friction_limit")]
    pub gyroscopic_friction_limit: f64,
    /// "gupta" | "murch-wilson" | "wilson-sheu" | "none".
    #[serde(default)]
    pub thermal_reduction: raceway::film::ThermalReduction,
    /// "quasi-static" | "quasi-dynamic".
    #[serde(default)]
    pub analysis: Analysis,
    /// "power-minimisation" | "equilibrium" | "race-control".
    #[serde(default)]
    pub kinematics: raceway::quasi_dynamic::KinematicHypothesis,
    /// "houpert" | "newtonian".
    #[serde(default)]
    pub traction: ShearLawChoice,
    /// "houpert" | "full-film".
    #[serde(default)]
    pub load_sharing: raceway::traction::LoadSharing,
    /// Heat the film by its own shear.
    #[serde(default)]
    pub shear_heating: bool,
    /// Parker's oil fraction: "percent" | "fraction".
    #[serde(default)]
    pub oil_fraction_unit: raceway::traction::drag::OilFractionUnit,
    /// Relative change of loads and cage speed that ends the coupling.
    #[serde(default = "default_coupling_tolerance")]
    pub coupling_tolerance: f64,
    /// The traction integral's rule, `"split-<n>x<m>"` (the defaults, converged: split 24 × 20
    /// under power minimisation, 12 × 10 otherwise) or `"tensor-<n>x<m>"` (for comparisons): n
    /// points across and m along the rolling direction (per piece of the split rule).
    #[serde(default)]
    pub traction_quadrature: Option<String>,
    /// "free" (the ring tilts under its loads: a bearing supporting the shaft alone) |
    /// "fixed" (the tilts are held at zero, or at `[displacements]`, by other bearings).
    #[serde(default)]
    pub tilt: Tilt,
}

/// Whether the inner ring tilts (`[model] tilt`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Tilt {
    /// The tilts are DOFs loaded by the moments (zero by default).
    #[default]
    Free,
    /// The tilts are imposed (zero unless `[displacements]` gives them).
    Fixed,
}

/// `[model] traction`: the lubricant's own shear law (Houpert's Eyring with limiting shear
/// stress, with the lubricant's parameters) or a Newtonian film in its place (for checks).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShearLawChoice {
    /// The lubricant's Houpert (1985) parameters.
    #[default]
    Houpert,
    /// τ = η γ̇.
    Newtonian,
}

impl std::fmt::Display for ShearLawChoice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Houpert => "Houpert (1985) Eyring shear with limiting shear stress",
            Self::Newtonian => "Newtonian shear",
        })
    }
}

/// Which analysis a case runs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Analysis {
    /// Loads, contacts and stiffness with race control (and films with a lubricant).
    #[default]
    QuasiStatic,
    /// Ball and cage kinematics from the tangential forces, coupled with the loads.
    QuasiDynamic,
}

fn default_coupling_tolerance() -> f64 {
    raceway::quasi_dynamic::QuasiDynamicOptions::default().coupling_tolerance
}

fn default_gyroscopic_friction_limit() -> f64 {
    raceway::ModelOptions::default().gyroscopic_friction_limit
}

impl Default for ModelSection {
    fn default() -> Self {
        Self {
            centrifugal: true,
            gyroscopic: true,
            race_control: raceway::RaceControl::default(),
            hertz: raceway::HertzModel::default(),
            gyroscopic_friction_limit: default_gyroscopic_friction_limit(),
            thermal_reduction: raceway::film::ThermalReduction::default(),
            analysis: Analysis::default(),
            kinematics: raceway::quasi_dynamic::KinematicHypothesis::default(),
            traction: ShearLawChoice::default(),
            load_sharing: raceway::traction::LoadSharing::default(),
            shear_heating: false,
            oil_fraction_unit: raceway::traction::drag::OilFractionUnit::default(),
            coupling_tolerance: default_coupling_tolerance(),
            traction_quadrature: None,
            tilt: Tilt::default(),
        }
    }
}

fn yes() -> bool {
    true
}

/// `[solver]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSection {
    /// Relative force tolerance.
    #[serde(default = "default_tolerance")]
    pub tolerance: f64,
    /// Newton iterations per attempt.
    #[serde(default = "default_iterations")]
    pub max_iterations: i64,
    /// Continuation steps if Newton fails from the geometric start.
    #[serde(default = "default_load_steps")]
    pub load_steps: i64,
}

impl Default for SolverSection {
    fn default() -> Self {
        Self {
            tolerance: default_tolerance(),
            max_iterations: default_iterations(),
            load_steps: default_load_steps(),
        }
    }
}

fn default_tolerance() -> f64 {
    raceway::SolverOptions::default().tolerance
}

fn default_iterations() -> i64 {
    raceway::SolverOptions::default().max_iterations as i64
}

fn default_load_steps() -> i64 {
    raceway::SolverOptions::default().load_steps as i64
}

// --- Ratings, operating clearance and duty cycles (docs/model.md §13) ---

/// `[bearing]`: boundary dimensions and catalogue ratings.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingSection {
    /// Bore d.
    pub bore_mm: Option<f64>,
    /// Outside diameter D_o.
    pub outside_diameter_mm: Option<f64>,
    /// Width B.
    pub width_mm: Option<f64>,
    /// C given instead of computed (a catalogue value).
    pub dynamic_load_rating_n: Option<f64>,
    /// C₀ given instead of computed.
    pub static_load_rating_n: Option<f64>,
}

/// `[rating]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RatingSection {
    /// Reliability of the modified lives [%] (90: L10m).
    #[serde(default = "default_reliability")]
    pub reliability_percent: f64,
    /// e_C: a number in [0, 1] or an ISO 281 Table 13 level ("extreme", "high", "normal",
    /// "slight", "typical", "severe", "very-severe").
    #[serde(default)]
    pub contamination: Contamination,
    /// Operating kinematic viscosity ν [mm²/s] (default: the lubricant at its inlet temperature).
    pub viscosity_mm2_s: Option<f64>,
    /// "iso-76" | "contact-stress".
    #[serde(default)]
    pub static_rating: raceway::rating::StaticRatingMethod,
    /// "simplified" | "contact-stress".
    #[serde(default)]
    pub fatigue_limit: raceway::rating::FatigueLimitMethod,
}

impl Default for RatingSection {
    fn default() -> Self {
        Self {
            reliability_percent: default_reliability(),
            contamination: Contamination::default(),
            viscosity_mm2_s: None,
            static_rating: raceway::rating::StaticRatingMethod::default(),
            fatigue_limit: raceway::rating::FatigueLimitMethod::default(),
        }
    }
}

fn default_reliability() -> f64 {
    90.0
}

/// `[rating] contamination`: a factor or a named level.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum Contamination {
    /// e_C itself.
    Factor(f64),
    /// An ISO 281 Table 13 level.
    Level(String),
}

impl Default for Contamination {
    fn default() -> Self {
        Self::Factor(1.0)
    }
}

/// `[fits]`: diametral interferences (negative: loose) and the mating parts.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitsSection {
    /// Inner ring on the shaft \[µm\].
    #[serde(default)]
    pub shaft_interference_um: f64,
    /// Outer ring in the housing \[µm\].
    #[serde(default)]
    pub housing_interference_um: f64,
    /// Bore of a hollow shaft (0: solid).
    #[serde(default)]
    pub shaft_bore_mm: f64,
    /// Outside diameter of the housing (absent: an infinite housing).
    pub housing_outside_diameter_mm: Option<f64>,
    /// Shaft material (default: the rings').
    pub shaft_youngs_modulus_gpa: Option<f64>,
    /// Shaft Poisson's ratio.
    pub shaft_poisson_ratio: Option<f64>,
    /// Shaft density.
    pub shaft_density_kg_m3: Option<f64>,
    /// Housing material (default: the rings').
    pub housing_youngs_modulus_gpa: Option<f64>,
    /// Housing Poisson's ratio.
    pub housing_poisson_ratio: Option<f64>,
    /// Housing density.
    pub housing_density_kg_m3: Option<f64>,
}

/// `[temperatures]` (default 20 °C) and the expansion coefficients.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TemperaturesSection {
    /// Inner ring.
    #[serde(default = "twenty")]
    pub inner_ring_c: f64,
    /// Outer ring.
    #[serde(default = "twenty")]
    pub outer_ring_c: f64,
    /// Shaft.
    #[serde(default = "twenty")]
    pub shaft_c: f64,
    /// Housing.
    #[serde(default = "twenty")]
    pub housing_c: f64,
    /// Balls (default: the mean of the rings').
    pub ball_c: Option<f64>,
    /// Rings' expansion coefficient [1/K] (default 11.5e-6, bearing steel).
    pub ring_expansion_per_k: Option<f64>,
    /// Balls' (default: the rings').
    pub ball_expansion_per_k: Option<f64>,
    /// Shaft's (default: the rings').
    pub shaft_expansion_per_k: Option<f64>,
    /// Housing's (default: the rings').
    pub housing_expansion_per_k: Option<f64>,
}

fn twenty() -> f64 {
    20.0
}

/// One `[[duty]]` entry: its time fraction and the keys of `[loads]`, `[operating]`,
/// `[temperatures]` and the lubricant's inlet temperature it sets (the others stay the case's).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DutyEntry {
    /// Share of the operating time, (0, 1]; the shares sum to 1.
    pub time_fraction: f64,
    /// `loads.axial_n`.
    pub axial_n: Option<f64>,
    /// `loads.radial_y_n`.
    pub radial_y_n: Option<f64>,
    /// `loads.radial_z_n`.
    pub radial_z_n: Option<f64>,
    /// `loads.moment_y_nm`.
    pub moment_y_nm: Option<f64>,
    /// `loads.moment_z_nm`.
    pub moment_z_nm: Option<f64>,
    /// `operating.inner_speed_rpm`.
    pub inner_speed_rpm: Option<f64>,
    /// `operating.outer_speed_rpm`.
    pub outer_speed_rpm: Option<f64>,
    /// `temperatures.inner_ring_c`.
    pub inner_ring_c: Option<f64>,
    /// `temperatures.outer_ring_c`.
    pub outer_ring_c: Option<f64>,
    /// `temperatures.shaft_c`.
    pub shaft_c: Option<f64>,
    /// `temperatures.housing_c`.
    pub housing_c: Option<f64>,
    /// `temperatures.ball_c`.
    pub ball_c: Option<f64>,
    /// `lubricant.inlet_temperature_c`.
    pub inlet_temperature_c: Option<f64>,
    /// `rating.viscosity_mm2_s`.
    pub viscosity_mm2_s: Option<f64>,
}

impl DutyEntry {
    /// The (table, key, value) the entry sets.
    pub fn settings(&self) -> Vec<(&'static str, &'static str, f64)> {
        [
            ("loads", "axial_n", self.axial_n),
            ("loads", "radial_y_n", self.radial_y_n),
            ("loads", "radial_z_n", self.radial_z_n),
            ("loads", "moment_y_nm", self.moment_y_nm),
            ("loads", "moment_z_nm", self.moment_z_nm),
            ("operating", "inner_speed_rpm", self.inner_speed_rpm),
            ("operating", "outer_speed_rpm", self.outer_speed_rpm),
            ("temperatures", "inner_ring_c", self.inner_ring_c),
            ("temperatures", "outer_ring_c", self.outer_ring_c),
            ("temperatures", "shaft_c", self.shaft_c),
            ("temperatures", "housing_c", self.housing_c),
            ("temperatures", "ball_c", self.ball_c),
            ("lubricant", "inlet_temperature_c", self.inlet_temperature_c),
            ("rating", "viscosity_mm2_s", self.viscosity_mm2_s),
        ]
        .into_iter()
        .filter_map(|(t, k, v)| v.map(|v| (t, k, v)))
        .collect()
    }
}

//! From the parsed case file to validated library objects: every value converted to SI once
//! and validated by the library, every library error restated with the case key, its line and
//! its allowed range in the key's unit.

use crate::CaseError;
use crate::error;
use crate::lubricants::{self, InlineDefaults, LubricantFile};
use crate::schema::{
    self, CaseFile, LubricantSection, MaterialProperties, MaterialSection, SurfaceSection,
};
use crate::units::{self, ParamSource, celsius, gpa, l_per_h, mm, mpa, mrad, per_gpa, rpm, um};
use raceway::cage::{Cage, CageGuidance, ShortJournal};
use raceway::film::Lubrication;
use raceway::heat_balance::{HeatBalance, HeatBalanceSpec, Seat, SurfaceConvection};
use raceway::lubricant::{
    Barus, Density, Houpert, Lubricant, Newtonian, ShearModel, ViscosityModel,
};
use raceway::quasi_dynamic::{
    KinematicHypothesis, QuasiDynamicOptions, QuasiDynamicProblem, TribologyOptions,
};
use raceway::traction::{MAX_POINTS, Quadrature};
use raceway::{
    Analysis, Bearing, DofControl, LoadCase, Material, ModelOptions, QuasiStaticProblem,
    SolverOptions, Speeds,
};
use std::path::Path;

/// The analysis and solver options of a parsed case file (`text` and `origin` locate errors;
/// lubricant files are read relative to `directory`).
pub(crate) fn build(
    file: &CaseFile,
    text: &str,
    origin: &str,
    directory: Option<&Path>,
    notes: &mut Vec<String>,
) -> Result<(Analysis, SolverOptions), CaseError> {
    let context = Context { text, origin };
    let mut problem = build_problem(file, &context)?;
    if let Some(lubrication) = build_lubrication(file, &context, directory)? {
        problem = problem.with_lubrication(lubrication);
    }
    let solver = build_solver(file, &context)?;
    let analysis = match file.model.analysis {
        schema::Analysis::QuasiStatic => {
            if file.cage.is_some() {
                // Switching the analysis is one key: the cage is kept for the quasi-dynamic
                // analysis, and said to be unused.
                notes.push(
                    "[cage] is not used by the quasi-static analysis (kept for analysis = \"quasi-dynamic\")"
                        .into(),
                );
            }
            if file.thermal.is_some() {
                notes.push(
                    "[thermal] is not used by the quasi-static analysis (the heat balance needs the \
                     quasi-dynamic losses)"
                        .into(),
                );
            }
            Analysis::QuasiStatic(problem)
        }
        schema::Analysis::QuasiDynamic => {
            Analysis::QuasiDynamic(build_quasi_dynamic(file, &context, &problem)?)
        }
    };
    Ok((analysis, solver))
}

/// Text and origin of the file being validated, for error locations.
pub(crate) struct Context<'a> {
    pub(crate) text: &'a str,
    pub(crate) origin: &'a str,
}

impl Context<'_> {
    pub(crate) fn invalid(&self, key: &str, message: String) -> CaseError {
        self.invalid_with(key, message, None)
    }

    /// [`Self::invalid`] with the allowed range typed.
    pub(crate) fn invalid_with(
        &self,
        key: &str,
        message: String,
        allowed: Option<String>,
    ) -> CaseError {
        CaseError::Invalid {
            origin: self.origin.to_string(),
            key: key.to_string(),
            location: error::locate(self.text, key),
            message,
            allowed,
        }
    }

    /// "`value` is out of range (allowed `allowed`)`: why`" at `key`, with the range typed.
    pub(crate) fn out_of_range(
        &self,
        key: &str,
        value: impl std::fmt::Display,
        allowed: String,
        why: &str,
    ) -> CaseError {
        let why = if why.is_empty() {
            String::new()
        } else {
            format!(": {why}")
        };
        let message = format!("{value} is out of range (allowed {allowed}){why}");
        self.invalid_with(key, message, Some(allowed))
    }

    /// Translates a library error into one that names the case-file key in its unit.
    pub(crate) fn library(&self, e: raceway::Error, material_table: &'static str) -> CaseError {
        let (name, message, range) = match &e {
            raceway::Error::InvalidParameter {
                name,
                value,
                allowed,
                reason,
            } => {
                let (message, range) =
                    out_of_range_in_unit(*name, *value, *allowed, reason, material_table);
                (*name, message, Some(range))
            }
            raceway::Error::Inconsistent { name, reason } => (*name, reason.clone(), None),
            other => return self.invalid("case", other.to_string()),
        };
        match units::source_of(name, material_table) {
            ParamSource::Case(k) => self.invalid_with(k.key, message, range),
            ParamSource::LubricantFile(k) => {
                self.invalid_with("lubricant", format!("{}: {message}", k.key), range)
            }
            ParamSource::TractionCurve | ParamSource::Internal => {
                self.invalid("case", e.to_string())
            }
        }
    }
}

/// "x is out of range (allowed [a, b] unit): why" in the unit of the parameter's key.
pub(crate) fn out_of_range(
    name: raceway::Param,
    value: f64,
    allowed: raceway::Allowed,
    reason: &str,
    material_table: &'static str,
) -> String {
    out_of_range_in_unit(name, value, allowed, reason, material_table).0
}

/// [`out_of_range`] and the allowed range alone ("[a, b] unit").
pub(crate) fn out_of_range_in_unit(
    name: raceway::Param,
    value: f64,
    allowed: raceway::Allowed,
    reason: &str,
    material_table: &'static str,
) -> (String, String) {
    let unit = match units::source_of(name, material_table) {
        ParamSource::Case(k) | ParamSource::LubricantFile(k) => k.unit,
        ParamSource::TractionCurve | ParamSource::Internal => units::Unit::One,
    };
    let shown = unit.of_si(value);
    let range = allowed.scaled(unit.from_si()).shifted(unit.offset());
    let label = if unit.label().is_empty() {
        String::new()
    } else {
        format!(" {}", unit.label())
    };
    let why = if reason.is_empty() {
        String::new()
    } else {
        format!(": {reason}")
    };
    let range = range.display_apart_from(shown);
    (
        format!(
            "{} is out of range (allowed {range}{label}){why}",
            Shown(shown)
        ),
        format!("{range}{label}"),
    )
}

/// Formats a value as written in a case file (NaN and infinities as TOML spells them).
struct Shown(f64);

impl std::fmt::Display for Shown {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.0 {
            x if x.is_nan() => f.write_str("nan"),
            x if x.is_infinite() => f.write_str(if x > 0.0 { "inf" } else { "-inf" }),
            x => write!(f, "{}", (x * 1e9).round() / 1e9),
        }
    }
}

pub(crate) fn build_materials(
    m: &MaterialSection,
    c: &Context,
) -> Result<(Material, Material), CaseError> {
    let shared = match (m.youngs_modulus_gpa, m.poisson_ratio, m.density_kg_m3) {
        (Some(e), Some(nu), Some(rho)) => Some(MaterialProperties {
            youngs_modulus_gpa: e,
            poisson_ratio: nu,
            density_kg_m3: rho,
        }),
        (None, None, None) => None,
        _ => {
            return Err(c.invalid(
                "material",
                "give all three of youngs_modulus_gpa, poisson_ratio and density_kg_m3 (or \
                 [material.ball] and [material.rings])"
                    .into(),
            ));
        }
    };
    let make = |props: Option<MaterialProperties>, table: &'static str| {
        let p = props.or(shared).ok_or_else(|| {
            c.invalid(
                table,
                format!(
                    "no material for the {}: add [{table}] or a shared [material]",
                    &table[9..]
                ),
            )
        })?;
        Material::new(gpa(p.youngs_modulus_gpa), p.poisson_ratio, p.density_kg_m3)
            .map_err(|e| c.library(e, if props.is_some() { table } else { "material" }))
    };
    Ok((
        make(m.ball, "material.ball")?,
        make(m.rings, "material.rings")?,
    ))
}

/// The bearing with its unmounted clearance.
fn nominal_bearing(file: &CaseFile, ball_count: usize, c: &Context) -> Result<Bearing, CaseError> {
    let spec = crate::conditions::geometry_spec(file, ball_count, c)?;
    let (ball, rings) = build_materials(&file.material, c)?;
    Bearing::new(spec, ball, rings).map_err(|e| c.library(e, "material"))
}

fn build_problem(file: &CaseFile, c: &Context) -> Result<QuasiStaticProblem, CaseError> {
    let g = &file.geometry;
    let ball_count = usize::try_from(g.ball_count)
        .map_err(|_| c.out_of_range("geometry.ball_count", g.ball_count, ">= 3".into(), ""))?;
    // Clearance, shims and lands as given (docs/model.md §13.6); the operating clearance
    // replaces the unmounted one below (§13.7).
    let nominal = nominal_bearing(file, ball_count, c)?;
    let speeds = Speeds {
        inner: rpm(file.operating.inner_speed_rpm),
        outer: rpm(file.operating.outer_speed_rpm),
    };
    let bearing = crate::conditions::operating_bearing(file, c, nominal, &speeds)?;
    let l = &file.loads;
    let d = &file.displacements;
    let pairs = [
        (
            l.axial_n,
            d.axial_um.map(um),
            "loads.axial_n",
            "displacements.axial_um",
        ),
        (
            l.radial_y_n,
            d.radial_y_um.map(um),
            "loads.radial_y_n",
            "displacements.radial_y_um",
        ),
        (
            l.radial_z_n,
            d.radial_z_um.map(um),
            "loads.radial_z_n",
            "displacements.radial_z_um",
        ),
        (
            l.moment_y_nm,
            d.tilt_y_mrad.map(mrad),
            "loads.moment_y_nm",
            "displacements.tilt_y_mrad",
        ),
        (
            l.moment_z_nm,
            d.tilt_z_mrad.map(mrad),
            "loads.moment_z_nm",
            "displacements.tilt_z_mrad",
        ),
    ];
    let fixed_tilt = file.model.tilt == schema::Tilt::Fixed;
    let mut dofs = [DofControl::Load(0.0); 5];
    for (i, (load, imposed, load_key, imposed_key)) in pairs.into_iter().enumerate() {
        // A fixed tilt is an imposed zero tilt unless the file imposes another.
        let imposed = if fixed_tilt && i >= 3 {
            if load.is_some() {
                return Err(c.invalid(
                    load_key,
                    "[model] tilt = \"fixed\" holds the tilts: the moment is a reaction, not a load (remove it or set tilt = \"free\")".into(),
                ));
            }
            imposed.or(Some(0.0))
        } else {
            imposed
        };
        dofs[i] = match (load, imposed) {
            (Some(_), Some(_)) => {
                return Err(c.invalid(
                    imposed_key,
                    format!(
                        "this DOF is also loaded by {load_key}: a DOF is either loaded or imposed"
                    ),
                ));
            }
            (_, Some(x)) => DofControl::Displacement(x),
            (f, None) => DofControl::Load(f.unwrap_or(0.0)),
        };
    }
    let options = ModelOptions {
        centrifugal: file.model.centrifugal,
        gyroscopic: file.model.gyroscopic,
        race_control: file.model.race_control,
        hertz: file.model.hertz,
        gyroscopic_friction_limit: file.model.gyroscopic_friction_limit,
    };
    QuasiStaticProblem::new(bearing, speeds, LoadCase { dofs }, options)
        .map_err(|e| c.library(e, "material"))
}

fn build_solver(file: &CaseFile, c: &Context) -> Result<SolverOptions, CaseError> {
    let s = &file.solver;
    let count = |x: i64, key: &str| {
        usize::try_from(x).map_err(|_| c.out_of_range(key, x, ">= 0".into(), ""))
    };
    let iterations = count(s.max_iterations, "solver.max_iterations")?;
    let steps = count(s.load_steps, "solver.load_steps")?;
    SolverOptions::new(s.tolerance, iterations, steps).map_err(|e| c.library(e, "material"))
}

/// `[lubricant]` and `[surface]` → the library's lubrication (None when there is no
/// `[lubricant]`).
fn build_lubrication(
    file: &CaseFile,
    c: &Context,
    directory: Option<&Path>,
) -> Result<Option<Lubrication>, CaseError> {
    let (section, surface) = match (&file.lubricant, &file.surface) {
        (None, None) => return Ok(None),
        (None, Some(_)) => {
            return Err(c.invalid(
                "surface",
                "a [surface] without a [lubricant] has no use: add [lubricant] or remove [surface]"
                    .into(),
            ));
        }
        (Some(_), None) => {
            return Err(c.invalid(
                "lubricant",
                "a lubricated case needs [surface] ball_roughness_um and raceway_roughness_um"
                    .into(),
            ));
        }
        (Some(l), Some(s)) => (l, *s),
    };
    let inlet = celsius(section.inlet_temperature_c);
    let lubricant = match (&section.name, &section.file, &section.model) {
        (Some(name), None, None) => {
            reject_inline_keys(section, c, "lubricant.name")?;
            let data = lubricants::shipped(name).ok_or_else(|| {
                let known: Vec<&str> = lubricants::SHIPPED.iter().map(|(n, _)| *n).collect();
                c.invalid(
                    "lubricant.name",
                    format!(
                        "no shipped lubricant \"{name}\" (shipped: {})",
                        known.join(", ")
                    ),
                )
            })?;
            from_file(&data, c, "lubricant.name")?
        }
        (None, Some(path), None) => {
            reject_inline_keys(section, c, "lubricant.file")?;
            let path = directory.map_or_else(|| Path::new(path).to_path_buf(), |d| d.join(path));
            let data = lubricants::read_lubricant(&path)?;
            from_file(&data, c, "lubricant.file")?
        }
        (None, None, Some(model)) if model == "barus" => inline_barus(section, inlet, c)?,
        (None, None, Some(model)) => {
            return Err(c.invalid(
                "lubricant.model",
                format!("unknown inline model \"{model}\" (allowed: \"barus\"; other oils by name or file)"),
            ));
        }
        _ => {
            return Err(c.invalid(
                "lubricant",
                "give exactly one of name (a shipped oil), file (a lubricant file) or \
                 model = \"barus\" (an inline oil)"
                    .into(),
            ));
        }
    };
    // `[model] traction = "newtonian"` replaces the lubricant's own shear law.
    let lubricant = match file.model.traction {
        schema::ShearLawChoice::Houpert => lubricant,
        schema::ShearLawChoice::Newtonian => Lubricant {
            shear: ShearModel::Newtonian(Newtonian),
            ..lubricant
        },
    };
    build_supply(lubricant, section, &surface, file, c).map(Some)
}

fn build_supply(
    lubricant: Lubricant,
    section: &LubricantSection,
    surface: &SurfaceSection,
    file: &CaseFile,
    c: &Context,
) -> Result<Lubrication, CaseError> {
    Lubrication::new(
        lubricant,
        celsius(section.inlet_temperature_c),
        l_per_h(section.oil_flow_l_per_h),
        um(surface.ball_roughness_um),
        um(surface.raceway_roughness_um),
        file.model.thermal_reduction,
    )
    .map_err(|e| c.library(e, "material"))
}

fn from_file(data: &LubricantFile, c: &Context, key: &str) -> Result<Lubricant, CaseError> {
    data.lubricant().map_err(|e| {
        c.invalid(
            key,
            format!(
                "lubricant \"{}\" has an invalid parameter: {}",
                data.name,
                LubricantFile::explain(&e)
            ),
        )
    })
}

/// The keys that only an inline oil may have.
fn inline_keys(l: &LubricantSection) -> [(&'static str, Option<f64>); 10] {
    [
        ("viscosity_pa_s", l.viscosity_pa_s),
        ("pressure_viscosity_per_gpa", l.pressure_viscosity_per_gpa),
        ("temperature_viscosity_per_k", l.temperature_viscosity_per_k),
        ("density_kg_m3", l.density_kg_m3),
        ("thermal_conductivity_w_mk", l.thermal_conductivity_w_mk),
        ("specific_heat_j_kgk", l.specific_heat_j_kgk),
        ("eyring_stress_mpa", l.eyring_stress_mpa),
        ("limiting_shear_stress_mpa", l.limiting_shear_stress_mpa),
        ("limiting_shear_coefficient", l.limiting_shear_coefficient),
        ("boundary_friction", l.boundary_friction),
    ]
}

fn reject_inline_keys(l: &LubricantSection, c: &Context, by: &str) -> Result<(), CaseError> {
    match inline_keys(l).iter().find(|(_, v)| v.is_some()) {
        Some((key, _)) => Err(c.invalid(
            &format!("lubricant.{key}"),
            format!("only an inline oil (model = \"barus\") takes this key; the oil given by {by} has its own"),
        )),
        None => Ok(()),
    }
}

/// An inline Barus oil at the inlet temperature, with [`InlineDefaults`] for what is not given.
fn inline_barus(l: &LubricantSection, inlet: f64, c: &Context) -> Result<Lubricant, CaseError> {
    let lib = |e| c.library(e, "material");
    let required = |v: Option<f64>, key: &str| {
        v.ok_or_else(|| c.invalid(key, "required for an inline oil (model = \"barus\")".into()))
    };
    let viscosity = Barus::new(
        required(l.viscosity_pa_s, "lubricant.viscosity_pa_s")?,
        per_gpa(required(
            l.pressure_viscosity_per_gpa,
            "lubricant.pressure_viscosity_per_gpa",
        )?),
        l.temperature_viscosity_per_k.unwrap_or(0.0),
        inlet,
    )
    .map_err(lib)?;
    let density = Density::new(
        l.density_kg_m3.unwrap_or(InlineDefaults::DENSITY),
        inlet,
        0.0,
    )
    .map_err(lib)?;
    let shear = ShearModel::Houpert(
        Houpert::new(
            mpa(l.eyring_stress_mpa.unwrap_or(InlineDefaults::EYRING_MPA)),
            mpa(l
                .limiting_shear_stress_mpa
                .unwrap_or(InlineDefaults::LIMITING_MPA)),
            l.limiting_shear_coefficient
                .unwrap_or(InlineDefaults::LIMITING_COEFFICIENT),
        )
        .map_err(lib)?,
    );
    Lubricant::new(
        "inline barus",
        ViscosityModel::Barus(viscosity),
        density,
        l.thermal_conductivity_w_mk
            .unwrap_or(InlineDefaults::CONDUCTIVITY),
        l.specific_heat_j_kgk
            .unwrap_or(InlineDefaults::SPECIFIC_HEAT),
        shear,
        l.boundary_friction
            .unwrap_or(InlineDefaults::BOUNDARY_FRICTION),
    )
    .map_err(lib)
}

/// `[cage]` and the `[model]` switches of the quasi-dynamic analysis.
fn build_quasi_dynamic(
    file: &CaseFile,
    c: &Context,
    problem: &QuasiStaticProblem,
) -> Result<QuasiDynamicProblem, CaseError> {
    let Some(section) = &file.cage else {
        return Err(c.invalid(
            "cage",
            "the quasi-dynamic analysis needs a [cage] (guidance, land, pocket, mass)".into(),
        ));
    };
    if problem.lubrication().is_none() {
        return Err(c.invalid(
            "lubricant",
            "the quasi-dynamic analysis needs a [lubricant] and [surface]".into(),
        ));
    }
    let journal = match section.guidance {
        CageGuidance::Ball => None,
        guidance => {
            let need = |v: Option<f64>, key: &str| {
                v.ok_or_else(|| {
                    c.invalid(
                        key,
                        format!("required for a {guidance} cage (the land journal)"),
                    )
                })
            };
            let land = mm(need(section.land_diameter_mm, "cage.land_diameter_mm")?);
            let clearance = um(need(section.land_clearance_um, "cage.land_clearance_um")?);
            let width = mm(need(section.land_width_mm, "cage.land_width_mm")?);
            check_cage_land(problem.bearing(), guidance, land, clearance, c)?;
            // The cage bore rides on an inner land, its rim in an outer one.
            let cage_diameter = match guidance {
                CageGuidance::OuterRing => land - clearance,
                _ => land + clearance,
            };
            Some(
                ShortJournal::new(land, cage_diameter, width, section.journal)
                    .map_err(|e| c.library(e, "material"))?,
            )
        }
    };
    let cage = Cage::new(
        section.guidance,
        journal,
        mm(section.pocket_clearance_mm),
        section.pocket_friction,
        section.mass_kg,
        problem.bearing().ball_diameter(),
    )
    .map_err(|e| c.library(e, "material"))?;
    let m = &file.model;
    let quadrature = match &m.traction_quadrature {
        Some(text) => parse_quadrature(text)
            .map_err(|message| c.invalid("model.traction_quadrature", message))?,
        None => m.kinematics.converged_quadrature(),
    };
    let options = QuasiDynamicOptions {
        hypothesis: m.kinematics,
        tribology: TribologyOptions {
            load_sharing: m.load_sharing,
            shear_heating: m.shear_heating,
            pocket_friction: cage.pocket_friction,
            oil_fraction_unit: m.oil_fraction_unit,
            quadrature,
        },
        coupling_tolerance: m.coupling_tolerance,
        ..QuasiDynamicOptions::default()
    };
    let quasi_dynamic = QuasiDynamicProblem::new(problem.clone(), cage, options)
        .map_err(|e| c.library(e, "material"))?;
    let Some(t) = &file.thermal else {
        return Ok(quasi_dynamic);
    };
    let quasi_dynamic = quasi_dynamic
        .with_heat_balance(build_heat_balance(file, t, c)?)
        .map_err(|e| c.library(e, "material"))?;
    if !t.clearance_from_temperatures {
        return Ok(quasi_dynamic);
    }
    // The operating clearance follows the computed temperatures (docs/model.md §14.4).
    let nominal = nominal_bearing(file, problem.bearing().ball_count(), c)?;
    match crate::conditions::mounting(file, c, &nominal)? {
        Some(mounting) => quasi_dynamic
            .with_thermal_clearance(nominal, mounting)
            .map_err(|e| c.library(e, "material")),
        None => Ok(quasi_dynamic),
    }
}

/// `[thermal]` with the ring dimensions of `[bearing]`.
fn build_heat_balance(
    file: &CaseFile,
    t: &schema::ThermalSection,
    c: &Context,
) -> Result<HeatBalance, CaseError> {
    let b = file.bearing.as_ref();
    let need = |v: Option<f64>, key: &str| {
        v.ok_or_else(|| {
            c.invalid(
                key,
                "[thermal] needs the bearing's bore_mm, outside_diameter_mm and width_mm (the \
                 rings' conduction paths and cavity surfaces)"
                    .into(),
            )
        })
    };
    let bore = mm(need(b.and_then(|b| b.bore_mm), "bearing.bore_mm")?);
    let outside = mm(need(
        b.and_then(|b| b.outside_diameter_mm),
        "bearing.outside_diameter_mm",
    )?);
    let width = mm(need(b.and_then(|b| b.width_mm), "bearing.width_mm")?);
    let seat = |temperature: Option<f64>, conductance: f64| {
        temperature.map(|tc| Seat {
            temperature: celsius(tc),
            contact_conductance: conductance,
        })
    };
    HeatBalance::new(HeatBalanceSpec {
        bore,
        outside_diameter: outside,
        width,
        ring_conductivity: t.ring_conductivity_w_mk,
        ball_conductivity: t.ball_conductivity_w_mk,
        ring_specific_heat: t.ring_specific_heat_j_kgk,
        ball_specific_heat: t.ball_specific_heat_j_kgk,
        shaft: seat(t.shaft_temperature_c, t.shaft_fit_conductance_w_m2k),
        housing: seat(t.housing_temperature_c, t.housing_fit_conductance_w_m2k),
        convection: t.surface_heat_transfer_w_m2k.map_or(
            SurfaceConvection::Correlations,
            SurfaceConvection::Coefficient,
        ),
        medium: t.surface_medium,
        tolerance: t.tolerance_k,
        max_iterations: t.max_passes.max(0) as usize,
    })
    .map_err(|e| c.library(e, "material"))
}

/// The cage's guiding land and its clearance against the rings: the land diameter D_r lies
/// between the rings' lands (or, where a land is not given, the groove bottoms), on the guiding
/// ring's side of the pitch circle, the diametral clearance is positive (a negative one would
/// put the cage inside its land) and below 10 % of D_r, and the cage's own guiding surface,
/// D_r + clearance for a cage riding on an inner-ring land or D_r − clearance in an outer-ring
/// one, stays between the rings too.
fn check_cage_land(
    bearing: &Bearing,
    guidance: CageGuidance,
    land: f64,
    clearance: f64,
    c: &Context,
) -> Result<(), CaseError> {
    use raceway::geometry::Ring;
    let spec = bearing.spec();
    let bottom = |ring: Ring| {
        bearing
            .arcs()
            .iter()
            .filter(|a| a.ring == ring)
            .map(|a| {
                let e = a.centre_x.abs();
                let depth = (a.groove_radius * a.groove_radius - e * e).max(0.0).sqrt();
                2.0 * (a.centre_r + a.radial_sign() * depth)
            })
            .fold(f64::NAN, f64::max)
    };
    let inner = spec
        .inner_land_diameter
        .unwrap_or_else(|| bottom(Ring::Inner));
    let outer = spec
        .outer_land_diameter
        .unwrap_or_else(|| bottom(Ring::Outer));
    let pitch = spec.pitch_diameter;
    let (range, side) = match guidance {
        CageGuidance::OuterRing => (
            raceway::Allowed::closed(pitch, outer),
            "an outer-ring land lies between the pitch circle and the outer ring's land",
        ),
        _ => (
            raceway::Allowed::closed(inner, pitch),
            "an inner-ring land lies between the inner ring's land and the pitch circle",
        ),
    };
    let range_mm = range.scaled(1e3);
    if !range.contains(land) {
        return Err(c.out_of_range(
            "cage.land_diameter_mm",
            Shown(crate::units::to_mm(land)),
            format!("{range_mm} mm"),
            side,
        ));
    }
    let clearances = raceway::Allowed::open(0.0, 0.1 * land);
    if !clearances.contains(clearance) {
        return Err(c.out_of_range(
            "cage.land_clearance_um",
            Shown(crate::units::to_um(clearance)),
            format!("{} µm", clearances.scaled(1e6)),
            "the diametral clearance between the cage and its land must be positive and below \
             10 % of the land diameter",
        ));
    }
    let cage = match guidance {
        CageGuidance::OuterRing => land - clearance,
        _ => land + clearance,
    };
    if !(cage > inner && cage < outer) {
        let rings = format!("{} mm", raceway::Allowed::open(inner, outer).scaled(1e3));
        return Err(c.invalid_with(
            "cage.land_clearance_um",
            format!(
                "{} µm puts the cage's guiding surface at {} mm, outside the rings (allowed \
                 {rings})",
                Shown(crate::units::to_um(clearance)),
                Shown(crate::units::to_mm(cage)),
            ),
            Some(rings),
        ));
    }
    Ok(())
}

/// `[model] traction_quadrature`: "split-<n>x<m>" or "tensor-<n>x<m>", 2 ≤ n, m ≤ 600.
fn parse_quadrature(text: &str) -> Result<Quadrature, String> {
    let (minimising, other) = (
        KinematicHypothesis::PowerMinimisation.converged_quadrature(),
        KinematicHypothesis::Equilibrium.converged_quadrature(),
    );
    let allowed = format!(
        "\"{text}\" is not a quadrature: expected \"split-<n>x<m>\" or \"tensor-<n>x<m>\" with 2 ≤ n, m ≤ {MAX_POINTS} (the default is \"split-{}x{}\" under power minimisation, \"split-{}x{}\" otherwise)",
        minimising.transverse, minimising.rolling, other.transverse, other.rolling
    );
    let (scheme, points) = text.trim().split_once('-').ok_or_else(|| allowed.clone())?;
    let (n, m) = points
        .split_once(['x', '×'])
        .ok_or_else(|| allowed.clone())?;
    let count = |v: &str| {
        v.trim()
            .parse::<usize>()
            .ok()
            .filter(|k| (2..=MAX_POINTS).contains(k))
            .ok_or_else(|| allowed.clone())
    };
    let (n, m) = (count(n)?, count(m)?);
    match scheme {
        "split" => Ok(Quadrature::split(n, m)),
        "tensor" => Ok(Quadrature::tensor(n, m)),
        _ => Err(allowed),
    }
}

#[cfg(test)]
mod quadrature_key {
    use super::*;

    #[test]
    fn rules_are_read_and_bad_ones_named() {
        assert_eq!(
            parse_quadrature("split-12x10"),
            Ok(Quadrature::split(12, 10))
        );
        assert_eq!(
            parse_quadrature("tensor-96x96"),
            Ok(Quadrature::tensor(96, 96))
        );
        for bad in [
            "split",
            "split-1x8",
            "gauss-10x8",
            "split-10x601",
            "split-ax8",
        ] {
            let e = parse_quadrature(bad).expect_err(bad);
            assert!(e.contains("split-<n>x<m>") && e.contains(bad), "{e}");
        }
    }
}

//! The readable summary of a solution and the default speed sweep.

use raceway_case::Case;
use raceway_case::report::{BallReport, ContactReport, Report};
use std::fmt::Write;

/// The summary of one operating point.
pub fn render(case: &Case, r: &Report) -> String {
    let mut s = String::new();
    let b = &r.bearing;
    let analysis = if r.kinematics.is_some() || case.quasi_dynamic().is_some() {
        "quasi-dynamic"
    } else {
        "quasi-static"
    };
    let _ = writeln!(
        s,
        "Raceway {analysis} analysis: {}  ({})",
        r.name, case.origin
    );
    let g = &case.file.geometry;
    let _ = writeln!(
        s,
        "  bearing: Z = {}, D = {} mm, d_m = {} mm, P_d = {} µm, f_i/f_e = {}/{}, shims {}°/{}°, contacts {}",
        g.ball_count,
        g.ball_diameter_mm,
        g.pitch_diameter_mm,
        raceway_case::output::labels::number(r.clearance.nominal_um, 0.01),
        g.inner_groove_curvature,
        g.outer_groove_curvature,
        r.clearance
            .derived_inner_shim_angle_deg
            .map_or(g.inner_shim_angle_deg, |a| (a * 1e4).round() / 1e4),
        r.clearance
            .derived_outer_shim_angle_deg
            .map_or(g.outer_shim_angle_deg, |a| (a * 1e4).round() / 1e4),
        b.contact_layout
    );
    let _ = writeln!(
        s,
        "  free contact angle {:.2}°, speeds inner/outer {:.0}/{:.0} rpm",
        b.free_contact_angle_deg, b.inner_speed_rpm, b.outer_speed_rpm
    );
    let _ = writeln!(s, "  model: {}", b.model);
    // A quasi-static state that converged under kinematics that did not: the line is the
    // quasi-static solver's, the kinematics' failure follows below.
    let kinematics_failed = r.failed_kinematics().is_some();
    let status = if r.converged {
        "converged".to_string()
    } else if kinematics_failed {
        "quasi-static state converged".to_string()
    } else if r.termination == raceway::Termination::LoadNotCarried {
        "LOAD NOT CARRIED".to_string()
    } else {
        format!("NOT CONVERGED ({})", r.termination)
    };
    let _ = writeln!(
        s,
        "  solver: {status} in {} iterations, residual {:.2e} N (tolerance {:.2e} N){}",
        r.iterations,
        r.residual_n,
        r.tolerance_n,
        if kinematics_failed {
            format!(
                "; the kinematics did NOT converge ({}, below)",
                r.termination
            )
        } else {
            String::new()
        }
    );
    if !r.message.is_empty() {
        let _ = writeln!(s, "  {}", r.message);
    }
    let d = &r.ring_displacement;
    let _ = writeln!(
        s,
        "\nRing displacement: axial {:.3} µm, radial y {:.3} µm, z {:.3} µm, tilt y {:.4} mrad, z {:.4} mrad",
        d.axial_um, d.radial_y_um, d.radial_z_um, d.tilt_y_mrad, d.tilt_z_mrad
    );
    let f = &r.reaction;
    let _ = writeln!(
        s,
        "Loads on the inner ring: F_x {:.1} N, F_y {:.1} N, F_z {:.1} N, M_y {:.2} N m, M_z {:.2} N m{}",
        f.axial_n,
        f.radial_y_n,
        f.radial_z_n,
        f.moment_y_nm,
        f.moment_z_nm,
        if r.imposed.is_empty() {
            String::new()
        } else {
            format!("  (imposed: {})", r.imposed.join(", "))
        }
    );
    if !r.imposed.contains(&"tilt_y") && !r.imposed.contains(&"tilt_z") {
        let _ = writeln!(
            s,
            "  tilt free: the ring is supported by this bearing alone ([model] tilt = \"fixed\" or [displacements] hold it)"
        );
    }
    if r.cage_speed_rpm != 0.0 {
        let _ = writeln!(
            s,
            "Cage (race control, mean of balls): {:.1} rpm, ω_c/ω_i = {:.4}",
            r.cage_speed_rpm, r.cage_speed_ratio
        );
    }
    let _ = writeln!(s, "\nStiffness K = dF/dq  [N/µm, N/mrad; N m/µm, N m/mrad]");
    let names = ["x", "y", "z", "tilt_y", "tilt_z"];
    let _ = writeln!(
        s,
        "{:>10}{}",
        "",
        names.iter().map(|n| format!("{n:>13}")).collect::<String>()
    );
    for (i, row) in r.stiffness.matrix.iter().enumerate() {
        let cells: String = row
            .iter()
            .enumerate()
            .map(|(j, k)| format!("{:>13.5e}", k * if j < 3 { 1e-6 } else { 1e-3 }))
            .collect();
        let _ = writeln!(s, "{:>10}{cells}", names[i]);
    }
    let _ = writeln!(
        s,
        "\nBalls and contacts (Q load, α contact angle, δ deflection, a×b ellipse, p_max, truncation)"
    );
    let _ = writeln!(
        s,
        "{:>4} {:>7} {:>8} {:>8} {:>7} | {:>2} {:>9} {:>7} {:>8} {:>13} {:>8} {:>6}",
        "ball",
        "ψ [°]",
        "F_c [N]",
        "M_g[Nm]",
        "β [°]",
        "#",
        "Q [N]",
        "α [°]",
        "δ [µm]",
        "a×b [mm]",
        "p [MPa]",
        "trunc"
    );
    let rows: Vec<Vec<String>> = r.balls.iter().map(ball_rows).collect();
    write_collapsed(&mut s, &rows, &r.balls);
    render_films(&mut s, r);
    render_kinematics(&mut s, r);
    crate::summary_rating::render(&mut s, r);
    for note in &r.diagnostics {
        let _ = writeln!(s, "note: {note}");
    }
    without_negative_zeros(&s)
}

/// The text with every number printed as a negative zero ("-0.000", "-0.0", "-0.00e0": a value
/// that rounds to zero at its precision) written as zero: in a padded column the sign becomes a
/// space (the column keeps its width), in running text it is dropped.
fn without_negative_zeros(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let starts_number = i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '.');
        if c == '-' && starts_number && chars.get(i + 1) == Some(&'0') {
            // The number's extent: digits and one point, then an optional exponent.
            let mut j = i + 1;
            while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
                j += 1;
            }
            let mantissa: String = chars[i + 1..j].iter().collect();
            if j < chars.len() && chars[j] == 'e' {
                j += 1;
                if j < chars.len() && (chars[j] == '-' || chars[j] == '+') {
                    j += 1;
                }
                while j < chars.len() && chars[j].is_ascii_digit() {
                    j += 1;
                }
            }
            let zero = mantissa.chars().all(|d| d == '0' || d == '.');
            let ends = j == chars.len() || !chars[j].is_alphanumeric();
            if zero && ends {
                let padded = i >= 2 && chars[i - 1] == ' ' && chars[i - 2] == ' ';
                if padded || i == 0 || chars[i - 1] == '\n' {
                    out.push(' ');
                }
                out.extend(&chars[i + 1..j]);
                i = j;
                continue;
            }
        }
        out.push(c);
        i += 1;
    }
    out
}

/// The lubricant at the inlet and the film of every loaded contact.
fn render_films(s: &mut String, r: &Report) {
    let Some(l) = &r.lubricant else { return };
    let _ = writeln!(
        s,
        "\nLubricant {} at {:.1} °C: η₀ = {:.4e} Pa s, α* = {:.2} 1/GPa, ρ = {:.1} kg/m³, \
         k = {:.3} W/(m K); thermal reduction {:?}, composite roughness {:.3} µm",
        l.name,
        l.inlet_temperature_c,
        l.inlet_viscosity_pa_s,
        l.pressure_viscosity_coefficient_per_gpa,
        l.density_kg_m3,
        l.thermal_conductivity_w_mk,
        l.thermal_reduction,
        l.composite_roughness_um
    );
    let _ = writeln!(
        s,
        "Films ({} kinematics: u entrainment speed, Φ_t thermal factor, Λ = h_min/σ)\n\
         {:>4} {:>7} {:>2} {:>9} {:>9} {:>9} {:>7} {:>7}",
        if r.kinematics.is_some() {
            "quasi-dynamic"
        } else {
            "race-control"
        },
        "ball",
        "ψ [°]",
        "#",
        "u [m/s]",
        "h_min[nm]",
        "h_cen[nm]",
        "Φ_t",
        "Λ"
    );
    let rows: Vec<Vec<String>> = r
        .balls
        .iter()
        .map(|ball| {
            ball.contacts
                .iter()
                .filter_map(|c| {
                    c.film.as_ref().map(|f| {
                        format!(
                            "{:>2} {:>9.3} {:>9.1} {:>9.1} {:>7.4} {:>7.2}",
                            c.id,
                            f.entrainment_speed_m_s,
                            f.h_min_nm,
                            f.h_cen_nm,
                            f.thermal_factor,
                            f.lambda
                        )
                    })
                })
                .collect()
        })
        .collect();
    write_collapsed(s, &rows, &r.balls);
}

/// The quasi-dynamic results: cage, losses, energy balance, and each ball's contacts.
fn render_kinematics(s: &mut String, r: &Report) {
    let Some(k) = &r.kinematics else { return };
    let _ = writeln!(
        s,
        "\nQuasi-dynamic kinematics ({}): {} after {} coupling iteration{} (change {})",
        k.hypothesis,
        if k.converged {
            "converged".to_string()
        } else {
            format!("NOT CONVERGED ({})", k.termination)
        },
        k.coupling_iterations,
        if k.coupling_iterations == 1 { "" } else { "s" },
        k.coupling_change
            .map_or("n/a".to_string(), |c| format!("{c:.1e}"))
    );
    let _ = writeln!(
        s,
        "  cage ω_c/ω_i = {:.5} (race control {:.5}), skidding {:.3} %, cage slip {:.3} % (against its balls' rolling), torque residual {:.1e}; land force {:.2} N, ε = {:.3}, friction force {:.3} N",
        k.cage_speed_ratio,
        k.pure_rolling_cage_speed_ratio,
        k.skidding_percent,
        k.cage_slip_percent,
        k.cage_torque_residual_relative,
        k.cage_land_force_n,
        k.eccentricity,
        k.cage_land_friction_force_n
    );
    let p = &k.power_losses;
    let _ = writeln!(
        s,
        "  power loss {:.1} W (sliding {:.1}, asperity {:.1}, rolling {:.1}, pocket {:.1}, drag {:.1}, land {:.1}); friction torque {:.4} N m",
        k.total_power_loss_w,
        p.sliding_w,
        p.asperity_w,
        p.rolling_w,
        p.pocket_w,
        p.drag_w,
        p.land_w,
        k.friction_torque_nm
    );
    let _ = writeln!(
        s,
        "  energy balance: drive {:.2} W = losses + unbalanced ball moments {:.2} W, error {:.1e}",
        k.drive_power_w, k.unbalanced_moment_power_w, k.energy_balance_error
    );
    if let Some(h) = &k.heat_balance {
        let _ = writeln!(
            s,
            "  heat balance ({}, {} passes, last change {:.3} K; surfaces to the {}): inner ring {:.1} °C, outer ring {:.1} °C, balls {:.1} °C, oil {:.1} → {:.1} °C; contact inlets {:.1} / {:.1} °C (inner / outer)",
            if h.converged {
                "converged"
            } else {
                "NOT CONVERGED"
            },
            h.passes,
            h.temperature_change_k,
            h.surface_medium,
            h.inner_ring_temperature_c,
            h.outer_ring_temperature_c,
            h.ball_temperature_c,
            h.oil_inlet_temperature_c,
            h.oil_outlet_temperature_c,
            h.inner_contact_oil_temperature_c,
            h.outer_contact_oil_temperature_c
        );
        let q = &h.sources;
        let _ = writeln!(
            s,
            "    heat into inner ring {:.1} W, outer ring {:.1} W, balls {:.1} W, oil {:.1} W; out by the oil flow {:.1} W, shaft {:.1} W, housing {:.1} W (residual {:.1e} W)",
            q.inner_ring_w,
            q.outer_ring_w,
            q.balls_w,
            q.oil_w,
            h.heat_to_oil_flow_w,
            h.heat_to_shaft_w,
            h.heat_to_housing_w,
            h.balance_residual_w
        );
    }
    let _ = writeln!(
        s,
        "{:>4} {:>7} {:>9} {:>7} {:>7} {:>8} {:>7} | {:>2} {:>8} {:>8} {:>7} {:>8} {:>7} {:>7}",
        "ball",
        "ψ [°]",
        "|ω|[1/s]",
        "β [°]",
        "β' [°]",
        "F_CBC[N]",
        "P [W]",
        "#",
        "u [m/s]",
        "Δu[m/s]",
        "ω_s/ω",
        "F_L [N]",
        "F_R [N]",
        "P [W]"
    );
    let rows: Vec<Vec<String>> = r
        .balls
        .iter()
        .map(|ball| {
            let Some(bk) = &ball.kinematics else {
                return Vec::new();
            };
            let loaded: Vec<&ContactReport> = ball
                .contacts
                .iter()
                .filter(|c| c.kinematics.is_some())
                .collect();
            loaded
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    let head = if i == 0 {
                        format!(
                            "{:>9.1} {:>7.2} {:>7.3} {:>8.3} {:>7.2}",
                            bk.angular_speed_rad_s,
                            ball.pitch_angle_deg,
                            bk.yaw_angle_deg,
                            bk.cage_force_n,
                            bk.power_loss_w
                        )
                    } else {
                        format!("{:>9} {:>7} {:>7} {:>8} {:>7}", "", "", "", "", "")
                    };
                    let ck = c.kinematics.as_ref().expect("filtered");
                    format!(
                        "{head} | {:>2} {:>8.3} {:>8.4} {:>7.3} {:>8.3} {:>7.4} {:>7.2}",
                        c.id,
                        ck.rolling_speed_m_s,
                        ck.sliding_speed_m_s,
                        ck.spin_to_roll,
                        ck.traction_n,
                        ck.rolling_force_n,
                        ck.power_loss_w
                    )
                })
                .collect()
        })
        .collect();
    write_collapsed(s, &rows, &r.balls);
}

/// The lines of one ball in the contact table, without the azimuth (so that balls of an
/// axisymmetric load compare equal); `write_collapsed` puts ψ back.
fn ball_rows(ball: &BallReport) -> Vec<String> {
    ball.contacts
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let head = if k == 0 {
                format!(
                    "{:>8.1} {:>8.4} {:>7.2}",
                    ball.centrifugal_force_n, ball.gyroscopic_moment_nm, ball.pitch_angle_deg
                )
            } else {
                format!("{:>8} {:>8} {:>7}", "", "", "")
            };
            format!("{head} | {}", contact_cells(c))
        })
        .collect()
}

/// Writes each ball's rows, but a run of balls whose rows equal the previous ball's as one line
/// ("balls 1–19 as ball 0").
fn write_collapsed(s: &mut String, rows: &[Vec<String>], balls: &[BallReport]) {
    let mut i = 0;
    while i < rows.len() {
        if rows[i].is_empty() {
            i += 1;
            continue;
        }
        for (k, line) in rows[i].iter().enumerate() {
            let head = if k == 0 {
                format!("{:>4} {:>7.1}", balls[i].index, balls[i].azimuth_deg)
            } else {
                format!("{:>4} {:>7}", "", "")
            };
            let _ = writeln!(s, "{head} {line}");
        }
        let mut j = i + 1;
        while j < rows.len() && rows[j] == rows[i] {
            j += 1;
        }
        if j == i + 2 {
            let _ = writeln!(
                s,
                "{:>12} ball {} as ball {}",
                "",
                balls[i + 1].index,
                balls[i].index
            );
        } else if j > i + 2 {
            let _ = writeln!(
                s,
                "{:>12} balls {}–{} as ball {}",
                "",
                balls[i + 1].index,
                balls[j - 1].index,
                balls[i].index
            );
        }
        i = j;
    }
}

fn contact_cells(c: &ContactReport) -> String {
    let ellipse = if c.resting {
        "resting".to_string()
    } else if c.load_n > 0.0 {
        format!("{:.3}×{:.3}", c.semi_major_mm, c.semi_minor_mm)
    } else {
        "open".to_string()
    };
    let trunc = if c.truncated {
        format!("{:.0}%", c.truncation_ratio * 100.0)
    } else {
        "-".into()
    };
    format!(
        "{:>2} {:>9.1} {:>7.2} {:>8.3} {:>13} {:>8.0} {:>6}",
        c.id, c.load_n, c.contact_angle_deg, c.deflection_um, ellipse, c.max_pressure_mpa, trunc
    )
}

#[cfg(test)]
mod tests {
    use super::without_negative_zeros;

    /// Negative zeros lose their sign, columns keep their width, real negatives are kept.
    #[test]
    fn negative_zeros_are_written_as_zero() {
        assert_eq!(
            without_negative_zeros("radial y -0.000 µm, z -0.0001 µm, F_y -0.0 N"),
            "radial y 0.000 µm, z -0.0001 µm, F_y 0.0 N"
        );
        assert_eq!(
            without_negative_zeros("   -2.01  -0.000   -0.110"),
            "   -2.01   0.000   -0.110"
        );
        assert_eq!(without_negative_zeros("k -0.00e0 x"), "k 0.00e0 x");
        assert_eq!(
            without_negative_zeros("a-0.0 (-0.5) -10.0"),
            "a-0.0 (-0.5) -10.0"
        );
        assert_eq!(without_negative_zeros("(-0.0)\n-0.0 x"), "(0.0)\n 0.0 x");
    }
}

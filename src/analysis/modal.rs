//! Modes of the linearised equations of any machine ([`super::linear::LinearSystem`]), named.
//!
//! The eigenvalues of the state matrix ([`super::eigen`]), one entry per complex-conjugate pair
//! (the one with Im λ > 0) and one per real eigenvalue, sorted by natural frequency, each named
//! from its eigenvector by the machine's layout ([`crate::sim::equations::Layout`]):
//!
//! - rigid 4-DOF machine and the Paper A rig (stator frame): `kind` by the largest share of the
//!   mode's kinetic energy — `translation` (rotor x, y: cylindrical), `tilt` (θx, θy: conical),
//!   `journal` (the journal DOFs on the films), `housing` (the rig's bearing housings on their
//!   brackets), `electromechanical` (the rotor lead ψ swinging on the synchronising torque; a
//!   free lead is `rigid_body`); `whirl` forward/backward from the circular components
//!   u ± i w of the pairs (x, y), (θy, −θx), (journal x, y) weighted by their inertia (`none`
//!   without rotation, for real eigenvalues, when both are within 1e-6, or when the lateral
//!   motion carries less than [`LATERAL_WHIRL_MIN`] of the mode's kinetic energy — a swing of
//!   the rotor lead whose lateral content is round-off has no whirl);
//! - flexible rim (hub frame turning at Ω): the eigenvector is taken to the coordinates of the
//!   constant-speed model (ring motion relative to the stator field: v + Rψ, ψ_j + ψ) and named
//!   by [`crate::analysis::rim_modes::classify`] — wave number, `hub_translation`,
//!   `rim_translation`, `hub_twist`, `rim_twist`, `ring_bending`, `ring_extensional`,
//!   `ring_shear`; `whirl` is the direction of travel seen from the stator.
//!
//! With an electrical machine (the salient-pole model's first-order states E'_q, ψ_kd, ψ''_q)
//! the energy classes above do not name a mode that lives in the windings: its eigenvector has
//! almost no mechanical motion, and the largest kinetic share of that little motion says
//! nothing. Such modes are named by their participation factors [PVS82], [Kundur, ch. 12],
//! p_i = w_i v_i (v the right, w the left eigenvector, wᵀv = 1: the rows of V⁻¹), which are
//! dimensionless and independent of the states' units. With the electrical share
//! e = Σ_electrical |p_i| / Σ |p_i|:
//!
//! - e ≥ [`ELECTRICAL_DOMINANT`]: the winding whose state participates most — `field_winding`
//!   (E'_q, the field circuit's decay), `d_damper` (ψ_kd), `q_damper` (ψ''_q); whirl `none`,
//!   wave number 0;
//! - [`ELECTROMECHANICAL_MIN`] ≤ e < [`ELECTRICAL_DOMINANT`]: `electromechanical` (both the
//!   windings and the mechanics matter: the rotor swinging against the grid);
//! - below: the mechanical class.
//!
//! `electrical_participation` reports e for every mode of a machine with electrical states.
//!
//! `frequency_hz` is in the frame of the equations (stator frame for the rigid machines and the
//! rig, hub frame for the rim); `fixed_frame_frequency_hz` is the frequency seen from the
//! stator for every machine (what a Campbell diagram plots against the excitation orders).

use super::eigen::{character, eigen, Eigen};
use super::linear::{AnalysisError, LinearSystem};
use super::modes::whirl_components;
use super::rim_modes::{self, RimMode};
use crate::mechanics::rim::{dof, RimModel};
use crate::sim::equations::Layout;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// Electrical participation from which a mode is named by its winding (module doc): the
/// windings' states carry the majority of the mode.
pub const ELECTRICAL_DOMINANT: f64 = 0.5;

/// Electrical participation from which a mechanical mode is `electromechanical` (module doc):
/// a tenth of the mode in the windings. A convention, not a standard's value; the labels do not
/// hinge on it on the presets (the default machine's swing has 0.165, its mechanical modes
/// below 2e-8).
pub const ELECTROMECHANICAL_MIN: f64 = 0.1;

/// Share of a mode's kinetic energy in the lateral motion (rotor translation and tilt,
/// journals, housings) below which the mode has no whirl (`none`): a lateral amplitude below
/// 1e-3 of the mode's. The rotor lead's swing of the G2 machine carries 1.4e-26 of its energy
/// laterally (round-off; the whirl of that round-off read forward) and 2.5e-13 with the
/// constructed shapes (their rotor-angle-mean coupling; read backward).
pub const LATERAL_WHIRL_MIN: f64 = 1e-6;

/// The share of the energy shares `shares` in the parts other than the rotor lead.
fn lateral_share(shares: &[(String, f64)]) -> f64 {
    shares.iter().filter(|(n, _)| n != "lead").map(|(_, v)| v).sum()
}

/// The winding of a first-order state of the electrical machine (by its unknown's name,
/// `crate::sim::equations::electrical_states`), None for any other state.
pub fn winding_of(state: &str) -> Option<&'static str> {
    match state {
        "electrical.E_q_transient" => Some("field_winding"),
        "electrical.psi_kd" => Some("d_damper"),
        "electrical.psi_q_subtransient" => Some("q_damper"),
        _ => None,
    }
}

/// One mode of a machine at an operating point.
#[derive(Clone, Debug, Serialize)]
pub struct Mode {
    /// Damped frequency Im λ/2π in the frame of the equations [Hz] (0 for real eigenvalues).
    pub frequency_hz: f64,
    /// |λ|/2π [Hz].
    pub natural_frequency_hz: f64,
    /// ζ = −Re λ/|λ| (0 for a numerically zero eigenvalue).
    pub damping_ratio: f64,
    pub eigenvalue_re: f64,
    pub eigenvalue_im: f64,
    /// A real eigenvalue (no oscillation).
    pub overdamped: bool,
    /// |Re λ| ≤ 1e-9 |λ|, or λ numerically zero ([`super::eigen`]).
    pub neutral: bool,
    /// Re λ > 1e-9 |λ|.
    pub unstable: bool,
    /// Physical class (module doc).
    pub kind: String,
    /// forward, backward, standing or none, seen from the stator.
    pub whirl: String,
    /// Frequency seen from the stator [Hz].
    pub fixed_frame_frequency_hz: f64,
    /// Wave number of the ring motion (flexible rim).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wave_number: Option<usize>,
    /// Direction of travel on the rotor (flexible rim).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub direction_rotor: Option<String>,
    /// Membrane share of the rim's strain energy (flexible rim).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub membrane_fraction: Option<f64>,
    /// Shares of the kinetic energy by part (`rotor_translation`, `rotor_tilt`, `journals`,
    /// `housings`, `lead`, `hub`, `rim` …), summing to 1.
    pub energy_shares: Vec<(String, f64)>,
    /// Share of the mode in the electrical machine's states by participation factors (module
    /// doc); only for a machine with electrical states.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub electrical_participation: Option<f64>,
    /// Right eigenvector, displacement part (q) and first-order states (y), unit norm.
    #[serde(skip)]
    pub shape: DVector<Complex64>,
    /// Flexible rim: the shape in the coordinates of the constant-speed rim model
    /// ([`RimModel`] DOFs, the ring relative to the stator field), as its pictures draw it.
    #[serde(skip)]
    pub field_shape: Option<DVector<Complex64>>,
}

impl Mode {
    pub fn eigenvalue(&self) -> Complex64 {
        Complex64::new(self.eigenvalue_re, self.eigenvalue_im)
    }
}

/// The modes of a linear system, sorted by natural frequency, named for `layout` (the
/// electrical machine's first-order states by participation, module doc).
pub fn modes(lin: &LinearSystem, layout: &Layout) -> Result<Vec<Mode>, AnalysisError> {
    let a = lin.state_matrix()?;
    let e = eigen(&a)?;
    modes_of_spectrum(lin, &e, layout)
}

/// The modes of the spectrum `e` (eigenvalues and right eigenvectors in the state space
/// (δq, δq̇, δy) of `lin`, e.g. the Floquet exponents of [`super::floquet`]), sorted by natural
/// frequency, named for `layout` with the matrices of `lin`.
pub fn modes_of_spectrum(lin: &LinearSystem, e: &Eigen, layout: &Layout) -> Result<Vec<Mode>, AnalysisError> {
    let all: Vec<usize> = (0..e.values.len()).collect();
    name_spectrum(lin, e, layout, e.vectors.is_square().then_some((&e.vectors, &all[..])))
}

/// [`modes_of_spectrum`] of a part of a spectrum (e.g. the resolved Floquet multipliers):
/// `basis` is the whole eigenvector basis (square) and `columns[j]` the column of `basis`
/// that the j-th entry of `e` is, so that the participation factors take the left
/// eigenvectors of the whole basis.
pub fn modes_of_partial_spectrum(
    lin: &LinearSystem,
    e: &Eigen,
    layout: &Layout,
    basis: &DMatrix<Complex64>,
    columns: &[usize],
) -> Result<Vec<Mode>, AnalysisError> {
    if !basis.is_square() || columns.len() != e.values.len() || columns.iter().any(|&c| c >= basis.ncols()) {
        return Err(AnalysisError::Input(
            "the eigenvector basis is not square or does not hold the spectrum's columns".into(),
        ));
    }
    name_spectrum(lin, e, layout, Some((basis, columns)))
}

/// The modes of `e`, the participation factors from the left eigenvectors of `basis` (none
/// without a basis: named by energy alone).
fn name_spectrum(
    lin: &LinearSystem,
    e: &Eigen,
    layout: &Layout,
    basis: Option<(&DMatrix<Complex64>, &[usize])>,
) -> Result<Vec<Mode>, AnalysisError> {
    let scale = e.values.iter().map(|z| z.norm()).fold(0.0, f64::max).max(1e-300);
    let namer = Namer::new(layout);
    let (n, m) = (lin.n, lin.m);
    let states: Vec<&str> = lin.unknowns.states.iter().map(|u| u.name.as_str()).collect();
    // the electrical states' rows in the state vector (δq, δq̇, δy), and the left eigenvectors
    // (rows of V⁻¹: Vᵀ w_k = e_k) from one factorisation
    let windings: Vec<(usize, &'static str)> = states
        .iter()
        .take(m)
        .enumerate()
        .filter_map(|(i, s)| winding_of(s).map(|w| (2 * n + i, w)))
        .collect();
    // the left eigenvectors need the whole eigenvector basis (a part of a spectrum without it
    // is named by energy alone)
    let left = match basis {
        Some((b, cols)) if !windings.is_empty() => Some((b.transpose().lu(), b, cols)),
        _ => None,
    };
    let mut out = Vec::new();
    for (idx, &lam0) in e.values.iter().enumerate() {
        if lam0.im < -super::eigen::NEUTRAL_RATIO * scale {
            continue;
        }
        let ch = character(lam0, scale);
        let lam = if ch.overdamped || ch.zero {
            Complex64::new(if ch.zero { 0.0 } else { lam0.re }, 0.0)
        } else {
            lam0
        };
        let col = e.vectors.column(idx);
        let mut shape = DVector::from_fn(n + m, |i, _| if i < n { col[i] } else { col[2 * n + (i - n)] });
        let nm = shape.norm();
        if nm > 0.0 {
            shape /= Complex64::new(nm, 0.0);
        }
        let mag = lam.norm();
        let mut mode = Mode {
            frequency_hz: lam.im.max(0.0) / (2.0 * PI),
            natural_frequency_hz: mag / (2.0 * PI),
            damping_ratio: if mag > 0.0 { -lam.re / mag } else { 0.0 },
            eigenvalue_re: lam.re,
            eigenvalue_im: lam.im,
            overdamped: ch.overdamped,
            neutral: ch.neutral,
            unstable: ch.unstable,
            kind: String::new(),
            whirl: "none".into(),
            fixed_frame_frequency_hz: lam.im.max(0.0) / (2.0 * PI),
            wave_number: None,
            direction_rotor: None,
            membrane_fraction: None,
            energy_shares: Vec::new(),
            electrical_participation: None,
            shape,
            field_shape: None,
        };
        namer.name(lin, &mut mode, ch.zero);
        if let Some((lu, b, cols)) = &left {
            let col = cols[idx];
            let mut unit = DVector::from_element(b.nrows(), Complex64::new(0.0, 0.0));
            unit[col] = Complex64::new(1.0, 0.0);
            if let Some(w) = lu
                .solve(&unit)
                .filter(|w| w.iter().all(|z| z.re.is_finite() && z.im.is_finite()))
            {
                let p: Vec<f64> = (0..w.len()).map(|i| (w[i] * b[(i, col)]).norm()).collect();
                let total: f64 = p.iter().sum();
                if total > 0.0 {
                    let share = |w: &str| {
                        windings
                            .iter()
                            .filter(|(_, x)| *x == w)
                            .map(|(i, _)| p[*i])
                            .sum::<f64>()
                            / total
                    };
                    let electrical = windings.iter().map(|(i, _)| p[*i]).sum::<f64>() / total;
                    mode.electrical_participation = Some(electrical);
                    if !ch.zero {
                        name_by_participation(&mut mode, electrical, |w| share(w));
                    }
                }
            }
        }
        out.push(mode);
    }
    out.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    Ok(out)
}

/// Rename a mode by its electrical participation `electrical` and the share of each winding
/// (module doc).
fn name_by_participation(mode: &mut Mode, electrical: f64, share: impl Fn(&str) -> f64) {
    if electrical >= ELECTRICAL_DOMINANT {
        let top = ["field_winding", "d_damper", "q_damper"]
            .into_iter()
            .map(|w| (w, share(w)))
            .fold(("field_winding", -1.0), |b, x| if x.1 > b.1 { x } else { b });
        mode.kind = top.0.into();
        mode.whirl = "none".into();
        if mode.wave_number.is_some() {
            mode.wave_number = Some(0);
            mode.direction_rotor = Some("none".into());
        }
    } else if electrical >= ELECTROMECHANICAL_MIN {
        mode.kind = "electromechanical".into();
    }
}

/// The largest growth rate max Re λ over the modes that are not neutral (−∞ when none).
pub fn max_growth_rate(ms: &[Mode]) -> f64 {
    ms.iter()
        .filter(|m| !m.neutral)
        .map(|m| m.eigenvalue_re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// What the naming needs of the layout, computed once.
enum Namer<'a> {
    Rigid {
        journals: bool,
        slot: Option<usize>,
        mass: f64,
        j_d: f64,
    },
    Rig {
        mass: f64,
        j_d: f64,
        housing: f64,
    },
    Rim {
        model: &'a RimModel,
        parts: [DMatrix<f64>; 3],
        m: DMatrix<f64>,
    },
}

impl<'a> Namer<'a> {
    fn new(layout: &Layout<'a>) -> Self {
        match *layout {
            Layout::Rigid { p, journals, slot } => Namer::Rigid {
                journals,
                slot,
                mass: p.total_mass(),
                j_d: p.j_d + p.pole_ring_mass * p.pole_offset.powi(2),
            },
            Layout::Rig { p } => Namer::Rig {
                mass: p.mass,
                j_d: p.j_d,
                housing: p.housing_mass,
            },
            Layout::Rim { model } => Namer::Rim {
                model,
                parts: model.rim_stiffness_parts().map(|k| k.to_dense()),
                m: model.mass().to_dense(),
            },
        }
    }

    fn name(&self, lin: &LinearSystem, mode: &mut Mode, zero: bool) {
        let x = &mode.shape;
        match self {
            Namer::Rigid {
                journals,
                slot,
                mass,
                j_d,
            } => {
                let mut parts: Vec<(&str, Vec<usize>)> =
                    vec![("rotor_translation", vec![0, 1]), ("rotor_tilt", vec![2, 3])];
                if *journals {
                    parts.push(("journals", vec![4, 5, 6, 7]));
                }
                if let Some(k) = slot {
                    parts.push(("lead", vec![*k]));
                }
                let shares = kinetic_shares(&lin.mass, x, &parts);
                let top = argmax(&shares);
                mode.kind = if zero {
                    "rigid_body".into()
                } else {
                    match top {
                        "rotor_translation" => "translation",
                        "rotor_tilt" => "tilt",
                        "journals" => "journal",
                        _ => "electromechanical",
                    }
                    .into()
                };
                let mut pairs = vec![(0, 1, 1.0, *mass), (3, 2, -1.0, *j_d)];
                if *journals {
                    let mj = lin.mass[(4, 4)];
                    pairs.push((4, 5, 1.0, mj));
                    pairs.push((6, 7, 1.0, mj));
                }
                let lateral = lateral_share(&shares) >= LATERAL_WHIRL_MIN;
                mode.whirl = stator_whirl(x, &pairs, lin.omega, mode.overdamped || zero || !lateral).into();
                mode.energy_shares = shares;
            }
            Namer::Rig { mass, j_d, housing } => {
                let parts: Vec<(&str, Vec<usize>)> = vec![
                    ("rotor_translation", vec![0, 1]),
                    ("rotor_tilt", vec![2, 3]),
                    ("housings", vec![4, 5, 6, 7]),
                ];
                let shares = kinetic_shares(&lin.mass, x, &parts);
                mode.kind = if zero {
                    "rigid_body".into()
                } else {
                    match argmax(&shares) {
                        "rotor_translation" => "translation",
                        "rotor_tilt" => "tilt",
                        _ => "housing",
                    }
                    .into()
                };
                let pairs = [
                    (0, 1, 1.0, *mass),
                    (3, 2, -1.0, *j_d),
                    (4, 5, 1.0, *housing),
                    (6, 7, 1.0, *housing),
                ];
                mode.whirl = stator_whirl(x, &pairs, lin.omega, mode.overdamped || zero).into();
                mode.energy_shares = shares;
            }
            Namer::Rim { model, parts, m } => {
                let field = to_field_frame(model, &lin.point.x.q, x);
                let mut rm = RimMode {
                    frequency_hz: mode.frequency_hz,
                    natural_frequency_hz: mode.natural_frequency_hz,
                    damping_ratio: mode.damping_ratio,
                    eigenvalue_re: mode.eigenvalue_re,
                    eigenvalue_im: mode.eigenvalue_im,
                    overdamped: mode.overdamped,
                    unstable: mode.unstable,
                    kind: String::new(),
                    wave_number: 0,
                    direction: String::new(),
                    direction_rotor: String::new(),
                    fixed_frame_frequency_hz: 0.0,
                    membrane_fraction: 0.0,
                    hub_fraction: 0.0,
                    shape: field.clone(),
                };
                rim_modes::classify(model, lin.omega, parts, m, &mut rm);
                mode.kind = if zero { "rigid_body".into() } else { rm.kind };
                mode.wave_number = Some(rm.wave_number);
                mode.whirl = rm.direction;
                mode.direction_rotor = Some(rm.direction_rotor);
                mode.fixed_frame_frequency_hz = rm.fixed_frame_frequency_hz;
                mode.membrane_fraction = Some(rm.membrane_fraction);
                let parts: Vec<(&str, Vec<usize>)> = vec![
                    ("hub", vec![dof::XI, dof::ETA]),
                    ("lead", vec![dof::TWIST]),
                    ("rim", (3..3 + 3 * model.nr).collect()),
                ];
                mode.energy_shares = kinetic_shares(m, &field, &parts);
                mode.field_shape = Some(field);
            }
        }
    }
}

/// Kinetic-energy shares ½|λ|² xᴴ M_pp x of each part (diagonal blocks of the mass), normalised.
fn kinetic_shares(mass: &DMatrix<f64>, x: &DVector<Complex64>, parts: &[(&str, Vec<usize>)]) -> Vec<(String, f64)> {
    let e: Vec<f64> = parts
        .iter()
        .map(|(_, idx)| {
            let mut s = 0.0;
            for &i in idx {
                for &j in idx {
                    s += (x[i].conj() * x[j]).re * mass[(i, j)];
                }
            }
            s.max(0.0)
        })
        .collect();
    let tot = e.iter().sum::<f64>();
    parts
        .iter()
        .zip(e)
        .map(|((n, _), v)| (n.to_string(), if tot > 0.0 { v / tot } else { 0.0 }))
        .collect()
}

fn argmax(shares: &[(String, f64)]) -> &str {
    shares
        .iter()
        .fold(("", -1.0), |b, (n, v)| if *v > b.1 { (n.as_str(), *v) } else { b })
        .0
}

/// Whirl seen from the stator of a stator-frame shape.
fn stator_whirl(x: &DVector<Complex64>, pairs: &[(usize, usize, f64, f64)], omega: f64, real: bool) -> &'static str {
    let (fw, bw) = whirl_components(x, pairs);
    if omega == 0.0 || real || (fw - bw).abs() <= 1e-6 * (fw + bw) {
        "none"
    } else if fw > bw {
        "forward"
    } else {
        "backward"
    }
}

/// A hub-frame shape of the speed model in the coordinates of the constant-speed model (the
/// ring relative to the stator field): v_i + Rψ, ψ_i + ψ, the hub turned by ψ about its static
/// offset h₀ (δh + ψ S h₀).
pub fn to_field_frame(model: &RimModel, q0: &DVector<f64>, x: &DVector<Complex64>) -> DVector<Complex64> {
    let n = model.ndof();
    let mut f = DVector::from_fn(n, |i, _| x[i]);
    let psi = x[dof::TWIST];
    f[dof::XI] -= psi * q0[dof::ETA];
    f[dof::ETA] += psi * q0[dof::XI];
    for i in 0..model.nr {
        f[dof::v(i)] += psi * model.p.rim_radius;
        f[dof::psi(i)] += psi;
    }
    f
}

//! Magnetic forces and moments on the rigid 4-DOF rotor ([G2, eqs. 2.19–2.43], [Lic, ch. 4];
//! coordinates of [`super`]: z up, dx/dz = θy, dy/dz = −θx), next to the machine they load
//! (as the flexible rim's `magnetic` and `maxwell`), built on the machine-independent air-gap
//! field of [`crate::magnetics`].
//!
//! Generalised force vector Q = (F_x, F_y, M_x, M_y) conjugate to q = (x, y, θx, θy). A force
//! (f_x, f_y) applied at height ξ above the rotor centre gives M_x = −ξ f_y, M_y = ξ f_x.
//!
//! # Linear model (thesis)
//! Q = e² (K_m q + Q_shape(Θ)): K_m is the distributed negative stiffness of
//! `Rigid4DofParams::magnetic_stiffness`; the shapes act per pole with the stiffness
//! 2k_m/n of the whole pole ([G2, eq. 2.32]), split into the upper and lower half (k_m/n each), the
//! upper shape acting at the lever l + l_s and the lower at l − l_s (l_s = `shape.lever_ratio`·h,
//! thesis h/3):
//! Q_shape = Σ_{edge} Σ_j (k_m/n) Δgap_edge(ψ_j, θ_j) ê(ψ_j) with its moments, ψ_j = Θ + θ_j
//! ([G2, eqs. 2.33–2.34, 2.40–2.41]). The upper and lower forces add, so forces are the same for
//! the mean shape and for two shapes; only the moments differ.
//!
//! The sums over the poles are formed once ([`ShapeSums`]): with Δgap = Δr(θ_j) − Δs(ψ_j) and
//! F = F_x + iF_y, Σ_j Δr(θ_j) e^{iψ_j} = e^{iΘ} Σ_j Δr(θ_j) e^{iθ_j} (a constant turned by Θ),
//! and for a stator given by harmonics of order ≤ K the stator part S(Θ) = Σ_j Δs(Θ + θ_j)
//! e^{i(Θ+θ_j)} has only the frequencies ln, |ln| ≤ K + 1 (the n equally spaced poles cancel
//! every other: Σ_j e^{imθ_j} = n when n divides m, else 0; the harmonic k acts through
//! k ± 1 ≡ 0 mod n), so its 2L + 1 coefficients, L = ⌊(K + 1)/n⌋, follow exactly from 2L + 1
//! samples of S over one pole pitch. A stator table is summed pole by pole at every Θ.
//!
//! # Maxwell model
//! The normal stress of [`crate::magnetics::maxwell`] over the circumference and the pole height, gap
//! δ(α, ξ) = δ₀ − (x + ξθy) cos α − (y − ξθx) sin α − Δgap(α, θ_j, ξ_rel), field amplitude e·B₀.
//! Its tangent at q = 0 without shapes is e²K_m (tested), its shape forces agree with the
//! linear model to first order in Δ/δ₀ up to the per-pole lumping factor and the lever of a
//! linearly varying shape, h/6 instead of l_s (module tests quantify both).

use super::Rigid4DofParams;
use crate::magnetics::maxwell::{gauss_legendre, AirGapField, GapClosed, PoleForce};
use crate::magnetics::saturation::Saturation;
use crate::magnetics::shapes::{Edge, Profile, ShapeSet};
use crate::magnetics::{GapGeometry, MagneticConfig, MagneticModel};
use crate::params::{ParamError, ParamValues};
use nalgebra::{Matrix4, Vector4};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Air-gap geometry of the rigid 4-DOF machine: mean gap radius, pole height as length.
pub fn geometry_of(p: &Rigid4DofParams) -> GapGeometry {
    GapGeometry {
        rotor_radius: p.rotor_radius,
        stator_radius: p.stator_radius,
        length: p.pole_height,
        poles: p.pole_count,
    }
}

/// The linear stiffness k_m of the machine: from `magnetic.flux_density` unless
/// `magnetic.k_m` (already read into `p.k_m`) overrides it (see the module doc of
/// [`super`]).
pub fn resolve_k_m(v: &ParamValues, p: &Rigid4DofParams) -> Result<f64, ParamError> {
    Ok(MagneticConfig::from_values(v, &geometry_of(p), p.k_m)?.k_m)
}

impl RigidMagnetics {
    /// Build from the parameter values, the resolved mechanics and the machine's shapes
    /// (applied as `shape.case`, scaled by `shape.scale`).
    pub fn from_values(v: &ParamValues, p: &Rigid4DofParams, shapes: &ShapeSet) -> Result<Self, ParamError> {
        use crate::magnetics::spec;
        let geom = geometry_of(p);
        let k_param = v.get(&super::spec::MAGNETIC_KM)?;
        let config = MagneticConfig::from_values(v, &geom, k_param)?;
        let case = crate::magnetics::shapes::ShapeCase::from_code(v.get_int(&spec::SHAPE_CASE)?)
            .ok_or_else(|| ParamError::Inconsistent("shape.case must be 0, 1 or 2".into()))?;
        let shapes = shapes.with_case(case, v.get(&spec::SHAPE_SCALE)?);
        Ok(RigidMagnetics::new(
            config,
            geom,
            p.pole_offset,
            v.get(&spec::SHAPE_LEVER)?,
            shapes,
            p.magnetic_stiffness(),
        ))
    }

    /// Linear law without shapes from the mechanics alone (the behaviour before shapes).
    pub fn linear_of(p: &Rigid4DofParams) -> Self {
        let geom = geometry_of(p);
        let b0 =
            (2.0 * crate::magnetics::airgap::MU0 * geom.delta0() * p.k_m / (PI * geom.radius() * geom.length)).sqrt();
        let config = MagneticConfig {
            model: MagneticModel::Linear,
            b0,
            k_m: p.k_m,
            saturation: 0.0,
            points_per_pole: 40,
            axial_points: 4,
        };
        RigidMagnetics::new(
            config,
            geom,
            p.pole_offset,
            1.0 / 3.0,
            ShapeSet::default(),
            p.magnetic_stiffness(),
        )
    }
}

/// Magnetic loads of one rigid 4-DOF machine.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidMagnetics {
    pub config: MagneticConfig,
    pub geom: GapGeometry,
    /// Pole-ring axial offset l above the rotor centre [m].
    pub offset: f64,
    /// Lever l_s of the upper/lower shape forces (linear model) [m].
    pub lever: f64,
    pub shapes: ShapeSet,
    /// K_m at excitation 1 (the linear law's matrix).
    pub k_mag: Matrix4<f64>,
    /// Gauss nodes ξ_rel ∈ [−½, ½] and weights (sum 1).
    gauss: Vec<(f64, f64)>,
    /// Largest gap reduction by the shapes (sampled): max Δr at the poles + max (−Δs).
    shape_bound: f64,
    /// No shape deviation at all (`shapes.is_zero()`, asked once: the residual's shape load
    /// is then zero without a look at the profiles).
    shapes_zero: bool,
    /// The linear law's shape load as sums over the poles formed once (module doc).
    sums: ShapeSums,
}

/// The sums over the poles of the linear law's shape load per edge (upper, lower): F_edge(Θ) =
/// (k_m/n)[e^{iΘ} `rotor` − S(Θ)] with F = F_x + iF_y (module doc).
#[derive(Clone, Debug, PartialEq)]
struct ShapeSums {
    /// Σ_j Δr(θ_j) e^{iθ_j}.
    rotor: [Complex64; 2],
    /// S(Θ) = Σ_l c_l e^{ilnΘ} as (l n, c_l), or `None` (a stator table): summed pole by pole.
    stator: [Option<Vec<(f64, Complex64)>>; 2],
}

impl ShapeSums {
    fn new(shapes: &ShapeSet, poles: u32) -> Self {
        let n = poles.max(1) as usize;
        let pole = |j: usize| 2.0 * PI * j as f64 / n as f64;
        let edges = [Edge::Upper, Edge::Lower];
        let rotor = edges.map(|e| {
            (0..n).fold(Complex64::new(0.0, 0.0), |acc, j| {
                acc + Complex64::from_polar(shapes.rotor_deviation(pole(j), e), pole(j))
            })
        });
        // the largest stator harmonic, when both stator profiles are harmonics
        let order = |p: &Profile| match p {
            Profile::Zero => Some(0),
            Profile::Fourier(h) => Some(h.iter().map(|t| t.0).max().unwrap_or(0)),
            Profile::Table { .. } => None,
        };
        let k_max = order(&shapes.stator.upper)
            .zip(order(&shapes.stator.lower))
            .map(|(a, b)| a.max(b));
        let stator = edges.map(|e| {
            k_max.map(|k| {
                // S at 2L + 1 angles over one pole pitch, then its coefficients (exact for a
                // trigonometric polynomial of these frequencies); at most
                // 2(MAX_HARMONIC_ORDER + 1)/n + 1 samples of n poles each
                let l = (k as usize + 1) / n;
                let m = 2 * l + 1;
                let at = |theta: f64| {
                    (0..n).fold(Complex64::new(0.0, 0.0), |acc, j| {
                        let psi = theta + pole(j);
                        acc + Complex64::from_polar(shapes.stator_deviation(psi, e), psi)
                    })
                };
                let samples: Vec<(f64, Complex64)> = (0..m)
                    .map(|p| {
                        let theta = 2.0 * PI * p as f64 / (n * m) as f64;
                        (theta, at(theta))
                    })
                    .collect();
                (-(l as i64)..=l as i64)
                    .map(|li| {
                        let freq = (li * n as i64) as f64;
                        let c = samples.iter().fold(Complex64::new(0.0, 0.0), |acc, &(th, sv)| {
                            acc + sv * Complex64::from_polar(1.0, -freq * th)
                        }) / m as f64;
                        (freq, c)
                    })
                    .filter(|t| t.1 != Complex64::new(0.0, 0.0))
                    .collect()
            })
        });
        ShapeSums { rotor, stator }
    }
}

impl RigidMagnetics {
    pub fn new(
        config: MagneticConfig,
        geom: GapGeometry,
        offset: f64,
        lever_ratio: f64,
        shapes: ShapeSet,
        k_mag: Matrix4<f64>,
    ) -> Self {
        let gauss = gauss_legendre(config.axial_points.max(1))
            .into_iter()
            .map(|(x, w)| (0.5 * x, 0.5 * w))
            .collect();
        // the largest gap reduction of any pole against any sampled stator angle, at either
        // edge (the sampled sums of `largest_gap_reduction`: no trigonometric call per sample,
        // so a 10 000-order stator profile costs 0.1 s here, not tens of seconds)
        let shape_bound = shapes
            .largest_gap_reduction(geom.poles)
            .map_or(0.0, |g| g.reduction.max(0.0));
        RigidMagnetics {
            config,
            geom,
            offset,
            lever: lever_ratio * geom.length,
            shapes_zero: shapes.is_zero(),
            sums: ShapeSums::new(&shapes, geom.poles),
            shapes,
            k_mag,
            gauss,
            shape_bound,
        }
    }

    pub fn model(&self) -> MagneticModel {
        self.config.model
    }

    /// Per-pole radial stiffness of the linear law, 2k_m/n ([G2, eq. 2.32]).
    pub fn pole_stiffness(&self) -> f64 {
        2.0 * self.config.k_m / self.geom.poles as f64
    }

    /// Per-pole preload of the linear law consistent with the Maxwell field at δ₀:
    /// F_pre = π R L B₀²/(2μ₀ n) = k_m δ₀/n.
    pub fn pole_preload(&self) -> f64 {
        self.config.k_m * self.geom.delta0() / self.geom.poles as f64
    }

    fn pole_angle(&self, j: usize) -> f64 {
        2.0 * PI * j as f64 / self.geom.poles as f64
    }

    /// Shape load of the linear model at rotor angle Θ and excitation 1, from the sums over the
    /// poles formed with the model (module doc): one sine and cosine of Θ (and one per stator
    /// frequency beyond the constant), the poles summed at Θ only for a stator table.
    pub fn linear_shape_force(&self, theta: f64) -> Vector4<f64> {
        let mut out = Vector4::zeros();
        if self.shapes_zero {
            return out;
        }
        let n = self.geom.poles as usize;
        let kh = self.config.k_m / n as f64;
        let (s, c) = theta.sin_cos();
        let turn = Complex64::new(c, s);
        for (i, (edge, arm)) in [
            (Edge::Upper, self.offset + self.lever),
            (Edge::Lower, self.offset - self.lever),
        ]
        .into_iter()
        .enumerate()
        {
            let stator = match &self.sums.stator[i] {
                Some(terms) => terms.iter().fold(Complex64::new(0.0, 0.0), |acc, &(freq, cl)| {
                    acc + if freq == 0.0 {
                        cl
                    } else {
                        cl * Complex64::from_polar(1.0, freq * theta)
                    }
                }),
                None => (0..n).fold(Complex64::new(0.0, 0.0), |acc, j| {
                    let psi = theta + self.pole_angle(j);
                    acc + Complex64::from_polar(self.shapes.stator_deviation(psi, edge), psi)
                }),
            };
            let f = (turn * self.sums.rotor[i] - stator) * kh;
            out += Vector4::new(f.re, f.im, -arm * f.im, arm * f.re);
        }
        out
    }

    /// [`RigidMagnetics::linear_shape_force`] summed pole by pole at Θ (the definition, [G2,
    /// eqs. 2.33–2.34]): the reference of the sums' test.
    #[cfg(test)]
    fn linear_shape_force_by_poles(&self, theta: f64) -> Vector4<f64> {
        let n = self.geom.poles as usize;
        let kh = self.config.k_m / n as f64;
        let mut out = Vector4::zeros();
        for (edge, arm) in [
            (Edge::Upper, self.offset + self.lever),
            (Edge::Lower, self.offset - self.lever),
        ] {
            let (mut fx, mut fy) = (0.0, 0.0);
            for j in 0..n {
                let th = self.pole_angle(j);
                let psi = theta + th;
                let f = kh * self.shapes.gap_reduction(psi, th, edge);
                fx += f * psi.cos();
                fy += f * psi.sin();
            }
            out += Vector4::new(fx, fy, -arm * fy, arm * fx);
        }
        out
    }

    fn field(&self, excitation: f64) -> AirGapField {
        AirGapField {
            radius: self.geom.radius(),
            delta0: self.geom.delta0(),
            poles: self.geom.poles,
            b0: self.config.b0 * excitation,
            saturation: Saturation::from_value(self.config.saturation),
        }
    }

    /// Maxwell-stress load at state q, rotor angle Θ, excitation e, with the pole forces
    /// (each summed over the pole height).
    pub fn maxwell_force(
        &self,
        q: &Vector4<f64>,
        theta: f64,
        excitation: f64,
    ) -> Result<(Vector4<f64>, Vec<PoleForce>), GapClosed> {
        let field = self.field(excitation);
        let h = self.geom.length;
        let d0 = self.geom.delta0();
        let n = self.geom.poles;
        let mut out = Vector4::zeros();
        let mut poles: Vec<PoleForce> = Vec::new();
        let zero_shape = self.shapes_zero;
        for &(xr, w) in &self.gauss {
            let xi = self.offset + xr * h;
            let ux = q[0] + xi * q[3];
            let uy = q[1] - xi * q[2];
            let pull = field.pull_per_length(theta, self.config.points_per_pole, |a, j| {
                let s = if zero_shape {
                    0.0
                } else {
                    self.shapes.gap_reduction_at(a, 2.0 * PI * j as f64 / n as f64, xr)
                };
                d0 - ux * a.cos() - uy * a.sin() - s
            })?;
            let (fx, fy) = (pull.fx * w * h, pull.fy * w * h);
            out += Vector4::new(fx, fy, -xi * fy, xi * fx);
            if poles.is_empty() {
                poles = pull
                    .poles
                    .iter()
                    .map(|p| PoleForce {
                        fx: 0.0,
                        fy: 0.0,
                        radial: 0.0,
                        ..*p
                    })
                    .collect();
            }
            for (acc, p) in poles.iter_mut().zip(&pull.poles) {
                acc.fx += p.fx * w * h;
                acc.fy += p.fy * w * h;
                acc.radial += p.radial * w * h;
            }
        }
        Ok((out, poles))
    }

    /// Pole forces of the linear law at state q (radial F_pre + k_pole·Δ_j along ê_j, Δ_j the
    /// mean over the edges of the gap reduction at the pole centre), excitation e.
    pub fn linear_pole_forces(&self, q: &Vector4<f64>, theta: f64, excitation: f64) -> Vec<PoleForce> {
        let n = self.geom.poles as usize;
        let e2 = excitation * excitation;
        (0..n)
            .map(|j| {
                let th = self.pole_angle(j);
                let psi = theta + th;
                let (c, s) = (psi.cos(), psi.sin());
                let ux = q[0] + self.offset * q[3];
                let uy = q[1] - self.offset * q[2];
                let shape = 0.5
                    * (self.shapes.gap_reduction(psi, th, Edge::Upper)
                        + self.shapes.gap_reduction(psi, th, Edge::Lower));
                let radial = e2 * (self.pole_preload() + self.pole_stiffness() * (ux * c + uy * s + shape));
                PoleForce {
                    angle: psi,
                    fx: radial * c,
                    fy: radial * s,
                    radial,
                }
            })
            .collect()
    }

    /// Total magnetic load Q(q, Θ, e) of the active model.
    pub fn force(&self, q: &Vector4<f64>, theta: f64, excitation: f64) -> Result<Vector4<f64>, GapClosed> {
        match self.config.model {
            MagneticModel::Linear => Ok((self.k_mag * q + self.linear_shape_force(theta)) * (excitation * excitation)),
            MagneticModel::Maxwell => self.maxwell_force(q, theta, excitation).map(|r| r.0),
        }
    }

    /// The load beyond the linear matrix term, Q − e²K_m q, which the time integration adds
    /// to the right-hand side (K − e²K_m stays in the matrix). Independent of q for the
    /// linear model.
    pub fn residual_force(&self, q: &Vector4<f64>, theta: f64, excitation: f64) -> Result<Vector4<f64>, GapClosed> {
        let e2 = excitation * excitation;
        match self.config.model {
            // no shape load: zero, as linear_shape_force(θ)·e² (for any finite field)
            MagneticModel::Linear if self.shapes_zero && e2.is_finite() => Ok(Vector4::zeros()),
            MagneticModel::Linear => Ok(self.linear_shape_force(theta) * e2),
            MagneticModel::Maxwell => Ok(self.maxwell_force(q, theta, excitation)?.0 - self.k_mag * q * e2),
        }
    }

    /// Whether [`RigidMagnetics::residual_force`] is zero at every state and finite field (the
    /// linear law without shapes).
    #[inline]
    pub fn residual_free(&self) -> bool {
        self.shapes_zero && self.config.model == MagneticModel::Linear
    }

    /// Whether the residual force depends on the state (needs iteration in time).
    pub fn state_dependent(&self) -> bool {
        self.config.model == MagneticModel::Maxwell && self.config.b0 > 0.0
    }

    /// Smallest gap over the upper and lower pole edge and the circumference, and the stator
    /// angle where it is. Without shapes it is exact (δ₀ minus the larger edge excursion);
    /// with shapes it is taken on the integration grid (points_per_pole per pole, at least 8).
    pub fn min_gap(&self, q: &Vector4<f64>, theta: f64) -> (f64, f64) {
        let d0 = self.geom.delta0();
        let h = self.geom.length;
        let mut best = (f64::INFINITY, 0.0);
        for (edge, xr) in [(Edge::Upper, 0.5), (Edge::Lower, -0.5)] {
            let xi = self.offset + xr * h;
            let ux = q[0] + xi * q[3];
            let uy = q[1] - xi * q[2];
            if self.shapes_zero {
                let r = ux.hypot(uy);
                if d0 - r < best.0 {
                    best = (d0 - r, uy.atan2(ux));
                }
                continue;
            }
            let n = self.geom.poles as usize;
            let m = self.config.points_per_pole.max(8);
            let da = 2.0 * PI / (n * m) as f64;
            for j in 0..n {
                let th = self.pole_angle(j);
                for k in 0..m {
                    let a = theta + th - PI / n as f64 + (k as f64 + 0.5) * da;
                    let g = d0 - ux * a.cos() - uy * a.sin() - self.shapes.gap_reduction(a, th, edge);
                    if g < best.0 {
                        best = (g, a.rem_euclid(2.0 * PI));
                    }
                }
            }
        }
        if best.1 > PI {
            best.1 -= 2.0 * PI;
        }
        best
    }

    /// True when the gap may have closed (exact test only then): the rigid excursion plus the
    /// largest shape reduction leaves less than 1e-3 δ₀.
    pub fn may_touch(&self, q: &Vector4<f64>) -> bool {
        let h = self.geom.length;
        // the larger edge excursion from its square (one root: this is a test with a margin of
        // 1e-3 δ₀, far above the round-off of x² + y² against hypot)
        let exc2 = [0.5, -0.5]
            .iter()
            .map(|xr| {
                let xi = self.offset + xr * h;
                let (x, y) = (q[0] + xi * q[3], q[1] - xi * q[2]);
                x * x + y * y
            })
            .fold(0.0, f64::max);
        self.geom.delta0() - exc2.sqrt() - self.shape_bound < 1e-3 * self.geom.delta0()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::magnetics::shapes::{EdgePair, Profile};

    fn setup(model: MagneticModel, shapes: ShapeSet, offset: f64) -> RigidMagnetics {
        let geom = GapGeometry {
            rotor_radius: 2.7625,
            stator_radius: 2.775,
            length: 1.18,
            poles: 44,
        };
        let b0 = 0.5;
        let k_m = crate::magnetics::airgap::behrend_stiffness(geom.radius(), geom.length, b0, geom.delta0());
        let config = MagneticConfig {
            model,
            b0,
            k_m,
            saturation: 0.0,
            points_per_pole: 40,
            axial_points: 4,
        };
        let h = geom.length;
        let g = ((h / 2.0 + offset).powi(3) + (h / 2.0 - offset).powi(3)) / (3.0 * h);
        let l = offset;
        let km = Matrix4::new(
            k_m,
            0.0,
            0.0,
            k_m * l, //
            0.0,
            k_m,
            -k_m * l,
            0.0, //
            0.0,
            -k_m * l,
            k_m * g,
            0.0, //
            k_m * l,
            0.0,
            0.0,
            k_m * g,
        );
        RigidMagnetics::new(config, geom, offset, 1.0 / 3.0, shapes, km)
    }

    #[test]
    fn maxwell_tangent_at_nominal_gap_is_the_linear_matrix() {
        // Central differences of the Maxwell load at q = 0 against K_m (with the tilt terms
        // Γ and the offset l), every entry.
        let m = setup(MagneticModel::Maxwell, ShapeSet::default(), 0.15);
        let scale = m.k_mag.norm();
        for c in 0..4 {
            let h = 1e-7;
            let mut qp = Vector4::zeros();
            qp[c] = h;
            let fp = m.force(&qp, 0.13, 1.0).unwrap();
            let fm = m.force(&(-qp), 0.13, 1.0).unwrap();
            let col = (fp - fm) / (2.0 * h);
            for r in 0..4 {
                assert!(
                    (col[r] - m.k_mag[(r, c)]).abs() < 1e-6 * scale,
                    "K[{r},{c}] {} vs {}",
                    col[r],
                    m.k_mag[(r, c)]
                );
            }
        }
    }

    #[test]
    fn shape_sums_equal_the_pole_by_pole_load() {
        // rotor tables and harmonics, stator harmonics that act (1, n ± 1, 2n − 1) and that
        // cancel over the poles (2, 7), or a stator table (summed pole by pole), in the three
        // shape cases: the load from the sums is the definition's to round-off
        let n = 44;
        let rotor_table = Profile::table((0..n).map(|j| 1e-4 * ((j * j % 7) as f64 - 3.0)).collect());
        let harmonics = Profile::Fourier(vec![
            (1, 2e-5, -1e-5),
            (2, -1.8e-4, 7e-5),
            (7, 3e-5, 0.0),
            (n as u32 - 1, 1e-5, 4e-6),
            (n as u32 + 1, -6e-6, 2e-6),
            (2 * n as u32 - 1, 3e-6, -5e-6),
        ]);
        let stator_table = Profile::table((0..90).map(|i| 2e-5 * (0.3 * i as f64).sin()).collect());
        let rotors = [
            EdgePair {
                upper: rotor_table.clone(),
                lower: Profile::Fourier(vec![(1, 5e-5, 1e-5), (3, -2e-5, 0.0)]),
            },
            EdgePair::default(),
        ];
        let stators = [
            EdgePair {
                upper: harmonics.clone(),
                lower: Profile::Fourier(vec![(1, -1e-5, 3e-6), (5, 2e-5, 1e-5)]),
            },
            EdgePair {
                upper: stator_table,
                lower: harmonics,
            },
            EdgePair::default(),
        ];
        for rotor in &rotors {
            for stator in &stators {
                for case in [
                    crate::magnetics::shapes::ShapeCase::TwoShapes,
                    crate::magnetics::shapes::ShapeCase::Mean,
                    crate::magnetics::shapes::ShapeCase::UpperOnly,
                ] {
                    let shapes = ShapeSet::new(rotor.clone(), stator.clone()).with_case(case, 1.0);
                    let m = setup(MagneticModel::Linear, shapes, 0.1);
                    let scale = m.config.k_m * 4e-4;
                    for th in [0.0, 0.3, 1.7, -2.9, 40.1] {
                        let (fast, direct) = (m.linear_shape_force(th), m.linear_shape_force_by_poles(th));
                        assert!(
                            (fast - direct).amax() <= 1e-12 * scale,
                            "Θ = {th}: {fast:?} vs {direct:?}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn shape_forces_linear_vs_maxwell_first_order() {
        // A small stator ovality + rotor 1-lobe on the upper edge only: the Maxwell load
        // scaled down to the linear range agrees with the linear law in force (both take the
        // lobes k = 1 at full weight) and, with the lever of a linearly varying shape (h/6),
        // in moment.
        let tiny = 1e-7;
        let shapes = ShapeSet::new(
            EdgePair {
                upper: Profile::Fourier(vec![(1, tiny, 0.5 * tiny)]),
                lower: Profile::Zero,
            },
            EdgePair {
                upper: Profile::Fourier(vec![(1, 0.3 * tiny, 0.0), (2, tiny, 0.0)]),
                lower: Profile::Fourier(vec![(1, 0.0, -0.2 * tiny)]),
            },
        );
        let mut lin = setup(MagneticModel::Linear, shapes.clone(), 0.0);
        lin.lever = lin.geom.length / 6.0;
        let mx = setup(MagneticModel::Maxwell, shapes, 0.0);
        let z = Vector4::zeros();
        for &th in &[0.0, 0.4, 2.0] {
            let fl = lin.force(&z, th, 1.0).unwrap();
            let fm = mx.force(&z, th, 1.0).unwrap();
            let s = fl.norm();
            // rotor part: the Maxwell pole sector spreads the pole force over ±π/n (factor
            // c_n = (n/π) sin(π/n) n²/(n² − 1) = 0.99967 for n = 44); allow 1e-3.
            assert!((fl - fm).norm() < 1e-3 * s, "Θ = {th}: {fl:?} vs {fm:?}");
        }
    }

    #[test]
    fn min_gap_without_shapes_is_exact_and_with_shapes_on_the_grid() {
        let m = setup(MagneticModel::Linear, ShapeSet::default(), 0.0);
        let q = Vector4::new(1e-3, 0.0, 0.0, 2e-3);
        let (g, a) = m.min_gap(&q, 0.0);
        assert!((g - (0.0125 - (1e-3 + 0.59 * 2e-3))).abs() < 1e-15 && a.abs() < 1e-15);
        let sh = ShapeSet::new(
            EdgePair::default(),
            EdgePair {
                upper: Profile::Fourier(vec![(2, -1e-3, 0.0)]),
                lower: Profile::Zero,
            },
        );
        let m = setup(MagneticModel::Linear, sh, 0.0);
        // stator bore 1 mm inward at α = 0 and π on the upper edge; the grid (40 points per
        // pole) misses the exact minimum by half a spacing: 1 mm·(1 − cos(2·π/1760)) = 6.4e-9 m
        let (g, _) = m.min_gap(&Vector4::zeros(), 0.0);
        assert!(g >= 0.0115 && g - 0.0115 < 1e-8, "{g}");
    }
}

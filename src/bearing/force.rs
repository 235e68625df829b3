//! Paper A's time-domain bearing force law with its exact tangent.
//!
//! At the journal displacement e = (x, y) and velocity v (relative to the bearing housing):
//! ε = |e|/c_b, α = atan2(y, x), T = T(α) ([PaperA, eq. 11]), local displacement T e = (|e|, 0),
//! local velocity w = T v, and ([PaperA, eqs. 12–13])
//!
//!   F = −Tᵀ [K_eq(ε, α) T e + C(ε, α) T v] = −K_T e − C_T v,
//!
//! K_eq: the secant stiffness [PaperA, eq. 10] of the local coefficients [PaperA, eqs. 1–4], C: the local damping
//! [PaperA, eqs. 5–8] at the current ε (the damping force is linear in the velocity at the current
//! position; `secant_damping` applies [PaperA, eq. 10] to the damping as well, as one reading of
//! Paper A's text does). Stiffness scales with ω/ω_ref (see [`super::map`]).
//!
//! The tangent (∂F/∂e, ∂F/∂v) for the implicit integrator is the exact derivative of this
//! F, through ε, α and T(α) (verified against finite differences in the tests). At e = 0 the
//! load angle is undefined; the force is continuous there, and the tangent is taken with
//! α = θ₀.

use super::coefficients::{Coefficient, LocalModel, Variant};
use super::map::CurveSet;
use super::pad_forces::PadForceTable;
use super::table_bank::{BankPoint, TableBank};
use super::BearingError;
use nalgebra::{Matrix2, Vector2};

/// Everything the force law knows at one journal state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BearingState {
    /// Film force on the journal (fixed frame) [N].
    pub force: [f64; 2],
    /// ∂F/∂e and ∂F/∂v.
    pub dfde: Matrix2<f64>,
    pub dfdv: Matrix2<f64>,
    pub eps: f64,
    pub alpha: f64,
    /// Fixed-frame secant stiffness K_T and damping C_T of [PaperA, eqs. 12–13].
    pub k_fixed: Matrix2<f64>,
    pub c_fixed: Matrix2<f64>,
    /// ε beyond the coefficient data.
    pub out_of_range: bool,
}

/// The part of a [`BearingState`] a Newton tangent takes: force, ∂F/∂e, ∂F/∂v and ε.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JournalTangent {
    pub force: [f64; 2],
    pub dfde: Matrix2<f64>,
    pub dfdv: Matrix2<f64>,
    pub eps: f64,
}

/// A journal force law: 2-DOF journal state in, force and tangent out. Reusable by any
/// machine model (the rigid 4-DOF machine, the Paper A rig, the flexible-rim machine).
pub trait JournalForce: Send + Sync {
    /// Force on the journal at displacement `e` and velocity `v` relative to the housing,
    /// speed ω [rad/s].
    fn evaluate(&self, e: [f64; 2], v: [f64; 2], omega: f64) -> BearingState;
    /// The force on the journal and ε alone (a residual needs no tangent): the `force` and
    /// `eps` of [`JournalForce::evaluate`], to the last bit.
    fn evaluate_force(&self, e: [f64; 2], v: [f64; 2], omega: f64) -> ([f64; 2], f64) {
        let s = self.evaluate(e, v, omega);
        (s.force, s.eps)
    }
    /// The force, tangent and ε alone (no load angle, no fixed-frame matrices): those of
    /// [`JournalForce::evaluate`], to the last bit.
    fn evaluate_tangent(&self, e: [f64; 2], v: [f64; 2], omega: f64) -> JournalTangent {
        let s = self.evaluate(e, v, omega);
        JournalTangent {
            force: s.force,
            dfde: s.dfde,
            dfdv: s.dfdv,
            eps: s.eps,
        }
    }
    /// Largest eccentricity ratio with coefficient data.
    fn eps_max(&self) -> f64;

    /// The film force on each pad at displacement `e` and speed ω into `out` (pad k at
    /// θ₀ + 2πk/N; [`super::pad_forces`]), left empty by laws that resolve no pad.
    fn pad_forces(&self, e: [f64; 2], omega: f64, out: &mut Vec<f64>) {
        let _ = (e, omega);
        out.clear();
    }

    /// Feed the data that define the law (coefficient curves, geometry) to `h`, so that a
    /// restored FMU state can check that the law it is rebuilt with is the one it was saved
    /// with. A law defined by its code and parameters alone adds nothing.
    fn fingerprint(&self, h: &mut crate::bytes::Fingerprint) {
        let _ = h;
    }
}

/// The tilting-pad bearing force law of Paper A.
#[derive(Clone, Debug, PartialEq)]
pub struct TiltingPadForce {
    /// The k^max/k^min(ε) curves, fixed at construction ([`TiltingPadForce::new`] evaluates
    /// tables on one grid through their [`TableBank`]).
    pub curves: CurveSet,
    pub pads: usize,
    pub first_pivot: f64,
    /// Radial bearing clearance c_b [m].
    pub clearance: f64,
    pub variant: Variant,
    pub secant_damping: bool,
    /// The pad solver's static pad forces (`None`: the curves came without pad data).
    pub pad_table: Option<std::sync::Arc<PadForceTable>>,
    /// The curves evaluated together when they are tables on one grid ([`TableBank`]).
    bank: Option<TableBank>,
    /// cos/sin of θ₀ and of Nθ₀ for the pads and first pivot it was computed for.
    phase: PivotPhase,
}

/// The pivots' phases of [`TiltingPadForce::local`]: with u = (cos α, sin α) = e/|e|, the
/// phase of the N-pad dependence ψ = N(α − θ₀) is e^{iψ} = (cos α + i sin α)^N e^{−iNθ₀}, no
/// trigonometric function of α needed (the same angle as N(atan2(y, x) − θ₀), to round-off).
#[derive(Clone, Copy, Debug, PartialEq)]
struct PivotPhase {
    pads: usize,
    first_pivot: f64,
    /// cos θ₀, sin θ₀ (the centred journal's load angle), cos Nθ₀, sin Nθ₀.
    c0: f64,
    s0: f64,
    cn: f64,
    sn: f64,
}

impl PivotPhase {
    fn new(pads: usize, first_pivot: f64) -> Self {
        let (s0, c0) = first_pivot.sin_cos();
        let (sn, cn) = (pads as f64 * first_pivot).sin_cos();
        PivotPhase {
            pads,
            first_pivot,
            c0,
            s0,
            cn,
            sn,
        }
    }

    /// (cos ψ, sin ψ) at the load angle of direction (cos α, sin α) = (ca, sa).
    #[inline]
    fn at(&self, ca: f64, sa: f64) -> (f64, f64) {
        let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
        // z^N by squaring, one pass per bit of N (bounded by the width of usize, whatever N;
        // N ≤ 32 pads takes at most 6)
        let (mut z, mut acc) = ((ca, sa), (1.0, 0.0));
        for bit in 0..usize::BITS {
            let rest = self.pads >> bit;
            if rest == 0 {
                break;
            }
            if rest & 1 == 1 {
                acc = mul(acc, z);
            }
            if rest > 1 {
                z = mul(z, z);
            }
        }
        mul(acc, (self.cn, -self.sn))
    }
}

impl TiltingPadForce {
    pub fn new(
        curves: CurveSet,
        pads: usize,
        first_pivot: f64,
        clearance: f64,
        variant: Variant,
    ) -> Result<Self, BearingError> {
        if curves.curves.len() != 16 {
            return Err(BearingError::Fit("curve set must have 16 curves".into()));
        }
        if !(clearance > 0.0) || pads == 0 {
            return Err(BearingError::Geometry(
                "clearance and pad count must be positive".into(),
            ));
        }
        Ok(TiltingPadForce {
            pads,
            first_pivot,
            clearance,
            variant,
            secant_damping: false,
            pad_table: None,
            bank: TableBank::of(&curves.curves),
            curves,
            phase: PivotPhase::new(pads, first_pivot),
        })
    }

    /// The pivots' phases for the current pads and first pivot (the fields are public: a
    /// change after construction is followed, at the price of two trigonometric calls).
    #[inline]
    fn phase(&self) -> PivotPhase {
        if self.phase.pads == self.pads && self.phase.first_pivot == self.first_pivot {
            self.phase
        } else {
            PivotPhase::new(self.pads, self.first_pivot)
        }
    }

    /// Local matrices (stiffness used for the force, damping) at ε and the N-pad phase
    /// (cos ψ, sin ψ): `[value, ∂/∂ε, ∂/∂α]` of each, what `need` asks for and the rest
    /// left zero. The local displacement T e = (|e|, 0) meets the stiffness's first column
    /// (k_ξξ, k_ηξ) alone: a force ([`Need::Force`]) takes that column and the damping; a
    /// tangent ([`Need::Tangent`]) the whole stiffness (for K_T) with the derivatives of its
    /// first column, and the damping with its derivatives; the tangent off the centre
    /// ([`Need::Slopes`]) that column and the damping with their derivatives. The curves are evaluated only
    /// where asked ([`super::table_bank::BankPoint`]), by the arithmetic of a full
    /// evaluation: every entry computed is the same to the last bit whatever `need`.
    // always inlined: `need` is then a constant, and each coefficient's path is decided by
    // the compiler, not at every evaluation
    #[inline(always)]
    #[allow(clippy::type_complexity)]
    fn local(&self, eps: f64, psi: (f64, f64), kscale: f64, need: Need) -> ([Matrix2<f64>; 3], [Matrix2<f64>; 3]) {
        use Coefficient as K;
        let model = LocalModel {
            pads: self.pads,
            first_pivot: self.first_pivot,
            variant: self.variant,
        };
        let bank = self.bank.as_ref().map(|b| b.at(eps));
        // (a macro, not a closure: each coefficient's call is inlined with its constants)
        macro_rules! at {
            ($coef:expr, $slope:expr) => {
                self.coefficient(bank.as_ref(), &model, eps, psi, kscale, $coef, $slope)
            };
        }
        let (tangent, whole) = (need != Need::Force, need == Need::Tangent);
        // value, ∂/∂ε, ∂/∂α of each coefficient
        let (kxx, kex) = (at!(K::Kxixi, tangent), at!(K::Ketaxi, tangent));
        let (kxe, kee) = if whole {
            (at!(K::Kxieta, false), at!(K::Ketaeta, false))
        } else {
            ([0.0; 3], [0.0; 3])
        };
        let (cxx, cxe, cex, cee) = (
            at!(K::Cxixi, tangent),
            at!(K::Cxieta, tangent),
            at!(K::Cetaxi, tangent),
            at!(K::Cetaeta, tangent),
        );
        // Coefficient::index: ξξ (0, 0), ξη (0, 1), ηξ (1, 0), ηη (1, 1)
        (
            std::array::from_fn(|j| Matrix2::new(kxx[j], kxe[j], kex[j], kee[j])),
            std::array::from_fn(|j| Matrix2::new(cxx[j], cxe[j], cex[j], cee[j])),
        )
    }

    /// Coefficient `coef`'s value (stiffness scaled by `kscale`) and, with `slope`, its ε-
    /// and α-derivatives (else 0) at ε and the N-pad phase `psi`, from the curves' bank point
    /// (or the curves one by one where they have no bank).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the local model's inputs, one per physical quantity
    fn coefficient(
        &self,
        bank: Option<&BankPoint<'_>>,
        model: &LocalModel,
        eps: f64,
        (cp, sp): (f64, f64),
        kscale: f64,
        coef: Coefficient,
        slope: bool,
    ) -> [f64; 3] {
        let ci = coef as usize;
        let stiff = coef.is_stiffness();
        let secant = stiff || self.secant_damping;
        let ((kp, dkp), (km, dkm)) = match bank {
            Some(at) if secant => (at.secant(2 * ci, slope), at.secant(2 * ci + 1, slope)),
            Some(at) => (at.plain(2 * ci, slope), at.plain(2 * ci + 1, slope)),
            None => {
                let (cmax, cmin) = (&self.curves.curves[2 * ci], &self.curves.curves[2 * ci + 1]);
                if secant {
                    (cmax.secant(eps), cmin.secant(eps))
                } else {
                    (cmax.eval(eps), cmin.eval(eps))
                }
            }
        };
        let (v, dv, da) = model.eval(coef, kp, km, dkp, dkm, cp, sp);
        let s = if stiff { kscale } else { 1.0 };
        if slope {
            [v * s, dv * s, da * s]
        } else {
            [v * s, 0.0, 0.0]
        }
    }

    /// The journal's polar state at displacement `e`: |e|, ε, whether it is centred, the
    /// load angle's direction u = e/|e| (α = θ₀ at the centre) and the N-pad phase.
    #[inline]
    fn polar(&self, e: [f64; 2]) -> Polar {
        let r = Vector2::new(e[0], e[1]).norm();
        let cb = self.clearance;
        let centred = r <= 1e-12 * cb;
        let ph = self.phase();
        let (ca, sa) = if centred { (ph.c0, ph.s0) } else { (e[0] / r, e[1] / r) };
        let psi = if centred { (1.0, 0.0) } else { ph.at(ca, sa) };
        Polar {
            r,
            eps: r / cb,
            centred,
            ca,
            sa,
            psi,
        }
    }

    /// The local force f = −(K[:,0] |e| + C w), w = T v, with T = T(α) ([PaperA, eqs. 12–13]),
    /// and the fixed-frame force Tᵀ f.
    #[inline]
    fn film_force(
        p: &Polar,
        k: &Matrix2<f64>,
        c: &Matrix2<f64>,
        t: &Matrix2<f64>,
        vv: &Vector2<f64>,
    ) -> [Vector2<f64>; 2] {
        let w = t * vv;
        let kcol = Vector2::new(k[(0, 0)], k[(1, 0)]);
        let f_loc = -(kcol * p.r + c * w);
        [f_loc, t.transpose() * f_loc]
    }

    /// [`JournalForce::evaluate`]: force, tangent, load angle and the fixed-frame matrices.
    #[inline]
    fn state(&self, e: [f64; 2], v: [f64; 2], omega: f64) -> BearingState {
        let (t, centred, k_fixed, c_fixed) = self.tangent(e, v, omega, Need::Tangent);
        let alpha = if centred { self.first_pivot } else { e[1].atan2(e[0]) };
        BearingState {
            force: t.force,
            dfde: t.dfde,
            dfdv: t.dfdv,
            eps: t.eps,
            alpha,
            k_fixed,
            c_fixed,
            out_of_range: t.eps > self.curves.eps_max,
        }
    }

    /// Force, tangent and ε ([`JournalForce::evaluate_tangent`]), whether the journal is
    /// centred, and the fixed-frame K_T and C_T: what [`TiltingPadForce::state`] takes, the
    /// load angle aside (a tangent needs none: its direction is e/|e|). `need` is
    /// [`Need::Tangent`], or [`Need::Slopes`] for a caller that drops K_T: off the centre
    /// the tangent takes the stiffness's first column alone, and K_T is then that column's.
    // always inlined: `need` is then a constant, and a caller that drops K_T does not compute it
    #[inline(always)]
    fn tangent(
        &self,
        e: [f64; 2],
        v: [f64; 2],
        omega: f64,
        need: Need,
    ) -> (JournalTangent, bool, Matrix2<f64>, Matrix2<f64>) {
        let vv = Vector2::new(v[0], v[1]);
        let p = self.polar(e);
        let (r, eps, cb) = (p.r, p.eps, self.clearance);
        let (ca, sa) = (p.ca, p.sa);
        let kscale = omega / self.curves.omega_ref;
        let (k, c) = self.local(eps, p.psi, kscale, need);
        let (t, dt) = rot(sa, ca);
        let w = t * vv;
        let kcol = Vector2::new(k[0][(0, 0)], k[0][(1, 0)]);
        let [f_loc, force] = Self::film_force(&p, &k[0], &c[0], &t, &vv);
        // the centre's tangent is −K_T, of the whole stiffness
        let k_whole = if need == Need::Slopes && p.centred {
            self.local(eps, p.psi, kscale, Need::Tangent).0[0]
        } else {
            k[0]
        };
        let k_fixed = t.transpose() * k_whole * t;
        let c_fixed = t.transpose() * c[0] * t;
        let (dfde, dfdv) = if p.centred {
            // Limit at e = 0 along α = θ₀: only the r-derivative of the stiffness term and
            // the damping's ε-derivative contribute; the force is −K_T(0) e − C_T v to first order.
            (-k_fixed, -c_fixed)
        } else {
            let u = Vector2::new(ca, sa);
            let n = Vector2::new(-sa, ca);
            let dkcol_de = Vector2::new(k[1][(0, 0)], k[1][(1, 0)]);
            let dkcol_da = Vector2::new(k[2][(0, 0)], k[2][(1, 0)]);
            let df_loc_dr = -(kcol + dkcol_de * (r / cb) + c[1] * w / cb);
            let df_loc_da = -(dkcol_da * r + c[2] * w + c[0] * (dt * vv));
            let df_dr = t.transpose() * df_loc_dr;
            let df_da = dt.transpose() * f_loc + t.transpose() * df_loc_da;
            (df_dr * u.transpose() + df_da * n.transpose() / r, -c_fixed)
        };
        let tangent = JournalTangent {
            force: [force[0], force[1]],
            dfde,
            dfdv,
            eps,
        };
        (tangent, p.centred, k_fixed, c_fixed)
    }

    /// [`JournalForce::evaluate_force`]: the force of [`TiltingPadForce::state`] from the
    /// coefficients it needs alone (no tangent, no load angle, no fixed-frame matrices).
    #[inline]
    fn force_only(&self, e: [f64; 2], v: [f64; 2], omega: f64) -> ([f64; 2], f64) {
        let vv = Vector2::new(v[0], v[1]);
        let p = self.polar(e);
        let kscale = omega / self.curves.omega_ref;
        let (k, c) = self.local(p.eps, p.psi, kscale, Need::Force);
        let (t, _) = rot(p.sa, p.ca);
        let [_, force] = Self::film_force(&p, &k[0], &c[0], &t, &vv);
        ([force[0], force[1]], p.eps)
    }
}

/// What [`TiltingPadForce::local`] evaluates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Need {
    /// The coefficients that act in the force (the stiffness's first column, the damping).
    Force,
    /// Every coefficient, with the derivatives the tangent takes.
    Tangent,
    /// The coefficients of the force with the derivatives the tangent takes (the tangent
    /// off the centre: the rest of the stiffness meets no displacement).
    Slopes,
}

/// The journal's displacement in polar form ([`TiltingPadForce::polar`]).
#[derive(Clone, Copy, Debug)]
struct Polar {
    /// |e| [m] and ε = |e|/c_b.
    r: f64,
    eps: f64,
    /// |e| ≤ 10⁻¹² c_b: the load angle is taken as θ₀.
    centred: bool,
    /// cos α, sin α.
    ca: f64,
    sa: f64,
    /// (cos ψ, sin ψ), ψ = N(α − θ₀).
    psi: (f64, f64),
}

/// T(α) of [PaperA, eq. 11] and dT/dα from s = sin α, c = cos α.
#[inline]
fn rot(s: f64, c: f64) -> (Matrix2<f64>, Matrix2<f64>) {
    (Matrix2::new(c, s, -s, c), Matrix2::new(-s, c, -c, -s))
}

impl JournalForce for TiltingPadForce {
    fn fingerprint(&self, h: &mut crate::bytes::Fingerprint) {
        use super::fit::Curve;
        let c = &self.curves;
        h.f64(c.omega_ref);
        h.f64(c.eps_max);
        for curve in &c.curves {
            match curve {
                Curve::Table(t) => {
                    let (x, y) = t.nodes();
                    h.f64s(x);
                    h.f64s(y);
                }
                Curve::Exp(f) => {
                    for v in [f.a, f.b, f.c, f.d] {
                        h.f64(v);
                    }
                }
            }
        }
        h.u64(self.pads as u64);
        h.f64(self.first_pivot);
        h.f64(self.clearance);
        h.str(&format!("{:?}", self.variant));
        h.u64(u64::from(self.secant_damping));
    }

    fn evaluate(&self, e: [f64; 2], v: [f64; 2], omega: f64) -> BearingState {
        self.state(e, v, omega)
    }

    fn evaluate_force(&self, e: [f64; 2], v: [f64; 2], omega: f64) -> ([f64; 2], f64) {
        self.force_only(e, v, omega)
    }

    fn evaluate_tangent(&self, e: [f64; 2], v: [f64; 2], omega: f64) -> JournalTangent {
        self.tangent(e, v, omega, Need::Slopes).0
    }

    fn eps_max(&self) -> f64 {
        self.curves.eps_max
    }

    fn pad_forces(&self, e: [f64; 2], omega: f64, out: &mut Vec<f64>) {
        match &self.pad_table {
            Some(t) => {
                let r = e[0].hypot(e[1]);
                let alpha = if r <= 1e-12 * self.clearance {
                    self.first_pivot
                } else {
                    e[1].atan2(e[0])
                };
                t.evaluate(r / self.clearance, alpha, omega, out);
            }
            None => out.clear(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bearing::coefficients::LoadAngle;
    use crate::bearing::fit::ExpFit;

    fn synthetic(variant: Variant) -> TiltingPadForce {
        // Distinct, smooth K± curves for all 16 (values of the size of the Paper A bearing).
        let fits: Vec<ExpFit> = (0..16)
            .map(|i| {
                let s = if (i / 2) % 4 == 1 || (i / 2) % 4 == 2 {
                    0.05
                } else {
                    1.0
                };
                let base = if i < 8 { 4e5 } else { 1e3 };
                ExpFit {
                    a: base * s * (1.0 + 0.1 * i as f64),
                    b: 0.5 + 0.05 * i as f64,
                    c: base * s * 0.01 * (1 + i % 2) as f64,
                    d: 5.0 + 0.1 * i as f64,
                }
            })
            .collect();
        let cs = CurveSet::from_fits(&fits, 200.0, 0.95, "synthetic").unwrap();
        TiltingPadForce::new(cs, 8, 0.1, 1.3e-4, variant).unwrap()
    }

    #[test]
    fn tangent_matches_finite_differences_for_every_variant() {
        let variants = [
            Variant::default(),
            Variant {
                load_angle: LoadAngle::Max,
                ..Variant::default()
            },
            Variant {
                cross_damping: false,
                ..Variant::default()
            },
            Variant {
                cross_stiffness: false,
                load_angle: LoadAngle::Min,
                cross_damping: true,
            },
        ];
        for (iv, var) in variants.into_iter().enumerate() {
            for secant_damping in [false, true] {
                let mut f = synthetic(var);
                f.secant_damping = secant_damping;
                let omega = 180.0;
                for (e, v) in [
                    ([0.3e-4, 0.7e-4], [0.01, -0.02]),
                    ([-0.9e-4, 0.2e-4], [-0.005, 0.015]),
                    ([1e-7, -2e-7], [0.02, 0.0]),
                ] {
                    let s = f.evaluate(e, v, omega);
                    let (he, hv) = (1e-10, 1e-6);
                    for j in 0..2 {
                        let (mut ep, mut em, mut vp, mut vm) = (e, e, v, v);
                        ep[j] += he;
                        em[j] -= he;
                        vp[j] += hv;
                        vm[j] -= hv;
                        let (fp, fm) = (f.evaluate(ep, v, omega).force, f.evaluate(em, v, omega).force);
                        let (gp, gm) = (f.evaluate(e, vp, omega).force, f.evaluate(e, vm, omega).force);
                        for i in 0..2 {
                            let de = (fp[i] - fm[i]) / (2.0 * he);
                            let dv = (gp[i] - gm[i]) / (2.0 * hv);
                            let se = s.dfde.norm();
                            let sv = s.dfdv.norm();
                            assert!(
                                (s.dfde[(i, j)] - de).abs() < 2e-5 * se,
                                "variant {iv}: dF{i}/de{j} {} vs {de}",
                                s.dfde[(i, j)]
                            );
                            assert!(
                                (s.dfdv[(i, j)] - dv).abs() < 1e-7 * sv,
                                "variant {iv}: dF{i}/dv{j} {} vs {dv}",
                                s.dfdv[(i, j)]
                            );
                        }
                    }
                }
            }
        }
    }

    /// The bits of every number of a state (NaN and the sign of zero included).
    fn bits(s: &BearingState) -> Vec<u64> {
        let mut v: Vec<f64> = vec![s.force[0], s.force[1], s.eps, s.alpha];
        for m in [&s.dfde, &s.dfdv, &s.k_fixed, &s.c_fixed] {
            v.extend(m.iter());
        }
        v.iter()
            .map(|x| x.to_bits())
            .chain([u64::from(s.out_of_range)])
            .collect()
    }

    #[test]
    fn the_bank_and_the_force_alone_equal_the_curve_by_curve_law_to_the_last_bit() {
        // the synthetic fits sampled on a graded grid: 16 tables on one grid, a bank
        let fits = synthetic(Variant::default()).curves;
        let rows: Vec<[f64; 17]> = (0..30)
            .map(|i| {
                let eps = 0.95 * (1.0 - (1.0 - i as f64 / 29.0).powi(2));
                let mut row = [eps; 17];
                for (c, curve) in fits.curves.iter().enumerate() {
                    row[c + 1] = curve.eval(eps).0;
                }
                row
            })
            .collect();
        let cs = CurveSet::from_table(&rows, 200.0, "synthetic table").unwrap();
        let variants = [
            Variant::default(),
            Variant {
                load_angle: LoadAngle::Max,
                ..Variant::default()
            },
            Variant {
                cross_stiffness: false,
                load_angle: LoadAngle::Min,
                cross_damping: false,
            },
        ];
        let mut n = 0;
        for var in variants {
            for secant_damping in [false, true] {
                let mut banked = TiltingPadForce::new(cs.clone(), 8, 0.1, 1.3e-4, var).unwrap();
                banked.secant_damping = secant_damping;
                assert!(banked.bank.is_some());
                let mut plain = banked.clone();
                plain.bank = None;
                for k in 0..400 {
                    let (a, rho) = (0.37 * k as f64, [0.0, 1e-17, 1e-11, 0.4, 0.8, 0.9999, 1.2][k % 7]);
                    let r = rho * 1.3e-4;
                    let e = [r * a.cos(), r * a.sin()];
                    let v = [0.02 * (0.3 * k as f64).sin(), -0.01 * (0.7 * k as f64).cos()];
                    let omega = [180.0, -50.0, 0.0][k % 3];
                    let s = plain.evaluate(e, v, omega);
                    assert_eq!(bits(&banked.evaluate(e, v, omega)), bits(&s), "ε = {rho}, α = {a}");
                    for law in [&banked, &plain] {
                        let t = law.evaluate_tangent(e, v, omega);
                        let mut tangent_bits = vec![t.force[0], t.force[1], t.eps];
                        tangent_bits.extend(t.dfde.iter().chain(t.dfdv.iter()));
                        let mut state_bits = vec![s.force[0], s.force[1], s.eps];
                        state_bits.extend(s.dfde.iter().chain(s.dfdv.iter()));
                        assert_eq!(
                            tangent_bits.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                            state_bits.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                            "tangent alone at ε = {rho}, α = {a}"
                        );
                        let (f, eps) = law.evaluate_force(e, v, omega);
                        assert_eq!(
                            [f[0].to_bits(), f[1].to_bits(), eps.to_bits()],
                            [s.force[0].to_bits(), s.force[1].to_bits(), s.eps.to_bits()],
                            "force alone at ε = {rho}, α = {a}"
                        );
                    }
                    n += 1;
                }
            }
        }
        assert_eq!(n, 2400);
    }

    #[test]
    fn the_pad_phase_without_trigonometry_is_the_angle_n_alpha_minus_n_theta0() {
        for pads in 1..=32 {
            for theta0 in [0.0, 0.1, -2.3] {
                let ph = PivotPhase::new(pads, theta0);
                for k in 0..50 {
                    let alpha = -3.1 + 0.1237 * k as f64;
                    let (cp, sp) = ph.at(alpha.cos(), alpha.sin());
                    let psi = pads as f64 * (alpha - theta0);
                    assert!(
                        (cp - psi.cos()).abs() < 1e-13 && (sp - psi.sin()).abs() < 1e-13,
                        "N = {pads}, θ₀ = {theta0}, α = {alpha}: ({cp}, {sp}) against ψ = {psi}"
                    );
                }
            }
        }
    }

    #[test]
    fn force_is_secant_stiffness_times_displacement_and_frame_invariant() {
        let f = synthetic(Variant::default());
        let e = [0.5e-4, -0.4e-4];
        let s = f.evaluate(e, [0.0, 0.0], 200.0);
        let kf = s.k_fixed * Vector2::new(e[0], e[1]);
        assert!((s.force[0] + kf[0]).abs() < 1e-12 * kf.norm() && (s.force[1] + kf[1]).abs() < 1e-12 * kf.norm());
        // one pad pitch further the same local force, rotated by the pitch
        let p = 2.0 * std::f64::consts::PI / 8.0;
        let (sn, cs) = p.sin_cos();
        let e2 = [cs * e[0] - sn * e[1], sn * e[0] + cs * e[1]];
        let s2 = f.evaluate(e2, [0.0, 0.0], 200.0);
        let rf = [cs * s.force[0] - sn * s.force[1], sn * s.force[0] + cs * s.force[1]];
        assert!((s2.force[0] - rf[0]).abs() < 1e-10 * kf.norm() && (s2.force[1] - rf[1]).abs() < 1e-10 * kf.norm());
        // stiffness scales with the speed, damping does not
        let s3 = f.evaluate(e, [0.01, 0.0], 100.0);
        let s4 = f.evaluate(e, [0.01, 0.0], 200.0);
        assert!((s3.k_fixed * 2.0 - s4.k_fixed).norm() < 1e-9 * s4.k_fixed.norm());
        assert_eq!(s3.c_fixed, s4.c_fixed);
    }
}

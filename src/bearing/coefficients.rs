//! Local-frame coefficients of an N-pad bearing with their periodic load-angle dependence,
//! [PaperA, eqs. 1–8] ([Lic, eqs. 2.1–2.8]), written for any N.
//!
//! Rotating the journal position by one pad pitch 2π/N maps the bearing onto itself, so in
//! the local frame (ξ along the journal displacement, η across) every coefficient is
//! periodic in the load angle with period 2π/N. Paper A keeps the first harmonic, with
//! ψ = N (α − θ₀) (θ₀ the first peg; α = θ₀ is load on pad, α = θ₀ + π/N load between pads):
//!
//!   k_ξξ = (K⁺+K⁻)/2 + (K⁺−K⁻)/2 · cos ψ,   k_ξη = (K⁺+K⁻)/2 − (K⁺−K⁻)/2 · sin ψ,
//!   k_ηξ = (K⁺+K⁻)/2 − (K⁺−K⁻)/2 · sin ψ,   k_ηη = (K⁺+K⁻)/2 − (K⁺−K⁻)/2 · cos ψ,
//!
//! and the same four for damping, each coefficient with its own K⁺ = k^max(ε) and
//! K⁻ = k^min(ε). (The signs of the sine and cosine
//! terms only decide which of the pair is called "max": [`crate::bearing::map`] projects the
//! pad solver's coefficients onto exactly these shapes, so the pair is consistent with them.
//! The direct terms are extremal at load-on-pad and load-between-pads, the cross terms
//! vanish there for a symmetric pad set — both shown by the pad solver.)

/// One of the eight local coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coefficient {
    Kxixi = 0,
    Kxieta = 1,
    Ketaxi = 2,
    Ketaeta = 3,
    Cxixi = 4,
    Cxieta = 5,
    Cetaxi = 6,
    Cetaeta = 7,
}

impl Coefficient {
    pub const ALL: [Coefficient; 8] = [
        Coefficient::Kxixi,
        Coefficient::Kxieta,
        Coefficient::Ketaxi,
        Coefficient::Ketaeta,
        Coefficient::Cxixi,
        Coefficient::Cxieta,
        Coefficient::Cetaxi,
        Coefficient::Cetaeta,
    ];

    pub fn name(self) -> &'static str {
        [
            "k_xixi", "k_xieta", "k_etaxi", "k_etaeta", "c_xixi", "c_xieta", "c_etaxi", "c_etaeta",
        ][self as usize]
    }

    #[inline]
    pub fn is_stiffness(self) -> bool {
        (self as usize) < 4
    }

    /// Shape function s(ψ) of [PaperA, eqs. 1–8] and its derivative ds/dψ.
    #[inline]
    pub fn shape(self, cos_psi: f64, sin_psi: f64) -> (f64, f64) {
        match (self as usize) % 4 {
            0 => (cos_psi, -sin_psi),
            1 | 2 => (-sin_psi, -cos_psi),
            _ => (-cos_psi, sin_psi),
        }
    }

    /// Row and column (0 = ξ, 1 = η) in the 2×2 matrix.
    pub fn index(self) -> (usize, usize) {
        match (self as usize) % 4 {
            0 => (0, 0),
            1 => (0, 1),
            2 => (1, 0),
            _ => (1, 1),
        }
    }
}

/// k^max and k^min of the eight coefficients at one eccentricity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MaxMin {
    pub max: [f64; 8],
    pub min: [f64; 8],
}

/// Which simplification of the local model is used (the cases of Paper A Figs. 10-11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LoadAngle {
    /// Eqs. (1)-(8): periodic in the load angle.
    Dependent,
    /// Load-angle independent, every coefficient at its k^max(ε).
    Max,
    /// Load-angle independent, every coefficient at its k^min(ε).
    Min,
}

impl LoadAngle {
    pub fn from_index(i: i64) -> Option<Self> {
        match i {
            0 => Some(LoadAngle::Dependent),
            1 => Some(LoadAngle::Max),
            2 => Some(LoadAngle::Min),
            _ => None,
        }
    }
}

/// Model variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    pub load_angle: LoadAngle,
    /// Keep k_ξη, k_ηξ.
    pub cross_stiffness: bool,
    /// Keep c_ξη, c_ηξ.
    pub cross_damping: bool,
}

impl Default for Variant {
    fn default() -> Self {
        Variant {
            load_angle: LoadAngle::Dependent,
            cross_stiffness: true,
            cross_damping: true,
        }
    }
}

/// Local model evaluation: coefficient value and its partial derivatives in ε and α from the
/// max/min curves (values and ε-derivatives).
#[derive(Clone, Copy, Debug)]
pub struct LocalModel {
    pub pads: usize,
    pub first_pivot: f64,
    pub variant: Variant,
}

impl LocalModel {
    /// Value, ∂/∂ε and ∂/∂α of coefficient `c` from K± and dK±/dε at load angle α.
    #[inline]
    #[allow(clippy::too_many_arguments)] // the local model's inputs, one per physical quantity
    pub fn eval(
        &self,
        c: Coefficient,
        kp: f64,
        km: f64,
        dkp: f64,
        dkm: f64,
        cos_psi: f64,
        sin_psi: f64,
    ) -> (f64, f64, f64) {
        let cross = matches!(
            c,
            Coefficient::Kxieta | Coefficient::Ketaxi | Coefficient::Cxieta | Coefficient::Cetaxi
        );
        if cross
            && ((c.is_stiffness() && !self.variant.cross_stiffness)
                || (!c.is_stiffness() && !self.variant.cross_damping))
        {
            return (0.0, 0.0, 0.0);
        }
        match self.variant.load_angle {
            LoadAngle::Max => (kp, dkp, 0.0),
            LoadAngle::Min => (km, dkm, 0.0),
            LoadAngle::Dependent => {
                let (s, ds) = c.shape(cos_psi, sin_psi);
                let mean = 0.5 * (kp + km);
                let amp = 0.5 * (kp - km);
                let v = mean + amp * s;
                let dv = 0.5 * (dkp + dkm) + 0.5 * (dkp - dkm) * s;
                (v, dv, amp * ds * self.pads as f64)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_match_paper_a_extremes() {
        // load on pad (ψ = 0): direct ξξ at max, ηη at min, cross at the mean.
        let m = LocalModel {
            pads: 8,
            first_pivot: 0.0,
            variant: Variant::default(),
        };
        let (kp, km) = (3.0, 1.0);
        assert_eq!(m.eval(Coefficient::Kxixi, kp, km, 0.0, 0.0, 1.0, 0.0).0, 3.0);
        assert_eq!(m.eval(Coefficient::Ketaeta, kp, km, 0.0, 0.0, 1.0, 0.0).0, 1.0);
        assert_eq!(m.eval(Coefficient::Kxieta, kp, km, 0.0, 0.0, 1.0, 0.0).0, 2.0);
        // load between pads (ψ = π): the other way round.
        assert_eq!(m.eval(Coefficient::Kxixi, kp, km, 0.0, 0.0, -1.0, 0.0).0, 1.0);
        // ∂/∂α by a finite difference in α, N = 8
        let a: f64 = 0.1;
        let f = |a: f64| {
            m.eval(Coefficient::Cxieta, kp, km, 0.0, 0.0, (8.0 * a).cos(), (8.0 * a).sin())
                .0
        };
        let d = m
            .eval(Coefficient::Cxieta, kp, km, 0.0, 0.0, (8.0 * a).cos(), (8.0 * a).sin())
            .2;
        assert!((d - (f(a + 1e-6) - f(a - 1e-6)) / 2e-6).abs() < 1e-6);
    }
}

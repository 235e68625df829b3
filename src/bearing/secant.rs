//! Secant ("equivalent") linearisation of an eccentricity-dependent coefficient,
//! [PaperA, eq. 10] ([Lic, Fig. 2.4]):
//!
//!   k_eq(ε, α) = (1/ε) ∫₀^ε k(ζ, α) dζ.
//!
//! Why: along a ray of fixed load angle the film force grows as F(ε) = c_b ∫₀^ε k(ζ) dζ when k
//! is the tangent stiffness dF/de, so F = k_eq · e: the secant stiffness times the
//! displacement is the force, which the equation of motion M ü + C u̇ + K u = F needs.
//! Because [PaperA, eqs. 1–8] are linear in K⁺ and K⁻, k_eq has the same form with K⁺_eq, K⁻_eq.
//!
//! For the time-domain tangent the derivative is d k_eq/dε = (k(ε) − k_eq(ε))/ε, with the
//! limit k'(0)/2 at ε → 0.

/// Secant value and derivative from the integral S = ∫₀^ε k, the value k(ε) and the values
/// k(0), k'(0) used below ε = 1e-6.
#[inline]
pub fn from_integral(eps: f64, integral: f64, k: f64, k0: f64, dk0: f64) -> (f64, f64) {
    let keq = value_from_integral(eps, integral, k0, dk0);
    if eps.abs() < 1e-6 {
        (keq, 0.5 * dk0)
    } else {
        (keq, (k - keq) / eps)
    }
}

/// The secant value of [`from_integral`] alone (a force needs no derivative, nor k(ε)).
#[inline]
pub fn value_from_integral(eps: f64, integral: f64, k0: f64, dk0: f64) -> f64 {
    if eps.abs() < 1e-6 {
        k0 + 0.5 * dk0 * eps
    } else {
        integral / eps
    }
}

/// Secant by composite Simpson quadrature of any k(ζ) (reference for the tests).
pub fn by_quadrature(k: impl Fn(f64) -> f64, eps: f64, n: usize) -> f64 {
    if eps == 0.0 {
        return k(0.0);
    }
    let n = n + n % 2;
    let h = eps / n as f64;
    let mut s = k(0.0) + k(eps);
    for i in 1..n {
        s += k(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0 / eps
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn secant_of_linear_stiffness_is_half_way() {
        // k = k0 (1 + ε): F = k0 (ε + ε²/2) c, k_eq = k0 (1 + ε/2)
        let k = |e: f64| 2.0 * (1.0 + e);
        assert!((by_quadrature(k, 0.6, 10) - 2.0 * 1.3).abs() < 1e-12);
        let (v, d) = from_integral(0.6, 2.0 * (0.6 + 0.18), k(0.6), 2.0, 2.0);
        assert!((v - 2.6).abs() < 1e-12 && (d - 1.0).abs() < 1e-12);
    }
}

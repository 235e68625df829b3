//! Saturation of the air-gap flux density ([Lic, ch. 4.3.1]).
//!
//! The thesis only states the effect: where the gap narrows, the iron saturates and leakage
//! grows, so the flux density — and with it the pull — cannot grow without bound; it flattens
//! (and with heavy saturation may even fall, Dorrell 1999). "Many studies include the effect
//! of saturation by modifying the expression of the magnetic flux density" (ch. 4.3.1).
//! This module does exactly that in the simplest documented form: the local amplitude of the
//! fundamental flux density is limited,
//!
//! B̂(α) = min(B₀ δ₀/δ(α), B_sat),
//!
//! so the local normal stress never exceeds B_sat²/(2μ₀). With B_sat > B₀ the field, the
//! preload and the tangent stiffness at the nominal gap are unchanged (the limit is not
//! reached near δ₀), so the linear law stays consistent with it; the pull flattens once the
//! smallest gap is below δ₀·B₀/B_sat. The limit is a model assumption, not a material law.

/// Flux-density limit of the air-gap field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Saturation {
    /// Unsaturated: B̂ = B₀ δ₀/δ.
    None,
    /// Amplitude limited to B_sat [T].
    Limit(f64),
}

impl Saturation {
    /// From the parameter value: 0 = off, otherwise the limit in T.
    pub fn from_value(b_sat: f64) -> Self {
        if b_sat > 0.0 {
            Saturation::Limit(b_sat)
        } else {
            Saturation::None
        }
    }

    /// Local amplitude of the fundamental flux density for the unsaturated amplitude `b`.
    pub fn apply(self, b: f64) -> f64 {
        match self {
            Saturation::None => b,
            Saturation::Limit(bs) => b.min(bs),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limit_only_above_the_saturation_value() {
        let s = Saturation::from_value(1.2);
        assert_eq!(s.apply(0.7), 0.7);
        assert_eq!(s.apply(1.5), 1.2);
        assert_eq!(Saturation::from_value(0.0).apply(9.0), 9.0);
    }
}

//! The 16 k^max/k^min(ε) tables of a tilting-pad force law ([`super::map::CurveSet`]) when they
//! share one ε grid (the pad solver's map, a user table): evaluated together, with one segment
//! search and one cubic Hermite basis for all of them ([`HermiteBasis`]) instead of one per
//! table, and the nodes of the 16 tables side by side in memory.
//!
//! Every value is computed by the same arithmetic, in the same order, as the table's own
//! [`Pchip::eval_full`] and [`Pchip::secant`]: the bank is a faster evaluation of the same
//! curves, equal to the last bit (tested below).

use super::fit::{Curve, HermiteBasis, Pchip};
use super::secant;

/// Number of curves of a tilting-pad law (k^max and k^min of eight coefficients).
pub const CURVES: usize = 16;

/// The 16 tables on their shared grid: node j of curve c at index j·16 + c.
#[derive(Clone, Debug, PartialEq)]
pub struct TableBank {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
    cum: Vec<f64>,
}

/// Every curve at one ε: value, ε-derivative and ∫₀^ε (the last two only where asked).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BankValues {
    pub v: [f64; CURVES],
    pub dv: [f64; CURVES],
    pub int: [f64; CURVES],
}

impl TableBank {
    /// The bank of `curves` when they are 16 tables on one grid (else `None`: the curves are
    /// evaluated one by one).
    pub fn of(curves: &[Curve]) -> Option<Self> {
        if curves.len() != CURVES {
            return None;
        }
        let tables: Vec<&Pchip> = curves
            .iter()
            .map(|c| match c {
                Curve::Table(t) => Some(t),
                Curve::Exp(_) => None,
            })
            .collect::<Option<_>>()?;
        let x = tables[0].parts().0;
        if tables.iter().any(|t| t.parts().0 != x) {
            return None;
        }
        let n = x.len();
        let gather = |k: usize| -> Vec<f64> {
            (0..n * CURVES)
                .map(|idx| {
                    let p = tables[idx % CURVES].parts();
                    [p.1, p.2, p.3][k][idx / CURVES]
                })
                .collect()
        };
        Some(TableBank {
            x: x.to_vec(),
            y: gather(0),
            m: gather(1),
            cum: gather(2),
        })
    }

    /// Every curve at ε = `e`: values, derivatives and integrals ([`Pchip::eval_full`]).
    #[inline]
    pub fn eval(&self, e: f64) -> BankValues {
        let b = HermiteBasis::at(&self.x, e);
        let (lo, hi) = (b.i * CURVES, (b.i + 1) * CURVES);
        let (y0, y1) = (&self.y[lo..lo + CURVES], &self.y[hi..hi + CURVES]);
        let (m0, m1) = (&self.m[lo..lo + CURVES], &self.m[hi..hi + CURVES]);
        let cum = &self.cum[lo..lo + CURVES];
        let mut out = BankValues {
            v: [0.0; CURVES],
            dv: [0.0; CURVES],
            int: [0.0; CURVES],
        };
        for c in 0..CURVES {
            let [v, dv, iv] = b.combine(y0[c], y1[c], m0[c], m1[c]);
            out.v[c] = v;
            out.dv[c] = dv;
            out.int[c] = cum[c] + iv;
        }
        out
    }

    /// Curve `c` as [`Pchip::eval`] (value, derivative) from [`TableBank::eval`]'s values.
    #[inline]
    pub fn plain(&self, at: &BankValues, c: usize) -> (f64, f64) {
        (at.v[c], at.dv[c])
    }

    /// Curve `c` as [`Pchip::secant`] at `e` from [`TableBank::eval`]'s values.
    #[inline]
    pub fn secant(&self, at: &BankValues, c: usize, e: f64) -> (f64, f64) {
        secant::from_integral(e, at.int[c], at.v[c], self.y[c], self.m[c])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tables(shift: f64) -> Vec<Curve> {
        let x: Vec<f64> = (0..20).map(|i| 0.9 * (i as f64 / 19.0).powf(1.2)).collect();
        (0..CURVES)
            .map(|c| {
                let y: Vec<f64> = x
                    .iter()
                    .map(|e| (1.0 + c as f64) * 1e5 / (1.0 - e * e + shift).powi(2) - 3e3 * (c as f64 * e).sin())
                    .collect();
                Curve::Table(Pchip::new(&x, &y).unwrap())
            })
            .collect()
    }

    #[test]
    fn the_bank_equals_every_table_to_the_last_bit() {
        let curves = tables(0.0);
        let bank = TableBank::of(&curves).expect("one grid");
        for k in 0..=1000 {
            // inside, on the nodes, beyond the last node, at and just above zero
            let e = [k as f64 * 0.00097, 0.9 * (7.0f64 / 19.0).powf(1.2), 1e-9, 0.0][k % 4];
            let at = bank.eval(e);
            for (c, curve) in curves.iter().enumerate() {
                let Curve::Table(t) = curve else { unreachable!() };
                assert_eq!(bank.plain(&at, c), t.eval(e), "curve {c} at {e}");
                assert_eq!(bank.secant(&at, c, e), t.secant(e), "secant of curve {c} at {e}");
            }
        }
    }

    #[test]
    fn curves_on_different_grids_or_fits_have_no_bank() {
        let mut curves = tables(0.0);
        let x: Vec<f64> = (0..20).map(|i| 0.05 * i as f64).collect();
        curves[3] = Curve::Table(Pchip::new(&x, &x).unwrap());
        assert!(TableBank::of(&curves).is_none());
        let mut curves = tables(0.0);
        curves[5] = Curve::Exp(super::super::fit::ExpFit {
            a: 1.0,
            b: 0.0,
            c: 0.0,
            d: 0.0,
        });
        assert!(TableBank::of(&curves).is_none());
        assert!(TableBank::of(&tables(0.1)[..15]).is_none());
    }
}

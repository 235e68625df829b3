//! The 16 k^max/k^min(ε) tables of a tilting-pad force law ([`super::map::CurveSet`]) when they
//! share one ε grid (the pad solver's map, a user table): evaluated together, with one segment
//! search and one cubic Hermite basis for all of them ([`HermiteBasis`]) instead of one per
//! table, and the nodes of the 16 tables side by side in memory. Each curve's value,
//! derivative, integral and secant is then computed only where the law asks for it
//! ([`BankPoint`]): a force needs no derivative, a secant stiffness no value.
//!
//! The segment is found through a bucket index over the grid ([`TableBank::segment`]) instead
//! of a binary search: the same segment, in a few comparisons.
//!
//! Every value is computed by the same arithmetic, in the same order, as the table's own
//! [`Pchip::eval_full`] and [`Pchip::secant`]: the bank is a faster evaluation of the same
//! curves, equal to the last bit (tested below).

use super::fit::{Curve, HermiteBasis, Pchip};
use super::secant;

/// Number of curves of a tilting-pad law (k^max and k^min of eight coefficients).
pub const CURVES: usize = 16;

use crate::limits::TABLE_BANK_MAX_BUCKETS;

/// The 16 tables on their shared grid, node by node.
#[derive(Clone, Debug, PartialEq)]
pub struct TableBank {
    x: Vec<f64>,
    nodes: Vec<Node>,
    /// Segment index: bucket k = ⌊ε/Δ⌋ of [0, x_{n−2}) starts in segment `start[k]`.
    start: Vec<usize>,
    /// 1/Δ.
    inv_width: f64,
}

/// One node ε_j of the 16 tables, side by side: what a segment's evaluation fetches.
#[derive(Clone, Debug, PartialEq)]
struct Node {
    /// k(ε_j), k'(ε_j) (the Fritsch–Carlson slope) and ∫₀^{ε_j} k of each curve.
    y: [f64; CURVES],
    m: [f64; CURVES],
    cum: [f64; CURVES],
}

/// Every curve of a [`TableBank`] at one ε: the segment's nodes and the Hermite basis, from
/// which each curve's value, derivative, integral and secant are computed on demand.
#[derive(Clone, Copy, Debug)]
pub struct BankPoint<'a> {
    e: f64,
    basis: HermiteBasis,
    /// The segment's ends.
    lo: &'a Node,
    hi: &'a Node,
    /// The node at ε = 0 (k(0), k'(0): the secant's limit at ε → 0).
    first: &'a Node,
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
        let nodes = (0..n)
            .map(|j| Node {
                y: std::array::from_fn(|c| tables[c].parts().1[j]),
                m: std::array::from_fn(|c| tables[c].parts().2[j]),
                cum: std::array::from_fn(|c| tables[c].parts().3[j]),
            })
            .collect();
        // buckets no wider than the smallest segment below x_{n−2}: one or two segments each
        // (a table starts at ε = 0 and increases strictly, [`Pchip::new`])
        let end = x[n - 2];
        let narrowest = x[..n - 1].windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        let buckets = if end > 0.0 {
            ((end / narrowest).ceil() as usize).clamp(1, TABLE_BANK_MAX_BUCKETS)
        } else {
            1
        };
        let width = if end > 0.0 { end / buckets as f64 } else { 1.0 };
        let start = (0..buckets)
            .map(|k| HermiteBasis::segment(x, k as f64 * width))
            .collect();
        Some(TableBank {
            x: x.to_vec(),
            nodes,
            start,
            inv_width: 1.0 / width,
        })
    }

    /// The segment of ε = `e`, [`HermiteBasis::segment`]'s: from the bucket of ε forward
    /// (and back, where the bucket's rounding put ε just before its start) to
    /// x_i ≤ ε < x_{i+1}; at most the grid's nodes are passed.
    #[inline]
    pub fn segment(&self, e: f64) -> usize {
        let x = &self.x;
        let n = x.len();
        if !(e >= 0.0) || e >= x[n - 2] {
            return HermiteBasis::segment(x, e);
        }
        // 0 ≤ ε < x_{n−2}: the loops stop at the segment of ε, i ≤ n − 3
        let k = ((e * self.inv_width) as usize).min(self.start.len() - 1);
        let mut i = self.start[k];
        while i > 0 && x[i] > e {
            i -= 1;
        }
        while x[i + 1] <= e {
            i += 1;
        }
        i
    }

    /// Every curve at ε = `e` ([`Pchip::eval_full`] and [`Pchip::secant`] of each, on demand).
    // always inlined: what the caller does not ask for (a basis, a curve) is not computed
    #[inline(always)]
    pub fn at(&self, e: f64) -> BankPoint<'_> {
        let i = self.segment(e);
        BankPoint {
            e,
            basis: HermiteBasis::on_segment(&self.x, i, e),
            lo: &self.nodes[i],
            hi: &self.nodes[i + 1],
            first: &self.nodes[0],
        }
    }
}

impl BankPoint<'_> {
    /// Curve `c`'s value k(ε).
    #[inline(always)]
    pub fn value(&self, c: usize) -> f64 {
        let (lo, hi) = (self.lo, self.hi);
        self.basis.value(lo.y[c], hi.y[c], lo.m[c], hi.m[c])
    }

    /// Curve `c`'s derivative dk/dε.
    #[inline(always)]
    pub fn slope(&self, c: usize) -> f64 {
        let (lo, hi) = (self.lo, self.hi);
        self.basis.slope(lo.y[c], hi.y[c], lo.m[c], hi.m[c])
    }

    /// Curve `c`'s integral ∫₀^ε k.
    #[inline(always)]
    pub fn integral(&self, c: usize) -> f64 {
        let (lo, hi) = (self.lo, self.hi);
        lo.cum[c] + self.basis.integral(lo.y[c], hi.y[c], lo.m[c], hi.m[c])
    }

    /// Curve `c` as [`Pchip::eval`] (value, derivative), the derivative only with `slope`
    /// (else 0).
    #[inline(always)]
    pub fn plain(&self, c: usize, slope: bool) -> (f64, f64) {
        (self.value(c), if slope { self.slope(c) } else { 0.0 })
    }

    /// Curve `c` as [`Pchip::secant`] (secant value, its derivative), the derivative only
    /// with `slope` (else 0).
    #[inline(always)]
    pub fn secant(&self, c: usize, slope: bool) -> (f64, f64) {
        if slope {
            secant::from_integral(
                self.e,
                self.integral(c),
                self.value(c),
                self.first.y[c],
                self.first.m[c],
            )
        } else {
            let keq = secant::value_from_integral(self.e, self.integral(c), self.first.y[c], self.first.m[c]);
            (keq, 0.0)
        }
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
            let at = bank.at(e);
            assert_eq!(bank.segment(e), HermiteBasis::segment(&bank.x, e), "segment at {e}");
            for (c, curve) in curves.iter().enumerate() {
                let Curve::Table(t) = curve else { unreachable!() };
                let (v, dv, int) = t.eval_full(e);
                assert_eq!(at.plain(c, true), t.eval(e), "curve {c} at {e}");
                assert_eq!(at.secant(c, true), t.secant(e), "secant of curve {c} at {e}");
                // the parts alone, to the bit
                assert_eq!(
                    (at.value(c), at.slope(c), at.integral(c)),
                    (v, dv, int),
                    "curve {c} at {e}"
                );
                assert_eq!(at.plain(c, false), (v, 0.0), "value of curve {c} at {e}");
                assert_eq!(
                    at.secant(c, false),
                    (t.secant(e).0, 0.0),
                    "secant value of curve {c} at {e}"
                );
            }
        }
    }

    #[test]
    fn the_bucket_index_finds_the_binary_search_segment() {
        // an even grid, a graded one, one whose narrowest segment caps the buckets, two nodes
        let grids: [Vec<f64>; 4] = [
            (0..30).map(|i| i as f64 / 29.0).collect(),
            (0..25)
                .map(|i| 0.95 * (1.0 - (1.0 - i as f64 / 24.0).powi(2)))
                .collect(),
            vec![0.0, 1e-9, 2e-9, 0.3, 0.31, 0.9],
            vec![0.0, 0.5],
        ];
        for x in grids {
            let y: Vec<f64> = x.iter().map(|e| 1.0 + e).collect();
            let curves: Vec<Curve> = (0..CURVES).map(|_| Curve::Table(Pchip::new(&x, &y).unwrap())).collect();
            let bank = TableBank::of(&curves).expect("one grid");
            let mut probes = vec![-1.0, -0.0, f64::NAN, f64::INFINITY, 2.0];
            for &v in &x {
                probes.extend([v, v.next_down(), v.next_up(), 0.5 * v, v + 1e-12]);
            }
            probes.extend((0..2000).map(|k| k as f64 * 0.000_517));
            for e in probes {
                assert_eq!(bank.segment(e), HermiteBasis::segment(&x, e), "ε = {e} on {x:?}");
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

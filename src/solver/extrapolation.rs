//! Extrapolation of co-simulation inputs from their own history: what keeps a zero-order-hold
//! master accurate at large communication steps.
//!
//! A fixed-step (Jacobi) master holds every input over a communication step at its value from
//! the start of the step, so each connection lags by about half a step; around a loop of
//! FMUs the lag acts as negative damping (`docs/electrical.md`, "Coupling accuracy";
//! `docs/studies/frequency-regulation.md`). An FMU that knows an input's values at its last
//! communication points can follow it with the secant instead,
//!
//! u(t) ≈ u_k + u̇_k (t − t_k),  u̇_k = (u_k − u_{k−1})/(t_k − t_{k−1}),
//!
//! which removes the first-order part of the lag (the FMI 2.0 input derivatives,
//! `fmi2SetRealInputDerivatives`, do the same with the master's derivative; an FMU prefers
//! those when the master sets them).
//!
//! # Jumps
//! A step of an input (a load or torque step, a switched field) is not a trend: extrapolating
//! it would overshoot by the whole jump over the next step. A change is treated as a jump, and
//! the input held over the step, when it is both larger than the channel's threshold J and
//! inconsistent with the change before it: |Δ_k| > J and |Δ_k − Δ_{k−1}| > ½|Δ_k| (Δ the
//! change over one communication step, Δ_{k−1} = 0 when unknown). A smooth signal changes
//! consistently from step to step (its second difference is small against its first) and a
//! small change is never a jump, so smooth signals are always extrapolated; after a jump
//! the next change is zero and the input is held again. J = [`JUMP_FRACTION`] of the
//! channel's scale (the larger of |u_k|, |u_{k−1}| and a nominal value per channel).
//!
//! # State
//! The history (the last two points with their changes) is part of the FMU state ([`Extrapolator::save`]):
//! a master that rolls back with `fmi2SetFMUstate` and repeats a step gets the same rates, bit
//! for bit. The first step after the start holds its inputs (no history yet).

use crate::bytes::{BytesError, Reader, Writer};

/// J/scale: the threshold of a jump relative to the channel's scale (1e-3: a 0.1 % change of
/// an input within one communication step that does not continue the previous change).
pub const JUMP_FRACTION: f64 = 1e-3;

/// One recorded point of an input: time, value and the change that led to it (0 when
/// unknown).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Point {
    t: f64,
    u: f64,
    du: f64,
}

/// The history of one input: its last two communication points (`known` of them).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Channel {
    known: u8,
    older: Point,
    newer: Point,
}

/// Rates of several inputs from their history ([module doc](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct Extrapolator {
    channels: Vec<Channel>,
    /// Nominal scale of each channel (a floor of the jump threshold's scale).
    nominal: Vec<f64>,
}

impl Extrapolator {
    /// Channels with these nominal scales (e.g. the rated value of each input).
    pub fn new(nominal: Vec<f64>) -> Self {
        Extrapolator {
            channels: vec![Channel::default(); nominal.len()],
            nominal,
        }
    }

    pub fn len(&self) -> usize {
        self.channels.len()
    }

    pub fn is_empty(&self) -> bool {
        self.channels.is_empty()
    }

    /// Forget the history (a new start).
    pub fn reset(&mut self) {
        for c in &mut self.channels {
            *c = Channel::default();
        }
    }

    /// The rates u̇_k for a step from t with the inputs `u` (zero: hold), then `u` recorded as
    /// the newest point. A step repeated from the same t (a retry after a discarded step)
    /// replaces the newest point and gets its rates from the point before; a time before the
    /// newest point (no state restored) starts the history again. `u.len()` must equal the
    /// number of channels.
    pub fn rates(&mut self, t: f64, u: &[f64]) -> Vec<f64> {
        assert_eq!(u.len(), self.channels.len(), "one value per channel");
        let mut out = vec![0.0; u.len()];
        for (i, (c, &x)) in self.channels.iter_mut().zip(u).enumerate() {
            let reference = if c.known >= 1 && t == c.newer.t {
                // the same communication point again: the newest point is replaced
                c.known -= 1;
                (c.known >= 1).then_some(c.older)
            } else if c.known >= 1 && t > c.newer.t {
                c.older = c.newer;
                Some(c.newer)
            } else {
                c.known = 0;
                None
            };
            let mut du = 0.0;
            if let Some(r) = reference {
                let d = x - r.u;
                let scale = x.abs().max(r.u.abs()).max(self.nominal[i].abs());
                let jump = d.abs() > JUMP_FRACTION * scale && (d - r.du).abs() > 0.5 * d.abs();
                if d.is_finite() {
                    if !jump {
                        out[i] = d / (t - r.t);
                    }
                    du = d;
                }
            }
            c.newer = Point { t, u: x, du };
            c.known = (c.known + 1).min(2);
        }
        out
    }

    /// Write the history (part of an FMU state).
    pub fn save(&self, w: &mut Writer) {
        w.u64(self.channels.len() as u64);
        for c in &self.channels {
            w.0.push(c.known);
            for p in [c.older, c.newer] {
                w.f64s(&[p.t, p.u, p.du]);
            }
        }
    }

    /// Read what [`Extrapolator::save`] wrote, for the same number of channels.
    pub fn load(&mut self, r: &mut Reader) -> Result<(), BytesError> {
        let n = r.u64()?;
        if n != self.channels.len() as u64 {
            return Err(BytesError::Length);
        }
        let mut channels = Vec::with_capacity(self.channels.len());
        for _ in 0..n {
            let known = r.bytes(1)?[0];
            let mut pts = [Point::default(); 2];
            for p in &mut pts {
                let v = r.f64s()?;
                if v.len() != 3 || !v.iter().all(|x| x.is_finite()) {
                    return Err(BytesError::Length);
                }
                *p = Point {
                    t: v[0],
                    u: v[1],
                    du: v[2],
                };
            }
            if known > 2 {
                return Err(BytesError::Length);
            }
            channels.push(Channel {
                known,
                older: pts[0],
                newer: pts[1],
            });
        }
        self.channels = channels;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ramp_is_followed_and_a_step_is_held() {
        let mut e = Extrapolator::new(vec![1.0]);
        // first point: no history
        assert_eq!(e.rates(0.0, &[1.0]), vec![0.0]);
        // a ramp of 0.5/s sampled every 10 ms (changes of 5e-3 > J, but consistent)
        let mut r = 0.0;
        for k in 1..5 {
            let t = k as f64 * 0.01;
            r = e.rates(t, &[1.0 + 0.5 * t])[0];
        }
        assert!((r - 0.5).abs() < 1e-12, "{r}");
        // a step of 0.1 after the ramp: held
        assert_eq!(e.rates(0.05, &[1.125 + 0.1])[0], 0.0);
        // then constant: rate 0
        assert_eq!(e.rates(0.06, &[1.225])[0], 0.0);
        // small changes are never jumps
        let mut s = Extrapolator::new(vec![1.0]);
        s.rates(0.0, &[1.0]);
        let r = s.rates(0.01, &[1.0 + 5e-4])[0];
        assert!((r - 5e-2).abs() < 1e-12);
    }

    #[test]
    fn a_repeated_point_keeps_the_history_and_state_round_trips() {
        let mut e = Extrapolator::new(vec![1.0, 50.0]);
        e.rates(0.0, &[1.0, 50.0]);
        e.rates(0.02, &[1.01, 50.001]);
        let mut w = Writer::default();
        e.save(&mut w);
        let a = e.rates(0.04, &[1.02, 50.002]);
        let mut f = Extrapolator::new(vec![1.0, 50.0]);
        f.load(&mut Reader::new(&w.0)).unwrap();
        assert_eq!(f.rates(0.04, &[1.02, 50.002]), a, "bit for bit after a restore");
        // the same point again (a retry): the same rates
        assert_eq!(f.rates(0.04, &[1.02, 50.002]), a);
        // a time before the newest point: the history starts again
        assert_eq!(f.rates(0.01, &[1.5, 51.0]), vec![0.0, 0.0]);
        assert!(Extrapolator::new(vec![1.0]).load(&mut Reader::new(&w.0)).is_err());
    }
}

//! Fixed-step classical Runge–Kutta (RK4) integration of a [`Block`] with sub-steps that end
//! exactly on the block's breakpoints. Fourth-order accurate for smooth right-hand sides
//! (checked in the tests); the plant blocks are small and non-stiff at the default step.

use super::Block;

/// State of an integrated block.
#[derive(Clone, Debug, PartialEq)]
pub struct BlockState {
    pub t: f64,
    pub x: Vec<f64>,
}

/// One RK4 step of length `h` with the inputs `u(t)` (evaluated at the stages' times), inside
/// the breakpoint segment that contains `t_seg`.
fn rk4_with<B: Block>(b: &B, s: &mut BlockState, u: &dyn Fn(f64) -> Vec<f64>, h: f64, t_seg: f64) {
    let n = s.x.len();
    let mut k = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let mut tmp = vec![0.0; n];
    b.derivatives(s.t, t_seg, &s.x, &u(s.t), &mut k[0]);
    for (stage, (c, dt)) in [(0.5, 0.5), (0.5, 0.5), (1.0, 1.0)].iter().enumerate() {
        for ((t, x), k) in tmp.iter_mut().zip(&s.x).zip(&k[stage]) {
            *t = x + c * h * k;
        }
        let (_, rest) = k.split_at_mut(stage + 1);
        let t = s.t + dt * h;
        b.derivatives(t, t_seg, &tmp, &u(t), &mut rest[0]);
    }
    for (i, x) in s.x.iter_mut().enumerate() {
        *x += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    }
    s.t += h;
    b.project(&mut s.x);
}

/// One RK4 step of length `h` with inputs `u` held constant, inside the breakpoint segment
/// that contains `t_seg`.
pub fn rk4<B: Block>(b: &B, s: &mut BlockState, u: &[f64], h: f64, t_seg: f64) {
    rk4_with(b, s, &|_| u.to_vec(), h, t_seg);
}

/// Advance by `h` with sub-steps no longer than `max_step`, split at breakpoints, inputs held.
pub fn advance<B: Block>(b: &B, s: &mut BlockState, u: &[f64], h: f64, max_step: f64) {
    advance_ramp(b, s, u, &vec![0.0; u.len()], h, max_step);
}

/// Advance by `h` with the inputs u(t) = u₀ + u̇ (t − t₀) over the step (t₀ the state's time;
/// `rates` = u̇, zero: held, bit for bit [`advance`]), sub-steps no longer than `max_step`,
/// split at breakpoints.
pub fn advance_ramp<B: Block>(b: &B, s: &mut BlockState, u0: &[f64], rates: &[f64], h: f64, max_step: f64) {
    let t0 = s.t;
    let held = rates.iter().all(|r| *r == 0.0);
    let u = |t: f64| -> Vec<f64> {
        if held {
            u0.to_vec()
        } else {
            u0.iter().zip(rates).map(|(x, r)| x + r * (t - t0)).collect()
        }
    };
    let t_end = s.t + h;
    let mut marks: Vec<f64> = b
        .breakpoints()
        .into_iter()
        .filter(|&tb| tb > s.t && tb < t_end)
        .collect();
    marks.sort_by(f64::total_cmp);
    marks.push(t_end);
    for m in marks {
        let span = m - s.t;
        if span <= 0.0 {
            continue;
        }
        let n = (span / max_step * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let hs = span / n as f64;
        let t_seg = s.t + 0.5 * span;
        for _ in 0..n {
            rk4_with(b, s, &u, hs, t_seg);
        }
        s.t = m;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{ParamError, ParamValues};
    use crate::plant::BlockInfo;

    /// ẋ = −x + u, with a step of u at t = 0.25 (breakpoint).
    #[derive(Clone)]
    struct Lag;
    static INFO: BlockInfo = BlockInfo {
        model_identifier: "Lag",
        description: "",
        inputs: &[],
        outputs: &[],
        params: &[],
        sources: "",
    };
    impl Block for Lag {
        fn info() -> &'static BlockInfo {
            &INFO
        }
        fn new(_: &ParamValues) -> Result<Self, ParamError> {
            Ok(Lag)
        }
        fn n_states(&self) -> usize {
            1
        }
        fn initial_state(&self, _: f64, _: &[f64]) -> Vec<f64> {
            vec![0.0]
        }
        fn derivatives(&self, _t: f64, t_seg: f64, x: &[f64], _: &[f64], dx: &mut [f64]) {
            dx[0] = -x[0] + if t_seg >= 0.25 { 1.0 } else { 0.0 };
        }
        fn outputs(&self, _: f64, _: &[f64], _: &[f64], _: &mut [f64]) {}
        fn breakpoints(&self) -> Vec<f64> {
            vec![0.25]
        }
    }

    fn err(max_step: f64) -> f64 {
        let mut s = BlockState { t: 0.0, x: vec![0.0] };
        advance(&Lag, &mut s, &[], 1.0, max_step);
        (s.x[0] - (1.0 - (-0.75f64).exp())).abs()
    }

    #[test]
    fn fourth_order_with_breakpoint() {
        let (e1, e2) = (err(0.125), err(0.0625));
        let order = (e1 / e2).log2();
        assert!(order > 3.8 && order < 4.3, "order {order}: {e1:e} {e2:e}");
    }
}

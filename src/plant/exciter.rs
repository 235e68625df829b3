//! Static exciter with voltage regulator: a potential-source controlled-rectifier excitation
//! system in the simplified structure of IEEE Std 421.5 type ST1A [IEEE421] (the structure
//! PSS/E's SEXS model shares [PSSE]): voltage transducer, transient gain reduction, the
//! regulator's gain and lag, field-voltage limits.
//!
//! # Equations
//! With the terminal voltage V_t and the set point V_ref [pu]:
//!
//! T_R dV_m/dt = V_t − V_m                                   (voltage transducer),
//! e = V_ref + V_0 − V_m,
//! T_B dx/dt = e − x,  y = x + (T_C/T_B)(e − x)              (lead-lag (1 + sT_C)/(1 + sT_B)),
//! T_A dE_fd/dt = K_A y − E_fd,  E_min ≤ E_fd ≤ E_max        (regulator and bridge),
//!
//! the limit a non-windup one (the lag stops at a limit while it drives beyond it [IEEE421]).
//! The steady gain is K_A, the transient gain K_A T_C/T_B (transient gain reduction: a high
//! steady gain for the voltage, a moderate one in the frequency range of the swing, which it
//! would otherwise damp less [Kundur, ch. 8 and ch. 12]).
//!
//! # Output and start
//! The generator's input `excitation` is the relative field, E_fd = excitation · E_fd,0 with
//! its start field E_fd,0 (`init.E_fd` of HydroGenerator), so the block outputs
//! `excitation` = E_fd/E_fd,0 with `exciter.E_fd0` = E_fd,0, and `E_fd` [pu] itself. It starts
//! in equilibrium at the start inputs with `excitation` = 1 (E_fd = E_fd,0): a proportional
//! regulator needs the error E_fd,0/K_A for that field, and the offset V_0 = E_fd,0/K_A + V_t −
//! V_ref (a state with zero derivative) provides it, as PSS/E initialises its V_ref; a later
//! change of V_ref moves the set point by the same amount.
//!
//! # Data (assumed, typical)
//! K_A = 200, T_R = 0.02 s: the thyristor exciter of [Kundur, ch. 12]'s small-signal
//! examples; transient gain reduction T_C = 1 s, T_B = 10 s (transient gain 20), as there;
//! T_A = 0.02 s (the bridge's delay, ST1A typical [IEEE421]); E_max = 4.5 pu (about three
//! times the field of the default generator at rated load, 1.51 pu; static exciters have
//! ceiling factors 2–3 [Kundur, ch. 8]); E_min = 0 (the generator's `excitation` is
//! non-negative). E_fd,0 = 1.314 pu: the default generator's field at the default plant's
//! 70 MW start (`docs/electrical.md`); set it to the generator's `init.E_fd`.

use super::{Block, BlockInfo, SignalSpec};
use crate::params::{ParamError, ParamValues};

pub mod spec {
    use crate::params::ParamSpec;
    pub const K_A: ParamSpec = ParamSpec::real(
        "exciter.K_A",
        "1",
        1.0,
        1e4,
        200.0,
        "Regulator gain K_A [pu field voltage per pu voltage error] (steady-state gain).",
    );
    pub const T_R: ParamSpec = ParamSpec::real(
        "exciter.T_R",
        "s",
        1e-3,
        1.0,
        0.02,
        "Time constant of the terminal-voltage transducer.",
    );
    pub const T_C: ParamSpec = ParamSpec::real(
        "exciter.T_C",
        "s",
        0.0,
        100.0,
        1.0,
        "Lead time constant of the transient gain reduction (transient gain K_A*T_C/T_B).",
    );
    pub const T_B: ParamSpec = ParamSpec::real(
        "exciter.T_B",
        "s",
        1e-3,
        100.0,
        10.0,
        "Lag time constant of the transient gain reduction.",
    );
    pub const T_A: ParamSpec = ParamSpec::real(
        "exciter.T_A",
        "s",
        1e-3,
        10.0,
        0.02,
        "Time constant of the regulator and rectifier bridge.",
    );
    pub const E_MAX: ParamSpec = ParamSpec::real(
        "exciter.E_max",
        "1",
        0.0,
        50.0,
        4.5,
        "Largest field voltage [pu, air-gap-line base of the generator].",
    );
    pub const E_MIN: ParamSpec = ParamSpec::real(
        "exciter.E_min",
        "1",
        0.0,
        50.0,
        0.0,
        "Smallest field voltage [pu] (not below 0: the generator's excitation is non-negative).",
    );
    pub const E_FD0: ParamSpec = ParamSpec::real(
        "exciter.E_fd0",
        "1",
        1e-3,
        50.0,
        1.314,
        "The generator's start field E_fd,0 [pu] (HydroGenerator's calculated parameter init.E_fd): the output excitation is E_fd/E_fd0. Default: the default generator at the default plant's 70 MW start.",
    );
    pub const ALL: &[ParamSpec] = &[K_A, T_R, T_C, T_B, T_A, E_MAX, E_MIN, E_FD0];
}

pub static INFO: BlockInfo = BlockInfo {
    model_identifier: "HydroExciter",
    description: "Static exciter with voltage regulator (IEEE 421.5 ST1A-type, transient gain reduction): drives the generator's relative field input from its terminal voltage.",
    inputs: &[
        SignalSpec {
            name: "V_t",
            unit: "1",
            start: 1.0,
            min: 0.0,
            max: 3.0,
            description: "Generator terminal voltage [pu] (HydroGenerator output V_t).",
        },
        SignalSpec {
            name: "V_ref",
            unit: "1",
            start: 1.0,
            min: 0.0,
            max: 3.0,
            description: "Voltage set point [pu]; its start value is the generator's init.V_t (the regulator starts in equilibrium at any start value, a later change moves the set point).",
        },
    ],
    outputs: &[
        SignalSpec {
            name: "excitation",
            unit: "1",
            start: 1.0,
            min: 0.0,
            max: 50.0,
            description: "Relative field E_fd/exciter.E_fd0 for HydroGenerator's input excitation (1 at the start).",
        },
        SignalSpec {
            name: "E_fd",
            unit: "1",
            start: 1.314,
            min: 0.0,
            max: 50.0,
            description: "Field voltage [pu, air-gap-line base].",
        },
    ],
    params: spec::ALL,
    sources: "IEEE Std 421.5-2016, type ST1A (simplified: no current limit, no commutation drop); Kundur, Power System Stability and Control (1994), ch. 8 and 12 (thyristor exciter with transient gain reduction).",
};

#[derive(Clone, Debug, PartialEq)]
pub struct Exciter {
    pub k_a: f64,
    pub t_r: f64,
    pub t_c: f64,
    pub t_b: f64,
    pub t_a: f64,
    pub e_max: f64,
    pub e_min: f64,
    pub e_fd0: f64,
}

impl Exciter {
    /// (error e, regulator input y) for states x = (V_m, x_ll, E_fd, V_0).
    fn regulator(&self, x: &[f64], u: &[f64]) -> (f64, f64) {
        let e = u[1] + x[3] - x[0];
        (e, x[1] + self.t_c / self.t_b * (e - x[1]))
    }
}

impl Block for Exciter {
    fn info() -> &'static BlockInfo {
        &INFO
    }

    fn new(v: &ParamValues) -> Result<Self, ParamError> {
        use spec::*;
        let x = Exciter {
            k_a: v.get(&K_A)?,
            t_r: v.get(&T_R)?,
            t_c: v.get(&T_C)?,
            t_b: v.get(&T_B)?,
            t_a: v.get(&T_A)?,
            e_max: v.get(&E_MAX)?,
            e_min: v.get(&E_MIN)?,
            e_fd0: v.get(&E_FD0)?,
        };
        if !(x.e_min < x.e_max && x.e_min <= x.e_fd0 && x.e_fd0 <= x.e_max) {
            return Err(ParamError::Inconsistent(format!(
                "exciter.E_min = {} <= exciter.E_fd0 = {} <= exciter.E_max = {} (with E_min < E_max) is needed for a start in equilibrium",
                x.e_min, x.e_fd0, x.e_max
            )));
        }
        Ok(x)
    }

    /// States: V_m, the lead-lag's x, E_fd, the offset V_0.
    fn n_states(&self) -> usize {
        4
    }

    /// Equilibrium with E_fd = E_fd,0 at the start inputs (module doc).
    fn initial_state(&self, _t0: f64, u: &[f64]) -> Vec<f64> {
        let err = self.e_fd0 / self.k_a;
        vec![u[0], err, self.e_fd0, err + u[0] - u[1]]
    }

    fn derivatives(&self, _t: f64, _t_seg: f64, x: &[f64], u: &[f64], dx: &mut [f64]) {
        let (e, y) = self.regulator(x, u);
        dx[0] = (u[0] - x[0]) / self.t_r;
        dx[1] = (e - x[1]) / self.t_b;
        let de = (self.k_a * y - x[2]) / self.t_a;
        let held = (x[2] >= self.e_max && de > 0.0) || (x[2] <= self.e_min && de < 0.0);
        dx[2] = if held { 0.0 } else { de };
        dx[3] = 0.0;
    }

    fn outputs(&self, _t: f64, x: &[f64], _u: &[f64], y: &mut [f64]) {
        y[0] = x[2] / self.e_fd0;
        y[1] = x[2];
    }

    fn project(&self, x: &mut [f64]) {
        x[2] = x[2].clamp(self.e_min, self.e_max);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::ode::{advance, BlockState};

    fn exciter() -> Exciter {
        Exciter::new(&ParamValues::defaults(spec::ALL)).unwrap()
    }

    #[test]
    fn starts_in_equilibrium_with_unit_output() {
        let x = exciter();
        for u in [[1.0, 1.0], [0.98, 1.03]] {
            let s = x.initial_state(0.0, &u);
            let mut dx = [0.0; 4];
            x.derivatives(0.0, 0.0, &s, &u, &mut dx);
            assert!(dx.iter().all(|d| d.abs() < 1e-12), "{dx:?}");
            let mut y = [0.0; 2];
            x.outputs(0.0, &s, &u, &mut y);
            assert_eq!(y[0], 1.0);
        }
    }

    #[test]
    fn steady_and_transient_gain() {
        // a set-point step ΔV_ref with V_t held: the field moves by the transient gain
        // K_A T_C/T_B ΔV_ref within a few T_A, T_R, then by K_A ΔV_ref with the time constant T_B
        let x = exciter();
        let u0 = [1.0, 1.0];
        let mut s = BlockState {
            t: 0.0,
            x: x.initial_state(0.0, &u0),
        };
        let dv = 1e-3;
        let u = [1.0, 1.0 + dv];
        advance(&x, &mut s, &u, 0.3, 1e-4);
        let transient = (s.x[2] - x.e_fd0) / dv;
        let want = x.k_a * x.t_c / x.t_b;
        // after 0.3 s (15 T_A) the lag has moved x by 3 % of its way: (1 − e^{−0.03}) of the rest
        let drift = (x.k_a - want) * (1.0 - (-0.3f64 / x.t_b).exp());
        assert!(
            (transient - want - drift).abs() < 0.02 * want,
            "{transient} vs {want} + {drift}"
        );
        advance(&x, &mut s, &u, 200.0, 1e-3);
        assert!(((s.x[2] - x.e_fd0) / dv - x.k_a).abs() < 1e-6 * x.k_a);
    }

    #[test]
    fn the_ceiling_holds_without_windup() {
        let x = exciter();
        let u0 = [1.0, 1.0];
        let mut s = BlockState {
            t: 0.0,
            x: x.initial_state(0.0, &u0),
        };
        // a deep voltage dip: the field goes to its ceiling and stays there
        advance(&x, &mut s, &[0.5, 1.0], 0.2, 1e-4);
        assert_eq!(s.x[2], x.e_max);
        // voltage back: the field leaves the ceiling at once (the limited lag did not wind up)
        advance(&x, &mut s, &[1.2, 1.0], 0.1, 1e-4);
        assert!(s.x[2] < x.e_max - 0.5, "{}", s.x[2]);
        // and a refused start outside the limits
        let mut v = ParamValues::defaults(spec::ALL);
        v.set("exciter.E_fd0", 6.0);
        assert!(Exciter::new(&v).is_err());
    }
}

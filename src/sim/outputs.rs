//! Outputs of a machine simulation, declared once with unit and meaning.
//! The FMU's output variables are generated from [`OUTPUTS`].

/// Output values at the current time. A model leaves at zero what it does not compute
/// (documented per output).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub shaft_x: f64,
    pub shaft_y: f64,
    pub shaft_theta_x: f64,
    pub shaft_theta_y: f64,
    pub speed: f64,
    /// Hub angle Θ from the stator x axis [rad], unwrapped.
    pub angle: f64,
    /// Electrical load angle p (Θ − Θ_s) of the poles over the stator field [rad].
    pub load_angle: f64,
    pub bearing_fx: f64,
    pub bearing_fy: f64,
    pub ump_fx: f64,
    pub ump_fy: f64,
    pub airgap_min: f64,
    pub airgap_min_angle: f64,
    /// Flexible-rim model only (0 otherwise).
    pub rim_expansion: f64,
    pub rim_ovality: f64,
    pub pole_dr: f64,
    pub pole_dalpha: f64,
    pub t_el: f64,
    /// Electrical power delivered [W]: T_el Ω (`paper_b`), the terminal power (salient pole).
    pub p_el: f64,
    /// Salient-pole model only (0 otherwise): reactive power [var], terminal voltage and
    /// current [pu], field voltage [pu], emf behind x_d [pu], field current [pu].
    pub q_el: f64,
    pub v_t: f64,
    pub i_t: f64,
    pub e_fd: f64,
    pub e_q: f64,
    pub field_current: f64,
    /// Per guide bearing (upper a, lower b): film force on the rotor, journal eccentricity
    /// ratio and load angle (tilting-pad models; linear bearings: see each model).
    pub bearing_upper_fx: f64,
    pub bearing_upper_fy: f64,
    pub bearing_upper_eccentricity: f64,
    pub bearing_upper_load_angle: f64,
    pub bearing_lower_fx: f64,
    pub bearing_lower_fy: f64,
    pub bearing_lower_eccentricity: f64,
    pub bearing_lower_load_angle: f64,
}

impl Outputs {
    /// Take the electrical outputs of the salient-pole model (P_el, T_el, load angle, Q_el,
    /// V_t, I_t, E_fd, E_q, field current).
    pub fn set_electrical(&mut self, e: &crate::electrical::ElectricalOutputs) {
        self.p_el = e.p_el;
        self.t_el = e.torque;
        self.load_angle = e.load_angle;
        self.q_el = e.q_el;
        self.v_t = e.v_t;
        self.i_t = e.i_t;
        self.e_fd = e.e_fd;
        self.e_q = e.e_q;
        self.field_current = e.field_current;
    }
}

/// Declaration of one output.
pub struct OutputSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    pub get: fn(&Outputs) -> f64,
}

pub const OUTPUTS: &[OutputSpec] = &[
    OutputSpec {
        name: "shaft.x",
        unit: "m",
        description: "Rotor (hub) centre displacement x in the stator frame.",
        get: |o| o.shaft_x,
    },
    OutputSpec {
        name: "shaft.y",
        unit: "m",
        description: "Rotor (hub) centre displacement y in the stator frame.",
        get: |o| o.shaft_y,
    },
    OutputSpec {
        name: "shaft.theta_x",
        unit: "rad",
        description: "Rotor tilt about x (dy/dz = -theta_x).",
        get: |o| o.shaft_theta_x,
    },
    OutputSpec {
        name: "shaft.theta_y",
        unit: "rad",
        description: "Rotor tilt about y (dx/dz = theta_y).",
        get: |o| o.shaft_theta_y,
    },
    OutputSpec {
        name: "speed",
        unit: "rad/s",
        description: "Mechanical rotor speed (a state of the flexible-rim and rigid4dof models; imposed for the tilting_pad_rig).",
        get: |o| o.speed,
    },
    OutputSpec {
        name: "angle",
        unit: "rad",
        description: "Hub (rotor) angle from the stator x axis, unwrapped; d(angle)/dt = speed.",
        get: |o| o.angle,
    },
    OutputSpec {
        name: "load_angle",
        unit: "rad",
        description: "Electrical load angle [rad el.]: the rotor's q-axis (pole pairs times the mean lead of the pole faces) ahead of the grid voltage phasor, electrical.x_grid included, in (-pi, pi] (positive when generating; 0 for models without a speed state).",
        get: |o| o.load_angle,
    },
    OutputSpec {
        name: "bearing.Fx",
        unit: "N",
        description: "Total guide-bearing reaction on the rotor, x.",
        get: |o| o.bearing_fx,
    },
    OutputSpec {
        name: "bearing.Fy",
        unit: "N",
        description: "Total guide-bearing reaction on the rotor, y.",
        get: |o| o.bearing_fy,
    },
    OutputSpec {
        name: "ump.Fx",
        unit: "N",
        description: "Unbalanced magnetic pull on the rotor, x.",
        get: |o| o.ump_fx,
    },
    OutputSpec {
        name: "ump.Fy",
        unit: "N",
        description: "Unbalanced magnetic pull on the rotor, y.",
        get: |o| o.ump_fy,
    },
    OutputSpec {
        name: "airgap.min",
        unit: "m",
        description: "Smallest rotor-to-stator air gap (rigid model: at the upper or lower pole edge).",
        get: |o| o.airgap_min,
    },
    OutputSpec {
        name: "airgap.min_angle",
        unit: "rad",
        description: "Stator-frame angle where the air gap is smallest.",
        get: |o| o.airgap_min_angle,
    },
    OutputSpec {
        name: "rim.expansion",
        unit: "m",
        description: "Mean radial displacement of the rim nodes relative to the hub centre (flexible-rim model; 0 otherwise).",
        get: |o| o.rim_expansion,
    },
    OutputSpec {
        name: "rim.ovality",
        unit: "m",
        description: "Amplitude of the n = 2 Fourier component of the rim nodes' radial displacement (flexible-rim model; 0 otherwise).",
        get: |o| o.rim_ovality,
    },
    OutputSpec {
        name: "pole.dr",
        unit: "m",
        description: "Radial displacement of the rim node of pole probe_pole, from the hub centre (flexible-rim model; 0 otherwise).",
        get: |o| o.pole_dr,
    },
    OutputSpec {
        name: "pole.dalpha",
        unit: "m",
        description: "Tangential displacement of the rim node of pole probe_pole relative to the stator field: relative to the hub plus rim.radius times the hub's lead on the field, reduced to one pole pitch (flexible-rim model; 0 otherwise).",
        get: |o| o.pole_dalpha,
    },
    OutputSpec {
        name: "T_el",
        unit: "N.m",
        description: "Electrical torque from the tangential magnetic forces on the poles, braking the rotor when positive (0 with the breaker open; 0 for the tilting_pad_rig).",
        get: |o| o.t_el,
    },
    OutputSpec {
        name: "P_el",
        unit: "W",
        description: "Active electrical power delivered to the grid (0 with the breaker open): salient_pole, the terminal power of the salient-pole model; paper_b, T_el * speed.",
        get: |o| o.p_el,
    },
    OutputSpec {
        name: "Q_el",
        unit: "var",
        description: "Reactive power at the terminals, positive when supplied (over-excited) (salient_pole; 0 for paper_b).",
        get: |o| o.q_el,
    },
    OutputSpec {
        name: "V_t",
        unit: "1",
        description: "Terminal voltage [pu of electrical.rated_voltage]; with the stator open the speed voltage (salient_pole; 0 for paper_b).",
        get: |o| o.v_t,
    },
    OutputSpec {
        name: "I_t",
        unit: "1",
        description: "Stator current [pu of the rated current] (salient_pole; 0 for paper_b).",
        get: |o| o.i_t,
    },
    OutputSpec {
        name: "E_fd",
        unit: "1",
        description: "Field voltage E_fd = excitation * init.E_fd [pu, air-gap-line base: 1 pu gives 1 pu open-circuit voltage unsaturated] (salient_pole; 0 for paper_b).",
        get: |o| o.e_fd,
    },
    OutputSpec {
        name: "E_q",
        unit: "1",
        description: "Unsaturated emf behind x_d, the E_q of the phasor diagram [pu] (salient_pole; 0 for paper_b).",
        get: |o| o.e_q,
    },
    OutputSpec {
        name: "field_current",
        unit: "1",
        description: "Field current X_ad*I_fd [pu, air-gap-line base] (salient_pole; 0 for paper_b).",
        get: |o| o.field_current,
    },
    OutputSpec {
        name: "bearing.upper.Fx",
        unit: "N",
        description: "Upper guide-bearing (a) reaction on the rotor, x.",
        get: |o| o.bearing_upper_fx,
    },
    OutputSpec {
        name: "bearing.upper.Fy",
        unit: "N",
        description: "Upper guide-bearing (a) reaction on the rotor, y.",
        get: |o| o.bearing_upper_fy,
    },
    OutputSpec {
        name: "bearing.upper.eccentricity",
        unit: "1",
        description: "Upper journal displacement relative to its housing over the radial bearing clearance (tilting-pad bearings; 0 for linear bearings, which have no clearance).",
        get: |o| o.bearing_upper_eccentricity,
    },
    OutputSpec {
        name: "bearing.upper.load_angle",
        unit: "rad",
        description: "Direction of the upper journal displacement from +x (pegs of pad k at first_pivot + 2 pi k / N).",
        get: |o| o.bearing_upper_load_angle,
    },
    OutputSpec {
        name: "bearing.lower.Fx",
        unit: "N",
        description: "Lower guide-bearing (b) reaction on the rotor, x.",
        get: |o| o.bearing_lower_fx,
    },
    OutputSpec {
        name: "bearing.lower.Fy",
        unit: "N",
        description: "Lower guide-bearing (b) reaction on the rotor, y.",
        get: |o| o.bearing_lower_fy,
    },
    OutputSpec {
        name: "bearing.lower.eccentricity",
        unit: "1",
        description: "Lower journal displacement relative to its housing over the radial bearing clearance (tilting-pad bearings; 0 for linear bearings).",
        get: |o| o.bearing_lower_eccentricity,
    },
    OutputSpec {
        name: "bearing.lower.load_angle",
        unit: "rad",
        description: "Direction of the lower journal displacement from +x.",
        get: |o| o.bearing_lower_load_angle,
    },
];

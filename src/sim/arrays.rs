//! Per-pole and per-pad outputs (FMI 3.0 arrays), declared once with unit, meaning and the
//! parameter that gives their length. A machine simulation fills them through
//! [`MachineSim::array_output`](super::MachineSim::array_output); a model that does not
//! compute one leaves it empty and the FMU reports zeros of the declared length. The per-pad
//! forces of the tilting-pad bearings are the quasi-static law of [`crate::bearing::pad_forces`],
//! evaluated by each machine on tilting pads at its journals' displacement.

use crate::mechanics::electromech::wrap_lead;
use crate::mechanics::rim::speed::{Drive, SpeedModel, SLOT};
use crate::mechanics::rim::{dof, magnetic, RimModel};
use nalgebra::DVector;

/// Which array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrayId {
    PolesDr,
    PolesDalpha,
    PolesFr,
    PolesFt,
    AirgapPoles,
    UpperPadForce,
    LowerPadForce,
}

/// Declaration of one array output.
pub struct ArrayOutput {
    pub id: ArrayId,
    pub name: &'static str,
    pub unit: &'static str,
    /// Name of the integer parameter that gives the length.
    pub dimension: &'static str,
    pub description: &'static str,
}

pub const ARRAY_OUTPUTS: &[ArrayOutput] = &[
    ArrayOutput {
        id: ArrayId::PolesDr,
        name: "poles.dr",
        unit: "m",
        dimension: "pole.count",
        description: "Radial displacement of the rim node of each pole (pole 1 first), from the hub centre (flexible-rim model; 0 otherwise).",
    },
    ArrayOutput {
        id: ArrayId::PolesDalpha,
        name: "poles.dalpha",
        unit: "m",
        dimension: "pole.count",
        description: "Tangential displacement of the rim node of each pole relative to the stator field, as pole.dalpha (flexible-rim model; 0 otherwise).",
    },
    ArrayOutput {
        id: ArrayId::PolesFr,
        name: "poles.Fr",
        unit: "N",
        dimension: "pole.count",
        description: "Radial magnetic force on each pole, outward positive: flexible-rim model, the pole forces whose vector sum is ump.Fx/ump.Fy; rigid 4-DOF model, the pole forces of the active magnetic law (linear: preload plus pole stiffness times the gap reduction at the pole; maxwell: Maxwell stress over the pole, summed over its height); 0 for the tilting-pad rig.",
    },
    ArrayOutput {
        id: ArrayId::PolesFt,
        name: "poles.Ft",
        unit: "N",
        dimension: "pole.count",
        description: "Tangential magnetic force on each pole, in the direction of rotation (flexible-rim model; -pole_face_radius times their sum is T_el; 0 otherwise).",
    },
    ArrayOutput {
        id: ArrayId::AirgapPoles,
        name: "airgap.poles",
        unit: "m",
        dimension: "pole.count",
        description: "Air gap at each pole face (flexible-rim model; its minimum is airgap.min; 0 otherwise).",
    },
    ArrayOutput {
        id: ArrayId::UpperPadForce,
        name: "bearing.upper.pad_force",
        unit: "N",
        dimension: "bearing.upper.pads",
        description: "Film force on each pad of the upper tilting-pad bearing (pad k at first_pivot + 2 pi k/pads): the magnitude of the pad solver's static pad force, the load on its pivot, interpolated from the coefficient map at the journal's eccentricity and load angle (quasi-static: no squeeze film, pads at their tilt equilibrium); 0 with linear bearings or user coefficient tables.",
    },
    ArrayOutput {
        id: ArrayId::LowerPadForce,
        name: "bearing.lower.pad_force",
        unit: "N",
        dimension: "bearing.lower.pads",
        description: "Film force on each pad of the lower tilting-pad bearing (pad k at first_pivot + 2 pi k/pads): the magnitude of the pad solver's static pad force, the load on its pivot, interpolated from the coefficient map at the journal's eccentricity and load angle (quasi-static: no squeeze film, pads at their tilt equilibrium); 0 with linear bearings or user coefficient tables.",
    },
];

/// Per-pole arrays of the flexible-rim machine at the hub-frame state `u`, `v` and hub angle
/// `angle`: the same pole kinematics, gaps and magnetic forces as `rim_outputs` (whose
/// scalar outputs are their sums, minimum and probe-pole entries), with the drive `d` and the
/// field of the radial pull `field`.
#[allow(clippy::too_many_arguments)]
pub fn rim_array(
    which: ArrayId,
    model: &RimModel,
    speed: &SpeedModel,
    u: &DVector<f64>,
    v: &DVector<f64>,
    angle: f64,
    d: &Drive,
    field: f64,
    out: &mut Vec<f64>,
) {
    let p = &model.p;
    let n = p.pole_count;
    out.clear();
    match which {
        ArrayId::PolesDr => out.extend((0..n).map(|j| u[dof::u(p.pole_node(j))])),
        ArrayId::PolesDalpha => {
            let lead = wrap_lead(u[SLOT], n as f64 / 2.0);
            out.extend((0..n).map(|j| u[dof::v(p.pole_node(j))] + p.rim_radius * lead));
        }
        ArrayId::AirgapPoles => out.extend(magnetic::gaps(p, u.as_slice(), angle).iter().map(|g| g.0)),
        ArrayId::PolesFr => out.extend(
            magnetic::gaps(p, u.as_slice(), angle)
                .iter()
                .map(|g| magnetic::radial_force(p, g.0, field)),
        ),
        ArrayId::PolesFt => out.extend(speed.tangential_forces(u, v, d)),
        ArrayId::UpperPadForce | ArrayId::LowerPadForce => {}
    }
}

/// Which bearing a per-pad array belongs to (0 upper, 1 lower), `None` for the other arrays.
pub fn pad_bearing(which: ArrayId) -> Option<usize> {
    match which {
        ArrayId::UpperPadForce => Some(0),
        ArrayId::LowerPadForce => Some(1),
        _ => None,
    }
}

/// Per-pole arrays of the rigid 4-DOF machines (linear or tilting-pad bearings) at the rotor
/// state `q` = (x, y, θx, θy) and angle `theta`: the radial pole forces of the active
/// magnetic law ([`RigidMagnetics::linear_pole_forces`], or the pole forces of
/// [`RigidMagnetics::maxwell_force`]; where the Maxwell law finds a closed gap, the linear
/// law's, as the scalar outputs fall back to the linear matrix). The rotor is rigid: its
/// poles do not move relative to the hub, so `poles.dr`/`poles.dalpha` stay empty (zeros),
/// and the rigid machine resolves no per-pole tangential force or gap.
pub fn rigid_array(
    which: ArrayId,
    mag: &crate::mechanics::rigid4dof::magnetic::RigidMagnetics,
    q: &nalgebra::Vector4<f64>,
    theta: f64,
    excitation: f64,
    out: &mut Vec<f64>,
) {
    use crate::magnetics::MagneticModel;
    out.clear();
    if which != ArrayId::PolesFr {
        return;
    }
    let poles = match mag.model() {
        MagneticModel::Maxwell => mag
            .maxwell_force(q, theta, excitation)
            .map(|r| r.1)
            .unwrap_or_else(|_| mag.linear_pole_forces(q, theta, excitation)),
        MagneticModel::Linear => mag.linear_pole_forces(q, theta, excitation),
    };
    out.extend(poles.iter().map(|p| p.radial));
}

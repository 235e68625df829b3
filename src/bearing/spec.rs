//! Named parameters of a tilting-pad bearing, one set per bearing position
//! (`bearing.upper.*`, `bearing.lower.*`), and the construction of its force law.
//!
//! Defaults: the Paper A bearing (Table 2) with the documented assumptions of
//! `src/machine/presets/paper_a_rig.toml` for the data the paper does not give (pad length,
//! viscosity).

use super::coefficients::{LoadAngle, Variant};
use super::force::TiltingPadForce;
use super::geometry::{Axial, BearingGeometry, Cavitation, Mesh};
use super::map::{CoefficientMap, CurveSet};
use super::map_cache::{MapContext, MapSource};
use super::pad::PadAssembly;
use super::pad_forces::PadForceTable;
use super::BearingError;
use crate::params::{ParamError, ParamSpec, ParamValues};

macro_rules! bearing_specs {
    ($m:ident, $p:literal, $what:literal) => {
        #[doc = concat!("Parameters of the ", $what, " guide bearing (`", $p, ".*`).")]
        pub mod $m {
            use crate::params::ParamSpec;
            pub const DIAMETER: ParamSpec = ParamSpec::real(
                concat!($p, ".diameter"),
                "m",
                1e-3,
                20.0,
                0.050,
                concat!("Journal diameter D of the ", $what, " tilting-pad bearing."),
            );
            pub const LENGTH: ParamSpec = ParamSpec::real(
                concat!($p, ".length"),
                "m",
                1e-4,
                10.0,
                0.020,
                concat!("Pad axial length L of the ", $what, " tilting-pad bearing."),
            );
            pub const PADS: ParamSpec = ParamSpec::integer(
                concat!($p, ".pads"),
                1,
                32,
                8,
                concat!(
                    "Number of pads N of the ",
                    $what,
                    " tilting-pad bearing (pegs equally spaced)."
                ),
            );
            pub const PAD_ARC: ParamSpec = ParamSpec::real(
                concat!($p, ".pad_arc"),
                "rad",
                0.01,
                core::f64::consts::TAU,
                0.452040,
                concat!(
                    "Pad arc of the ",
                    $what,
                    " tilting-pad bearing (Paper A: 25.9 deg)."
                ),
            );
            pub const PIVOT_OFFSET: ParamSpec = ParamSpec::real(
                concat!($p, ".pivot_offset"),
                "1",
                0.0,
                1.0,
                0.60,
                concat!(
                    "Pivot offset (fraction of the arc from the leading edge) of the ",
                    $what,
                    " bearing."
                ),
            );
            pub const PRELOAD: ParamSpec = ParamSpec::real(
                concat!($p, ".preload"),
                "1",
                0.0,
                0.95,
                0.18,
                concat!("Preload m = 1 - c_b/c_p of the ", $what, " bearing."),
            );
            pub const CLEARANCE: ParamSpec = ParamSpec::real(
                concat!($p, ".clearance"),
                "m",
                1e-7,
                0.1,
                0.13e-3,
                concat!(
                    "Radial bearing (pivot-circle) clearance c_b of the ",
                    $what,
                    " bearing."
                ),
            );
            pub const VISCOSITY: ParamSpec = ParamSpec::real(
                concat!($p, ".viscosity"),
                "Pa.s",
                1e-5,
                10.0,
                0.028,
                concat!(
                    "Oil dynamic viscosity (isoviscous film) of the ",
                    $what,
                    " bearing."
                ),
            );
            pub const FIRST_PIVOT: ParamSpec = ParamSpec::real(
                concat!($p, ".first_pivot"),
                "rad",
                -7.0,
                7.0,
                0.0,
                concat!("Angle of the first peg from +x of the ", $what, " bearing."),
            );
            pub const SOURCE: ParamSpec = ParamSpec::integer(
                concat!($p, ".coefficient_source"),
                0,
                1,
                0,
                concat!(
                    "k^max/k^min(eps) of the ",
                    $what,
                    " bearing: 0 pad solver tables, 1 exponential fits of them."
                ),
            );
            pub const LOAD_ANGLE: ParamSpec = ParamSpec::integer(
                concat!($p, ".load_angle_model"),
                0,
                2,
                0,
                concat!(
                    "Load-angle dependence of the ",
                    $what,
                    " bearing: 0 periodic (Paper A eqs. 1-8), 1 constant at k^max, 2 constant at k^min."
                ),
            );
            pub const CROSS_STIFFNESS: ParamSpec = ParamSpec::boolean(
                concat!($p, ".cross_stiffness"),
                true,
                concat!("Keep the cross-coupled stiffness of the ", $what, " bearing."),
            );
            pub const CROSS_DAMPING: ParamSpec = ParamSpec::boolean(
                concat!($p, ".cross_damping"),
                true,
                concat!("Keep the cross-coupled damping of the ", $what, " bearing."),
            );
            pub const SECANT_DAMPING: ParamSpec = ParamSpec::boolean(
                concat!($p, ".secant_damping"),
                false,
                concat!(
                    "Apply the secant average [PaperA, eq. 10] to the damping of the ",
                    $what,
                    " bearing too (default: stiffness only)."
                ),
            );
            pub const REDUCTION_RATIO: ParamSpec = ParamSpec::real(
                concat!($p, ".reduction_ratio"),
                "1",
                0.0,
                10.0,
                1.0,
                concat!(
                    "Frequency of Lund's pad reduction over the speed (1 synchronous, 0 static) for the ",
                    $what,
                    " bearing."
                ),
            );
            pub const CAVITATION: ParamSpec = ParamSpec::integer(
                concat!($p, ".cavitation"),
                0,
                1,
                0,
                concat!(
                    "Cavitation model of the ",
                    $what,
                    " bearing's pad solver: 0 Reynolds condition, 1 Guembel (half-Sommerfeld)."
                ),
            );
            pub const MESH_THETA: ParamSpec = ParamSpec::integer(
                concat!($p, ".mesh_theta"),
                4,
                400,
                40,
                concat!("Pad solver intervals along the arc, ", $what, " bearing."),
            );
            pub const MESH_Z: ParamSpec = ParamSpec::integer(
                concat!($p, ".mesh_z"),
                1,
                200,
                12,
                concat!("Pad solver intervals over the half length, ", $what, " bearing."),
            );
            pub const MAP_EPS_MAX: ParamSpec = ParamSpec::real(
                concat!($p, ".map_eps_max"),
                "1",
                0.1,
                0.99,
                0.95,
                concat!(
                    "Largest eccentricity ratio of the coefficient map, ",
                    $what,
                    " bearing."
                ),
            );
            pub const MAP_N_EPS: ParamSpec = ParamSpec::integer(
                concat!($p, ".map_n_eps"),
                4,
                200,
                20,
                concat!("Eccentricities in the coefficient map, ", $what, " bearing."),
            );
            pub const MAP_N_ALPHA: ParamSpec = ParamSpec::integer(
                concat!($p, ".map_n_alpha"),
                3,
                200,
                16,
                concat!(
                    "Load angles per pad pitch in the coefficient map, ",
                    $what,
                    " bearing."
                ),
            );
            pub const ALL: &[ParamSpec] = &[
                DIAMETER,
                LENGTH,
                PADS,
                PAD_ARC,
                PIVOT_OFFSET,
                PRELOAD,
                CLEARANCE,
                VISCOSITY,
                FIRST_PIVOT,
                SOURCE,
                LOAD_ANGLE,
                CROSS_STIFFNESS,
                CROSS_DAMPING,
                SECANT_DAMPING,
                REDUCTION_RATIO,
                CAVITATION,
                MESH_THETA,
                MESH_Z,
                MAP_EPS_MAX,
                MAP_N_EPS,
                MAP_N_ALPHA,
            ];
        }
    };
}

bearing_specs!(upper, "bearing.upper", "upper");
bearing_specs!(lower, "bearing.lower", "lower");

/// Which bearing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Position {
    Upper,
    Lower,
}

impl Position {
    pub fn specs(self) -> &'static [ParamSpec] {
        match self {
            Position::Upper => upper::ALL,
            Position::Lower => lower::ALL,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Position::Upper => "upper",
            Position::Lower => "lower",
        }
    }
}

/// Both bearings' parameters.
pub fn all_specs() -> &'static [ParamSpec] {
    const PARTS: &[&[ParamSpec]] = &[upper::ALL, lower::ALL];
    static ALL: [ParamSpec; crate::specs::total(PARTS)] = crate::specs::concat(PARTS);
    &ALL
}

/// Everything needed to build one bearing's force law.
#[derive(Clone, Debug, PartialEq)]
pub struct BearingParams {
    pub position: Position,
    pub geometry: BearingGeometry,
    pub mesh: Mesh,
    pub cavitation: Cavitation,
    pub variant: Variant,
    pub secant_damping: bool,
    pub reduction_ratio: f64,
    pub fitted: bool,
    pub eps_max: f64,
    pub n_eps: usize,
    pub n_alpha: usize,
}

impl BearingParams {
    pub fn from_values(pos: Position, v: &ParamValues) -> Result<Self, ParamError> {
        let s = pos.specs();
        // Order of `ALL` in the macro.
        let g = |i: usize| v.get(&s[i]);
        let gi = |i: usize| v.get_int(&s[i]);
        let gb = |i: usize| v.get_bool(&s[i]);
        let geometry = BearingGeometry {
            diameter: g(0)?,
            length: g(1)?,
            pads: gi(2)? as usize,
            pad_arc: g(3)?,
            pivot_offset: g(4)?,
            preload: g(5)?,
            clearance: g(6)?,
            viscosity: g(7)?,
            first_pivot: g(8)?,
        };
        geometry
            .validate_named(&format!("bearing.{}.", pos.name()))
            .map_err(|e| ParamError::Inconsistent(e.to_string()))?;
        let variant = Variant {
            load_angle: LoadAngle::from_index(gi(10)?).expect("range-checked"),
            cross_stiffness: gb(11)?,
            cross_damping: gb(12)?,
        };
        Ok(BearingParams {
            position: pos,
            geometry,
            fitted: gi(9)? == 1,
            variant,
            secant_damping: gb(13)?,
            reduction_ratio: g(14)?,
            cavitation: Cavitation::from_index(gi(15)?).expect("range-checked"),
            mesh: Mesh {
                n_theta: gi(16)? as usize,
                n_z: gi(17)? as usize,
                axial: Axial::Finite,
            },
            eps_max: g(18)?,
            n_eps: gi(19)? as usize,
            n_alpha: gi(20)? as usize,
        })
    }

    /// Uniform ε grid 0 … ε_max of the map.
    pub fn eps_grid(&self) -> Vec<f64> {
        (0..self.n_eps)
            .map(|i| self.eps_max * i as f64 / (self.n_eps - 1) as f64)
            .collect()
    }

    /// Run the pad-assembly solver over the map at speed ω_ref (one thread).
    pub fn map(&self, omega_ref: f64) -> Result<CoefficientMap, BearingError> {
        self.compute_map(omega_ref, 1, &mut |_, _| {})
    }

    /// Run the pad-assembly solver over the map at speed ω_ref on `threads` threads
    /// ([`CoefficientMap::generate_parallel`]: the same map for any number of threads).
    pub fn compute_map(
        &self,
        omega_ref: f64,
        threads: usize,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<CoefficientMap, BearingError> {
        let mut a = PadAssembly::new(self.geometry, self.mesh, self.cavitation)?;
        CoefficientMap::generate_parallel(
            &mut a,
            &self.eps_grid(),
            self.n_alpha,
            omega_ref,
            self.reduction_ratio,
            threads,
            progress,
        )
    }

    /// The force law from a map, with the map's pad forces ([`super::pad_forces`]).
    pub fn force_from_map(&self, map: &CoefficientMap) -> Result<TiltingPadForce, BearingError> {
        let curves = if self.fitted {
            CurveSet::fitted_from_map(map)?.0
        } else {
            CurveSet::from_map(map)?
        };
        let mut f = TiltingPadForce::new(
            curves,
            self.geometry.pads,
            self.geometry.first_pivot,
            self.geometry.clearance,
            self.variant,
        )?;
        f.secant_damping = self.secant_damping;
        f.pad_table = PadForceTable::from_map(map)?.map(std::sync::Arc::new);
        Ok(f)
    }

    /// Map at ω_ref and force law, the map computed here (not shared).
    pub fn build_force(&self, omega_ref: f64) -> Result<(TiltingPadForce, CoefficientMap), BearingError> {
        let m = self.map(omega_ref)?;
        Ok((self.force_from_map(&m)?, m))
    }

    /// The force law from user k^max/k^min(ε) curves (machine file, [`super::user`]): pads,
    /// first pivot, clearance and the model variant from the parameters; the pad solver's
    /// geometry parameters are not used.
    pub fn force_from_curves(&self, curves: &CurveSet) -> Result<TiltingPadForce, BearingError> {
        let mut f = TiltingPadForce::new(
            curves.clone(),
            self.geometry.pads,
            self.geometry.first_pivot,
            self.geometry.clearance,
            self.variant,
        )?;
        f.secant_damping = self.secant_damping;
        Ok(f)
    }

    /// The force law of this bearing: from the user curves when given, else from the pad
    /// solver's map at ω_ref, shared in the process and read from `ctx.dir` when precomputed
    /// there ([`super::map_cache::shared_map`]); errors name the bearing (`bearing.upper: …`).
    pub fn force_law(
        &self,
        curves: Option<&CurveSet>,
        omega_ref: f64,
        ctx: &mut MapContext,
    ) -> Result<TiltingPadForce, ParamError> {
        let name = format!("bearing.{}", self.position.name());
        match curves {
            Some(c) => self.force_from_curves(c),
            None => super::map_cache::shared_map(&self.canonical(), omega_ref, &name, ctx)
                .and_then(|m| self.force_from_map(&m)),
        }
        .map_err(|e| ParamError::Inconsistent(format!("{name}: {e}")))
    }

    /// The same parameters as the upper bearing's (the map does not depend on the position).
    fn canonical(&self) -> BearingParams {
        BearingParams {
            position: Position::Upper,
            ..self.clone()
        }
    }
}

/// The upper and lower bearing of a machine from its parameter values (`bearing.upper.*`,
/// `bearing.lower.*`) and its user coefficient tables (`[bearing.<position>.coefficients]`,
/// `None`: the pad solver at ω_ref, its map shared in the process or precomputed in
/// `ctx.dir`); two identical parameter sets without tables share one force law.
pub fn bearing_pair(
    values: &ParamValues,
    curves: &[Option<CurveSet>; 2],
    omega_ref: f64,
    ctx: &mut MapContext,
) -> Result<[std::sync::Arc<dyn super::JournalForce>; 2], ParamError> {
    use std::sync::Arc;
    let bu = BearingParams::from_values(Position::Upper, values)?;
    let bl = BearingParams::from_values(Position::Lower, values)?;
    let [cu, cl] = curves;
    let fu: Arc<dyn super::JournalForce> = Arc::new(bu.force_law(cu.as_ref(), omega_ref, ctx)?);
    let same = cl.is_none() && cu.is_none() && bl.canonical() == bu;
    let fl: Arc<dyn super::JournalForce> = if same {
        fu.clone()
    } else {
        Arc::new(bl.force_law(cl.as_ref(), omega_ref, ctx)?)
    };
    Ok([fu, fl])
}

impl MapSource for BearingParams {
    fn write_key(&self, w: &mut crate::bytes::Writer) {
        let g = &self.geometry;
        for x in [
            g.diameter,
            g.length,
            g.pad_arc,
            g.pivot_offset,
            g.preload,
            g.clearance,
            g.viscosity,
            g.first_pivot,
        ] {
            w.f64(x);
        }
        w.u64(g.pads as u64);
        w.u64(self.mesh.n_theta as u64);
        w.u64(self.mesh.n_z as u64);
        w.u64(self.mesh.axial as u64);
        w.u64(self.cavitation as u64);
        w.f64s(&self.eps_grid());
        w.u64(self.n_alpha as u64);
        w.f64(self.reduction_ratio);
    }

    fn map_eps(&self) -> Vec<f64> {
        self.eps_grid()
    }

    fn map_n_alpha(&self) -> usize {
        self.n_alpha
    }

    fn map_pads(&self) -> usize {
        self.geometry.pads
    }

    fn solve_map(
        &self,
        omega_ref: f64,
        threads: usize,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<CoefficientMap, BearingError> {
        self.compute_map(omega_ref, threads, progress)
    }
}

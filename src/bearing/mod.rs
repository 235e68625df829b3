//! Tilting-pad guide bearings of vertical machines ([Lic, ch. 2], [PaperA]; `docs/models.md#bearings`).
//!
//! Two layers:
//!
//! 1. **Pad-assembly solver** ([`pad`]): the isoviscous, incompressible, finite-length
//!    Reynolds equation on every pad (finite differences), the tilt equilibrium of each pad
//!    about its pivot, the perturbation (Lund) coefficients of each pad including its tilt
//!    degree of freedom, and their reduction to the journal's 2×2 stiffness and damping
//!    (Lund's pad-assembly method). It produces the coefficients at any journal position,
//!    and from them the k^max/k^min(ε) curves of the time-domain model.
//! 2. **Time-domain force law** ([`force`]): Paper A's model. Local-frame coefficients
//!    with the N-pad periodic load-angle dependence [PaperA, eqs. 1–8] ([`coefficients`]), their
//!    ε-dependence from a table or the exponential fit a e^{bε} + c e^{dε} ([`fit`]), the
//!    secant (equivalent) stiffness [PaperA, eq. 10] ([`secant`]) and the transformation to the fixed
//!    frame [PaperA, eqs. 11–13], evaluated at every solver step with its exact tangent.
//!
//! # Frames and signs (used everywhere in this module)
//! Fixed frame (x, y), z up, the journal spins at ω > 0 about +z (counter-clockwise seen
//! from above). The journal centre displacement is e = (x, y); eccentricity ratio
//! ε = |e|/c_b with c_b the radial bearing (pivot-circle) clearance; the load angle is
//! α = atan2(y, x) (Paper A: "the angle between the local coordinate ξ and the stationary
//! coordinate x"). Pad k's pivot (peg) is at θ_k = θ₀ + 2πk/N (θ₀ = 0: first peg on +x).
//! Local frame: ξ along e, η 90° ahead; [ξ; η] = T [x; y], T = [cos α  sin α; −sin α  cos α].
//! Bearing force on the journal F = −K e − C ė (coefficients positive for a restoring
//! film).

pub mod coefficients;
pub mod coupling;
pub mod fit;
pub mod force;
pub mod geometry;
pub mod map;
pub mod map_cache;
pub mod pad;
pub mod pad_forces;
pub mod secant;
pub mod spec;
pub mod table_bank;
pub mod user;

pub use coefficients::{Coefficient, LoadAngle, LocalModel, MaxMin, Variant};
pub use force::{BearingState, JournalForce, TiltingPadForce};
pub use geometry::{Axial, BearingGeometry, Cavitation, Mesh};
pub use map::{CoefficientMap, CurveSet};

/// Why a bearing computation failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BearingError {
    #[error("invalid bearing geometry: {0}")]
    Geometry(String),
    #[error("film thickness not positive on pad {pad} (h_min = {h_min:e} m): journal at ε = {eps:.4} touches the pad")]
    Contact { pad: usize, h_min: f64, eps: f64 },
    #[error("pad {pad}: tilt equilibrium not found after {iterations} iterations (moment residual {residual:e} N)")]
    TiltEquilibrium {
        pad: usize,
        iterations: usize,
        residual: f64,
    },
    #[error("Reynolds solver: {0}")]
    Reynolds(String),
    #[error("coefficient fit: {0}")]
    Fit(String),
    #[error("coefficient table: {0}")]
    Table(String),
    #[error("eccentricity ratio {eps:.4} outside the coefficient range [0, {max:.4}]")]
    OutOfRange { eps: f64, max: f64 },
    #[error(
        "coefficient map too large to compute: {n_eps} eccentricities (map_n_eps) x {n_alpha} load angles (map_n_alpha) x {pads} pads on a {n_theta} x {n_z} pad mesh (mesh_theta x mesh_z) is {work:.3e} pad-solver work units, {ratio:.0} times the default map, above the limit of {limit:.3e} ({limit_ratio:.0} default maps, about {seconds:.0} s on one core); coarsen the map grid or the pad mesh, or precompute the map with `hydrogenerator bearing-maps`"
    )]
    WorkLimit {
        n_eps: usize,
        n_alpha: usize,
        pads: usize,
        n_theta: usize,
        n_z: usize,
        work: f64,
        ratio: f64,
        limit: f64,
        limit_ratio: f64,
        seconds: f64,
    },
}

//! Rim-to-spider connection plates ([PaperB, eqs. 16–17]; `docs/models.md#rim-plates`), re-derived in one frame.
//!
//! Plate k joins ring node k to the hub spider at the same radius R. With δr measured from the
//! hub centre (see the module root), the relative displacements are the node's radial
//! displacement u_k and its tangential displacement relative to the twisting hub v_k − Rφ_R:
//!
//! U_k = ½ k_δ u_k² + ½ k_t (v_k − R φ_R)².
//!
//! The −x cos φ_k − y sin φ_k terms of [PaperB, eq. 16] belong to a δr measured from the stator centre; here
//! they do not appear, and a rigid translation or rotation of hub and rim stores no energy
//! (tested in `assembly`).

use super::dof;
use crate::solver::bordered_banded::RingArrow;

/// Add the plate stiffness of one plate on ring node `node`.
pub fn add_plate(k: &mut RingArrow<f64>, node: usize, radius: f64, k_radial: f64, k_tangential: f64) {
    let u = dof::u(node);
    k.add(u, u, k_radial);
    // a = e_v − R e_φR
    let a = [(dof::v(node), 1.0), (dof::TWIST, -radius)];
    for (i, ai) in a {
        for (j, aj) in a {
            k.add(i, j, k_tangential * ai * aj);
        }
    }
}

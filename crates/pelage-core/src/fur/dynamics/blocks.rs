//! The strands' state as the substep streams it: blocks of `LANES` strands, one array per
//! component (AoSoA), so the kernel's loops run straight over fixed-size arrays and vectorize.

use glam::Vec3;

use super::wind;

/// Strands per block. State is stored as blocks of this many lanes per component (AoSoA), so the
/// step's inner loop is branch-free over fixed-size arrays and the compiler vectorizes it.
pub(super) const LANES: usize = 16;

pub(super) type Lanes = [f32; LANES];
pub(super) type Lanes3 = [Lanes; 3];

/// The moving part of a block: q = (p − p0)/L0 and dq/dt.
#[derive(Clone, Copy)]
pub(super) struct StateBlock {
    pub(super) q: Lanes3,
    pub(super) v: Lanes3,
}

/// Where a block's strands stand: face normal n, rest direction d (n unless a groom combs it), rest
/// tip x relative to the rotation centre (fur lengths), the gust coefficients, and the acceleration a deforming surface gives them (−p̈0/L0,
/// fur lengths/s²; zero on a rigid mesh). Fixed for a rigid mesh; a skinned one updates n, x and a
/// every frame (`StrandSystem::follow`).
#[derive(Clone, Copy)]
pub(super) struct RestBlock {
    pub(super) n: Lanes3,
    pub(super) d: Lanes3,
    pub(super) x: Lanes3,
    pub(super) a: Lanes3,
    pub(super) gust: [Lanes; 2 * wind::WAVES],
}

/// Strand `i`'s vector of a block's three-component lanes.
pub(super) fn get(lanes: &Lanes3, i: usize) -> Vec3 {
    Vec3::new(lanes[0][i], lanes[1][i], lanes[2][i])
}

/// Sets strand `i`'s vector of a block's three-component lanes.
pub(super) fn put(lanes: &mut Lanes3, i: usize, v: Vec3) {
    (lanes[0][i], lanes[1][i], lanes[2][i]) = (v.x, v.y, v.z);
}

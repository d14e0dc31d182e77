//! What a raw mesh must be before it is built: finite, in range, consistent, with proper triangles.

use glam::Vec3;

use super::{MeshError, RawMesh};

/// Refuses what would otherwise become a silently wrong picture or a panic downstream.
pub(super) fn validate(raw: &RawMesh) -> Result<(), MeshError> {
    if raw.position_indices.is_empty() {
        return Err(MeshError::Empty);
    }
    if let Some(index) = raw.positions.iter().position(|p| !p.is_finite()) {
        return Err(MeshError::NonFinite { index });
    }
    let mut uvs = raw.uvs.iter().chain(&raw.fur_uvs);
    if uvs.any(|t| !t.is_finite()) || raw.normals.iter().any(|n| !n.is_finite()) {
        return Err(MeshError::Invalid("a UV or normal has a non-finite value".into()));
    }
    let check = |indices: &[u32], len: usize, what: &str| match indices.iter().find(|&&i| i as usize >= len) {
        Some(i) => Err(MeshError::Invalid(format!("{what} index {} is out of range ({len} {what}s)", i + 1))),
        None => Ok(()),
    };
    check(&raw.position_indices, raw.positions.len(), "vertex")?;
    check(&raw.uv_indices, raw.uvs.len(), "UV")?;
    check(&raw.fur_uv_indices, raw.fur_uvs.len(), "fur UV")?;
    check(&raw.normal_indices, raw.normals.len(), "normal")?;
    let counts = [(raw.uv_indices.len(), "UV"), (raw.normal_indices.len(), "normal"), (raw.fur_uv_indices.len(), "fur UV")];
    for (len, what) in counts {
        if len != 0 && len != raw.position_indices.len() {
            return Err(MeshError::Invalid(format!("some faces have {what}s and others do not")));
        }
    }
    Ok(())
}

/// Which triangles are proper: three distinct corners spanning a non-zero area.
pub(super) fn proper_triangles(positions: &[Vec3], indices: &[u32]) -> Vec<bool> {
    indices
        .chunks_exact(3)
        .map(|t| {
            let p = [t[0], t[1], t[2]].map(|i| positions[i as usize]);
            t[0] != t[1]
                && t[1] != t[2]
                && t[0] != t[2]
                && (p[1] - p[0]).cross(p[2] - p[0]).length_squared() > 0.0
        })
        .collect()
}

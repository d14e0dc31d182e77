//! Wavefront OBJ: `v`, `vt`, `vn` and `f` (polygons fan-triangulated, negative indices relative).

use glam::{Vec2, Vec3};

use super::budget::{Tally, MAX_TRIANGLES, MAX_VERTICES};
use super::{MeshError, RawMesh};

fn parse_error(line: usize, message: impl Into<String>) -> MeshError {
    MeshError::Parse { line, message: message.into() }
}

fn floats<const N: usize>(fields: &[&str], line: usize, what: &str) -> Result<[f32; N], MeshError> {
    if fields.len() < N {
        return Err(parse_error(line, format!("`{what}` needs {N} numbers, found {}", fields.len())));
    }
    let mut out = [0.0; N];
    for (o, f) in out.iter_mut().zip(fields) {
        *o = f.parse().map_err(|_| parse_error(line, format!("`{f}` is not a number")))?;
    }
    Ok(out)
}

/// Resolves a 1-based (or negative, relative) OBJ index against the `count` elements defined so far.
fn resolve(field: &str, count: usize, line: usize, what: &str) -> Result<u32, MeshError> {
    let i: i64 = field.parse().map_err(|_| parse_error(line, format!("`{field}` is not a {what} index")))?;
    let resolved = if i < 0 { count as i64 + i } else { i - 1 };
    if i == 0 || resolved < 0 || resolved >= count as i64 {
        return Err(parse_error(
            line,
            format!("{what} index {i} is out of range ({count} {what}s defined so far)"),
        ));
    }
    Ok(resolved as u32)
}

/// One face corner `v`, `v/vt`, `v//vn` or `v/vt/vn`.
struct Corner {
    position: u32,
    uv: Option<u32>,
    normal: Option<u32>,
}

fn parse_corner(token: &str, mesh: &RawMesh, line: usize) -> Result<Corner, MeshError> {
    let mut parts = token.split('/');
    let position = resolve(parts.next().unwrap_or(""), mesh.positions.len(), line, "vertex")?;
    let optional = |part: Option<&str>, count, what| match part {
        None | Some("") => Ok(None),
        Some(f) => resolve(f, count, line, what).map(Some),
    };
    let uv = optional(parts.next(), mesh.uvs.len(), "UV")?;
    let normal = optional(parts.next(), mesh.normals.len(), "normal")?;
    Ok(Corner { position, uv, normal })
}

/// Parses OBJ text. Materials, groups and smoothing groups are ignored.
pub fn parse_obj(text: &str) -> Result<RawMesh, MeshError> {
    let mut mesh = RawMesh::default();
    let mut has_uv = None;
    let mut has_normal = None;
    let mut vertices = Tally::new("vertices", MAX_VERTICES);
    let mut triangles = Tally::new("triangles", MAX_TRIANGLES);
    for (number, raw_line) in text.lines().enumerate() {
        let line = number + 1;
        let mut fields = raw_line.split_whitespace();
        let Some(keyword) = fields.next() else {
            continue;
        };
        let rest: Vec<&str> = fields.collect();
        match keyword {
            "v" => {
                vertices.add(1, 1).map_err(|e| parse_error(line, e.to_string()))?;
                mesh.positions.push(Vec3::from_array(floats::<3>(&rest, line, "v")?));
            }
            "vt" => {
                // Files put v = 0 at the image's bottom; textures here have row 0 at the top.
                let [u, v] = floats::<2>(&rest, line, "vt")?;
                mesh.uvs.push(Vec2::new(u, 1.0 - v));
            }
            "vn" => mesh.normals.push(Vec3::from_array(floats::<3>(&rest, line, "vn")?)),
            "f" => {
                if rest.len() < 3 {
                    return Err(parse_error(
                        line,
                        format!("a face needs 3 or more corners, found {}", rest.len()),
                    ));
                }
                let corners: Vec<Corner> =
                    rest.iter().map(|t| parse_corner(t, &mesh, line)).collect::<Result<_, _>>()?;
                for c in &corners {
                    let consistent = |seen: &mut Option<bool>, now: bool| *seen.get_or_insert(now) == now;
                    if !consistent(&mut has_uv, c.uv.is_some())
                        || !consistent(&mut has_normal, c.normal.is_some())
                    {
                        return Err(parse_error(
                            line,
                            "face corners mix forms (some have UVs or normals, others not)",
                        ));
                    }
                }
                triangles.add(corners.len() as u64 - 2, 1).map_err(|e| parse_error(line, e.to_string()))?;
                for k in 1..corners.len() - 1 {
                    for c in [&corners[0], &corners[k], &corners[k + 1]] {
                        mesh.position_indices.push(c.position);
                        mesh.uv_indices.extend(c.uv);
                        mesh.normal_indices.extend(c.normal);
                    }
                }
            }
            "mtllib" if mesh.material_library.is_none() => mesh.material_library = Some(rest.join(" ")),
            "usemtl" if mesh.material.is_none() => mesh.material = rest.first().map(|m| m.to_string()),
            _ => {}
        }
    }
    Ok(mesh)
}

/// Writes `raw` as OBJ text (`v`, `vt` with v flipped back to OBJ's bottom-up convention, `vn`,
/// `f`), after `header` comment lines. Numbers are written exactly, so reading it back gives the
/// same positions.
pub fn write_obj(raw: &RawMesh, header: &str) -> String {
    use std::fmt::Write as _;
    let mut out = String::with_capacity(raw.positions.len() * 40 + raw.position_indices.len() * 12);
    for line in header.lines() {
        let _ = writeln!(out, "# {line}");
    }
    for p in &raw.positions {
        let _ = writeln!(out, "v {} {} {}", p.x, p.y, p.z);
    }
    for t in &raw.uvs {
        let _ = writeln!(out, "vt {} {}", t.x, 1.0 - t.y);
    }
    for n in &raw.normals {
        let _ = writeln!(out, "vn {} {} {}", n.x, n.y, n.z);
    }
    for (c, p) in raw.position_indices.iter().enumerate() {
        let _ = write!(out, "{}{}", if c % 3 == 0 { "f " } else { " " }, p + 1);
        match (raw.uv_indices.get(c), raw.normal_indices.get(c)) {
            (Some(t), Some(n)) => {
                let _ = write!(out, "/{}/{}", t + 1, n + 1);
            }
            (Some(t), None) => {
                let _ = write!(out, "/{}", t + 1);
            }
            (None, Some(n)) => {
                let _ = write!(out, "//{}", n + 1);
            }
            (None, None) => {}
        }
        if c % 3 == 2 {
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::mesh::Mesh;

    const QUAD_WITH_SEAM: &str = "\
# a quad whose right edge is a UV seam shared with a triangle
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0.5 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0 0.5
vt 0.2 0.2
vt 0.2 0.8
f 1/1 2/2 3/3 4/4
f -4/-1 -1/-3 -3/-2
";

    #[test]
    fn quads_become_two_triangles_and_negative_indices_resolve() {
        let raw = parse_obj(QUAD_WITH_SEAM).unwrap();
        assert_eq!(raw.position_indices, vec![0, 1, 2, 0, 2, 3, 1, 4, 2]);
        assert_eq!(raw.uv_indices, vec![0, 1, 2, 0, 2, 3, 6, 4, 5]);
        assert_eq!(raw.uvs[2], Vec2::new(1.0, 0.0), "v is flipped to texture rows (row 0 on top)");
    }

    #[test]
    fn seam_vertices_are_split_but_share_their_position_and_normal() {
        let mesh = Mesh::from_raw(parse_obj(QUAD_WITH_SEAM).unwrap()).unwrap();
        // Positions 2 and 3 (1-based) appear with two different UVs each: 5 positions + 2 copies.
        assert_eq!(mesh.positions.len(), 7);
        assert_eq!(mesh.triangle_count(), 3);
        let copies: Vec<usize> = (0..7).filter(|&i| mesh.source_position[i] == 1).collect();
        assert_eq!(copies.len(), 2);
        assert_eq!(mesh.normals[copies[0]], mesh.normals[copies[1]]);
        assert_ne!(mesh.uvs[copies[0]], mesh.uvs[copies[1]]);
    }

    #[test]
    fn bad_input_names_the_line() {
        let cases = [
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: vertex index 4 is out of range"),
            ("v 0 0\n", "line 1: `v` needs 3 numbers"),
            ("v 0 zero 0\n", "line 1: `zero` is not a number"),
            ("v 0 0 0\nf 1 1\n", "line 2: a face needs 3 or more corners"),
            ("v 0 0 0\nf 0 1 1\n", "line 2: vertex index 0 is out of range"),
            ("v 0 0 0\nvt 0 0\nf 1/1 1 1\n", "line 3: face corners mix forms"),
        ];
        for (text, expected) in cases {
            let message = parse_obj(text).unwrap_err().to_string();
            assert!(message.starts_with(expected), "{message:?} should start with {expected:?}");
        }
    }

    #[test]
    fn meshes_without_uvs_or_faces_are_refused() {
        let no_uv = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        assert!(matches!(Mesh::from_raw(no_uv), Err(MeshError::NoUvs)));
        let empty = parse_obj("v 0 0 0\n").unwrap();
        assert!(matches!(Mesh::from_raw(empty), Err(MeshError::Empty)));
        let nan = parse_obj("v 0 NaN 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n").unwrap();
        assert!(matches!(Mesh::from_raw(nan), Err(MeshError::NonFinite { index: 0 })));
    }

    #[test]
    fn written_obj_reads_back_the_same() {
        let raw = parse_obj(QUAD_WITH_SEAM).unwrap();
        let text = write_obj(&raw, "made by a test\nsecond line");
        assert!(text.starts_with("# made by a test\n# second line\n"));
        let back = parse_obj(&text).unwrap();
        assert_eq!(back.positions, raw.positions);
        assert_eq!((back.position_indices, back.uv_indices), (raw.position_indices, raw.uv_indices.clone()));
        for (a, b) in back.uvs.iter().zip(&raw.uvs) {
            assert!((*a - *b).abs().max_element() < 1e-6, "{a} vs {b}");
        }
    }
}

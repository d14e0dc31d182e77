//! PLY, ASCII and binary little-endian: `vertex` (x y z, optional nx ny nz and s t / u v) and
//! `face` (a list of vertex indices, fan-triangulated). Other elements and properties are skipped.

use glam::{Vec2, Vec3};

use super::budget::{Tally, MAX_TRIANGLES, MAX_VERTICES};
use super::{MeshError, RawMesh};

fn invalid(message: impl Into<String>) -> MeshError {
    MeshError::Invalid(format!("PLY: {}", message.into()))
}

#[derive(Clone, Copy, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Result<Scalar, MeshError> {
        Ok(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            other => return Err(invalid(format!("unknown property type `{other}`"))),
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn decode(self, b: &[u8]) -> f64 {
        match self {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes(b[..8].try_into().expect("8 bytes")),
        }
    }
}

struct Property {
    name: String,
    /// For a list property: the type of its count; the element type is `scalar`.
    list_count: Option<Scalar>,
    scalar: Scalar,
}

struct Element {
    name: String,
    count: usize,
    properties: Vec<Property>,
}

/// A source of numbers: whitespace-separated tokens or little-endian bytes.
enum Reader<'a> {
    Ascii(std::str::SplitAsciiWhitespace<'a>),
    Binary(&'a [u8]),
}

impl Reader<'_> {
    fn next(&mut self, scalar: Scalar) -> Result<f64, MeshError> {
        match self {
            Reader::Ascii(tokens) => {
                let token = tokens
                    .next()
                    .ok_or_else(|| invalid("the file ends before its data does (truncated?)"))?;
                token.parse().map_err(|_| invalid(format!("`{token}` is not a number")))
            }
            Reader::Binary(bytes) => {
                let n = scalar.size();
                if bytes.len() < n {
                    return Err(invalid("the file ends before its data does (truncated?)"));
                }
                let value = scalar.decode(bytes);
                *bytes = &bytes[n..];
                Ok(value)
            }
        }
    }
}

fn parse_header(text: &str) -> Result<(bool, Vec<Element>), MeshError> {
    let mut lines = text.lines();
    if lines.next().map(str::trim) != Some("ply") {
        return Err(invalid("the file does not start with `ply`"));
    }
    let (mut binary, mut elements) = (None, Vec::<Element>::new());
    for line in lines {
        let f: Vec<&str> = line.split_whitespace().collect();
        match f.as_slice() {
            ["format", "ascii", _] => binary = Some(false),
            ["format", "binary_little_endian", _] => binary = Some(true),
            ["format", other, ..] => {
                return Err(invalid(format!(
                    "format `{other}` is not supported (use ascii or binary_little_endian)"
                )))
            }
            ["element", name, count] => elements.push(Element {
                name: name.to_string(),
                count: count.parse().map_err(|_| invalid(format!("bad element count `{count}`")))?,
                properties: Vec::new(),
            }),
            ["property", "list", count, item, name] => {
                let element = elements.last_mut().ok_or_else(|| invalid("property before any element"))?;
                element.properties.push(Property {
                    name: name.to_string(),
                    list_count: Some(Scalar::parse(count)?),
                    scalar: Scalar::parse(item)?,
                });
            }
            ["property", ty, name] => {
                let element = elements.last_mut().ok_or_else(|| invalid("property before any element"))?;
                element.properties.push(Property {
                    name: name.to_string(),
                    list_count: None,
                    scalar: Scalar::parse(ty)?,
                });
            }
            ["end_header"] => return Ok((binary.ok_or_else(|| invalid("no `format` line"))?, elements)),
            _ => {}
        }
    }
    Err(invalid("no `end_header` line"))
}

/// Looks up the index of the first property named any of `names`.
fn find(element: &Element, names: &[&str]) -> Option<usize> {
    element.properties.iter().position(|p| names.contains(&p.name.as_str()))
}

fn read_vertices(element: &Element, reader: &mut Reader, mesh: &mut RawMesh) -> Result<(), MeshError> {
    let xyz = ["x", "y", "z"].map(|n| find(element, &[n]));
    let [Some(x), Some(y), Some(z)] = xyz else {
        return Err(invalid("vertices need x, y and z"));
    };
    let normal = ["nx", "ny", "nz"].map(|n| find(element, &[n]));
    let uv = [
        find(element, &["s", "u", "texture_u", "texture_s"]),
        find(element, &["t", "v", "texture_v", "texture_t"]),
    ];
    let mut values = vec![0.0f64; element.properties.len()];
    for _ in 0..element.count {
        for (value, property) in values.iter_mut().zip(&element.properties) {
            if property.list_count.is_some() {
                return Err(invalid("list properties on vertices are not supported"));
            }
            *value = reader.next(property.scalar)?;
        }
        mesh.positions.push(Vec3::new(values[x] as f32, values[y] as f32, values[z] as f32));
        if let [Some(a), Some(b), Some(c)] = normal {
            mesh.normals.push(Vec3::new(values[a] as f32, values[b] as f32, values[c] as f32));
        }
        if let [Some(s), Some(t)] = uv {
            // v = 0 at the image's bottom in files, at the top in textures here.
            mesh.uvs.push(Vec2::new(values[s] as f32, 1.0 - values[t] as f32));
        }
    }
    Ok(())
}

fn read_faces(element: &Element, reader: &mut Reader, mesh: &mut RawMesh) -> Result<(), MeshError> {
    let list = find(element, &["vertex_indices", "vertex_index"])
        .ok_or_else(|| invalid("faces need a vertex_indices list"))?;
    let mut corners = Vec::new();
    // A fan of n corners is n − 2 triangles: the file's size alone does not bound them.
    let mut triangles = Tally::new("triangles", MAX_TRIANGLES);
    for face in 0..element.count {
        for (i, property) in element.properties.iter().enumerate() {
            let Some(count_type) = property.list_count else {
                reader.next(property.scalar)?;
                continue;
            };
            let count = reader.next(count_type)?;
            if !(0.0..=1e6).contains(&count) {
                return Err(invalid(format!("face {face} has an invalid corner count {count}")));
            }
            corners.clear();
            for _ in 0..count as usize {
                corners.push(reader.next(property.scalar)?);
            }
            if i != list {
                continue;
            }
            if corners.len() < 3 {
                return Err(invalid(format!("face {face} has fewer than 3 corners")));
            }
            triangles.add(corners.len() as u64 - 2, 1)?;
            for k in 1..corners.len() - 1 {
                for &c in &[corners[0], corners[k], corners[k + 1]] {
                    if c < 0.0 || c as usize >= mesh.positions.len() {
                        return Err(invalid(format!(
                            "face {face}: vertex index {c} is out of range ({} vertices)",
                            mesh.positions.len()
                        )));
                    }
                    mesh.position_indices.push(c as u32);
                }
            }
        }
    }
    Ok(())
}

/// Parses a PLY file. Per-vertex attributes share the position index (PLY has no face-varying UVs).
pub fn parse_ply(bytes: &[u8]) -> Result<RawMesh, MeshError> {
    let header_end = bytes
        .windows(10)
        .position(|w| w == b"end_header")
        .ok_or_else(|| invalid("no `end_header` line (not a PLY file?)"))?;
    let body_start =
        bytes[header_end..].iter().position(|&b| b == b'\n').map_or(bytes.len(), |p| header_end + p + 1);
    let header = std::str::from_utf8(&bytes[..body_start]).map_err(|_| invalid("the header is not text"))?;
    let (binary, elements) = parse_header(header)?;
    let body = &bytes[body_start..];
    let mut reader = if binary {
        Reader::Binary(body)
    } else {
        Reader::Ascii(
            std::str::from_utf8(body)
                .map_err(|_| invalid("ASCII body is not text"))?
                .split_ascii_whitespace(),
        )
    };
    let mut vertices = Tally::new("vertices", MAX_VERTICES);
    for element in elements.iter().filter(|e| e.name == "vertex") {
        vertices.add(element.count as u64, 1)?;
    }
    let mut mesh = RawMesh::default();
    for element in &elements {
        match element.name.as_str() {
            "vertex" => read_vertices(element, &mut reader, &mut mesh)?,
            "face" => read_faces(element, &mut reader, &mut mesh)?,
            _ => skip(element, &mut reader)?,
        }
    }
    if !mesh.uvs.is_empty() {
        mesh.uv_indices = mesh.position_indices.clone();
    }
    if !mesh.normals.is_empty() {
        mesh.normal_indices = mesh.position_indices.clone();
    }
    Ok(mesh)
}

fn skip(element: &Element, reader: &mut Reader) -> Result<(), MeshError> {
    for _ in 0..element.count {
        for property in &element.properties {
            let n = match property.list_count {
                Some(count_type) => reader.next(count_type)? as usize,
                None => 1,
            };
            for _ in 0..n {
                reader.next(property.scalar)?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII: &str = "ply\nformat ascii 1.0\ncomment tiny\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty float s\nproperty float t\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n4 0 1 2 3\n";

    fn binary_ply(face_index: i32, truncate: usize) -> Vec<u8> {
        let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nelement face 1\nproperty uchar flags\nproperty list uchar uint vertex_indices\nend_header\n".to_vec();
        for v in [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
            v.iter().for_each(|c| b.extend(c.to_le_bytes()));
            b.push(200);
        }
        b.extend([7u8, 3]);
        for i in [0, 1, face_index] {
            b.extend(i.to_le_bytes());
        }
        b.truncate(b.len() - truncate);
        b
    }

    #[test]
    fn ascii_with_uvs_and_a_quad() {
        let mesh = parse_ply(ASCII.as_bytes()).unwrap();
        assert_eq!(mesh.positions.len(), 4);
        assert_eq!(mesh.position_indices, vec![0, 1, 2, 0, 2, 3]);
        assert_eq!(mesh.uvs[2], Vec2::new(1.0, 0.0), "v is flipped to texture rows");
        assert_eq!(mesh.uv_indices, mesh.position_indices);
    }

    #[test]
    fn binary_little_endian_skips_unknown_properties() {
        let mesh = parse_ply(&binary_ply(2, 0)).unwrap();
        assert_eq!(mesh.positions[1], Vec3::X);
        assert_eq!(mesh.position_indices, vec![0, 1, 2]);
        assert!(mesh.uvs.is_empty());
    }

    #[test]
    fn bad_ply_is_an_error() {
        let out_of_range = parse_ply(&binary_ply(3, 0)).unwrap_err().to_string();
        assert!(out_of_range.contains("vertex index 3 is out of range"), "{out_of_range}");
        let truncated = parse_ply(&binary_ply(2, 3)).unwrap_err().to_string();
        assert!(truncated.contains("truncated"), "{truncated}");
        let garbage = parse_ply(b"\x00\x01garbage").unwrap_err().to_string();
        assert!(garbage.contains("end_header"), "{garbage}");
        let ascii_truncated = parse_ply(&ASCII.as_bytes()[..ASCII.len() - 4]).unwrap_err().to_string();
        assert!(ascii_truncated.contains("truncated"), "{ascii_truncated}");
    }
}

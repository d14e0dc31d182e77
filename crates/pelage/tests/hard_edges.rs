//! A flat-shaded mesh grows the fur its smooth twin grows: a file that splits its vertices at every
//! hard edge (each face its own three corners and normal, as low-poly glTF characters are made) is
//! welded by position, so the shells are extruded and lit along one normal there and no sheet opens
//! along the edges.

mod common;

use common::*;
use pelage::core::input::mesh::RawMesh;
use pelage::glam::{Vec2, Vec3};
use pelage::{Config, FurAssets, Mesh};

/// An icosphere subdivided twice (320 faces): its corners, and its faces as corner triples.
fn icosphere() -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let t = (1.0 + 5f32.sqrt()) / 2.0;
    let mut points: Vec<Vec3> = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ]
    .map(|p| Vec3::from_array(p).normalize())
    .to_vec();
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..2 {
        let mut middle = std::collections::HashMap::new();
        let mut split = |a: u32, b: u32, points: &mut Vec<Vec3>| {
            *middle.entry((a.min(b), a.max(b))).or_insert_with(|| {
                points.push(((points[a as usize] + points[b as usize]) * 0.5).normalize());
                points.len() as u32 - 1
            })
        };
        faces = faces
            .iter()
            .flat_map(|&[a, b, c]| {
                let (ab, bc, ca) =
                    (split(a, b, &mut points), split(b, c, &mut points), split(c, a, &mut points));
                [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
            })
            .collect();
    }
    (points, faces)
}

/// Longitude and latitude as UVs, given per corner.
fn sphere_uv(p: Vec3) -> Vec2 {
    Vec2::new(0.5 + p.z.atan2(p.x) / std::f32::consts::TAU, 0.5 - p.y.asin() / std::f32::consts::PI)
}

/// The sphere with shared corners (smooth: normals from the faces around each), or with every face
/// its own three corners and its face normal (flat-shaded, split at every edge).
fn sphere(flat: bool) -> Mesh {
    let (points, faces) = icosphere();
    let mut raw = RawMesh::default();
    for (f, face) in faces.iter().enumerate() {
        let corners = face.map(|i| points[i as usize]);
        let normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]).normalize();
        raw.normals.push(normal);
        for (k, &corner) in corners.iter().enumerate() {
            raw.uvs.push(sphere_uv(corner));
            raw.uv_indices.push(raw.uvs.len() as u32 - 1);
            if flat {
                raw.positions.push(corner);
                raw.position_indices.push(raw.positions.len() as u32 - 1);
                raw.normal_indices.push(f as u32);
            } else {
                raw.position_indices.push(face[k]);
            }
        }
    }
    if !flat {
        (raw.positions, raw.normals) = (points, Vec::new());
    }
    Mesh::from_raw(raw).unwrap()
}

#[test]
fn a_flat_shaded_mesh_grows_the_fur_of_its_smooth_twin() {
    let Some(ctx) = gpu() else { return };
    let (smooth, flat) = (sphere(false), sphere(true));
    let distinct = |v: &[u32]| v.iter().collect::<std::collections::HashSet<_>>().len();
    assert_eq!(distinct(&smooth.source_position), 162, "the smooth sphere shares its corners");
    assert_eq!(distinct(&flat.source_position), 960, "the flat sphere splits every corner");
    assert_eq!(distinct(&flat.weld), 162, "its 960 corners weld back to the sphere's 162 points");
    let mut config = Config::default();
    (config.output.width, config.output.height, config.shadows.enabled) = (200, 150, false);
    let render = |mesh: Mesh| {
        let assets = FurAssets::prepare(mesh, &config).unwrap();
        pelage::render_image(ctx, &assets, &config).unwrap()
    };
    let (a, b) = (render(smooth), render(flat));
    write_picture("hard-edges", "smooth", &a);
    write_picture("hard-edges", "flat", &b);
    // Measured: FLIP 0.008 at 400×300 (0.046 before the weld, sheets along every edge).
    let flip = flip(&b, &a);
    eprintln!("flat against smooth: FLIP {flip:.4}");
    assert!(flip < 0.02, "the flat-shaded sphere's fur differs from its smooth twin's: FLIP {flip:.4}");
    let (covered_a, covered_b) = (coverage(&a, &config), coverage(&b, &config));
    assert!((covered_a - covered_b).abs() < 0.01, "coverage {covered_b:.3} against {covered_a:.3}");
}

#[test]
fn thin_parts_keep_their_shape_under_default_fur() {
    // A bar 0.1 thick and 2 long: at 0.12 R its fur would be 0.12 long, more than the bar is thick.
    let bar = pelage::core::input::mesh::torus(&pelage::core::input::mesh::TorusParams {
        major_radius: 1.0,
        minor_radius: 0.05,
        ..Default::default()
    })
    .unwrap();
    use pelage::core::settings::config::DEFAULT_LENGTH;
    let config = Config::default();
    let assets = FurAssets::prepare(bar, &config).unwrap();
    let radius = assets.bounds.radius();
    let length = assets.fur_length(&config);
    assert!(length < DEFAULT_LENGTH * radius * 0.6, "{length} of {}", DEFAULT_LENGTH * radius);
    let share = config.fur.thickness_share;
    assert!((length - share * 0.1).abs() < 0.01 * share, "{share} of the tube's 0.1: {length}");
    assert!(assets.length_note(&config).unwrap().contains("--length (fur.length) sets it"));
    // A length asked for is the length drawn, and says nothing.
    let mut asked = config.clone();
    asked.fur.length = Some(DEFAULT_LENGTH);
    assert_eq!(assets.fur_length(&asked), DEFAULT_LENGTH * radius, "the length asked");
    assert!(assets.length_note(&asked).is_none());
    let mut unlimited = config.clone();
    unlimited.fur.thickness_share = 0.0;
    assert_eq!(assets.fur_length(&unlimited), DEFAULT_LENGTH * radius, "share 0: no limit");
    // The default torus keeps its length: its tube is 0.7 thick, more than 0.12 R.
    let torus =
        FurAssets::prepare(pelage::core::input::mesh::torus(&Default::default()).unwrap(), &config).unwrap();
    assert_eq!(torus.fur_length(&config), DEFAULT_LENGTH * torus.bounds.radius());
    assert!(torus.length_note(&config).is_none());
}

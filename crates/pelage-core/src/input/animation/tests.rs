use std::path::Path;

use glam::{Mat4, Quat, Vec3};

use super::*;
use crate::input::files::{Folder, PathPolicy};
use crate::input::mesh::parse_gltf;

fn model(name: &str) -> std::path::PathBuf {
    crate::input::test_models::shared(name)
}

fn rig_of(bytes: &[u8], folder: &Path) -> Result<Rig, String> {
    let (raw, _) = parse_gltf(bytes, Some(Folder { path: folder, policy: PathPolicy::BesideOnly }))
        .map_err(|e| e.to_string())?;
    Ok((*raw.rig.ok_or("the file has no rig")?).clone())
}

/// The document and its buffers, read here (data URIs or files beside it) and not by the loader.
fn import(name: &str) -> (gltf::Document, Vec<Vec<u8>>) {
    use base64::Engine as _;
    let path = model(name);
    let gltf = gltf::Gltf::open(&path).unwrap();
    let buffers = gltf
        .document
        .buffers()
        .map(|b| match b.source() {
            gltf::buffer::Source::Uri(uri) => match uri.split_once(";base64,") {
                Some((_, data)) => base64::engine::general_purpose::STANDARD.decode(data).unwrap(),
                None => std::fs::read(path.parent().unwrap().join(uri)).unwrap(),
            },
            gltf::buffer::Source::Bin => gltf.blob.clone().unwrap(),
        })
        .collect();
    (gltf.document, buffers)
}

fn curve(times: &[f32], values: &[f32], width: usize, interpolation: Interpolation, rotation: bool) -> Curve {
    Curve::new(times.to_vec(), values.to_vec(), width, interpolation, rotation).unwrap()
}

fn at(curve: &Curve, t: f32) -> Vec<f32> {
    let mut out = vec![0.0; curve.width];
    curve.sample(t, &mut out);
    out
}

#[test]
fn step_holds_each_key_until_the_next() {
    let c = curve(&[0.0, 1.0, 2.0], &[1.0, 5.0, -3.0], 1, Interpolation::Step, false);
    assert_eq!(at(&c, -1.0), [1.0]);
    assert_eq!(at(&c, 0.99), [1.0]);
    assert_eq!(at(&c, 1.0), [5.0]);
    assert_eq!(at(&c, 1.7), [5.0]);
    assert_eq!(at(&c, 9.0), [-3.0]);
}

#[test]
fn linear_interpolates_vectors_and_slerps_rotations_along_the_shorter_arc() {
    let c = curve(&[1.0, 3.0], &[0.0, 2.0, 4.0, 1.0, 0.0, 8.0], 3, Interpolation::Linear, false);
    // A quarter of the way: 0 + 0.25·(1 − 0), 2 + 0.25·(0 − 2), 4 + 0.25·(8 − 4).
    assert_eq!(at(&c, 1.5), [0.25, 1.5, 5.0]);
    // 0° about z to 90° about z, stored as −q for the second key: the short way is 45° at the middle,
    // not the 135° the long way round would give.
    let (s, c45) = (std::f32::consts::FRAC_1_SQRT_2, (std::f32::consts::PI / 8.0).cos());
    let r = curve(&[0.0, 1.0], &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -s, -s], 4, Interpolation::Linear, true);
    let q = Quat::from_slice(&at(&r, 0.5));
    let expected = Quat::from_xyzw(0.0, 0.0, (std::f32::consts::PI / 8.0).sin(), c45);
    assert!(q.dot(expected).abs() > 1.0 - 1e-6, "{q} vs {expected}");
    assert!((q.length() - 1.0).abs() < 1e-6);
    // Slerp keeps constant angular speed: a quarter of the way is 22.5°.
    let quarter = Quat::from_slice(&at(&r, 0.25));
    assert!((quarter.angle_between(Quat::IDENTITY) - std::f32::consts::PI / 8.0).abs() < 1e-5);
}

#[test]
fn cubic_spline_follows_the_hermite_basis_with_tangents_scaled_by_the_gap() {
    // Keys (in-tangent, value, out-tangent): t=0: (9, 0, 1); t=2: (3, 4, 9). At s = 0.5 (t = 1):
    // h00 = h01 = 0.5, h10 = 0.125, h11 = −0.125, so p = 0.5·0 + 0.125·2·1 + 0.5·4 − 0.125·2·3 = 1.5.
    let c = curve(&[0.0, 2.0], &[9.0, 0.0, 1.0, 3.0, 4.0, 9.0], 1, Interpolation::CubicSpline, false);
    assert!((at(&c, 1.0)[0] - 1.5).abs() < 1e-6, "{:?}", at(&c, 1.0));
    assert_eq!(at(&c, 0.0), [0.0]);
    assert_eq!(at(&c, 2.0), [4.0]);
    // Out of range: the end values, not the tangents.
    assert_eq!(at(&c, 5.0), [4.0]);
}

#[test]
fn malformed_curves_are_refused_with_a_reason() {
    let bad = |times: &[f32], values: &[f32]| {
        Curve::new(times.to_vec(), values.to_vec(), 1, Interpolation::Linear, false).unwrap_err()
    };
    assert!(
        bad(&[0.0, 1.0], &[1.0]).contains("2 key times but 1 output values"),
        "{}",
        bad(&[0.0, 1.0], &[1.0])
    );
    assert!(bad(&[0.0, f32::NAN], &[1.0, 2.0]).contains("not a finite number"));
    assert!(bad(&[0.0, 1.0], &[1.0, f32::INFINITY]).contains("not a finite number"));
    assert!(bad(&[1.0, 1.0], &[1.0, 2.0]).contains("must increase"));
    assert!(bad(&[], &[]).contains("no keys"));
}

/// The glTF's own numbers, read with the glTF crate, independently of the rig.
struct SimpleSkin {
    positions: Vec<Vec3>,
    joints: Vec<[u16; 4]>,
    weights: Vec<[f32; 4]>,
    inverse_bind: Vec<Mat4>,
    times: Vec<f32>,
    rotations: Vec<Quat>,
}

fn simple_skin() -> SimpleSkin {
    let (document, buffers) = import("gltf/simple_skin.gltf");
    let get = |b: gltf::Buffer| Some(&buffers[b.index()][..]);
    let primitive = document.meshes().next().unwrap().primitives().next().unwrap();
    let reader = primitive.reader(get);
    let skin = document.skins().next().unwrap();
    let channel = document.animations().next().unwrap().channels().next().unwrap();
    let animation = channel.reader(get);
    let gltf::animation::util::ReadOutputs::Rotations(rotations) = animation.read_outputs().unwrap() else {
        panic!("simple_skin animates a rotation")
    };
    SimpleSkin {
        positions: reader.read_positions().unwrap().map(Vec3::from_array).collect(),
        joints: reader.read_joints(0).unwrap().into_u16().collect(),
        weights: reader.read_weights(0).unwrap().into_f32().collect(),
        inverse_bind: skin
            .reader(get)
            .read_inverse_bind_matrices()
            .unwrap()
            .map(|m| Mat4::from_cols_array_2d(&m))
            .collect(),
        times: animation.read_inputs().unwrap().collect(),
        // Unit quaternions, as glTF requires rotations to be (the file rounds √½ to 0.707).
        rotations: rotations.into_f32().map(|q| Quat::from_array(q).normalize()).collect(),
    }
}

#[test]
fn simple_skin_deforms_like_joint_matrices_times_inverse_bind_times_weights() {
    crate::needs_shared_models!("gltf/simple_skin.gltf");
    let file = simple_skin();
    let bytes = std::fs::read(model("gltf/simple_skin.gltf")).unwrap();
    let rig = rig_of(&bytes, &model("gltf")).unwrap();
    assert_eq!(rig.clips.len(), 1);
    let clip = Some(0);
    let mut checked = 0;
    for t in [0.0, 0.25, 0.5, 1.3, 2.0, 2.75, 4.1, 5.5, 7.0] {
        // The test's own pose: node 1 stands at (0, 1, 0); node 2, its child, turns by the keys,
        // interpolated with glam's slerp.
        let k = file.times.partition_point(|&k| k <= t).clamp(1, file.times.len() - 1) - 1;
        let s = ((t - file.times[k]) / (file.times[k + 1] - file.times[k])).clamp(0.0, 1.0);
        let rotation = file.rotations[k].slerp(file.rotations[k + 1], s);
        let joint1 = Mat4::from_translation(Vec3::Y);
        let joint2 = joint1 * Mat4::from_quat(rotation);
        let globals = [joint1, joint2];
        let posed = pose_points(&rig, &rig.pose(clip, t));
        for (v, p) in file.positions.iter().enumerate() {
            let mut m = Mat4::ZERO;
            for i in 0..4 {
                m += globals[file.joints[v][i] as usize]
                    * file.inverse_bind[file.joints[v][i] as usize]
                    * file.weights[v][i];
            }
            let expected = m.transform_point3(*p);
            let got = posed[v].position;
            assert!((got - expected).length() < 1e-5, "t = {t}, vertex {v}: {got} vs {expected}");
            checked += 1;
        }
    }
    assert_eq!(checked, 9 * 10);
    // The strip does bend: its top moves sideways at the 90° key.
    let bent = pose_points(&rig, &rig.pose(clip, 1.5));
    assert!((bent[9].position - file.positions[9]).length() > 0.5);
}

#[test]
fn animated_morph_cube_is_base_plus_weighted_deltas_at_its_keys() {
    crate::needs_shared_models!("gltf/AnimatedMorphCube.gltf");
    let (document, buffers) = import("gltf/AnimatedMorphCube.gltf");
    let get = |b: gltf::Buffer| Some(&buffers[b.index()][..]);
    let node = document.nodes().next().unwrap();
    let placed = Mat4::from_cols_array_2d(&node.transform().matrix());
    let primitive = document.meshes().next().unwrap().primitives().next().unwrap();
    let reader = primitive.reader(get);
    let base: Vec<Vec3> = reader.read_positions().unwrap().map(Vec3::from_array).collect();
    let deltas: Vec<Vec<Vec3>> =
        reader.read_morph_targets().map(|(p, _, _)| p.unwrap().map(Vec3::from_array).collect()).collect();
    let channel = document.animations().next().unwrap().channels().next().unwrap();
    let times: Vec<f32> = channel.reader(get).read_inputs().unwrap().collect();
    let gltf::animation::util::ReadOutputs::MorphTargetWeights(w) =
        channel.reader(get).read_outputs().unwrap()
    else {
        panic!("the cube animates weights")
    };
    let weights: Vec<f32> = w.into_f32().collect();
    assert_eq!(deltas.len(), 2);

    let bytes = std::fs::read(model("gltf/AnimatedMorphCube.gltf")).unwrap();
    let rig = rig_of(&bytes, &model("gltf")).unwrap();
    let mut largest = 0.0f32;
    for (k, &t) in times.iter().enumerate() {
        let posed = pose_points(&rig, &rig.pose(Some(0), t));
        for (v, b) in base.iter().enumerate() {
            let morphed = *b + deltas[0][v] * weights[2 * k] + deltas[1][v] * weights[2 * k + 1];
            let expected = placed.transform_point3(morphed);
            assert!((posed[v].position - expected).length() < 1e-4, "key {k}, vertex {v}");
            largest = largest.max((expected - placed.transform_point3(*b)).length());
        }
    }
    assert!(largest > 1.0, "the keys move the cube's vertices visibly ({largest})");
}

#[test]
fn parents_come_before_children_in_the_pose_order() {
    let order = parent_first_order(&[Some(2), None, Some(1), Some(0)]);
    let position = |n: usize| order.iter().position(|&o| o == n).unwrap();
    assert_eq!(order.len(), 4);
    assert!(position(1) < position(2) && position(2) < position(0) && position(0) < position(3));
}

#[test]
fn the_cofactor_maps_normals_like_the_inverse_transpose() {
    let m =
        glam::Mat3::from_cols(Vec3::new(2.0, 0.3, 0.0), Vec3::new(0.1, 1.0, 0.4), Vec3::new(0.0, 0.2, 3.0));
    let n = Vec3::new(0.3, 0.8, -0.5).normalize();
    let expected = (m.inverse().transpose() * n).normalize();
    assert!((normal_matrix(m) * n).normalize().dot(expected) > 1.0 - 1e-6);
    let mirrored = m * glam::Mat3::from_diagonal(Vec3::new(-1.0, 1.0, 1.0));
    let expected = (mirrored.inverse().transpose() * n).normalize();
    assert!((normal_matrix(mirrored) * n).normalize().dot(expected) > 1.0 - 1e-6);
}

/// simple_skin.gltf with `from` replaced by `to` (once, and it must be there).
fn edited(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(model("gltf/simple_skin.gltf")).unwrap();
    assert!(text.contains(from), "{from:?} is in simple_skin.gltf");
    text.replacen(from, to, 1)
}

fn refusal(text: &str) -> String {
    rig_of(text.as_bytes(), &model("gltf")).unwrap_err()
}

#[test]
fn broken_skins_and_animations_are_refused_with_one_line_naming_the_problem() {
    crate::needs_shared_models!("gltf/simple_skin.gltf");
    let cases = [
        (
            edited("\"joints\" : [ 1, 2 ]", "\"joints\" : [ 1, 9 ]"),
            "skin 0 lists joint node 9, but there are 3 nodes",
        ),
        (edited("\"joints\" : [ 1, 2 ]", "\"joints\" : [ 1, 2, 0 ]"), "2 inverse bind matrices for 3 joints"),
        (
            edited("\"joints\" : [ 1, 2 ]", "\"joints\" : [ 1 ]").replacen(
                "\"count\" : 2,",
                "\"count\" : 1,",
                1,
            ),
            "vertex 2 uses joint 1, but its skin has 1 joints",
        ),
        (edited("\"node\" : 2,", "\"node\" : 5,"), "animation 0 channel 0 targets node 5, but there are 3"),
        (edited("\"count\" : 12,", "\"count\" : 11,"), "has 11 key times but 12 output values"),
    ];
    for (text, expected) in cases {
        let message = refusal(&text);
        assert!(message.contains(expected), "{message:?} should say {expected:?}");
        assert!(!message.contains('\n'), "one line: {message:?}");
    }
}

/// Why simple_skin.gltf is refused once `patch` has changed the bytes of its buffer `buffer`.
fn refusal_with_patched_buffer(buffer: usize, patch: impl Fn(&mut Vec<u8>)) -> String {
    use base64::Engine as _;
    let text = std::fs::read_to_string(model("gltf/simple_skin.gltf")).unwrap();
    let engine = base64::engine::general_purpose::STANDARD;
    let uri = text.split("data:application/gltf-buffer;base64,").nth(buffer + 1).unwrap();
    let uri = &uri[..uri.find('"').unwrap()];
    let mut data = engine.decode(uri).unwrap();
    patch(&mut data);
    refusal(&text.replace(uri, &engine.encode(&data)))
}

#[test]
fn a_nan_key_time_is_refused() {
    crate::needs_shared_models!("gltf/simple_skin.gltf");
    // Buffer 3 holds the 12 key times, then the rotations.
    let message = refusal_with_patched_buffer(3, |data| data[4..8].copy_from_slice(&f32::NAN.to_le_bytes()));
    assert!(message.contains("key time 1 is not a finite number"), "{message}");
}

#[test]
fn all_zero_weights_name_the_mesh() {
    crate::needs_shared_models!("gltf/simple_skin.gltf");
    // Buffer 1: joints (10 × 8 bytes), then the weights (10 × 16 bytes) from byte 160.
    let message = refusal_with_patched_buffer(1, |data| data[160 + 3 * 16..160 + 4 * 16].fill(0));
    assert!(message.contains("mesh 0 vertex 3 has all joint weights zero"), "{message}");
}

#[test]
fn an_unknown_clip_lists_the_clips_there_are() {
    crate::needs_shared_models!("gltf/simple_skin.gltf");
    let bytes = std::fs::read(model("gltf/simple_skin.gltf")).unwrap();
    let rig = rig_of(&bytes, &model("gltf")).unwrap();
    let message = rig.clip_index("Walk").unwrap_err();
    assert!(
        message.contains("no clip named \"Walk\"") && message.contains("animation 0 (5.50 s)"),
        "{message}"
    );
}

#[test]
fn wuson_binds_where_it_loads_and_runs_away_from_it() {
    crate::needs_shared_models!("wuson_skinned.glb");
    let bytes = std::fs::read(model("wuson_skinned.glb")).unwrap();
    let (raw, _) =
        parse_gltf(&bytes, Some(Folder { path: &model(""), policy: PathPolicy::BesideOnly })).unwrap();
    let rig = raw.rig.unwrap();
    let radius = crate::input::mesh::Bounds::of(&raw.positions).radius();
    let farthest = |pose: &Pose| {
        let posed = pose_points(&rig, pose);
        posed.iter().zip(&raw.positions).map(|(a, b)| (a.position - *b).length()).fold(0.0, f32::max) / radius
    };
    // The static load is the rest pose; the Wuson_Bind clip, and the file's stored positions, are it too.
    assert!(farthest(&rig.pose(Some(rig.clip_index("Wuson_Bind").unwrap()), 0.0)) < 1e-5);
    let stored =
        rig.bind_positions.iter().zip(&raw.positions).map(|(a, b)| (*a - *b).length()).fold(0.0, f32::max);
    assert!(stored / radius < 1e-5, "{stored}");
    let run = rig.clip_index("Wuson_Run").unwrap();
    assert!(farthest(&rig.pose(Some(run), 0.3)) > 0.1, "the run moves the legs by a tenth of R");
}

#[test]
fn the_deformer_at_the_rest_pose_gives_back_the_loaded_frames_and_keeps_seams_welded() {
    crate::needs_shared_models!("wuson_skinned.glb");
    let mesh = crate::Mesh::load(&model("wuson_skinned.glb")).unwrap();
    let rig = mesh.rig.clone().unwrap();
    let deformer = Deformer::new(rig.clone(), &mesh);
    let mut surface = Surface::default();
    deformer.deform(&rig.rest_pose(), &mut surface);
    let worst = |a: &[Vec3], b: &[Vec3]| a.iter().zip(b).map(|(x, y)| (*x - *y).length()).fold(0.0, f32::max);
    assert!(worst(&surface.positions, &mesh.positions) < 1e-5);
    assert!(worst(&surface.normals, &mesh.normals) < 1e-4);
    assert!(worst(&surface.tangents, &mesh.tangents) < 1e-4);
    assert!(worst(&surface.bitangents, &mesh.bitangents) < 1e-4);
    // Mid-run: unit, orthogonal frames, and every seam copy of a position where its twin is.
    deformer.deform(&rig.pose(Some(rig.clip_index("Wuson_Run").unwrap()), 0.4), &mut surface);
    let mut first = std::collections::HashMap::new();
    for v in 0..surface.positions.len() {
        let (n, t, b) = (surface.normals[v], surface.tangents[v], surface.bitangents[v]);
        assert!((n.length() - 1.0).abs() < 1e-4 && (t.length() - 1.0).abs() < 1e-4 && n.dot(t).abs() < 1e-4);
        assert!((b - n.cross(t)).length() < 1e-4 || (b + n.cross(t)).length() < 1e-4);
        let twin = *first.entry(mesh.source_position[v]).or_insert(v);
        assert_eq!(surface.positions[v], surface.positions[twin]);
        assert_eq!(surface.normals[v], surface.normals[twin]);
    }
    assert!(worst(&surface.positions, &mesh.positions) > 0.1);
}

#[test]
fn the_gpu_tables_deform_like_the_reference() {
    crate::needs_shared_models!("wuson_skinned.glb", "gltf/AnimatedMorphCube.gltf", "gltf/simple_skin.gltf");
    for name in ["wuson_skinned.glb", "gltf/AnimatedMorphCube.gltf", "gltf/simple_skin.gltf"] {
        let bytes = std::fs::read(model(name)).unwrap();
        let (raw, _) = parse_gltf(&bytes, Some(Folder::of(&model(name), PathPolicy::BesideOnly))).unwrap();
        let rig = raw.rig.unwrap();
        let mesh = crate::Mesh::load(&model(name)).unwrap();
        let tables = DeformTables::new(&Deformer::new(rig.clone(), &mesh));
        assert_eq!(tables.rest_frames.len(), 2 * mesh.positions.len());
        for t in [0.0, 0.3, 0.77] {
            let error = tables_error(&rig, &tables, &rig.pose(Some(0), t));
            assert!(error < 1e-4, "{name} at {t}: {error}");
        }
    }
}

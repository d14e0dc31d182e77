// Skinning and morphing, once per frame, one invocation per render vertex (pelage-core's
// `Deformer` is the reference): p = M·(b + Σ wᵢδᵢ), M = Σ w_j·J_j; the rest frame is carried by
// M's linear part, normals by its cofactor with det's sign. Writes position, normal, tangent and
// bitangent into the mesh vertex buffer that the base pass and every shell read.

struct DeformPoint {
    position: vec4<f32>,
    joints: array<u32, 8>,
    weights: array<f32, 8>,
    // First delta triple, stride between targets, target count, first weight.
    morph: vec4<u32>,
}

struct DeformParams {
    vertex_count: u32,
    floats_per_vertex: u32,
    _pad0: u32,
    _pad1: u32,
}

@group(0) @binding(0) var<storage, read> points: array<DeformPoint>;
@group(0) @binding(1) var<storage, read> deltas: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> rest_frames: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> joint_matrices: array<mat4x4<f32>>;
@group(0) @binding(4) var<storage, read> morph_weights: array<f32>;
@group(0) @binding(5) var<storage, read_write> vertices: array<f32>;
@group(0) @binding(6) var<uniform> params: DeformParams;

fn cofactor(m: mat3x3<f32>) -> mat3x3<f32> {
    return mat3x3<f32>(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
}

fn write3(base: u32, v: vec3<f32>) {
    vertices[base] = v.x;
    vertices[base + 1u] = v.y;
    vertices[base + 2u] = v.z;
}

@compute @workgroup_size(64)
fn deform(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = id.x;
    if (v >= params.vertex_count) {
        return;
    }
    let rest_normal = rest_frames[2u * v];
    let rest_tangent = rest_frames[2u * v + 1u];
    let point = points[bitcast<u32>(rest_tangent.w)];
    var p = point.position.xyz;
    var dn = vec3<f32>(0.0);
    var dt = vec3<f32>(0.0);
    for (var t = 0u; t < point.morph.z; t++) {
        let k = 3u * (point.morph.x + t * point.morph.y);
        let w = morph_weights[point.morph.w + t];
        p += deltas[k].xyz * w;
        dn += deltas[k + 1u].xyz * w;
        dt += deltas[k + 2u].xyz * w;
    }
    var m = mat4x4<f32>(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
    for (var i = 0u; i < 8u; i++) {
        let w = point.weights[i];
        if (w != 0.0) {
            m += joint_matrices[point.joints[i]] * w;
        }
    }
    let l = mat3x3<f32>(m[0].xyz, m[1].xyz, m[2].xyz);
    let sign = select(1.0, -1.0, determinant(l) < 0.0);
    var n = cofactor(l) * sign * (rest_normal.xyz + dn);
    n = select(vec3<f32>(0.0, 1.0, 0.0), normalize(n), dot(n, n) > 1e-30);
    var t = l * (rest_tangent.xyz + dt);
    t = t - n * dot(n, t);
    if (dot(t, t) > 1e-30) {
        t = normalize(t);
    } else {
        // Any unit vector across the normal (the reference uses glam's any_orthonormal_vector).
        let s = select(-1.0, 1.0, n.z >= 0.0);
        let a = -1.0 / (s + n.z);
        t = vec3<f32>(1.0 + s * n.x * n.x * a, s * n.x * n.y * a, -s * n.x);
    }
    let base = v * params.floats_per_vertex;
    write3(base, (m * vec4<f32>(p, 1.0)).xyz);
    write3(base + 3u, n);
    write3(base + 6u, t);
    write3(base + 9u, cross(n, t) * rest_normal.w);
}

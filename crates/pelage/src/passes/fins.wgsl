// Fins at the silhouette (beyond the paper, Lengyel et al. 2001): one instance per mesh edge, a strip of
// `fur.fin_segments` quads standing on the edge and bent like the shells (β + φ, the groom, the
// wetness), textured with the strands seen from the side. The vertex stage keeps silhouette edges
// (one face towards the eye and one away, or a border), fades each by how edge-on its surface is
// (`fin_weight`) and collapses the fins that do not show.

// a, b, the corner opposite in the first triangle and in the second (FIN_NO_TRIANGLE: a border).
@group(2) @binding(FIN_BINDING_EDGES) var<storage, read> fin_edges: array<vec4<u32>>;
@group(2) @binding(FIN_BINDING_VERTICES) var<storage, read> mesh_vertices: array<f32>;
@group(2) @binding(FIN_BINDING_STRANDS) var<storage, read> strand_vertices: array<f32>;
@group(2) @binding(FIN_BINDING_GROOM) var<storage, read> groom_vertices: array<f32>;
// Coverage of the strands seen from the side: x along the tile, y the height (roots in row 0).
@group(2) @binding(FIN_BINDING_TEXTURE) var fin_texture: texture_2d<f32>;

fn vec3_at(i: u32) -> vec3<f32> {
    return vec3<f32>(mesh_vertices[i], mesh_vertices[i + 1u], mesh_vertices[i + 2u]);
}

// The vertex buffers' vertex `i`, as the shells' vertex stage receives it.
fn mesh_vertex(i: u32) -> MeshVertex {
    let b = i * MESH_VERTEX_FLOATS;
    let uv = vec2<f32>(mesh_vertices[b + 12u], mesh_vertices[b + 13u]);
    let wet_uv = vec2<f32>(mesh_vertices[b + 14u], mesh_vertices[b + 15u]);
    let color_uv = vec2<f32>(mesh_vertices[b + 16u], mesh_vertices[b + 17u]);
    return MeshVertex(vec3_at(b), vec3_at(b + 3u), vec3_at(b + 6u), vec3_at(b + 9u), uv, wet_uv, color_uv);
}

fn strand_vertex(i: u32) -> StrandVertex {
    let b = i * STRAND_VERTEX_FLOATS;
    return StrandVertex(vec3<f32>(strand_vertices[b], strand_vertices[b + 1u], strand_vertices[b + 2u]));
}

fn groom_vertex(i: u32) -> GroomVertex {
    let b = i * GROOM_VERTEX_FLOATS;
    return GroomVertex(groom_vertices[b], vec2<f32>(groom_vertices[b + 1u], groom_vertices[b + 2u]), groom_vertices[b + 3u]);
}

// The colour UV's Jacobian in the fur's UV on the triangle a, b, c (zero where degenerate).
fn color_jacobian(a: MeshVertex, b: MeshVertex, c: MeshVertex) -> mat2x2<f32> {
    let f1 = b.uv - a.uv;
    let f2 = c.uv - a.uv;
    let det = f1.x * f2.y - f2.x * f1.y;
    if !(abs(det) > 0.0) || !(abs(det) < 1e30) {
        return mat2x2<f32>(vec2<f32>(0.0), vec2<f32>(0.0));
    }
    let inverse = mat2x2<f32>(vec2<f32>(f2.y, -f1.y), vec2<f32>(-f2.x, f1.x)) * (1.0 / det);
    return mat2x2<f32>(b.color_uv - a.color_uv, c.color_uv - a.color_uv) * inverse;
}

struct FinVarying {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) uv: vec2<f32>,
    @location(2) tangent: vec3<f32>,
    @location(3) height: f32,
    // Along the edge, in tiles of the fur texture (a phase per edge, so fins do not repeat).
    @location(4) along: f32,
    @location(5) @interpolate(flat) weight: f32,
    // The edge's direction in tile space: the clump offset moves the lookup along it.
    @location(6) @interpolate(flat) edge_direction: vec2<f32>,
    // The colour texture's UV, and the first triangle's Jacobian of it in the fur's UV (columns).
    @location(7) color_uv: vec2<f32>,
    @location(8) @interpolate(flat) to_color_u: vec2<f32>,
    @location(9) @interpolate(flat) to_color_v: vec2<f32>,
}

@vertex
fn vs_fin(@builtin(vertex_index) corner: u32, @builtin(instance_index) edge: u32) -> FinVarying {
    let ends = fin_edges[edge];
    let a = mesh_vertex(ends.x);
    let b = mesh_vertex(ends.y);
    let mid = (view.model * vec4<f32>((a.position + b.position) * 0.5, 1.0)).xyz;
    let normal = normalize((view.model * vec4<f32>(a.normal + b.normal, 0.0)).xyz);
    let eye = view.eye_position - mid;
    var weight = fin_weight(abs(dot(normal, normalize(eye))));
    if ends.w != FIN_NO_TRIANGLE {
        let c = vec3_at(ends.z * MESH_VERTEX_FLOATS);
        let d = vec3_at(ends.w * MESH_VERTEX_FLOATS);
        let eye_model = (transpose(view.model) * vec4<f32>(eye, 0.0)).xyz;
        let first = dot(cross(b.position - a.position, c - a.position), eye_model);
        let second = dot(cross(a.position - b.position, d - b.position), eye_model);
        weight = select(0.0, weight, first * second <= 0.0);
    }
    var out: FinVarying;
    out.weight = weight;
    if weight <= 0.0 {
        // Not near the silhouette: every corner on one point, nothing drawn.
        out.clip = vec4<f32>(0.0, 0.0, -1.0, 1.0);
        return out;
    }
    // A strip: corners 2j and 2j + 1 are the edge's two ends at height j / segments.
    let side = corner & 1u;
    let index = select(ends.x, ends.y, side == 1u);
    var v = a;
    if side == 1u {
        v = b;
    }
    let g = groom_vertex(index);
    let h = f32(corner >> 1u) / f32(fur.fin_segments);
    let frame = strand_frame(v, strand_vertex(index), g);
    let rho = vertex_wetness(v.wet_uv);
    let to_color = color_jacobian(a, b, mesh_vertex(ends.z));
    out.to_color_u = to_color[0];
    out.to_color_v = to_color[1];
    out.color_uv = v.color_uv;
    let world = (view.model * vec4<f32>(v.position + vertex_offset(h, frame, rho) * g.length, 1.0)).xyz;
    let span = (b.uv - a.uv) * fur.tiling;
    out.clip = view.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.uv = v.uv;
    out.tangent = (view.model * vec4<f32>(strand_tangent(h, frame, rho), 0.0)).xyz;
    out.height = h;
    out.along = fract(f32(edge) * 0.61803398) + f32(side) * length(span);
    out.edge_direction = span / max(length(span), 1e-12);
    return out;
}

@fragment
fn fs_fin(in: FinVarying) -> @location(0) vec4<f32> {
    let h = in.height;
    // The groom's maps where the pipeline reads them (`GROOMED`), else full density.
    var g = vec4<f32>(1.0);
    if GROOMED {
        g = textureSampleLevel(groom_texture, repeat_sampler, in.uv, 0.0);
    }
    let density = g.g;
    let clumpiness = g.b;
    if g.r < GROOM_BALD {
        discard;
    }
    // Algorithm 2 as the shells have it, the offset carried along the edge.
    let clump = clump_offset(in.uv, h, clumpiness);
    let along = in.along + dot(clump.offset * fur.tiling, in.edge_direction);
    // Rows are sampled at their centres: the tips never blend with the roots.
    let row = clamp(h, 0.5 / f32(FIN_ROWS), 1.0 - 0.5 / f32(FIN_ROWS));
    let coverage = textureSampleLevel(fin_texture, repeat_sampler, vec2<f32>(along, row), 0.0).r;
    // Near the roots the shells are dense even edge-on: the fin comes in above them, so its
    // root does not draw a line across the fur where the surface is not quite edge-on.
    let alpha = coverage * density * in.weight * smoothstep(0.0, FIN_ROOT_FADE, h);
    if !clump.keep || alpha < ALPHA_DISCARD {
        discard;
    }
    let uv_color = in.color_uv + mat2x2<f32>(in.to_color_u, in.to_color_v) * clump.offset;
    var k_color = textureSampleLevel(color_texture, repeat_sampler, uv_color, 0.0).rgb;
    if fur.tip_blend > 0.0 {
        let tip = textureSampleLevel(tip_texture, repeat_sampler, in.uv + clump.offset, 0.0).rgb;
        k_color = mix(k_color, tip, fur.tip_blend * h);
    }
    let wet = wet_look(k_color, max(fur.wetness, clump.wetness));
    let e = normalize(in.world - view.eye_position);
    let lit = light_transmission(in.world);
    return vec4<f32>(kajiya_kay(normalize(in.tangent), wet.albedo, e, h, wet.shine) * lit, alpha);
}

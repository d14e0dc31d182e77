// The virtual mass-spring strands as lines (the paper's Figure 4): mesh-space points, moved by
// the model matrix, drawn white over the fur.

@vertex
fn vs_strand_line(@location(0) point: vec3<f32>) -> @builtin(position) vec4<f32> {
    return view.view_proj * (view.model * vec4<f32>(point, 1.0));
}

@fragment
fn fs_strand_line() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0, 1.0, 1.0, 1.0);
}

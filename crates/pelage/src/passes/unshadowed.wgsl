// `shadow_sample.wgsl` left out, for `pelage export-shaders`: every fragment fully lit and no
// group 1 to bind (the light's opacity map needs passes of its own). The same names.

override SHADOWED: bool = false;
override SHADOW_VERTEX: bool = false;

fn light_transmission(world: vec3<f32>) -> f32 {
    return 1.0;
}

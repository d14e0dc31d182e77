//! The uniforms of one frame, from the configuration, the assets, the camera and the model
//! matrix: the fur's, the view's, the light's map and the LOD's layer count.

use crate::{Config, FrameView, FurAssets};
use glam::{Mat4, Vec3};

use super::{
    clump_test_code, contraction_code, control_point_code, FurUniforms, ShadowUniforms, ViewUniforms,
};

/// The fur uniforms for `config` on these assets. N is the geometry texture's layer count.
pub fn fur_uniforms(assets: &FurAssets, config: &Config) -> FurUniforms {
    let fur_length = assets.fur_length(config);
    let s = &config.shading;
    FurUniforms {
        tiling: assets.tiling(config).to_array(),
        fur_length,
        layer_count: config.fur.layers,
        curl_radius: config.fur.curl_units.scale(config.fur.curl_radius, assets.bounds.radius(), fur_length),
        curl_frequency: config.fur.curl_frequency,
        wetness: config.wetness.global,
        control_point: control_point_code(config.fur.control_point),
        specular_strength: s.specular_strength,
        specular_exponent: s.specular_exponent,
        k_shadow: s.k_shadow,
        skin_brightness: s.skin_brightness,
        clump_shape: config.wetness.clump_shape,
        clump_strength: config.wetness.clump_strength,
        wet_look: u32::from(config.wetness.wet_look),
        clump_test: clump_test_code(config.wetness.clump_test),
        mipmaps: u32::from(config.fur.mipmaps),
        clump_metric: assets.clump_metric(config).to_array(),
        clump_contraction: contraction_code(config.wetness.clump_contraction),
        tip_blend: config.groom.tip_blend,
        lod_layers: config.fur.layers as f32,
        edge_fade: if config.fins.enabled { config.fins.shell_fade } else { 0.0 },
        fin_band: config.fins.band,
        fin_segments: config.fins.segments.max(1),
        texture_layers: assets.geometry_texture.layers,
        sub_samples: config.lod.sub_samples(),
        sub_texels: config.lod.sub_texels,
        sub_pixels: config.lod.sub_pixels,
        clump_packing: u32::from(config.wetness.clump_packing),
        _pad0: 0,
        _pad1: 0,
    }
}

/// n, the layers the LOD draws of these assets seen from `view` (`crate::drawing::lod`).
pub fn lod_layers(assets: &FurAssets, config: &Config, view: &FrameView, model: Mat4) -> f32 {
    let fur_length = assets.fur_length(config);
    let bounds = (assets.bounds.center(), assets.bounds.radius() + fur_length);
    let pixels = crate::drawing::lod::projected_fur_pixels(view, model, bounds, fur_length);
    config.lod.layers(config.fur.layers, pixels)
}

/// The shells the light's opacity pass draws (`shadows.layers`, at most N), or none with
/// shadows off (the light's passes are skipped).
pub fn shadow_layers(config: &Config, layer_count: u32) -> Option<u32> {
    config.shadows.enabled.then(|| config.shadows.layers.clamp(1, layer_count))
}

/// The light's view of the furry mesh (placed by `model`) and the map's uniforms for `config`.
pub fn shadow_uniforms(
    assets: &FurAssets,
    config: &Config,
    model: Mat4,
) -> (crate::drawing::shadow::LightView, ShadowUniforms) {
    let s = &config.shadows;
    let fur_length = assets.fur_length(config);
    // A margin for a pose that leaves the rest bounds.
    let radius = (assets.bounds.radius() + fur_length) * 1.1;
    let light = Vec3::from_array(config.shading.light_direction);
    let view =
        crate::drawing::shadow::LightView::fit(light, model.transform_point3(assets.bounds.center()), radius);
    let uniforms = ShadowUniforms {
        light_view_proj: view.view_projection.to_cols_array_2d(),
        channel_depths: view.channel_depths(fur_length),
        bias: s.bias * fur_length / view.depth_scale,
        opacity: s.opacity,
        strength: s.strength,
        _pad: 0.0,
        enabled: u32::from(s.enabled),
    };
    (view, uniforms)
}

/// The view's uniforms seen from `view`, lit from `shading.light_direction`.
pub fn view_uniforms(view: &FrameView, model: Mat4, config: &Config) -> ViewUniforms {
    let light = Vec3::from_array(config.shading.light_direction).normalize_or(Vec3::Y);
    ViewUniforms {
        view_proj: view.clip_from_world.to_cols_array_2d(),
        model: model.to_cols_array_2d(),
        eye_position: view.eye.to_array(),
        viewport_width: view.viewport.x,
        light_direction: light.to_array(),
        viewport_height: view.viewport.y,
    }
}

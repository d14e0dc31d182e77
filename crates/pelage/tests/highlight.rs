//! Kajiya-Kay's highlight lands where the CPU formula says: a flat field of straight
//! strands (T = +Y everywhere) under a known light and camera shows its brightest band on the
//! rows whose viewing direction lies on the light's reflection cone, θ_E = π − θ_L.

mod common;

use common::*;
use pelage::core::drawing::shading::KajiyaKay;
use pelage::core::input::mesh::RawMesh;
use pelage::glam::{Vec2, Vec3};
use pelage::{Camera, Config, FurAssets, Mesh};

/// A 2 × 2 square in the XZ plane facing +Y, as a grid of quads with UVs.
fn floor_mesh() -> Mesh {
    let n = 16u32;
    let mut raw = RawMesh::default();
    for j in 0..=n {
        for i in 0..=n {
            let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
            raw.positions.push(Vec3::new(2.0 * u - 1.0, 0.0, 1.0 - 2.0 * v));
            raw.uvs.push(Vec2::new(u, v));
        }
    }
    for j in 0..n {
        for i in 0..n {
            let k = j * (n + 1) + i;
            for corner in [k, k + 1, k + n + 2, k, k + n + 2, k + n + 1] {
                raw.position_indices.push(corner);
                raw.uv_indices.push(corner);
            }
        }
    }
    Mesh::from_raw(raw).unwrap()
}

/// Mean luminance of each row over the pixels that are not background.
fn row_luminance(image: &pelage::RenderedImage) -> Vec<f64> {
    let bg = &image.rgba[..3];
    (0..image.height as usize)
        .map(|y| {
            let row = &image.rgba[y * image.width as usize * 4..(y + 1) * image.width as usize * 4];
            let fur: Vec<f64> = row
                .chunks(4)
                .filter(|p| (0..3).any(|c| (p[c] as i32 - bg[c] as i32).abs() > 6))
                .map(|p| 0.2126 * p[0] as f64 + 0.7152 * p[1] as f64 + 0.0722 * p[2] as f64)
                .collect();
            if fur.len() < 10 {
                0.0
            } else {
                fur.iter().sum::<f64>() / fur.len() as f64
            }
        })
        .collect()
}

fn argmax(values: &[f64]) -> usize {
    (0..values.len()).max_by(|&a, &b| values[a].total_cmp(&values[b])).unwrap()
}

#[test]
fn the_highlight_band_sits_on_the_reflection_cone() {
    let Some(ctx) = gpu() else { return };
    let mut config = Config::default();
    (config.output.width, config.output.height) = (240, 240);
    config.dynamics.enabled = false;
    config.camera.yaw = Some(0.0);
    config.camera.pitch = 30.0;
    // The light below the horizon, behind the field: its reflection cone (θ = 60° from +Y
    // towards the eye) crosses the rows the camera sees, at elevation 30°.
    config.shading.light_direction = [0.0, -0.5, -0.866];
    config.shading.specular_strength = 1.5;
    config.shading.specular_exponent = 40.0;
    let assets = FurAssets::prepare(floor_mesh(), &config).unwrap();
    let image = pelage::render_image(ctx, &assets, &config).unwrap();
    let fur_length = assets.fur_length(&config);
    let camera = Camera::framing(&assets.mesh.positions, fur_length, &config.camera, 1.0);
    let light = Vec3::from_array(config.shading.light_direction).normalize();
    let kk = KajiyaKay { specular_strength: 1.0, specular_exponent: 40.0, k_shadow: 1.0 };
    // The CPU prediction on the tip layer (y = L0) along the middle column.
    let predict = |towards_fragment: bool| -> Vec<f64> {
        (0..image.height)
            .map(|y| {
                let (eye, dir) = camera.ray(120.0, y as f32 + 0.5, 240.0, 240.0);
                let t = (fur_length - eye.y) / dir.y;
                if !(t > 0.0) || (eye + dir * t).x.abs() > 1.0 || (eye + dir * t).z.abs() > 1.0 {
                    return 0.0;
                }
                let e = if towards_fragment { dir } else { -dir };
                kk.shade(Vec3::Y, light, e, Vec3::ZERO, 1.0, 1.0).x as f64
            })
            .collect()
    };
    let (spec_row, retro_row) = (argmax(&predict(true)), argmax(&predict(false)));
    let rendered = argmax(&row_luminance(&image));
    eprintln!(
        "highlight row: rendered {rendered}, docs/METHOD.md's E {spec_row}, E towards the camera {retro_row}"
    );
    assert!(spec_row.abs_diff(retro_row) > 40, "the two readings must predict different rows");
    assert!(
        rendered.abs_diff(spec_row) <= 12,
        "the highlight is on row {rendered}; the reflection cone predicts {spec_row} (E towards the camera: {retro_row})"
    );
}

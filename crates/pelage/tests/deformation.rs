//! The GPU deformation pass against the CPU reference: Wuson mid-run and the morphing cube, every
//! vertex's position, normal, tangent and bitangent within 1e-4.

mod common;

use pelage::core::fur::dynamics::FurSimulation;
use pelage::{Config, FurAssets, Mesh, OffscreenRenderer};

fn compare(name: &str, clip: &str, time: f32) {
    let Some(ctx) = common::gpu() else { return };
    let mut config = Config::default();
    (config.output.width, config.output.height, config.fur.layers, config.fur.texture.size) = (64, 48, 4, 32);
    config.animation.clip = Some(clip.into());
    let Some(path) = common::shared_model(name) else { return };
    let assets = FurAssets::prepare(Mesh::load(&path).unwrap(), &config).unwrap();
    let mut offscreen = OffscreenRenderer::new(ctx, &assets, &config).unwrap();
    if !offscreen.renderer.deforms_on_gpu() {
        eprintln!("{}: no compute shaders here; the CPU reference deforms instead", ctx.adapter_summary());
        return;
    }
    let mut simulation = FurSimulation::new(&assets, &config).unwrap();
    simulation.settle(&config);
    simulation.advance_to(&assets, &config, time, 1.0 / 30.0);
    offscreen.draw(ctx, &assets, &config, &mut simulation).unwrap();
    let gpu = offscreen.renderer.read_vertices(&ctx.device, &ctx.queue).unwrap();
    let cpu = simulation.surface().unwrap();
    let floats = gpu.len() / cpu.positions.len();
    let mut worst = [0.0f32; 4];
    for v in 0..cpu.positions.len() {
        let fields = [cpu.positions[v], cpu.normals[v], cpu.tangents[v], cpu.bitangents[v]];
        for (f, reference) in fields.iter().enumerate() {
            let at = v * floats + 3 * f;
            let got = glam::Vec3::new(gpu[at], gpu[at + 1], gpu[at + 2]);
            worst[f] = worst[f].max((got - *reference).length());
        }
    }
    let moved =
        cpu.positions.iter().zip(&assets.mesh.positions).map(|(a, b)| (*a - *b).length()).fold(0.0, f32::max);
    assert!(moved > 0.05 * assets.bounds.radius(), "{name}: the pose moved the mesh ({moved})");
    assert!(
        worst.iter().all(|&w| w < 1e-4),
        "{name}: GPU vs CPU position, normal, tangent, bitangent: {worst:?}"
    );
}

#[test]
fn wuson_running_deforms_on_the_gpu_as_on_the_cpu() {
    compare("wuson_skinned.glb", "Wuson_Run", 0.4);
}

#[test]
fn the_morphing_cube_deforms_on_the_gpu_as_on_the_cpu() {
    compare("gltf/AnimatedMorphCube.gltf", "Square", 1.5);
}

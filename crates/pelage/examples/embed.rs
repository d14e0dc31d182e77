//! Embedding Pelage in your own wgpu program: your device, your queue, your target, your encoder.
//! Run with `cargo run -p pelage --example embed`.

use pelage::core::input::mesh::{torus, TorusParams};
use pelage::{Camera, Config, FrameTarget, FurAssets, FurRenderer, TargetDesc};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Your application's device and queue (here: any adapter, no window).
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let adapter = pollster::block_on(instance.request_adapter(&Default::default()))?;
    let (device, queue) = pollster::block_on(adapter.request_device(&Default::default()))?;

    // Your render target, in any colour format; Pelage needs a depth view of `pelage::DEPTH_FORMAT`.
    let (width, height) = (320, 240);
    let format = wgpu::TextureFormat::Rgba8UnormSrgb;
    let texture = |format, usage| {
        device.create_texture(&wgpu::TextureDescriptor {
            label: None,
            size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
    };
    let color = texture(format, wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC);
    let depth = texture(pelage::DEPTH_FORMAT, wgpu::TextureUsages::RENDER_ATTACHMENT);

    // Fur: CPU-side assets from a mesh and a configuration, then the GPU renderer.
    let config = Config::default();
    let assets = FurAssets::prepare(torus(&TorusParams::default())?, &config)?;
    let mut renderer = FurRenderer::new(&device, &queue, &assets, TargetDesc::new(format, 1));
    let camera = Camera::framing(
        &assets.mesh.positions,
        assets.fur_length(&config),
        // camera.distance is in the file's units; a mesh of extreme scale is rescaled on load.
        &config.camera.in_units(&assets.mesh.units),
        width as f32 / height as f32,
    );

    // Each frame: update the uniforms, record into your encoder, submit.
    renderer.update(&queue, &assets, &config, &camera, pelage::glam::Mat4::IDENTITY, height);
    let mut encoder = device.create_command_encoder(&Default::default());
    let (color_view, depth_view) =
        (color.create_view(&Default::default()), depth.create_view(&Default::default()));
    renderer.encode(
        &mut encoder,
        &FrameTarget { color: &color_view, resolve: None, depth: &depth_view },
        &config,
        None,
    );
    queue.submit([encoder.finish()]);
    device.poll(wgpu::PollType::wait_indefinitely())?;
    println!(
        "rendered {} triangles × {} layers into your {width}×{height} target",
        assets.mesh.triangle_count(),
        config.fur.layers
    );
    Ok(())
}

//! An error the device raises outside any error scope comes back from the next frame as a
//! `RenderError`, never as wgpu's panic. Its own test binary: the device is shared by the
//! tests of one binary, and another test's frame would take the error.

mod common;

use pelage::RenderError;

/// Here a buffer whose usage the device refuses, made by the caller; the frame after draws.
#[test]
fn an_error_outside_any_scope_comes_back_from_the_next_frame() {
    let Some(ctx) = common::gpu() else { return };
    let (config, assets, mut offscreen, mut simulation) = common::small_torus(ctx);
    drop(ctx.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("refused"),
        size: 16,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::MAP_WRITE,
        mapped_at_creation: false,
    }));
    match offscreen.draw(ctx, &assets, &config, &mut simulation) {
        Err(RenderError::Refused(message)) => assert!(message.contains("refused"), "{message}"),
        other => panic!("the device's error: {:?}", other.map(|f| f.layers)),
    }
    offscreen.draw(ctx, &assets, &config, &mut simulation).unwrap();
}

//! What the device cannot give comes back as a `RenderError`, never as wgpu's panic:
//! a target past the texture limit is refused in words and the renderer keeps drawing at its old
//! size; the frame's resources are made inside out-of-memory and validation error scopes.

mod common;

use pelage::RenderError;

#[test]
fn a_target_past_the_device_limit_is_an_error_and_the_old_one_stays() {
    let Some(ctx) = common::gpu() else { return };
    let (config, assets, mut offscreen, mut simulation) = common::small_torus(ctx);
    let most = ctx.device.limits().max_texture_dimension_2d;
    match offscreen.resize(ctx, most + 1, 16) {
        Err(RenderError::Limits(message)) => {
            assert!(
                message.contains("max_texture_dimension_2d") && message.contains(&most.to_string()),
                "{message}"
            )
        }
        other => panic!("a {}×16 target: {other:?}", most + 1),
    }
    let (rgba, _) = offscreen.render(ctx, &assets, &config, &mut simulation).unwrap();
    assert_eq!(rgba.len(), 24 * 16 * 4, "the old target stays");
    offscreen.resize(ctx, 32, 20).unwrap();
    let (rgba, _) = offscreen.render(ctx, &assets, &config, &mut simulation).unwrap();
    assert_eq!(rgba.len(), 32 * 20 * 4);
    assert!(rgba.chunks(4).any(|p| p != &rgba[..4]), "the resized frame shows the fur");
}

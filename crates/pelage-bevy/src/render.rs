//! The render world's side: each furry entity is extracted with its strands, mask and settings,
//! and drawn by Pelage's own `FurRenderer` on Bevy's device — the passes `pelage render` draws:
//! the light's opacity maps, the shells with their LOD and sampling, the fins — over every 3D
//! view after Bevy's transparent pass, against the view's depth.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use bevy::camera::visibility::InheritedVisibility;
use bevy::ecs::prelude::*;
use bevy::light::DirectionalLight;
use bevy::math::{Mat4, Vec3};
use bevy::render::renderer::{RenderContext, RenderDevice, RenderQueue, ViewQuery};
use bevy::render::sync_world::MainEntity;
use bevy::render::view::{ExtractedView, Msaa, ViewDepthStencilTexture, ViewTarget};
use bevy::render::Extract;
use bevy::transform::components::GlobalTransform;
use pelage::{FrameTarget, FurRenderer, TargetDesc};
use pelage_core::fur::wetness::Rect;
use pelage_core::input::animation::Surface;
use pelage_core::{Config, FrameView, FurAssets};

use crate::simulate::FurState;

/// What one furry entity hands the render world each frame. Kept from frame to frame, so the
/// per-frame copies (strands, a skinned surface) reuse their allocations.
pub struct ExtractedFur {
    assets: Arc<FurAssets>,
    generation: u64,
    /// The fur's settings, lit by the scene's light.
    config: Config,
    tips: Vec<[f32; 3]>,
    /// A skinned mesh's surface in this frame's pose.
    surface: Option<Surface>,
    /// The mask's texels that changed, or all of them for a fur the GPU does not hold yet.
    mask: Option<MaskPatch>,
    world_from_model: Mat4,
    /// World space: the furs of a view are drawn farthest first.
    centre: Vec3,
}

/// A rectangle of the wetness mask and its texels (`WetnessMask::region`).
pub struct MaskPatch {
    rect: Rect,
    texels: Vec<[f32; 4]>,
}

#[derive(Resource, Default)]
pub struct ExtractedFurs(HashMap<MainEntity, ExtractedFur>);

/// The light: the scene's first directional light (it shines along its forward axis), else the
/// fur's own `shading.light_direction`.
fn light_towards(light: Option<Vec3>, state: &FurState) -> [f32; 3] {
    let own = Vec3::from_array(state.config.shading.light_direction);
    light.unwrap_or(own).normalize_or(Vec3::Y).to_array()
}

/// `dst` becomes a copy of `src`, in the allocations it has.
fn copy_surface(dst: &mut Option<Surface>, src: Option<&Surface>) {
    match (dst.as_mut(), src) {
        (Some(d), Some(s)) => {
            d.positions.clone_from(&s.positions);
            d.normals.clone_from(&s.normals);
            d.tangents.clone_from(&s.tangents);
            d.bitangents.clone_from(&s.bitangents);
        }
        (_, src) => *dst = src.cloned(),
    }
}

impl ExtractedFur {
    fn new(state: &FurState) -> ExtractedFur {
        ExtractedFur {
            assets: state.assets.clone(),
            generation: state.generation,
            config: state.config.clone(),
            tips: Vec::new(),
            surface: None,
            mask: None,
            world_from_model: Mat4::IDENTITY,
            centre: Vec3::ZERO,
        }
    }

    /// This frame's state of `state`; `uploaded`: the GPU holds this generation's whole mask.
    fn refresh(
        &mut self,
        state: &FurState,
        transform: &GlobalTransform,
        light: Option<Vec3>,
        uploaded: bool,
    ) {
        if self.generation != state.generation {
            (self.assets, self.generation) = (state.assets.clone(), state.generation);
        }
        self.config.clone_from(&state.config);
        self.config.shading.light_direction = light_towards(light, state);
        self.tips.clear();
        self.tips.extend_from_slice(state.simulation.tips());
        copy_surface(&mut self.surface, state.simulation.surface());
        let mask = state.simulation.weather().mask();
        let changed = if uploaded { state.mask_changed } else { Some(mask.whole()) };
        self.mask = changed.map(|rect| MaskPatch { rect, texels: mask.region(rect) });
        self.world_from_model = state.world_from_model(transform);
        self.centre =
            self.world_from_model.transform_point3(Vec3::from_array(state.assets.bounds.center().to_array()));
    }
}

#[allow(clippy::type_complexity)]
pub fn extract_fur(
    mut extracted: ResMut<ExtractedFurs>,
    renderers: Res<FurRenderers>,
    furs: Extract<Query<(Entity, &FurState, &GlobalTransform, &InheritedVisibility), With<crate::fur::Fur>>>,
    lights: Extract<Query<&GlobalTransform, With<DirectionalLight>>>,
) {
    let light = lights.iter().next().map(|t| t.back().as_vec3());
    let mut live = HashSet::new();
    for (entity, state, transform, visibility) in &furs {
        if !visibility.get() {
            continue;
        }
        let entity = MainEntity::from(entity);
        live.insert(entity);
        let uploaded = renderers.complete.get(&entity) == Some(&state.generation);
        let fur = extracted.0.entry(entity).or_insert_with(|| ExtractedFur::new(state));
        fur.refresh(state, transform, light, uploaded);
    }
    extracted.0.retain(|entity, _| live.contains(entity));
}

/// One fur as one view draws it: Pelage's renderer for the view's target, with the view's
/// uniforms (a renderer holds one view's, so each view has its own).
struct ViewFur {
    generation: u64,
    target: TargetDesc,
    renderer: FurRenderer,
}

/// The renderers, per (view, fur).
#[derive(Resource, Default)]
pub struct FurRenderers {
    views: HashMap<(Entity, MainEntity), ViewFur>,
    /// The furs whose every renderer holds the whole mask of this generation.
    complete: HashMap<MainEntity, u64>,
}

/// What the renderer reads of a Bevy view: its matrices (infinite reversed Z) and viewport.
fn frame_view(view: &ExtractedView) -> FrameView {
    let world_from_view = view.world_from_view.to_matrix();
    let clip_from_world = view.clip_from_world.unwrap_or(view.clip_from_view * world_from_view.inverse());
    FrameView {
        clip_from_world: core_matrix(clip_from_world),
        eye: pelage_core::glam::Vec3::from_array(view.world_from_view.translation().to_array()),
        focal_y: view.clip_from_view.y_axis.y,
        // A perspective projection's near plane (`clip_from_view[3][2]`).
        near: view.clip_from_view.w_axis.z.max(1e-4),
        viewport: pelage_core::glam::Vec2::new(view.viewport.z as f32, view.viewport.w as f32),
    }
}

/// Makes each (view, fur) its renderer (again when the fur was rebuilt or the view's target
/// changed), and hands it the frame: strands, skin, the mask's change, the view.
pub fn prepare_fur(
    mut renderers: ResMut<FurRenderers>,
    extracted: Res<ExtractedFurs>,
    (device, queue): (Res<RenderDevice>, Res<RenderQueue>),
    views: Query<(Entity, &ExtractedView, &Msaa)>,
) {
    let renderers = &mut *renderers;
    let mut live = HashSet::new();
    for (view_entity, view, msaa) in &views {
        let target =
            TargetDesc { format: view.target_format, sample_count: msaa.samples(), reversed_z: true };
        let seen_from = frame_view(view);
        for (&entity, fur) in &extracted.0 {
            let key = (view_entity, entity);
            live.insert(key);
            let stale = renderers
                .views
                .get(&key)
                .is_none_or(|v| v.generation != fur.generation || v.target != target);
            if stale {
                let renderer = FurRenderer::new(device.wgpu_device(), &queue, &fur.assets, target);
                renderers.views.insert(key, ViewFur { generation: fur.generation, target, renderer });
            }
            let renderer = &mut renderers.views.get_mut(&key).expect("made above").renderer;
            renderer.set_strands(&queue, &fur.tips);
            if let Some(surface) = &fur.surface {
                renderer.set_surface(&queue, surface);
            }
            if let Some(patch) = &fur.mask {
                renderer.upload_wetness_region(&queue, patch.rect, &patch.texels);
            }
            let whole = Rect::covering(fur.assets.mask_size);
            match &fur.mask {
                Some(patch) if patch.rect == whole => _ = renderers.complete.insert(entity, fur.generation),
                // A new renderer holds a dry mask: the next frame hands every renderer the whole.
                _ if stale => _ = renderers.complete.remove(&entity),
                _ => {}
            }
            renderer.update_view(
                &queue,
                &fur.assets,
                &fur.config,
                &seen_from,
                core_matrix(fur.world_from_model),
            );
        }
    }
    renderers.views.retain(|key, _| live.contains(key));
    renderers.complete.retain(|entity, _| extracted.0.contains_key(entity));
}

fn core_matrix(m: Mat4) -> pelage_core::glam::Mat4 {
    pelage_core::glam::Mat4::from_cols_array(&m.to_cols_array())
}

/// Draws the view's furs, farthest first, over what Bevy's main passes drew.
pub fn draw_fur(
    view: ViewQuery<(&ExtractedView, &ViewTarget, &ViewDepthStencilTexture)>,
    renderers: Res<FurRenderers>,
    extracted: Res<ExtractedFurs>,
    mut ctx: RenderContext,
) {
    let view_entity = view.entity();
    let (extracted_view, target, depth) = view.into_inner();
    let (color, resolve) = match target.sampled_main_texture_view() {
        Some(sampled) => (&**sampled, Some(&**target.main_texture_view())),
        None => (&**target.main_texture_view(), None),
    };
    let depth = &**depth.attachment.depth_stencil_views().attachment_view();
    let frame = FrameTarget { color, resolve, depth };
    let eye = extracted_view.world_from_view.translation();
    let mut furs: Vec<(&ExtractedFur, &FurRenderer)> = extracted
        .0
        .iter()
        .filter_map(|(entity, fur)| Some((fur, &renderers.views.get(&(view_entity, *entity))?.renderer)))
        .collect();
    furs.sort_by(|a, b| b.0.centre.distance(eye).total_cmp(&a.0.centre.distance(eye)));
    for (fur, renderer) in furs {
        renderer.encode_over(ctx.command_encoder(), &frame, &fur.config);
    }
}

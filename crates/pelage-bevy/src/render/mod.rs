//! The render world's side: each furry entity is extracted with its strands, mask and uniforms,
//! uploaded, and queued in every 3D view's transparent phase as one instanced draw of all its
//! layers, after the opaque scene and against its depth.

mod gpu;
mod pipeline;

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use bevy::camera::visibility::InheritedVisibility;
use bevy::core_pipeline::core_3d::{Transparent3d, TransparentSortingInfo3d};
use bevy::ecs::prelude::*;
use bevy::ecs::query::ROQueryItem;
use bevy::ecs::system::lifetimeless::SRes;
use bevy::ecs::system::SystemParamItem;
use bevy::light::DirectionalLight;
use bevy::math::{Mat4, Vec3};
use bevy::render::render_phase::{
    DrawFunctions, PhaseItem, PhaseItemExtraIndex, RenderCommand, RenderCommandResult, SetItemPipeline,
    TrackedRenderPass, ViewSortedRenderPhases,
};
use bevy::render::render_resource::*;
use bevy::render::renderer::{RenderDevice, RenderQueue};
use bevy::render::sync_world::{MainEntity, RenderEntity};
use bevy::render::view::{ExtractedView, Msaa};
use bevy::render::Extract;
use bevy::transform::components::GlobalTransform;
use pelage_core::animation::Surface;
use pelage_core::shader_interface as si;
use pelage_core::wetness::Rect;
use pelage_core::FurAssets;

pub use gpu::GpuFur;
pub use pipeline::{bind_group_layout as pipeline_layout, shell_source, FurPipeline, FurPipelineKey};

use crate::simulate::FurState;

/// What one furry entity hands the render world each frame. Kept from frame to frame, so the
/// per-frame copies (strands, a skinned surface) reuse their allocations.
pub struct ExtractedFur {
    render_entity: Entity,
    assets: Arc<FurAssets>,
    generation: u64,
    tips: Vec<[f32; 3]>,
    /// A skinned mesh's surface in this frame's pose.
    surface: Option<Surface>,
    /// The mask's texels that changed, or all of them for a fur the GPU does not hold yet.
    mask: Option<MaskPatch>,
    uniforms: si::FurUniforms,
    world_from_model: Mat4,
    /// World space: where the transparent phase sorts it from.
    centre: Vec3,
    /// Unit vector towards the light, world space.
    light_direction: Vec3,
}

/// A rectangle of the wetness mask and its texels (`WetnessMask::region`).
pub struct MaskPatch {
    pub rect: Rect,
    pub texels: Vec<[f32; 4]>,
}

#[derive(Resource, Default)]
pub struct ExtractedFurs(HashMap<MainEntity, ExtractedFur>);

/// The light: the scene's first directional light (it shines along its forward axis), else the
/// fur's own `shading.light_direction`.
fn light_towards(light: Option<Vec3>, state: &FurState) -> Vec3 {
    light.unwrap_or_else(|| Vec3::from_array(state.config.shading.light_direction).normalize_or(Vec3::Y))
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
    fn new(render_entity: Entity, state: &FurState) -> ExtractedFur {
        ExtractedFur {
            render_entity,
            assets: state.assets.clone(),
            generation: state.generation,
            tips: Vec::new(),
            surface: None,
            mask: None,
            uniforms: si::FurUniforms::default(),
            world_from_model: Mat4::IDENTITY,
            centre: Vec3::ZERO,
            light_direction: Vec3::Y,
        }
    }

    /// This frame's state of `state`; `uploaded`: the GPU holds this generation of it already.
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
        self.tips.clear();
        self.tips.extend_from_slice(state.simulation.tips());
        copy_surface(&mut self.surface, state.simulation.surface());
        let mask = state.simulation.weather().mask();
        let changed = if uploaded { state.mask_changed } else { Some(mask.whole()) };
        self.mask = changed.map(|rect| MaskPatch { rect, texels: mask.region(rect) });
        self.uniforms = si::fur_uniforms(&state.assets, &state.config);
        // No fins are drawn here, so the shells must not fade where they would have taken over.
        self.uniforms.edge_fade = 0.0;
        self.world_from_model = state.world_from_model(transform);
        self.centre =
            self.world_from_model.transform_point3(Vec3::from_array(state.assets.bounds.center().to_array()));
        self.light_direction = light_towards(light, state);
    }
}

#[allow(clippy::type_complexity)]
pub fn extract_fur(
    mut extracted: ResMut<ExtractedFurs>,
    gpu: Res<FurGpu>,
    furs: Extract<
        Query<(Entity, &RenderEntity, &FurState, &GlobalTransform, &InheritedVisibility), With<crate::Fur>>,
    >,
    lights: Extract<Query<&GlobalTransform, With<DirectionalLight>>>,
) {
    let light = lights.iter().next().map(|t| t.back().as_vec3());
    let mut live = HashSet::new();
    for (entity, render_entity, state, transform, visibility) in &furs {
        if !visibility.get() {
            continue;
        }
        let entity = MainEntity::from(entity);
        live.insert(entity);
        let uploaded = gpu.furs.get(&entity).is_some_and(|g| g.generation == state.generation);
        let fur = extracted.0.entry(entity).or_insert_with(|| ExtractedFur::new(render_entity.id(), state));
        fur.render_entity = render_entity.id();
        fur.refresh(state, transform, light, uploaded);
    }
    extracted.0.retain(|entity, _| live.contains(entity));
}

/// Each fur's GPU copies, and per (view, fur) the view's uniforms and bind group 0.
#[derive(Resource, Default)]
pub struct FurGpu {
    furs: HashMap<MainEntity, GpuFur>,
    views: HashMap<(Entity, MainEntity), (u64, Buffer, BindGroup)>,
}

pub fn prepare_fur(
    mut gpu: ResMut<FurGpu>,
    extracted: Res<ExtractedFurs>,
    (device, queue): (Res<RenderDevice>, Res<RenderQueue>),
    (pipeline, cache): (Res<FurPipeline>, Res<PipelineCache>),
    views: Query<(Entity, &ExtractedView)>,
) {
    let gpu = &mut *gpu;
    gpu.furs.retain(|entity, _| extracted.0.contains_key(entity));
    for (&entity, fur) in &extracted.0 {
        let stale = gpu.furs.get(&entity).is_none_or(|g| g.generation != fur.generation);
        if stale {
            gpu.furs.insert(entity, GpuFur::new((&device, &queue), &fur.assets, fur.generation));
        }
        let frame = gpu::Frame {
            tips: &fur.tips,
            uniforms: &fur.uniforms,
            mask: fur.mask.as_ref(),
            surface: fur.surface.as_ref(),
        };
        gpu.furs.get_mut(&entity).expect("just made").write(&queue, &frame);
    }
    let layout = cache.get_bind_group_layout(&pipeline.layout);
    let mut live = HashSet::new();
    for (view_entity, view) in &views {
        let world_from_view = view.world_from_view.to_matrix();
        let view_proj = view.clip_from_world.unwrap_or(view.clip_from_view * world_from_view.inverse());
        for (&entity, fur) in &extracted.0 {
            let uniforms = si::ViewUniforms {
                view_proj: view_proj.to_cols_array_2d(),
                model: fur.world_from_model.to_cols_array_2d(),
                eye_position: view.world_from_view.translation().to_array(),
                viewport_width: view.viewport.z as f32,
                light_direction: fur.light_direction.to_array(),
                viewport_height: view.viewport.w as f32,
            };
            let key = (view_entity, entity);
            live.insert(key);
            match gpu.views.get(&key) {
                Some((generation, buffer, _)) if *generation == fur.generation => {
                    queue.write_buffer(buffer, 0, bytemuck::bytes_of(&uniforms));
                }
                _ => {
                    let buffer = device.create_buffer_with_data(&BufferInitDescriptor {
                        label: Some("pelage view uniforms"),
                        contents: bytemuck::bytes_of(&uniforms),
                        usage: BufferUsages::UNIFORM | BufferUsages::COPY_DST,
                    });
                    let bind_group = gpu.furs[&entity].bind_group(&device, &layout, &buffer);
                    gpu.views.insert(key, (fur.generation, buffer, bind_group));
                }
            }
        }
    }
    gpu.views.retain(|key, _| live.contains(key));
}

pub type DrawFurCommands = (SetItemPipeline, DrawFur);

/// Queues every extracted fur in every 3D view's transparent phase, sorted by its centre.
pub fn queue_fur(
    draw_functions: Res<DrawFunctions<Transparent3d>>,
    pipeline: Res<FurPipeline>,
    mut pipelines: ResMut<SpecializedRenderPipelines<FurPipeline>>,
    cache: Res<PipelineCache>,
    extracted: Res<ExtractedFurs>,
    mut phases: ResMut<ViewSortedRenderPhases<Transparent3d>>,
    views: Query<(&ExtractedView, &Msaa)>,
) {
    let draw_function = draw_functions.read().id::<DrawFurCommands>();
    for (view, msaa) in &views {
        let Some(phase) = phases.get_mut(&view.retained_view_entity) else {
            continue;
        };
        let key = FurPipelineKey { format: view.target_format, samples: msaa.samples() };
        let pipeline = pipelines.specialize(&cache, &pipeline, key);
        for (&entity, fur) in &extracted.0 {
            phase.add_transient(Transparent3d {
                sorting_info: TransparentSortingInfo3d::Sorted { mesh_center: fur.centre, depth_bias: 0.0 },
                distance: 0.0,
                pipeline,
                entity: (fur.render_entity, entity),
                draw_function,
                batch_range: 0..1,
                extra_index: PhaseItemExtraIndex::None,
                indexed: true,
            });
        }
    }
}

/// Binds one fur's buffers and group 0 for the view, and draws every layer in one instanced draw.
pub struct DrawFur;

impl<P: PhaseItem> RenderCommand<P> for DrawFur {
    type Param = SRes<FurGpu>;
    type ViewQuery = Entity;
    type ItemQuery = ();

    fn render<'w>(
        item: &P,
        view: ROQueryItem<'w, '_, Self::ViewQuery>,
        _: Option<ROQueryItem<'w, '_, Self::ItemQuery>>,
        gpu: SystemParamItem<'w, '_, Self::Param>,
        pass: &mut TrackedRenderPass<'w>,
    ) -> RenderCommandResult {
        let gpu = gpu.into_inner();
        let (Some(fur), Some((_, _, bind_group))) =
            (gpu.furs.get(&item.main_entity()), gpu.views.get(&(view, item.main_entity())))
        else {
            return RenderCommandResult::Skip;
        };
        pass.set_bind_group(0, bind_group, &[]);
        pass.set_vertex_buffer(0, fur.vertices.slice(..));
        pass.set_vertex_buffer(1, fur.strands.slice(..));
        pass.set_vertex_buffer(2, fur.groom.slice(..));
        pass.set_index_buffer(fur.indices.slice(..), IndexFormat::Uint32);
        pass.draw_indexed(0..fur.index_count, 0, 0..fur.layers);
        RenderCommandResult::Success
    }
}

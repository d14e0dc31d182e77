//! The main world's side: fur is built once its mesh and preset are there, its strands step from
//! the entity's `GlobalTransform`, water messages land, and `Wetness` follows the mask.

use std::collections::HashSet;
use std::sync::Arc;

use bevy::asset::{AssetEvent, AssetId, Assets};
use bevy::ecs::hierarchy::Children;
use bevy::ecs::prelude::*;
use bevy::log::{error, warn_once};
use bevy::math::{Mat4, Vec2, Vec3};
use bevy::mesh::skinning::{SkinnedMesh, SkinnedMeshInverseBindposes};
use bevy::mesh::{Mesh, Mesh3d};
use bevy::time::Time;
use bevy::transform::components::GlobalTransform;
use pelage_core::fur::dynamics::{FurSimulation, TransformTracker};
use pelage_core::fur::wetness::Rect;
use pelage_core::{Config, FurAssets};

use crate::fur::{Fur, FurPreset, FurredScene};
use crate::water::{aims_at, Dry, Rain, Soak, Splash, Wetness};

/// An entity's fur as it stands, added by the plugin once its mesh and settings are there: what
/// was built from them, and the strands and water since.
#[derive(Component)]
pub struct FurState {
    pub(crate) mesh: AssetId<Mesh>,
    pub(crate) config: Config,
    pub(crate) assets: Arc<FurAssets>,
    pub(crate) simulation: FurSimulation,
    tracker: TransformTracker,
    pub(crate) generation: u64,
    /// Drops a second from `Rain` messages.
    rain: f32,
    /// The texels of the wetness mask that changed this frame (what the render world uploads).
    pub(crate) mask_changed: Option<Rect>,
    /// A Bevy-skinned mesh's joints: their transforms pose the fur's surface each frame.
    joints: Option<Vec<Entity>>,
}

impl FurState {
    /// The settings in use (a preset's once it loaded).
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// What the fur was built from the mesh: textures, strands' rest frames, bounds.
    pub fn assets(&self) -> &FurAssets {
        &self.assets
    }

    /// The strands and the weather.
    pub fn simulation(&self) -> &FurSimulation {
        &self.simulation
    }

    /// ρ at a UV point of the mesh, from the wetness mask (0 where it is dry).
    pub fn wetness_at(&self, uv: Vec2) -> f32 {
        self.simulation.weather().mask().at(pelage_core::glam::Vec2::new(uv.x, uv.y))[3]
    }

    /// Counts rebuilds (a new mesh, or settings that change the textures or strands).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Pelage's mesh (internal units) → the entity's local space (the Bevy mesh's units).
    pub fn units_matrix(&self) -> Mat4 {
        let units = self.assets.mesh.units;
        Mat4::from_translation(Vec3::from_array(units.centre.to_array()))
            * Mat4::from_scale(Vec3::splat(units.scale))
    }

    /// Pelage's mesh → world: the entity's transform, or none for a skinned mesh (Bevy skins it
    /// straight into world space, and so does the fur's pose).
    pub fn world_from_model(&self, transform: &GlobalTransform) -> Mat4 {
        match self.joints {
            Some(_) => Mat4::IDENTITY,
            None => transform.to_matrix() * self.units_matrix(),
        }
    }
}

/// The fur could not be built; logged once, tried again when `Fur` or the mesh changes.
#[derive(Component)]
pub(crate) struct FurFailed;

fn build(
    mesh: &Mesh,
    skin: Option<&[Mat4]>,
    config: &Config,
) -> Result<(Arc<FurAssets>, FurSimulation), String> {
    config.validate().map_err(|e| e.to_string())?;
    let fur_mesh =
        crate::convert::skinned_fur_mesh(mesh, skin).map_err(|e| format!("its mesh cannot grow fur: {e}"))?;
    let assets = FurAssets::prepare(fur_mesh, config).map_err(|e| e.to_string())?;
    let mut simulation = FurSimulation::new(&assets, config)?;
    simulation.settle(config);
    Ok((Arc::new(assets), simulation))
}

/// The settings `fur` stands for now: its preset's once loaded, else its own (None while the
/// preset is still loading).
fn settings<'a>(fur: &'a Fur, presets: &'a Assets<FurPreset>) -> Option<&'a Config> {
    match &fur.preset {
        Some(handle) => presets.get(handle).map(|p| &p.config),
        None => Some(&fur.config),
    }
}

/// Builds fur that is new or whose mesh or settings changed (a preset edited on disk included).
#[allow(clippy::type_complexity)]
pub(crate) fn build_fur(
    mut commands: Commands,
    meshes: Res<Assets<Mesh>>,
    presets: Res<Assets<FurPreset>>,
    (mut preset_events, mut mesh_events): (
        MessageReader<AssetEvent<FurPreset>>,
        MessageReader<AssetEvent<Mesh>>,
    ),
    mut furs: Query<(Entity, Ref<Fur>, &Mesh3d, Option<&SkinnedMesh>, Option<&mut FurState>, Has<FurFailed>)>,
    // Bevy's mesh plugin registers these; a headless app without it has no skinned meshes.
    bindposes: Option<Res<Assets<SkinnedMeshInverseBindposes>>>,
    mut generation: Local<u64>,
) {
    let changed_presets: HashSet<AssetId<FurPreset>> = preset_events
        .read()
        .filter_map(|e| match *e {
            AssetEvent::Added { id }
            | AssetEvent::Modified { id }
            | AssetEvent::LoadedWithDependencies { id } => Some(id),
            _ => None,
        })
        .collect();
    let changed_meshes: HashSet<AssetId<Mesh>> = mesh_events
        .read()
        .filter_map(|e| match *e {
            AssetEvent::Modified { id } | AssetEvent::LoadedWithDependencies { id } => Some(id),
            _ => None,
        })
        .collect();
    for (entity, fur, mesh3d, skinned, state, failed) in &mut furs {
        let preset_changed = fur.preset.as_ref().is_some_and(|h| changed_presets.contains(&h.id()));
        let joints = skinned.map(|s| s.joints.clone());
        let stale = state.as_ref().is_none_or(|s| s.mesh != mesh3d.id() || s.joints != joints) && !failed;
        if !(stale || fur.is_changed() || preset_changed || changed_meshes.contains(&mesh3d.id())) {
            continue;
        }
        let (Some(config), Some(mesh)) = (settings(&fur, &presets), meshes.get(mesh3d.id())) else {
            continue;
        };
        let skin = match skinned.map(|s| bindposes.as_ref().and_then(|b| b.get(&s.inverse_bindposes))) {
            Some(None) => continue,
            Some(Some(bindposes)) => Some(&bindposes[..]),
            None => None,
        };
        if let Some(mut state) = state.filter(|s| {
            s.mesh == mesh3d.id() && s.joints == joints && !s.assets.rebuild_needed(&s.config, config)
        }) {
            // Shading, curls, clumping, drying: the same textures and strands take the new values.
            state.config = config.clone();
            continue;
        }
        match build(mesh, skin, config) {
            Ok((assets, simulation)) => {
                *generation += 1;
                let wetness = Wetness::measure(simulation.weather().mask());
                commands.entity(entity).remove::<FurFailed>().insert((
                    FurState {
                        mesh: mesh3d.id(),
                        config: config.clone(),
                        assets,
                        simulation,
                        tracker: TransformTracker::default(),
                        generation: *generation,
                        rain: 0.0,
                        mask_changed: None,
                        joints,
                    },
                    wetness,
                ));
            }
            Err(reason) => {
                error!("no fur on {entity}: {reason}");
                commands.entity(entity).remove::<FurState>().insert(FurFailed);
            }
        }
    }
}

/// Gives the meshes that appeared below a `FurredScene` its fur.
pub(crate) fn fur_scene_meshes(
    mut commands: Commands,
    scenes: Query<(Entity, &FurredScene)>,
    children: Query<&Children>,
    bare: Query<(), (With<Mesh3d>, Without<Fur>)>,
) {
    for (root, furred) in &scenes {
        for entity in children.iter_descendants(root).filter(|&e| bare.contains(e)) {
            commands.entity(entity).insert(furred.0.clone());
        }
    }
}

/// Fur taken off an entity (its `Fur` removed) lets go of what it built.
pub(crate) fn drop_removed_fur(mut commands: Commands, bare: Query<Entity, (With<FurState>, Without<Fur>)>) {
    for entity in &bare {
        commands.entity(entity).remove::<(FurState, FurFailed)>();
    }
}

/// The water messages of this frame, read once and handed to every fur.
#[derive(Default)]
pub(crate) struct Water {
    splashes: Vec<Splash>,
    rains: Vec<Rain>,
    soaks: Vec<Soak>,
    dries: Vec<Dry>,
}

pub(crate) fn read_water(
    mut splashes: MessageReader<Splash>,
    mut rains: MessageReader<Rain>,
    mut soaks: MessageReader<Soak>,
    mut dries: MessageReader<Dry>,
) -> Water {
    Water {
        splashes: splashes.read().copied().collect(),
        rains: rains.read().copied().collect(),
        soaks: soaks.read().copied().collect(),
        dries: dries.read().copied().collect(),
    }
}

/// Each splash lands on the furry mesh its ray meets first.
fn land_splashes(splashes: &[Splash], furs: &mut [(Entity, &GlobalTransform, Mut<FurState>)]) {
    for splash in splashes {
        let mut nearest: Option<(f32, usize, Vec3, Vec3)> = None;
        for (i, (_, transform, state)) in furs.iter_mut().enumerate() {
            let world_from_model = state.world_from_model(transform);
            let model_from_world = world_from_model.inverse();
            let origin = model_from_world.transform_point3(splash.ray.origin);
            let direction = model_from_world.transform_vector3(*splash.ray.direction);
            let state = &mut **state;
            let Some(hit) = state.simulation.ray_hit(&state.assets, to_core(origin), to_core(direction))
            else {
                continue;
            };
            let hit = world_from_model.transform_point3(Vec3::from_array(hit.to_array()));
            let distance = hit.distance(splash.ray.origin);
            if nearest.is_none_or(|(d, ..)| distance < d) {
                nearest = Some((distance, i, origin, direction));
            }
        }
        if let Some((_, i, origin, direction)) = nearest {
            let state = &mut *furs[i].2;
            let (o, d) = (to_core(origin), to_core(direction));
            state.simulation.splash(&state.assets, o, d, splash.radius, splash.wetness);
        }
    }
}

fn to_core(v: Vec3) -> pelage_core::glam::Vec3 {
    pelage_core::glam::Vec3::from_array(v.to_array())
}

/// Water first, then the strands and drying over the frame's time, moved as the entity moved.
pub(crate) fn step_fur(
    In(water): In<Water>,
    time: Res<Time>,
    mut furs: Query<(Entity, &GlobalTransform, &mut FurState, &mut Wetness), With<Fur>>,
    joints: Query<&GlobalTransform>,
) {
    let dt = time.delta_secs();
    let (mut states, mut wetness): (Vec<_>, Vec<_>) =
        furs.iter_mut().map(|(e, t, s, w)| ((e, t, s), w)).unzip();
    land_splashes(&water.splashes, &mut states);
    for ((entity, transform, state), wetness) in states.iter_mut().zip(wetness.iter_mut()) {
        let state = &mut **state;
        for rain in water.rains.iter().filter(|r| aims_at(r.target, *entity)) {
            state.rain = rain.rate.max(0.0);
        }
        let w = &state.config.wetness;
        let weather = state.simulation.weather_mut();
        for soak in water.soaks.iter().filter(|s| aims_at(s.target, *entity)) {
            weather.soak(w, soak.wetness.clamp(0.0, 1.0));
        }
        if water.dries.iter().any(|d| aims_at(d.target, *entity)) {
            weather.mask_mut().dry_all();
        }
        if state.rain > 0.0 {
            weather.rain_at(w, state.rain, dt);
        }
        if let Some(skeleton) = &state.joints {
            let matrices =
                skeleton.iter().map(|&j| joints.get(j).map_or(Mat4::IDENTITY, GlobalTransform::to_matrix));
            let pose = crate::skin::pose(matrices);
            if let Err(e) = state.simulation.pose_skin(&state.assets, pose) {
                warn_once!("the fur on {entity} does not follow its skin: {e}");
            }
        }
        let world_from_model = state.world_from_model(transform);
        let (scale, rotation, _) = world_from_model.to_scale_rotation_translation();
        let centre =
            world_from_model.transform_point3(Vec3::from_array(state.assets.bounds.center().to_array()));
        let rotation = pelage_core::glam::Quat::from_array(rotation.to_array());
        let mean_scale = (scale.x + scale.y + scale.z) / 3.0;
        state.simulation.host = Some(state.tracker.observe(rotation, to_core(centre), mean_scale, dt));
        state.simulation.advance(&state.assets, &state.config, dt);
        state.mask_changed = state.simulation.weather_mut().mask_mut().take_dirty();
        if state.mask_changed.is_some() {
            **wetness = Wetness::measure(state.simulation.weather().mask());
        }
    }
}

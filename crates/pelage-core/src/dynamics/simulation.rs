//! Drives the strands through a scenario at fixed time steps and hands the renderer what it needs
//! each frame: the model transform and the per-vertex tip offsets p − p0.

use glam::{Mat4, Vec3};

use super::{substeps, Forcing, SkinnedMotion, StrandSystem, VertexCarry};
use crate::animation::Surface;
use crate::assets::FurAssets;
use crate::config::Config;
use crate::mesh::Mesh;
use crate::scenario::{Motion, Pose};
use crate::wetness::Weather;

/// Why a simulation could not start; each message names the file or the clip and the fix.
#[derive(Debug, thiserror::Error)]
pub enum SimulationError {
    /// The wetness image or text of `[wetness]` cannot be used.
    #[error("{0}")]
    Wetness(String),
    /// The clip asked for is not in the mesh (the message lists the clips there are).
    #[error("{0}")]
    Clip(String),
}

/// Command-line glue reports errors as text.
impl From<SimulationError> for String {
    fn from(e: SimulationError) -> String {
        e.to_string()
    }
}

pub struct FurSimulation {
    strands: StrandSystem,
    carry: VertexCarry,
    /// Per render vertex, mesh units: what the shell pass reads as `tip_delta`.
    tips: Vec<[f32; 3]>,
    centre: Vec3,
    radius: f32,
    fur_length: f32,
    time: f32,
    weather: Weather,
    /// The clip playing on a skinned or morphing mesh, and the mesh in its current pose (what
    /// droplets hit).
    skinned: Option<SkinnedMotion>,
    posed: Option<Mesh>,
    /// Motion the application adds on top of the scenario.
    pub manual: ManualMotion,
}

/// Motion an application adds on top of the scenario (a viewer's turntable, a grabbed and swung
/// object), held constant over one `advance`: a rotation about y through the centre and a
/// translation, with the rates the strands feel.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ManualMotion {
    /// Radians about y, rad/s and rad/s².
    pub angle: f32,
    pub angular_speed: f32,
    pub angular_acceleration: f32,
    /// World offset (mesh units) and its acceleration (mesh units/s²).
    pub translation: Vec3,
    pub acceleration: Vec3,
}

impl FurSimulation {
    /// Fails on a wetness image that cannot be read and on a clip the mesh does not have.
    pub fn new(assets: &FurAssets, config: &Config) -> Result<FurSimulation, SimulationError> {
        let bounds = assets.bounds;
        let fur_length = assets.fur_length(config);
        let leans = assets.groom.face_leans(&assets.mesh);
        let wind = &config.dynamics.wind;
        let mut strands = StrandSystem::combed(&assets.mesh, fur_length, bounds.center(), wind, &leans);
        let skinned = SkinnedMotion::new(&assets.mesh, &config.animation, fur_length, leans)
            .map_err(SimulationError::Clip)?;
        if let Some(skinned) = &skinned {
            skinned.start(&mut strands, bounds.center());
        }
        let mut posed = skinned.as_ref().map(|_| assets.mesh.clone());
        if let (Some(mesh), Some(skinned)) = (&mut posed, &skinned) {
            mesh.positions = skinned.positions().to_vec();
        }
        Ok(FurSimulation {
            weather: Weather::new(assets, config).map_err(SimulationError::Wetness)?,
            skinned,
            posed,
            strands,
            carry: VertexCarry::new(&assets.mesh),
            tips: vec![[0.0; 3]; assets.mesh.positions.len()],
            centre: bounds.center(),
            radius: bounds.radius(),
            fur_length,
            time: 0.0,
            manual: ManualMotion::default(),
        })
    }

    /// Takes up a changed groom's comb (a brush stroke): the strands lean toward the new rest
    /// directions from the next step on.
    pub fn regroom(&mut self, assets: &FurAssets) {
        let leans = assets.groom.face_leans(&assets.mesh);
        self.strands.recomb(&assets.mesh, self.fur_length, self.centre, &leans);
        if let Some(skinned) = &mut self.skinned {
            skinned.set_leans(leans);
        }
    }

    /// The wetness mask and what changes it.
    pub fn weather(&self) -> &Weather {
        &self.weather
    }

    pub fn weather_mut(&mut self) -> &mut Weather {
        &mut self.weather
    }

    /// Seconds of scenario time simulated so far.
    pub fn time(&self) -> f32 {
        self.time
    }

    pub fn strands(&self) -> &StrandSystem {
        &self.strands
    }

    fn forcing(&self, config: &Config, t: f32) -> Forcing {
        let (wind, gusts) = config.scenario.wind(t);
        let mut motion = Motion::at(&config.scenario, t, self.radius);
        let m = self.manual;
        motion.rotation = self.pose(config, t).rotation();
        motion.angular_velocity += Vec3::Y * m.angular_speed;
        motion.angular_acceleration += Vec3::Y * m.angular_acceleration;
        motion.linear_acceleration += motion.rotation.transpose() * m.acceleration;
        Forcing::new(&config.dynamics, wind, gusts, &motion, [self.fur_length, self.radius], t)
    }

    /// Brings the fur to rest under the conditions at t = 0 (`dynamics.settle` seconds, clock held).
    pub fn settle(&mut self, config: &Config) {
        if config.dynamics.enabled {
            let forcing = Forcing { time: 0.0, ..self.forcing(config, 0.0) };
            let h = config.dynamics.substep;
            for _ in 0..(config.dynamics.settle / h).ceil() as usize {
                self.strands.substep(&config.dynamics, h, &forcing);
            }
        }
        self.update_tips();
    }

    /// Advances the scenario by `dt` in fixed substeps, each with the motion and wind of its instant,
    /// and the water events and drying over the same interval.
    pub fn advance(&mut self, assets: &FurAssets, config: &Config, dt: f32) {
        if !(dt > 0.0) {
            return;
        }
        if let Some(skinned) = &mut self.skinned {
            skinned.advance_to(self.time + dt, &mut self.strands, self.centre);
            if let Some(mesh) = &mut self.posed {
                mesh.positions.clear();
                mesh.positions.extend_from_slice(skinned.positions());
            }
            self.weather.surface_moved();
        }
        let (count, h) = substeps(dt, config.dynamics.substep);
        for i in 0..count {
            let t = self.time + (i as f32 + 1.0) * h;
            if config.dynamics.enabled {
                let forcing = self.forcing(config, t);
                self.strands.substep(&config.dynamics, h, &forcing);
            }
        }
        let to_model = self.model_matrix(config).inverse();
        let mesh = self.posed.as_ref().unwrap_or(&assets.mesh);
        self.weather.advance(mesh, config, self.time, dt, to_model);
        self.time += dt;
        self.update_tips();
    }

    fn update_tips(&mut self) {
        let strands = &self.strands;
        self.carry.carry(|f| strands.offset(f), self.fur_length, &mut self.tips);
    }

    pub fn tips(&self) -> &[[f32; 3]] {
        &self.tips
    }

    /// The deformed surface this frame, when a clip plays (the renderer draws it in place of the
    /// rest pose).
    pub fn surface(&self) -> Option<&Surface> {
        self.skinned.as_ref().map(SkinnedMotion::surface)
    }

    /// The clip playing, if any.
    pub fn skinned(&self) -> Option<&SkinnedMotion> {
        self.skinned.as_ref()
    }

    pub fn skinned_mut(&mut self) -> Option<&mut SkinnedMotion> {
        self.skinned.as_mut()
    }

    /// A droplet where the ray (model space) hits the surface as it stands now; the hit UV.
    pub fn splash(
        &mut self,
        assets: &FurAssets,
        origin: Vec3,
        direction: Vec3,
        radius: f32,
        wetness: f32,
    ) -> Option<glam::Vec2> {
        let mesh = self.posed.as_ref().unwrap_or(&assets.mesh);
        self.weather.splash(mesh, origin, direction, radius, wetness)
    }

    /// The mesh as it stands now: the posed copy while a clip plays, else the assets' own.
    pub fn posed_mesh<'a>(&'a self, assets: &'a FurAssets) -> &'a Mesh {
        self.posed.as_ref().unwrap_or(&assets.mesh)
    }

    /// Runs the scenario on to time `t` in frames of `frame` seconds: the still of a pose
    /// (`pelage render --time`), with the fur as the motion up to it left it.
    pub fn advance_to(&mut self, assets: &FurAssets, config: &Config, t: f32, frame: f32) {
        while self.time + 1e-6 < t {
            let dt = frame.min(t - self.time);
            self.advance(assets, config, dt);
        }
    }

    /// The virtual strands as line segments in mesh space, (root, tip) for at most `most` evenly
    /// spread triangles: root at the centroid, tip p = p0 + (p − p0) — the white lines of the
    /// paper's Figure 4 (all 9,360 of the torus would paint it white).
    pub fn strand_lines(&self, mesh: &crate::Mesh, most: usize) -> Vec<[f32; 3]> {
        let mesh = self.posed.as_ref().unwrap_or(mesh);
        let stride = self.strands.len().div_ceil(most.max(1)).max(1);
        let mut lines = Vec::with_capacity(self.strands.len() / stride * 2 + 2);
        let strands = crate::mesh::triangles(&mesh.indices).enumerate().take(self.strands.len());
        for (i, tri) in strands.step_by(stride) {
            let root = tri.map(|v| mesh.positions[v as usize]).iter().sum::<Vec3>() / 3.0;
            let tip = root + (self.strands.direction(i) + self.strands.offset(i)) * self.fur_length;
            lines.extend([root.to_array(), tip.to_array()]);
        }
        lines
    }

    /// The scenario's pose at t with the manual motion added.
    fn pose(&self, config: &Config, t: f32) -> Pose {
        let pose = config.scenario.pose(t, self.radius);
        Pose {
            angle: pose.angle + self.manual.angle,
            translation: pose.translation + self.manual.translation,
        }
    }

    /// Model → world at the current time.
    pub fn model_matrix(&self, config: &Config) -> Mat4 {
        self.pose(config, self.time).matrix(self.centre)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{torus, TorusParams};
    use crate::scenario::{Event, Scenario};

    fn assets(config: &Config) -> FurAssets {
        let mesh =
            torus(&TorusParams { major_segments: 12, minor_segments: 8, ..Default::default() }).unwrap();
        FurAssets::prepare(mesh, config).unwrap()
    }

    #[test]
    fn gravity_settles_and_a_static_scenario_stays_put() {
        let mut config = Config::default();
        config.fur.texture.size = 16;
        let assets = assets(&config);
        let mut sim = FurSimulation::new(&assets, &config).unwrap();
        sim.settle(&config);
        let settled = sim.tips().to_vec();
        assert!(settled.iter().any(|t| t[1] < -1e-3), "gravity must pull some tips down");
        sim.advance(&assets, &config, 0.5);
        let drift = sim
            .tips()
            .iter()
            .zip(&settled)
            .map(|(a, b)| (Vec3::from_array(*a) - Vec3::from_array(*b)).length())
            .fold(0.0, f32::max);
        assert!(drift < 1e-3 * assets.fur_length(&config), "a settled static scene drifted by {drift}");
    }

    #[test]
    fn a_spin_moves_the_model_and_the_fur() {
        let mut config = Config::default();
        config.fur.texture.size = 16;
        config.scenario =
            Scenario { events: vec![Event::Spin { start: 0.0, end: 2.0, speed: 180.0, ramp: 0.5 }] };
        let assets = assets(&config);
        let mut sim = FurSimulation::new(&assets, &config).unwrap();
        sim.settle(&config);
        let before = sim.tips().to_vec();
        assert_eq!(sim.model_matrix(&config), Mat4::IDENTITY);
        for _ in 0..20 {
            sim.advance(&assets, &config, 1.0 / 30.0);
        }
        assert_ne!(sim.model_matrix(&config), Mat4::IDENTITY);
        assert_ne!(sim.tips(), &before[..]);
    }

    #[test]
    fn a_grabbed_object_pushed_sideways_leaves_its_fur_behind() {
        let mut config = Config::default();
        config.fur.texture.size = 16;
        config.dynamics.gravity = [0.0; 3];
        let assets = assets(&config);
        let mut sim = FurSimulation::new(&assets, &config).unwrap();
        sim.settle(&config);
        sim.manual = ManualMotion { translation: Vec3::X, acceleration: Vec3::X * 2.0, ..Default::default() };
        for _ in 0..6 {
            sim.advance(&assets, &config, 1.0 / 30.0);
        }
        // The model moved; the tips lag towards −x (the object accelerates away under them).
        assert_eq!(sim.model_matrix(&config).transform_point3(Vec3::ZERO), Vec3::X);
        let mean_x = sim.tips().iter().map(|t| t[0]).sum::<f32>() / sim.tips().len() as f32;
        assert!(mean_x < -1e-3 * assets.fur_length(&config), "{mean_x}");
    }

    #[test]
    fn droplets_land_on_the_posed_skin() {
        let mut config = Config::default();
        config.fur.texture.size = 16;
        config.animation.clip = Some("Wuson_Run".into());
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/models/wuson_skinned.glb");
        let assets =
            FurAssets::prepare(crate::Mesh::load(std::path::Path::new(path)).unwrap(), &config).unwrap();
        let mut sim = FurSimulation::new(&assets, &config).unwrap();
        sim.settle(&config);
        sim.advance_to(&assets, &config, 0.3, 1.0 / 30.0);
        let surface = sim.surface().expect("a clip plays").clone();
        // The vertex the run carries farthest from where it rests.
        let moved = |v: usize| (surface.positions[v] - assets.mesh.positions[v]).length();
        let v = (0..surface.positions.len()).max_by(|&a, &b| moved(a).total_cmp(&moved(b))).unwrap();
        let radius = assets.bounds.radius();
        assert!(moved(v) > 0.1 * radius, "{}", moved(v));
        let origin = surface.positions[v] + surface.normals[v] * 0.5 * radius;
        let uv =
            sim.splash(&assets, origin, -surface.normals[v], 0.02, 1.0).expect("the ray hits the posed foot");
        assert!((uv - assets.mesh.uvs[v]).length() < 0.05, "hit {uv}, vertex at {}", assets.mesh.uvs[v]);
        assert!(sim.weather().mask().is_wet());
        // The rest pose is not where the foot is now: the same ray finds other fur, or none.
        let rest = crate::mesh::raycast::Raycaster::new(&assets.mesh).cast(origin, -surface.normals[v]);
        assert!(rest.is_none_or(|hit| (hit.uv - assets.mesh.uvs[v]).length() > 0.05));
    }

    #[test]
    fn a_scenario_splash_names_its_points_in_the_files_units() {
        // A torus in units of 1e19: loaded at R ≈ 1, while the splash's origin stays in the file's.
        let small = assets(&Config::default()).mesh;
        let scale = 1e19;
        let raw = crate::mesh::RawMesh {
            positions: small.positions.iter().map(|p| *p * scale).collect(),
            uvs: small.uvs.clone(),
            position_indices: small.indices.clone(),
            uv_indices: small.indices.clone(),
            ..Default::default()
        };
        let mesh = crate::Mesh::from_raw(raw).unwrap();
        assert!(!mesh.units.is_file() && mesh.bounds().radius() < 2.0);
        let mut config = Config::default();
        config.fur.texture.size = 16;
        let (origin, toward) = ([scale, 5.0 * scale, 0.02 * scale], [scale, 0.0, 0.02 * scale]);
        config.scenario =
            Scenario { events: vec![Event::Splash { at: 0.0, origin, toward, radius: 0.05, wetness: 1.0 }] };
        let assets = FurAssets::prepare(mesh, &config).unwrap();
        let mut sim = FurSimulation::new(&assets, &config).unwrap();
        sim.advance(&assets, &config, 1.0 / 30.0);
        assert!(sim.weather().mask().is_wet(), "the splash missed the rescaled mesh");
    }
}

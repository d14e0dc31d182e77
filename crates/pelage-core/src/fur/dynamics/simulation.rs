//! Drives the strands through a scenario at fixed time steps and hands the renderer what it needs
//! each frame: the model transform and the per-vertex tip offsets p − p0.

use glam::{Mat4, Vec3};

use super::{substeps, Forcing, HostSkin, SkinnedMotion, StrandSystem, VertexCarry};
use crate::fur::assets::FurAssets;
use crate::fur::scenario::{Motion, Placement};
use crate::fur::wetness::Weather;
use crate::input::animation::Surface;
use crate::input::mesh::Mesh;
use crate::settings::config::Config;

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

/// The strands and the weather of one furry mesh, stepped in fixed time steps (Algorithm 1).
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
    /// A skeleton the host engine poses in place of a clip (`pose_skin`), and the pose it gave
    /// for the next `advance`.
    host_skin: Option<HostSkin>,
    host_pose: Option<crate::input::animation::Pose>,
    /// Motion the application adds on top of the scenario.
    pub manual: ManualMotion,
    /// Motion a host engine drives in place of the scenario's and the manual one (its own
    /// transform, through a [`super::TransformTracker`]), held over each `advance`.
    pub host: Option<Motion>,
}

/// Motion an application adds on top of the scenario (a viewer's turntable, a grabbed and swung
/// object), held constant over one `advance`: a rotation about y through the centre and a
/// translation, with the rates the strands feel.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ManualMotion {
    /// Radians about y, rad/s and rad/s².
    pub angle: f32,
    /// (See `angle`.)
    pub angular_speed: f32,
    /// (See `angle`.)
    pub angular_acceleration: f32,
    /// World offset (mesh units) and its acceleration (mesh units/s²).
    pub translation: Vec3,
    /// (See `translation`.)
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
            host_skin: None,
            host_pose: None,
            strands,
            carry: VertexCarry::new(&assets.mesh),
            tips: vec![[0.0; 3]; assets.mesh.positions.len()],
            centre: bounds.center(),
            radius: bounds.radius(),
            fur_length,
            time: 0.0,
            manual: ManualMotion::default(),
            host: None,
        })
    }

    /// Takes up a changed groom's comb (a brush stroke): the strands lean toward the new rest
    /// directions from the next step on.
    pub fn regroom(&mut self, assets: &FurAssets) {
        let leans = assets.groom.face_leans(&assets.mesh);
        self.strands.recomb(&assets.mesh, self.fur_length, self.centre, &leans);
        if let Some(skin) = &mut self.host_skin {
            skin.set_leans(leans.clone());
        }
        if let Some(skinned) = &mut self.skinned {
            skinned.set_leans(leans);
        }
    }

    /// The wetness mask and what changes it.
    pub fn weather(&self) -> &Weather {
        &self.weather
    }

    /// (See `weather`.)
    pub fn weather_mut(&mut self) -> &mut Weather {
        &mut self.weather
    }

    /// Seconds of scenario time simulated so far.
    pub fn time(&self) -> f32 {
        self.time
    }

    /// The strands.
    pub fn strands(&self) -> &StrandSystem {
        &self.strands
    }

    fn forcing(&self, config: &Config, t: f32) -> Forcing {
        let (wind, gusts) = config.scenario.wind(t);
        let motion = self.host.unwrap_or_else(|| {
            let mut motion = Motion::at(&config.scenario, t, self.radius);
            let m = self.manual;
            motion.rotation = self.placement(config, t).rotation();
            motion.angular_velocity += Vec3::Y * m.angular_speed;
            motion.angular_acceleration += Vec3::Y * m.angular_acceleration;
            motion.linear_acceleration += motion.rotation.transpose() * m.acceleration;
            motion
        });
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
        if let (Some(skin), Some(pose)) = (&mut self.host_skin, self.host_pose.take()) {
            // Checked when it was given: it fits the rig.
            let _ = skin.follow(self.time + dt, &pose, &mut self.strands, self.centre);
            if let Some(mesh) = &mut self.posed {
                mesh.positions.clone_from(&skin.surface().positions);
            }
            self.weather.surface_moved();
        } else if let Some(skinned) = &mut self.skinned {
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
        let to_model = self.world_to_model(config);
        let mesh = self.posed.as_ref().unwrap_or(&assets.mesh);
        self.weather.advance(mesh, config, self.time, dt, to_model);
        self.time += dt;
        self.update_tips();
    }

    fn update_tips(&mut self) {
        let strands = &self.strands;
        self.carry.carry(|f| strands.offset(f), self.fur_length, &mut self.tips);
    }

    /// The strands' tips, one per triangle: what the renderer's strand buffer holds.
    pub fn tips(&self) -> &[[f32; 3]] {
        &self.tips
    }

    /// The deformed surface this frame, when a clip plays or the host poses the skeleton (the
    /// renderer draws it in place of the rest pose).
    pub fn surface(&self) -> Option<&Surface> {
        match &self.host_skin {
            Some(skin) => Some(skin.surface()),
            None => self.skinned.as_ref().map(SkinnedMotion::surface),
        }
    }

    /// The skeleton as the host engine poses it now (its nodes' global matrices, model space; the
    /// mesh's `rig` says which node is which), in place of a clip: the surface takes the pose at
    /// the next `advance`, and every strand feels its own root's motion. The first pose places
    /// the fur at rest on it. Refused for a mesh without a rig or a pose that does not fit it.
    pub fn pose_skin(
        &mut self,
        assets: &FurAssets,
        pose: crate::input::animation::Pose,
    ) -> Result<(), String> {
        if let Some(skin) = &self.host_skin {
            skin.fits(&pose)?;
            self.host_pose = Some(pose);
            return Ok(());
        }
        let leans = assets.groom.face_leans(&assets.mesh);
        let skin = HostSkin::new(&assets.mesh, self.fur_length, leans, self.time, &pose)?;
        skin.start(&mut self.strands, self.centre);
        let mut posed = assets.mesh.clone();
        posed.positions.clone_from(&skin.surface().positions);
        self.posed = Some(posed);
        self.weather.surface_moved();
        self.host_skin = Some(skin);
        self.update_tips();
        Ok(())
    }

    /// The clip playing, if any.
    pub fn skinned(&self) -> Option<&SkinnedMotion> {
        self.skinned.as_ref()
    }

    /// (See `skinned`.)
    pub fn skinned_mut(&mut self) -> Option<&mut SkinnedMotion> {
        self.skinned.as_mut()
    }

    /// A droplet of `radius` fur lengths where the ray (model space) hits the surface as it stands
    /// now; the hit UV.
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

    /// Where the ray (model space) meets the surface as it stands now: which of several furry
    /// objects a splash lands on.
    pub fn ray_hit(&mut self, assets: &FurAssets, origin: Vec3, direction: Vec3) -> Option<Vec3> {
        let mesh = self.posed.as_ref().unwrap_or(&assets.mesh);
        self.weather.ray_hit(mesh, origin, direction)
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
        let strands = crate::input::mesh::triangles(&mesh.indices).enumerate().take(self.strands.len());
        for (i, tri) in strands.step_by(stride) {
            let root = tri.map(|v| mesh.positions[v as usize]).iter().sum::<Vec3>() / 3.0;
            let tip = root + (self.strands.direction(i) + self.strands.offset(i)) * self.fur_length;
            lines.extend([root.to_array(), tip.to_array()]);
        }
        lines
    }

    /// The scenario's pose at t with the manual motion added.
    fn placement(&self, config: &Config, t: f32) -> Placement {
        let pose = config.scenario.placement(t, self.radius);
        Placement {
            angle: pose.angle + self.manual.angle,
            translation: pose.translation + self.manual.translation,
        }
    }

    /// Model → world at the current time: the scenario's pose (under a host, the host draws
    /// with its own transform).
    pub fn model_matrix(&self, config: &Config) -> Mat4 {
        self.placement(config, self.time).matrix(self.centre)
    }

    /// World → model, for a scenario's splashes (world points): under a host, its rotation
    /// about the centre undone (the transpose of a rotation is its inverse).
    fn world_to_model(&self, config: &Config) -> Mat4 {
        match self.host {
            Some(host) => {
                Mat4::from_translation(self.centre)
                    * Mat4::from_mat3(host.rotation.transpose())
                    * Mat4::from_translation(-self.centre)
            }
            None => self.model_matrix(config).inverse(),
        }
    }
}

#[cfg(test)]
#[path = "simulation_tests.rs"]
mod tests;

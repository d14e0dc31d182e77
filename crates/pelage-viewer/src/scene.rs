//! What the viewer shows and changes: the configuration, the furry mesh, its simulation and an
//! offscreen renderer (the CLI's render path), the orbit camera, and the water tools.

use pelage::core::drawing::camera::CameraConfig;
use pelage::core::fur::dynamics::{FurSimulation, ManualMotion};
use pelage::core::fur::groom::MapKind;
use pelage::glam::{Vec2, Vec3};
use pelage::{Camera, Config, FurAssets, GpuContext, Mesh, OffscreenRenderer};

use crate::grab::Grab;
use crate::source::{Host, MeshSource};

/// The water tools' settings, from the panel.
pub struct WaterTools {
    /// Droplet radius in fur lengths (as the rain's drops).
    pub radius: f32,
    /// Droplet wetness ρ (a dry click uses its negative).
    pub wetness: f32,
    /// Rain falls on the fur.
    pub raining: bool,
}

/// The viewer's scene: the furry mesh, its fur and water, the camera and the tools, drawn on the library's render path.
pub struct ViewerScene {
    /// The settings as edited.
    pub config: Config,
    /// The configuration the assets were built with: some changes need new assets.
    built: Config,
    /// The last configuration that passed validation; an edit that fails it is undone.
    valid: Config,
    /// Where the mesh came from.
    pub source: MeshSource,
    host: Host,
    pub(super) assets: FurAssets,
    /// The strands and the weather.
    pub simulation: FurSimulation,
    pub(super) offscreen: OffscreenRenderer,
    /// Camera around the mesh centre; `pan` moves the point looked at.
    pub camera: CameraConfig,
    pan: Vec3,
    /// The user zoomed or panned: a resize keeps their view instead of framing the object.
    zoomed: bool,
    /// The droplet and rain tools.
    pub tools: WaterTools,
    /// The groom brush.
    pub groom: crate::groom_tools::GroomTools,
    /// The turntable spins the mesh.
    pub turntable: bool,
    /// Turntable speed, degrees per second.
    pub turntable_speed: f32,
    grab: Grab,
    /// The last thing that went wrong (a mesh that did not load, a preset with an error).
    pub error: Option<String>,
    /// The shells the last frame drew (the LOD's choice); None before the first.
    pub layers_drawn: Option<u32>,
}

impl ViewerScene {
    /// Loads the mesh (the torus by default) through `host` and builds a scene of `size` pixels.
    pub fn new(
        ctx: &GpuContext,
        host: Host,
        source: MeshSource,
        config: Config,
        size: [u32; 2],
    ) -> Result<ViewerScene, String> {
        let mesh = host.load(&source, &config)?;
        ViewerScene::with_mesh(ctx, host, mesh, source, config, size)
    }

    fn with_mesh(
        ctx: &GpuContext,
        host: Host,
        mesh: Mesh,
        source: MeshSource,
        config: Config,
        size: [u32; 2],
    ) -> Result<ViewerScene, String> {
        let mut config = config;
        if config.animation.clip.is_none() {
            // A character opens moving: its first clip plays (the panel's picker has "none").
            config.animation.clip = mesh.rig.as_ref().and_then(|r| r.clips.first()).map(|c| c.name.clone());
        }
        let assets = host.prepare(mesh, &config)?;
        let mut scene_config = config.clone();
        (scene_config.output.width, scene_config.output.height) = (size[0].max(1), size[1].max(1));
        let offscreen = OffscreenRenderer::new(ctx, &assets, &scene_config)?;
        let mut simulation = FurSimulation::new(&assets, &config)?;
        simulation.settle(&config);
        // The yaw the framing chose stays: orbiting turns from there.
        let camera = CameraConfig {
            distance: Some(offscreen.camera.eye.distance(offscreen.camera.target)),
            ..config.camera.facing(&assets.mesh.positions)
        };
        Ok(ViewerScene {
            built: config.clone(),
            valid: config.clone(),
            config,
            source,
            host,
            assets,
            simulation,
            offscreen,
            camera,
            pan: Vec3::ZERO,
            zoomed: false,
            tools: WaterTools { radius: 1.0, wetness: 1.0, raining: false },
            groom: Default::default(),
            turntable: false,
            turntable_speed: 45.0,
            grab: Grab::default(),
            error: None,
            layers_drawn: None,
        })
    }

    /// The clips the mesh can play (none for a mesh without a rig).
    pub fn rig(&self) -> Option<std::sync::Arc<pelage::core::input::animation::Rig>> {
        self.assets.mesh.rig.clone()
    }

    /// Where the files a model or preset opened in this scene may name can lie (the host's).
    pub fn paths(&self) -> pelage::core::input::files::PathPolicy {
        self.host.paths
    }

    /// The mesh's triangles.
    pub fn triangles(&self) -> usize {
        self.assets.mesh.triangle_count()
    }

    /// Replaces the scene with a mesh (and configuration); on failure the current one stays and
    /// the error is kept for the window to show.
    pub fn open(&mut self, ctx: &GpuContext, source: MeshSource, config: Config) -> bool {
        // Another mesh has other clips: it plays its own first one.
        let config = Config {
            animation: pelage::core::input::animation::AnimationConfig { clip: None, ..config.animation },
            ..config
        };
        let scene = ViewerScene::new(ctx, self.host, source, config, self.size());
        self.replace(scene)
    }

    /// Takes a newly built scene, keeping the user's tools and turntable; keeps the error if the
    /// build failed.
    fn replace(&mut self, built: Result<ViewerScene, String>) -> bool {
        match built {
            Ok(mut scene) => {
                std::mem::swap(&mut scene.tools, &mut self.tools);
                scene.keep_brush(&self.groom);
                (scene.turntable, scene.turntable_speed) = (self.turntable, self.turntable_speed);
                *self = scene;
                true
            }
            Err(e) => {
                self.error = Some(e);
                false
            }
        }
    }

    /// New assets (layers, fur texture, mask size … changed) for the mesh already loaded — read
    /// again only when the torus or the unwrap settings changed. The view, the water (resampled
    /// where the mask's size changed), the swing and the turntable's angle carry over.
    fn rebuild(&mut self, ctx: &GpuContext) {
        let (source, config, size) = (self.source.clone(), self.config.clone(), self.size());
        let same_mesh = config.torus == self.built.torus && config.unwrap == self.built.unwrap;
        let built = if same_mesh {
            ViewerScene::with_mesh(ctx, self.host, self.assets.mesh.clone(), source, config, size)
        } else {
            ViewerScene::new(ctx, self.host, source, config, size)
        };
        // What the brushes painted stays unless the maps or the colour texture were replaced.
        let same_groom = same_mesh
            && self.config.fur.color_texture == self.built.fur.color_texture
            && MapKind::ALL.iter().all(|&k| self.config.groom.path(k) == self.built.groom.path(k));
        let painted = same_groom.then(|| {
            let groom = std::mem::take(&mut self.assets.groom);
            let color = self.assets.color_texture.clone();
            (groom, color, std::mem::take(&mut self.groom))
        });
        let water = self.simulation.weather().mask().clone();
        let (manual, camera, pan, zoomed) =
            (self.simulation.manual, self.camera.clone(), self.pan, self.zoomed);
        let grab = std::mem::take(&mut self.grab);
        if self.replace(built) {
            self.simulation.weather_mut().mask_mut().take_water(&water);
            self.simulation.manual = manual;
            (self.camera, self.pan, self.zoomed) = (camera, pan, zoomed);
            if let Some(painted) = painted {
                self.carry_groom(painted);
            }
        }
        self.grab = grab;
    }

    /// Takes one of the Figure 7 curl presets' curl radius and frequency (the rest stays).
    pub fn figure7(&mut self, name: &str) {
        let text = crate::FIGURE7.iter().find(|(n, _)| *n == name).map_or("", |(_, t)| t);
        if let Ok(preset) = Config::from_toml(text, name) {
            (self.config.fur.curl_radius, self.config.fur.curl_frequency) =
                (preset.fur.curl_radius, preset.fur.curl_frequency);
        }
    }

    /// The picture's size, pixels.
    pub fn size(&self) -> [u32; 2] {
        [self.offscreen.target.width, self.offscreen.target.height]
    }

    /// A view of `size` pixels; too large for the device, the old size stays and the error says why.
    pub fn resize(&mut self, ctx: &GpuContext, size: [u32; 2]) -> Result<(), pelage::RenderError> {
        if size != self.size() && size[0] > 0 && size[1] > 0 {
            self.offscreen.resize(ctx, size[0], size[1])?;
            // Until the user zooms or pans, the whole object stays framed at any window shape.
            if !self.zoomed {
                self.frame_all();
            }
        }
        Ok(())
    }

    /// The camera framing the whole furry mesh again, pan undone.
    pub fn frame_all(&mut self) {
        let aspect = self.aspect();
        let framed = Camera::framing(
            &self.assets.mesh.positions,
            self.assets.fur_length(&self.config),
            &CameraConfig { distance: None, ..self.camera.clone() },
            aspect,
        );
        self.camera.distance = Some(framed.eye.distance(framed.target));
        self.pan = Vec3::ZERO;
        self.zoomed = false;
    }

    fn aspect(&self) -> f32 {
        let [w, h] = self.size();
        w as f32 / h as f32
    }

    /// The camera as the view stands (orbit, zoom, pan).
    pub fn view_camera(&self) -> Camera {
        Camera::orbit(
            self.assets.bounds.center() + self.pan,
            &self.camera,
            self.aspect(),
            self.assets.bounds.radius() + self.assets.fur_length(&self.config),
        )
    }

    /// Turns the camera by a pointer drag of `delta` pixels.
    pub fn orbit(&mut self, delta: Vec2) {
        self.camera.yaw = Some((self.camera.yaw_degrees() - delta.x * 0.4).rem_euclid(360.0));
        self.camera.pitch = (self.camera.pitch + delta.y * 0.4).clamp(-89.0, 89.0);
    }

    /// Moves the point looked at by a drag of `delta` pixels.
    pub fn pan(&mut self, delta: Vec2) {
        self.zoomed = true;
        let camera = self.view_camera();
        let forward = (camera.target - camera.eye).normalize();
        let right = forward.cross(Vec3::Y).normalize_or(Vec3::X);
        let up = right.cross(forward);
        let per_pixel =
            camera.eye.distance(camera.target) * (camera.fov_y * 0.5).tan() * 2.0 / self.size()[1] as f32;
        self.pan += (-right * delta.x + up * delta.y) * per_pixel;
    }

    /// Wheel lines: positive moves closer.
    pub fn zoom(&mut self, lines: f32) {
        let radius = self.assets.bounds.radius();
        self.zoomed = true;
        let d = self.camera.distance.unwrap_or(radius * 3.0) * 0.9f32.powf(lines);
        self.camera.distance = Some(d.clamp(radius * 0.05, radius * 50.0));
    }

    /// Moves the grab target by a pointer delta (pixels), in the view plane.
    pub fn swing(&mut self, delta: Vec2) {
        // The view-plane step of a pan, applied to the grab target instead of the camera.
        let (pan, zoomed) = (self.pan, self.zoomed);
        self.pan(-delta);
        self.grab.target += self.pan - pan;
        (self.pan, self.zoomed) = (pan, zoomed);
    }

    /// Lets go of the fur held by the pointer: it springs back.
    pub fn release_grab(&mut self) {
        self.grab.target = Vec3::ZERO;
    }

    /// A droplet (or, with `dry`, a drying one) where the pixel's ray hits the mesh. Returns
    /// whether it hit.
    pub fn splash_at(&mut self, pixel: Vec2, dry: bool) -> bool {
        let [w, h] = self.size();
        let (origin, direction) = self.view_camera().ray(pixel.x, pixel.y, w as f32, h as f32);
        let to_model = self.simulation.model_matrix(&self.config).inverse();
        let (o, d) = (to_model.transform_point3(origin), to_model.transform_vector3(direction));
        let wetness = if dry { -1.0 } else { self.tools.wetness };
        self.simulation.splash(&self.assets, o, d, self.tools.radius, wetness).is_some()
    }

    /// Soaks the whole coat.
    pub fn soak_all(&mut self) {
        let w = &self.config.wetness;
        self.simulation.weather_mut().soak(w, 1.0);
    }

    /// Dries the whole coat.
    pub fn dry_all(&mut self) {
        self.simulation.weather_mut().mask_mut().dry_all();
    }

    /// Advances time by `dt`: turntable, grab spring, rain, the strands and drying.
    pub fn step(&mut self, ctx: &GpuContext, dt: f32) {
        if self.config != self.valid {
            match self.config.validate() {
                Ok(()) => self.valid = self.config.clone(),
                Err(e) => {
                    self.error = Some(e.to_string());
                    self.config = self.valid.clone();
                }
            }
        }
        if self.needs_new_assets() {
            self.rebuild(ctx);
            self.built = self.config.clone();
        }
        let dt = dt.clamp(0.0, 0.1);
        let mut manual = self.simulation.manual;
        // The turntable eases to its speed (time constant 0.4 s): a step would jolt the fur.
        let target = if self.turntable { self.turntable_speed.to_radians() } else { 0.0 };
        let speed = target + (manual.angular_speed - target) * (-dt / 0.4).exp();
        manual.angular_acceleration = if dt > 0.0 { (speed - manual.angular_speed) / dt } else { 0.0 };
        manual.angle = (manual.angle + (speed + manual.angular_speed) * 0.5 * dt) % std::f32::consts::TAU;
        manual.angular_speed = speed;
        let acceleration = self.grab.follow(dt);
        self.simulation.manual = ManualMotion { translation: self.grab.position, acceleration, ..manual };
        if self.tools.raining {
            self.simulation.weather_mut().rain_for(&self.config.wetness, dt);
        }
        if let Some(motion) = self.simulation.skinned_mut() {
            motion.speed = self.config.animation.speed;
        }
        self.simulation.advance(&self.assets, &self.config, dt);
    }

    /// Whether the picture keeps changing on its own: a spin, rain, a swing, wind, drying water
    /// or a scenario. A still scene is not redrawn until something happens.
    pub fn is_moving(&self) -> bool {
        let g = &self.grab;
        let c = &self.config;
        self.turntable
            || self.tools.raining
            || g.velocity.length() > 1e-4 * self.assets.bounds.radius()
            || g.target != g.position
            || (c.dynamics.enabled && c.dynamics.wind.strength != 0.0)
            || (self.simulation.weather().mask().is_wet() && c.wetness.evaporation > 0.0)
            || !c.scenario.events.is_empty()
            || self.simulation.skinned().is_some_and(|m| m.playing)
    }

    fn needs_new_assets(&self) -> bool {
        let (a, b) = (&self.config, &self.built);
        // The fur's own (`FurAssets::rebuild_needed`), then the mesh's source (torus, unwrap), the
        // target's MSAA and the clip's.
        self.assets.rebuild_needed(a, b)
            || a.torus != b.torus
            || a.unwrap != b.unwrap
            || a.output.msaa != b.output.msaa
            || a.animation.clip != b.animation.clip
    }

    /// Renders the scene into the offscreen picture (waits for the GPU).
    pub fn draw(&mut self, ctx: &GpuContext) -> Result<(), String> {
        self.upload_groom(ctx);
        self.offscreen.camera = self.view_camera();
        let drawn = self.offscreen.draw(ctx, &self.assets, &self.config, &mut self.simulation)?;
        self.layers_drawn = Some(drawn.layers);
        Ok(())
    }

    /// The last picture drawn, for the host to show.
    pub fn picture(&self) -> &wgpu::TextureView {
        self.offscreen.target.picture()
    }

    /// The last drawn scene as RGBA8.
    pub fn read(&self, ctx: &GpuContext) -> Result<Vec<u8>, String> {
        Ok(self.offscreen.read(ctx)?)
    }
}

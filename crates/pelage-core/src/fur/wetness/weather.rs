//! The water side of a scenario: the mask at the start (image, explicit droplets), then rain,
//! splashes, soaking and drying over time, at the simulation's fixed steps.

use glam::{Vec2, Vec3};

use super::{load_grey, paint_image, DropRanges, Droplet, Rain, SurfaceSampler, WetnessConfig, WetnessMask};
use crate::fur::assets::FurAssets;
use crate::fur::scenario::Event;
use crate::input::mesh::raycast::Raycaster;
use crate::settings::config::Config;

/// The water on one furry mesh: the wetness mask and what wets and dries it (droplets, rain, soaking, evaporation).
pub struct Weather {
    mask: WetnessMask,
    sampler: SurfaceSampler,
    rain: Rain,
    /// Built on the first splash: most scenarios never cast a ray.
    raycaster: Option<Raycaster>,
    /// L0, mesh units: drops, splashes and clumps are sized in fur lengths.
    fur_length: f32,
    /// Surface length of one UV unit (the geometric mean of U and V): a length on the surface
    /// over it is a radius in the mask's metric.
    uv_length: f32,
    /// × the rain's rate: drops sized in fur lengths fall (0.12 R / L0)² times as often as on
    /// fur of the default length, so a shower wets the same share of a short coat as of a long one.
    drop_rate_scale: f32,
}

/// (See `Weather::drop_rate_scale`.) 1 exactly at the default length; 1 where L0 is not positive.
fn drop_rate_scale(radius: f32, fur_length: f32) -> f32 {
    let reference = crate::settings::config::DEFAULT_LENGTH * radius;
    let scale = (reference / fur_length).powi(2);
    if scale.is_finite() && scale > 0.0 {
        scale
    } else {
        1.0
    }
}

fn drop_ranges(config: &WetnessConfig, fur_length: f32) -> DropRanges {
    DropRanges { radius: config.rain.drop_radius.map(|r| r * fur_length), wetness: config.rain.wetness }
}

impl Weather {
    /// The mask at t = 0: dry, then the configured image and droplets. Errors name the image file.
    pub fn new(assets: &FurAssets, config: &Config) -> Result<Weather, String> {
        let w = &config.wetness;
        let mut weather = Weather {
            mask: assets.wetness_mask(config),
            sampler: SurfaceSampler::new(&assets.mesh),
            rain: Rain::new(w.rain.seed),
            raycaster: None,
            fur_length: assets.fur_length(config),
            uv_length: assets.uv_length(),
            drop_rate_scale: drop_rate_scale(assets.bounds.radius(), assets.fur_length(config)),
        };
        let radius = weather.clump_radius(w);
        let mask = &mut weather.mask;
        if let Some(path) = &w.image {
            let (grey, width, height) = load_grey(path)?;
            paint_image(mask, &grey, width, height, radius, 1.0, w.rain.seed);
        }
        if let Some(text) = &w.text {
            let (grey, size) = super::text_picture(text);
            paint_image(mask, &grey, size, size, radius, 1.0, w.rain.seed);
        }
        for d in &w.droplets {
            mask.blend_droplet(Droplet {
                center: Vec2::from_array(d.uv),
                radius: d.radius,
                wetness: d.wetness,
            });
        }
        if w.initial_soak > 0.0 {
            weather.soak(w, w.initial_soak);
        }
        weather.rain_for(w, w.initial_rain);
        Ok(weather)
    }

    /// The radius of a soaking's or a painting's clumps, in the mask's metric
    /// (`clump_size::clump_radius`).
    pub fn clump_radius(&self, config: &WetnessConfig) -> f32 {
        super::clump_size::clump_radius(config, self.fur_length, self.uv_length)
    }

    /// Soaks the whole surface to ρ = `wetness` in clumps of `clump_radius` (`WetnessMask::soak`).
    pub fn soak(&mut self, config: &WetnessConfig, wetness: f32) {
        let radius = self.clump_radius(config);
        self.mask.soak(radius, wetness, config.rain.seed);
    }

    /// The mask.
    pub fn mask(&self) -> &WetnessMask {
        &self.mask
    }

    /// (See `mask`.)
    pub fn mask_mut(&mut self) -> &mut WetnessMask {
        &mut self.mask
    }

    /// Rain for `seconds` with the configured rate and drop sizes (`pelage render --rain-seconds`).
    pub fn rain_for(&mut self, config: &WetnessConfig, seconds: f32) {
        self.rain_at(config, config.rain.rate, seconds);
    }

    /// Rain for `seconds` at `rate` drops a second (on fur of the default length; see
    /// `drop_rate_scale`), with the configured drop sizes (a host's weather).
    pub fn rain_at(&mut self, config: &WetnessConfig, rate: f32, seconds: f32) {
        let ranges = drop_ranges(config, self.fur_length);
        self.rain.fall(&mut self.mask, &self.sampler, rate * self.drop_rate_scale, seconds, ranges);
    }

    /// Where the ray (model space) first meets `mesh`.
    pub fn ray_hit(
        &mut self,
        mesh: &crate::input::mesh::Mesh,
        origin: Vec3,
        direction: Vec3,
    ) -> Option<Vec3> {
        self.raycaster
            .get_or_insert_with(|| Raycaster::new(mesh))
            .cast(origin, direction)
            .map(|hit| hit.position)
    }

    /// A droplet of `radius` fur lengths where the ray (model space) hits the mesh; returns the hit UV.
    pub fn splash(
        &mut self,
        mesh: &crate::input::mesh::Mesh,
        origin: Vec3,
        direction: Vec3,
        radius: f32,
        wetness: f32,
    ) -> Option<Vec2> {
        let hit = self.raycaster.get_or_insert_with(|| Raycaster::new(mesh)).cast(origin, direction)?;
        let uv_radius = self.sampler.uv_radius(hit.triangle, radius * self.fur_length);
        self.mask.blend_droplet(Droplet { center: hit.uv, radius: uv_radius, wetness });
        Some(hit.uv)
    }

    /// The surface moved (a clip plays): the next splash builds its ray caster on the new pose.
    pub fn surface_moved(&mut self) {
        self.raycaster = None;
    }

    /// The scenario's water events over (t, t + dt], then evaporation; splashes land on `mesh` as
    /// it stands. `to_model` maps world points at time t into the model frame (the object may have
    /// moved).
    pub fn advance(
        &mut self,
        mesh: &crate::input::mesh::Mesh,
        config: &Config,
        t: f32,
        dt: f32,
        to_model: glam::Mat4,
    ) {
        let w = &config.wetness;
        let mut drying = w.evaporation;
        for event in &config.scenario.events {
            match *event {
                Event::Rain { start, end, rate } => {
                    let overlap = (t + dt).min(end) - t.max(start);
                    if overlap > 0.0 {
                        let ranges = drop_ranges(w, self.fur_length);
                        self.rain.fall(
                            &mut self.mask,
                            &self.sampler,
                            rate.unwrap_or(w.rain.rate),
                            overlap,
                            ranges,
                        );
                    }
                }
                Event::Splash { at, origin, toward, drop_radius, wetness } if at >= t && at < t + dt => {
                    // The points are in the file's units, the mesh in its loaded ones.
                    let (o, p) = (
                        to_model.transform_point3(mesh.units.point(Vec3::from_array(origin))),
                        to_model.transform_point3(mesh.units.point(Vec3::from_array(toward))),
                    );
                    self.splash(mesh, o, p - o, drop_radius, wetness);
                }
                Event::Soak { at, wetness } if at >= t && at < t + dt => self.soak(w, wetness),
                Event::Dry { start, end, rate } if t + dt > start && t < end => drying += rate,
                _ => {}
            }
        }
        self.mask.evaporate(drying, dt);
    }
}

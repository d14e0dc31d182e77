//! Water as messages (splash, rain, soak, dry) and the `Wetness` a game reads back.

use bevy::ecs::component::Component;
use bevy::ecs::entity::Entity;
use bevy::ecs::message::Message;
use bevy::shape::Ray3d;
use pelage_core::fur::wetness::WetnessMask;

/// A droplet where `ray` (world space) first meets a furry mesh: the paper's `blend_droplet` at
/// the hit, `radius` in that mesh's fur lengths (as the rain's drops and a scenario's splashes).
#[derive(Message, Clone, Copy, Debug)]
pub struct Splash {
    /// World space.
    pub ray: Ray3d,
    /// Fur lengths of the hit mesh.
    pub radius: f32,
    /// ρ of the droplet, 0 to 1.
    pub wetness: f32,
}

/// Rain on `target` (every furry entity when None) at `rate` drops a second, with the drop sizes
/// of its `[wetness.rain]`, until a `Rain` with rate 0.
#[derive(Message, Clone, Copy, Debug)]
pub struct Rain {
    /// The furry entity, or every one.
    pub target: Option<Entity>,
    /// Drops a second; 0 stops the rain.
    pub rate: f32,
}

/// Soaks `target` (every furry entity when None) through: the whole coat wet to `wetness`,
/// clumped at `wetness.clump_size` fur lengths (or `clump_radius`).
#[derive(Message, Clone, Copy, Debug)]
pub struct Soak {
    /// The furry entity, or every one.
    pub target: Option<Entity>,
    /// ρ everywhere, 0 to 1.
    pub wetness: f32,
}

/// Dries `target` (every furry entity when None) at once. Fur also dries by itself, at
/// `wetness.evaporation` a second.
#[derive(Message, Clone, Copy, Debug)]
pub struct Dry {
    /// The furry entity, or every one.
    pub target: Option<Entity>,
}

/// How wet an entity's fur is, updated whenever its wetness mask changes (for a lookup at a UV
/// point: `FurState::wetness_at`).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct Wetness {
    /// Share of the coat that is wet at all, 0 to 1.
    pub wet_fraction: f32,
    /// Mean ρ over the coat, 0 to 1 (a soaked coat is 1, one splash a few hundredths).
    pub mean: f32,
}

impl Wetness {
    pub(crate) fn measure(mask: &WetnessMask) -> Wetness {
        let on_charts = mask.texels().iter().zip(mask.charts()).filter(|(_, &c)| c);
        let (sum, count) = on_charts.fold((0.0f64, 0usize), |(s, n), (t, _)| (s + t[3] as f64, n + 1));
        Wetness { wet_fraction: mask.wet_fraction(), mean: (sum / count.max(1) as f64) as f32 }
    }
}

/// Whether a message aimed at `target` reaches `entity`.
pub(crate) fn aims_at(target: Option<Entity>, entity: Entity) -> bool {
    target.is_none_or(|t| t == entity)
}

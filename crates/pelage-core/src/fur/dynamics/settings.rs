//! The dynamics' tunables: the spring, damping and substep, gravity and the wind.

use serde::{Deserialize, Serialize};

/// Lengths and accelerations are relative to the mesh (R, fur lengths), so one setting bends fur
/// alike on any mesh scale.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DynamicsConfig {
    /// Simulate at all; off = fur at rest (β = h·L0·n).
    pub enabled: bool,
    /// Spring constant k (force per fur length of tip displacement).
    pub stiffness: f32,
    /// Strand mass m.
    pub mass: f32,
    /// Damping coefficient c (force per fur length per second).
    pub damping: f32,
    /// Largest fixed time step, seconds; longer steps are split into equal substeps.
    pub substep: f32,
    /// Gravity, world space, in R/s² (bounding radii per second²), as the object's own motion is
    /// measured: the default is 9.81 fur lengths/s² at the default fur length (0.12 R).
    pub gravity: [f32; 3],
    /// Steady wind.
    pub wind: WindConfig,
    /// Seconds simulated before a still frame or the first animation frame, so fur starts at rest.
    pub settle: f32,
}

impl Default for DynamicsConfig {
    fn default() -> Self {
        DynamicsConfig {
            enabled: true,
            stiffness: 60.0,
            mass: 1.0,
            damping: 6.0,
            substep: 1.0 / 120.0,
            gravity: [0.0, -1.18, 0.0],
            wind: WindConfig::default(),
            settle: 2.0,
        }
    }
}

/// `[dynamics.wind]`: a steady wind with seeded gusts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WindConfig {
    /// World-space direction (normalized on use).
    pub direction: [f32; 3],
    /// Force per strand, in mass × fur lengths/s².
    pub strength: f32,
    /// Gust amplitude relative to the strength: 0 = steady, 1 = gusts as strong as the wind.
    pub gusts: f32,
    /// How fast gusts change, Hz.
    pub gust_frequency: f32,
    /// Size of a gust, in mesh bounding radii.
    pub gust_scale: f32,
    /// The gusts' random seed.
    pub seed: u64,
}

impl Default for WindConfig {
    fn default() -> Self {
        WindConfig {
            direction: [1.0, 0.0, 0.0],
            strength: 0.0,
            gusts: 0.5,
            gust_frequency: 0.7,
            gust_scale: 0.8,
            seed: 7,
        }
    }
}

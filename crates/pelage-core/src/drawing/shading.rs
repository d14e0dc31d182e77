//! Kajiya-Kay shading with the shadow factor γ (docs/METHOD.md, "Rendering") and the wet look: the CPU
//! reference of what `common.wgsl` computes per fragment.

use glam::Vec3;

/// The wet look (not in the paper): colour × (1 − WET_DARKENING·ρ). Real wet fur darkens as water
/// fills the gaps between strands and light is trapped inside.
pub const WET_DARKENING: f32 = 0.4;
/// The wet look: specular × (1 + WET_SHINE·ρ); a water film makes strands glossier.
pub const WET_SHINE: f32 = 1.5;

/// The constants of Kajiya-Kay shading: K_s, the exponent p and K_shadow.
#[derive(Debug, Clone, Copy)]
pub struct KajiyaKay {
    /// K_s.
    pub specular_strength: f32,
    /// p.
    pub specular_exponent: f32,
    /// K_shadow: γ's darkening of the inner layers.
    pub k_shadow: f32,
}

impl KajiyaKay {
    /// C = γ·(K_color·‖T × L‖ + K_s·shine·((T·L)(T·E) + ‖T × L‖‖T × E‖)^p), γ = (K_shadow − 1 + h)/K_shadow.
    /// T: unit strand tangent; L: unit direction from the fragment to the light; E: unit viewing
    /// direction from the camera to the fragment **[choice, docs/METHOD.md]**, so the highlight lies on the
    /// reflection cone θ_E = π − θ_L. `shine` scales the specular term (the wet look).
    pub fn shade(&self, t: Vec3, l: Vec3, e: Vec3, k_color: Vec3, h: f32, shine: f32) -> Vec3 {
        let (sin_tl, sin_te) = (t.cross(l).length(), t.cross(e).length());
        let cosine = (t.dot(l) * t.dot(e) + sin_tl * sin_te).max(0.0);
        let specular = self.specular_strength * shine * cosine.powf(self.specular_exponent);
        let gamma = (self.k_shadow - 1.0 + h) / self.k_shadow;
        gamma * (k_color * sin_tl + Vec3::splat(specular))
    }
}

/// The wet look's (colour scale, specular scale) at wetness ρ; (1, 1) when it is off.
pub fn wet_look(rho: f32, on: bool) -> (f32, f32) {
    if on {
        (1.0 - WET_DARKENING * rho, 1.0 + WET_SHINE * rho)
    } else {
        (1.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const KK: KajiyaKay = KajiyaKay { specular_strength: 1.0, specular_exponent: 40.0, k_shadow: 1.0 };

    /// The highlight of a strand along X, lit from θ_L = 60°, peaks where the eye looks along the
    /// reflection cone (θ_E = 120° from T, measured from the camera's side), not on the light's cone.
    #[test]
    fn the_highlight_lies_on_the_reflection_cone() {
        let t = Vec3::X;
        let l = Vec3::new(60f32.to_radians().cos(), 60f32.to_radians().sin(), 0.0);
        let specular = |deg: f32| {
            // The eye sits at angle `deg` from T; E points from the camera to the fragment.
            let towards_eye = Vec3::new(deg.to_radians().cos(), 0.0, deg.to_radians().sin());
            KK.shade(t, l, -towards_eye, Vec3::ZERO, 1.0, 1.0).x
        };
        let peak = (0..=180).map(|d| d as f32).max_by(|a, b| specular(*a).total_cmp(&specular(*b))).unwrap();
        assert_eq!(peak, 120.0, "the highlight must sit at θ_E = π − θ_L");
        assert!(specular(60.0) < 0.01 * specular(120.0), "no retro-reflection on the light's own cone");
    }

    #[test]
    fn gamma_darkens_inner_layers_and_wet_fur_is_darker_and_shinier() {
        let kk = KajiyaKay { k_shadow: 2.0, ..KK };
        let (t, l, e) = (Vec3::Y, Vec3::X, Vec3::Z);
        let inner = kk.shade(t, l, e, Vec3::ONE, 0.25, 1.0);
        let outer = kk.shade(t, l, e, Vec3::ONE, 1.0, 1.0);
        assert!((inner.x / outer.x - 1.25 / 2.0).abs() < 1e-6);
        let (colour, shine) = wet_look(1.0, true);
        assert!(colour < 0.7 && shine > 1.5 - 1e-6);
        assert_eq!(wet_look(1.0, false), (1.0, 1.0));
    }
}

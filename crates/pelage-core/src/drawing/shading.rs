//! Kajiya-Kay shading with the shadow factor γ (docs/METHOD.md, "Rendering") and the wet look: the CPU
//! reference of what `common.wgsl` computes per fragment.

use glam::Vec3;

/// The wet look (not in the paper): an albedo a becomes a(1 − r)/(1 − r·a) with r = this × ρ
/// (Lekner and Dorf, "Why some things are darker when wet", Applied Optics 1988: the share of
/// light the water's surface reflects back onto the wet surface, about 0.6 for water).
pub const WET_REFLECTANCE: f32 = 0.6;
/// Packed wet strands' tone, strand to strand: × 1 ± this × ρ by the strand's rank.
pub const WET_STRAND_TONE: f32 = 0.3;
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

/// The wet look's (albedo, specular scale) for albedo `k` at wetness ρ; (k, 1) when it is off.
pub fn wet_look(k: Vec3, rho: f32, on: bool) -> (Vec3, f32) {
    if on {
        let r = WET_REFLECTANCE * rho;
        (k * (1.0 - r) / (Vec3::ONE - r * k), 1.0 + WET_SHINE * rho)
    } else {
        (k, 1.0)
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
        // Lekner and Dorf: a = 0.5 soaked is 0.5·0.4/0.7; darker albedos darken more.
        let (colour, shine) = wet_look(Vec3::new(0.5, 0.8, 0.2), 1.0, true);
        assert!((colour.x - 0.2 / 0.7).abs() < 1e-6 && shine > 2.5 - 1e-6, "{colour}");
        assert!(colour.z / 0.2 < colour.x / 0.5 && colour.x / 0.5 < colour.y / 0.8, "{colour}");
        assert_eq!(wet_look(Vec3::splat(0.5), 0.7, false), (Vec3::splat(0.5), 1.0));
        assert_eq!(wet_look(Vec3::splat(0.5), 0.0, true).0, Vec3::splat(0.5), "dry: unchanged");
    }
}

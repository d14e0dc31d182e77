//! Grooming (not in the paper) in pictures: style maps on the paper's furry square (u = x, v = −z), seen
//! from above or edge-on, with only the fur lit (black skin and background), and a groomed torus
//! against its golden image.

mod common;

use common::*;
use pelage::core::fur::groom::{MapKind, StyleMap};
use pelage::{Config, FurAssets, RenderedImage};

/// The square with still fur (no dynamics), only the fur lit, from `pitch` degrees.
fn square_config(pitch: f32) -> Config {
    let mut config = fur_only(&Config::default());
    (config.output.width, config.output.height) = (192, 192);
    config.fur.length = Some(0.2);
    config.fur.tiling = 3.0;
    config.fur.layers = 16;
    config.dynamics.enabled = false;
    config.camera.pitch = pitch;
    config.camera.yaw = Some(0.0);
    config.camera.distance = Some(3.6);
    config
}

/// Writes `map` as the `kind` map into a folder of this test's own and names it in `config`.
fn with_map(config: &mut Config, test: &str, kind: MapKind, map: StyleMap) {
    let folder = std::env::temp_dir().join(format!("pelage-groom-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let path = folder.join(format!("{}.png", kind.name()));
    map.save(kind, &path).unwrap();
    *config.groom.path_mut(kind) = Some(path);
}

/// A grey map over u: `value(u)` per column.
fn map_over_u(kind: MapKind, value: impl Fn(f32) -> f32) -> StyleMap {
    let mut map = StyleMap::neutral(kind, 64, 4);
    for y in 0..4 {
        for x in 0..64 {
            map.texel_mut(x, y)[0] = value((x as f32 + 0.5) / 64.0);
        }
    }
    map
}

/// Mean brightness of the columns `columns` (fractions of the width).
fn brightness_in(image: &RenderedImage, columns: std::ops::Range<f32>) -> f64 {
    let (w, h) = (image.width as usize, image.height as usize);
    let (a, b) = ((columns.start * w as f32) as usize, (columns.end * w as f32) as usize);
    let sum: f64 = (0..h)
        .flat_map(|y| (a..b).map(move |x| (y, x)))
        .map(|(y, x)| image.rgba[(y * w + x) * 4..][..3].iter().map(|&c| c as f64).sum::<f64>() / 3.0)
        .sum();
    sum / ((b - a) * h) as f64
}

#[test]
fn a_length_map_shaves_where_it_is_black_and_nowhere_else() {
    if gpu().is_none() {
        return;
    }
    let full_config = square_config(89.0);
    let full = render_square(&full_config, "pelage-groom-images", "full-above");
    let mut config = full_config.clone();
    with_map(
        &mut config,
        "half",
        MapKind::Length,
        map_over_u(MapKind::Length, |u| if u < 0.5 { 0.0 } else { 1.0 }),
    );
    let half = render_square(&config, "pelage-groom-images", "half-bald");
    // From above, image x runs along u; the middle columns are the square's.
    let (bald, furry) = (brightness_in(&half, 0.25..0.45), brightness_in(&half, 0.55..0.75));
    let (full_left, full_right) = (brightness_in(&full, 0.25..0.45), brightness_in(&full, 0.55..0.75));
    eprintln!(
        "half-bald square: left {bald:.2} (full fur {full_left:.2}), right {furry:.2} (full {full_right:.2})"
    );
    assert!(bald < 0.02 * full_left, "fur where the length map is black: {bald:.2} against {full_left:.2}");
    assert!(
        (furry - full_right).abs() < 0.05 * full_right,
        "the white half changed: {furry:.2} vs {full_right:.2}"
    );
}

/// Per column band, how high the fur reaches in the picture (pixels from the bottom to the highest
/// lit pixel; 0 where nothing is lit). Seen from just above the sheet (shells seen exactly edge-on
/// have no area), the highest lit pixel is the far edge's fur.
fn fur_heights(image: &RenderedImage, bands: usize) -> Vec<f64> {
    let (w, h) = (image.width as usize, image.height as usize);
    let lit = |x: usize, y: usize| image.rgba[(y * w + x) * 4..][..3].iter().any(|&c| c > 8);
    let top = |x: usize| (0..h).find(|&y| lit(x, y)).map_or(0, |y| h - y);
    let (a, b) = (w * 3 / 10, w * 7 / 10);
    (0..bands)
        .map(|k| {
            let columns = a + (b - a) * k / bands..a + (b - a) * (k + 1) / bands;
            columns.clone().map(top).sum::<usize>() as f64 / columns.len() as f64
        })
        .collect()
}

#[test]
fn a_gradient_length_map_gives_monotone_fur_height() {
    if gpu().is_none() {
        return;
    }
    let mut config = square_config_edge();
    with_map(&mut config, "gradient", MapKind::Length, map_over_u(MapKind::Length, |u| u));
    let heights = fur_heights(&render_square(&config, "pelage-groom-images", "gradient-edge-on"), 6);
    eprintln!("fur height along u (pixels, highest lit row from the bottom): {heights:.1?}");
    assert!(heights.windows(2).all(|p| p[1] >= p[0] - 0.5), "not monotone: {heights:.1?}");
    assert!(heights[5] > heights[0] + 4.0, "the long end must stand well above the short: {heights:.1?}");
}

#[test]
fn half_the_density_thins_the_rendered_fur() {
    if gpu().is_none() {
        return;
    }
    let full_config = square_config(89.0);
    let full = brightness_in(&render_square(&full_config, "pelage-groom-images", "full-above"), 0.3..0.7);
    let mut config = full_config.clone();
    with_map(&mut config, "density", MapKind::Density, map_over_u(MapKind::Density, |_| 0.5));
    let thinned = brightness_in(&render_square(&config, "pelage-groom-images", "density-half"), 0.3..0.7);
    eprintln!("density 0.5: brightness {thinned:.2} against {full:.2} ({:.2})", thinned / full);
    assert!((0.35..0.7).contains(&(thinned / full)), "half the strands should leave about half the fur");
}

/// The leftmost and rightmost lit columns of the picture: where the fur over the square's two
/// side edges ends.
fn fur_extent(image: &RenderedImage) -> (usize, usize) {
    let (w, h) = (image.width as usize, image.height as usize);
    let lit = |x: usize| (0..h).any(|y| image.rgba[(y * w + x) * 4..][..3].iter().any(|&c| c > 8));
    ((0..w).find(|&x| lit(x)).unwrap_or(w), (0..w).rev().find(|&x| lit(x)).unwrap_or(0))
}

#[test]
fn a_comb_along_u_leans_the_tips_along_u() {
    if gpu().is_none() {
        return;
    }
    let mut config = square_config_edge();
    // Far enough that both side edges of the square show.
    config.camera.distance = Some(6.0);
    let upright_image = render_square(&config, "pelage-groom-images", "upright-edge-on");
    let upright = fur_extent(&upright_image);
    let mut comb = StyleMap::neutral(MapKind::Direction, 8, 8);
    comb.values.chunks_exact_mut(2).for_each(|c| c[0] = 0.7);
    with_map(&mut config, "comb", MapKind::Direction, comb);
    let combed_image = render_square(&config, "pelage-groom-images", "combed-edge-on");
    let combed = fur_extent(&combed_image);
    eprintln!(
        "fur from column {} to {} upright, {} to {} combed along +u",
        upright.0, upright.1, combed.0, combed.1
    );
    // The roots stay on the square: its left edge holds, the tips reach past its right edge.
    assert!(
        combed.0 >= upright.0 && combed.1 >= upright.1 + 4,
        "combed fur must lean toward +u (image right)"
    );
    // Combed fur lies lower: the comb tilts the rest direction, it does not stretch the strand.
    let (upright_h, combed_h) = (fur_heights(&upright_image, 1)[0], fur_heights(&combed_image, 1)[0]);
    assert!(combed_h < upright_h, "combed fur stands {combed_h:.1} px, upright {upright_h:.1} px");
}

/// The square from 8° above its plane, looking along −z (u runs to the right).
fn square_config_edge() -> Config {
    square_config(8.0)
}

#[test]
fn a_neutral_groom_renders_exactly_like_none() {
    let Some(ctx) = gpu() else { return };
    let mut plain = scene_config("torus_rain_clumps");
    (plain.output.width, plain.output.height) = (160, 120);
    let mut groomed = plain.clone();
    for kind in MapKind::ALL {
        with_map(&mut groomed, "neutral", kind, StyleMap::neutral(kind, 16, 16));
    }
    let render = |config: &Config| {
        let assets =
            FurAssets::prepare(pelage::core::input::mesh::torus(&config.torus).unwrap(), config).unwrap();
        pelage::render_image(ctx, &assets, config).unwrap()
    };
    let (a, b) = (render(&plain), render(&groomed));
    assert_eq!(
        mean_difference(&a, &b),
        0.0,
        "white length, density, curl and clumpiness maps and an upright comb must change no pixel"
    );
}

#[test]
fn a_groomed_torus_matches_its_golden_image() {
    let Some(ctx) = gpu() else { return };
    let config = scene_config("torus_groomed");
    let groomed = render(ctx, &config);
    assert_matches_golden("torus_groomed", &groomed);
    let mut plain = config.clone();
    plain.groom = Default::default();
    let difference = mean_difference(&groomed, &render(ctx, &plain));
    eprintln!("groomed torus against the same torus without its groom: {difference:.2} levels");
    assert!(difference > 3.0, "the groom must show ({difference:.2} levels)");
    // Each map must show on its own: taking it away changes the picture.
    for kind in MapKind::ALL.into_iter().filter(|&k| config.groom.path(k).is_some()) {
        let mut without = config.clone();
        *without.groom.path_mut(kind) = None;
        let own = mean_difference(&groomed, &render(ctx, &without));
        eprintln!("groomed torus without its {} map: {own:.2} levels", kind.name());
        assert!(own > 1.0, "the {} map does not show ({own:.2} levels)", kind.name());
    }
}

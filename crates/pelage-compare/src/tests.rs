use super::*;

/// A 96×64 "fur" picture: stripes `period` pixels wide, and a corner of dark background.
fn striped(period: usize, jitter: u32) -> Vec<u8> {
    let (w, h) = (96usize, 64usize);
    let mut rgba = Vec::with_capacity(w * h * 4);
    let mut state = 0x9e37_79b9u32;
    for y in 0..h {
        for x in 0..w {
            // Everything but a corner of background: the fur fills the picture.
            let inside = x >= 8 || y >= 8;
            state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            let noise = if jitter > 0 { ((state >> 24) % jitter) as i32 - jitter as i32 / 2 } else { 0 };
            let v = if !inside {
                20
            } else if (x / period) % 2 == 0 {
                (190 + noise).clamp(0, 255) as u8
            } else {
                (100 + noise).clamp(0, 255) as u8
            };
            rgba.extend([v, v, v, 255]);
        }
    }
    rgba
}

fn picture(rgba: &[u8]) -> Picture<'_> {
    Picture::new(96, 64, rgba).unwrap()
}

#[test]
fn a_picture_against_itself_is_identical() {
    let a = striped(3, 0);
    let c = compare(picture(&a), picture(&a)).unwrap();
    assert_eq!(c.flip, 0.0);
    assert!((c.structure - 1.0).abs() < 1e-12, "{}", c.structure);
    assert_eq!(c.error_map.len(), 96 * 64);
}

#[test]
fn noise_adds_error_and_structure_and_blur_takes_structure_away() {
    let reference = striped(3, 0);
    let noisy = striped(3, 90);
    let c = compare(picture(&noisy), picture(&reference)).unwrap();
    assert!(c.flip > 0.05, "noise shows: FLIP {}", c.flip);
    assert!(c.structure > 1.0, "noise is detail the reference lacks: {}", c.structure);
    // Stripes a pixel wide are below the fur scale: the band-pass sees felt.
    let felt = striped(1, 0);
    let s = structure(picture(&felt), picture(&reference)).unwrap();
    assert!(s < 0.6, "detail below the fur scale: {s}");
    assert!(flip(picture(&felt), picture(&reference)).unwrap() > 0.05);
}

#[test]
fn bad_sizes_and_flat_references_are_errors() {
    let a = striped(3, 0);
    assert!(Picture::new(95, 64, &a).is_err(), "the bytes do not fit 95×64");
    let small = vec![0u8; 48 * 32 * 4];
    let err = flip(Picture::new(48, 32, &small).unwrap(), picture(&a)).unwrap_err();
    assert!(err.contains("48×32 against 96×64"), "{err}");
    let flat = vec![20u8; 96 * 64 * 4];
    assert!(structure(picture(&a), picture(&flat)).unwrap_err().contains("no fur"));
}

#[test]
fn the_heatmap_is_dark_where_the_pictures_agree() {
    let reference = striped(3, 0);
    let mut test = reference.clone();
    for p in test.chunks_mut(4).skip(96 * 30).take(96 * 4) {
        p[0] = 255;
    }
    let c = compare(picture(&test), picture(&reference)).unwrap();
    let map = heatmap(96, 64, &c.error_map);
    assert_eq!(map.len(), 96 * 64 * 4);
    let brightness = |row: usize| {
        map[row * 96 * 4..][..96 * 4]
            .chunks(4)
            .map(|p| p[..3].iter().map(|&v| v as u32).sum::<u32>())
            .sum::<u32>()
    };
    assert!(brightness(31) > 4 * brightness(2), "changed rows glow: {} vs {}", brightness(31), brightness(2));
}

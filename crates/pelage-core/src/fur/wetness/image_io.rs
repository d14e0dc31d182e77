//! The mask as files: 16-bit RGBA PNG (c_u, c_v, r, ρ, all in [0, 1]) for export and import, an
//! 8-bit picture of it (dry black, wet blue, as in the paper's figures), and greyscale images to paint.

use std::path::Path;

use image::ImageEncoder as _;

use super::WetnessMask;

/// Writes the whole mask as a 16-bit RGBA PNG (c_u, c_v, r, ρ): what `--mask-out` writes and
/// `--mask-in` starts from.
pub fn write_mask_png(mask: &WetnessMask, path: &Path) -> Result<(), String> {
    let mut outputs = crate::output::Outputs::default();
    outputs.stage(path, &encode_mask_png(mask)?)?;
    outputs.commit()
}

/// The mask as a 16-bit RGBA PNG's bytes (what `write_mask_png` writes).
pub fn encode_mask_png(mask: &WetnessMask) -> Result<Vec<u8>, String> {
    let samples: Vec<u8> = mask
        .texels()
        .iter()
        .flat_map(|t| t.map(|v| ((v.clamp(0.0, 1.0) * 65535.0).round() as u16).to_ne_bytes()))
        .flatten()
        .collect();
    let mut encoded = Vec::new();
    image::codecs::png::PngEncoder::new(&mut encoded)
        .write_image(&samples, mask.size(), mask.size(), image::ExtendedColorType::Rgba16)
        .map_err(|e| format!("the wetness mask: {e}"))?;
    Ok(encoded)
}

/// Reads a mask written by `write_mask_png` into `mask` (same size; chart texels only).
pub fn load_mask_png(mask: &mut WetnessMask, path: &Path) -> Result<(), String> {
    let bytes =
        crate::input::files::read_regular(path, crate::input::files::MAX_IMAGE_BYTES, "wetness mask")?;
    decode_mask_png(mask, &bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// `load_mask_png` on bytes in memory.
pub fn decode_mask_png(mask: &mut WetnessMask, bytes: &[u8]) -> Result<(), String> {
    let image = crate::input::picture::decode(bytes, "wetness mask")?.to_rgba16();
    if image.width() != mask.size() || image.height() != mask.size() {
        return Err(format!(
            "the mask is {}×{}, but wetness.mask_size is {}",
            image.width(),
            image.height(),
            mask.size()
        ));
    }
    let texels = image.pixels().map(|p| p.0.map(|v| v as f32 / 65535.0)).collect();
    mask.load_texels(texels)
}

/// RGBA8 picture of the mask: dry texels black, wet ones blue by ρ, outside the charts dark grey.
pub fn mask_visualization(mask: &WetnessMask) -> Vec<u8> {
    mask.texels()
        .iter()
        .zip(mask.charts())
        .flat_map(|(t, &chart)| match (chart, t[3] > 0.0) {
            (false, _) => [40, 40, 40, 255],
            (true, false) => [0, 0, 0, 255],
            (true, true) => [(30.0 * t[3]) as u8, (90.0 * t[3]) as u8, (80.0 + 175.0 * t[3]) as u8, 255],
        })
        .collect()
}

/// A greyscale image (luminance, 8-bit) for `paint_image`.
pub fn load_grey(path: &Path) -> Result<(Vec<u8>, u32, u32), String> {
    let bytes =
        crate::input::files::read_regular(path, crate::input::files::MAX_IMAGE_BYTES, "wetness image")?;
    let image = crate::input::picture::decode(&bytes, "wetness image")
        .map_err(|e| format!("{}: {e} (expected a PNG or JPEG)", path.display()))?
        .to_luma8();
    let (w, h) = (image.width(), image.height());
    Ok((image.into_raw(), w, h))
}

//! Decoding the pictures a user or a model names (colour textures, style maps, wetness images and
//! masks) within a budget: the size is read from the header and refused past what the use can
//! take before anything is decoded, the decoder's own allocations are capped, and its errors come
//! back on one line.

use image::{DynamicImage, ImageReader, Limits};

/// The most texels a picture may have: 8192² (256 MiB as RGBA8), the largest texture most GPUs
/// hold. Style maps and wetness images are resampled far below it.
pub const MAX_PICTURE_TEXELS: u64 = 8192 * 8192;

/// The most the decoder may allocate for one picture.
pub const MAX_DECODE_BYTES: u64 = 1 << 30;

/// An error's text on one line (decoders' messages may hold newlines).
pub fn one_line(e: impl std::fmt::Display) -> String {
    e.to_string().split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The picture in `bytes` (PNG or JPEG, by its content), or why not: its size past
/// `MAX_PICTURE_TEXELS` (`what` names it, and what to do), or the decoder's error on one line.
pub fn decode(bytes: &[u8], what: &str) -> Result<DynamicImage, String> {
    let reader = || {
        ImageReader::new(std::io::Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| format!("cannot read the {what}: {}", one_line(e)))
    };
    let (width, height) =
        reader()?.into_dimensions().map_err(|e| format!("cannot read the {what}: {}", one_line(e)))?;
    if width as u64 * height as u64 > MAX_PICTURE_TEXELS {
        return Err(format!(
            "the {what} is {width}×{height}, more than a picture may be (8192 × 8192 texels): save it smaller"
        ));
    }
    let mut limits = Limits::default();
    limits.max_alloc = Some(MAX_DECODE_BYTES);
    let mut reader = reader()?;
    reader.limits(limits);
    reader.decode().map_err(|e| format!("cannot read the {what}: {}", one_line(e)))
}

/// A PNG claiming `width` × `height` (8-bit grey) with no pixels in it: what a hostile file's
/// header says, for the tests of `decode`'s size check.
#[doc(hidden)]
pub fn png_without_pixels(width: u32, height: u32) -> Vec<u8> {
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = b"IHDR".to_vec();
    ihdr.extend(width.to_be_bytes());
    ihdr.extend(height.to_be_bytes());
    ihdr.extend([8, 0, 0, 0, 0]);
    png.extend(13u32.to_be_bytes());
    png.extend(&ihdr);
    png.extend(crc(&ihdr).to_be_bytes());
    for chunk in [&b"IDAT"[..], b"IEND"] {
        png.extend(0u32.to_be_bytes());
        png.extend(chunk);
        png.extend(crc(chunk).to_be_bytes());
    }
    png
}

fn crc(bytes: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
        }
    }
    !c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_picture_too_large_is_refused_from_its_header() {
        let start = std::time::Instant::now();
        let error = decode(&png_without_pixels(16384, 16384), "colour texture").unwrap_err();
        assert!(
            error.contains("16384×16384, more than a picture may be") && error.contains("save it smaller"),
            "{error}"
        );
        assert!(start.elapsed().as_millis() < 500, "refused before decoding");
        // Within the budget the header passes and the missing pixels are the decoder's error,
        // on one line.
        let error = decode(&png_without_pixels(64, 64), "style map").unwrap_err();
        assert!(error.starts_with("cannot read the style map: ") && !error.contains('\n'), "{error}");
        assert!(decode(b"not an image", "texture").unwrap_err().starts_with("cannot read the texture"));
        assert_eq!(one_line("a\n  b\tc"), "a b c");
    }
}

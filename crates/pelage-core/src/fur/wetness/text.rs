//! Text written in water (the paper's Figure 12 c, "CGI10" on a furry square): a string is drawn
//! with a built-in 5×7 pixel font into a greyscale picture of the UV square, then painted into
//! the mask like any wetness image. No font files: the same text gives the same mask anywhere.

/// Glyph rows, top first; bit 4 is the leftmost of the 5 columns.
fn glyph(c: char) -> Option<[u8; 7]> {
    Some(match c.to_ascii_uppercase() {
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        ' ' => [0; 7],
        '.' => [0, 0, 0, 0, 0, 0x0C, 0x0C],
        ',' => [0, 0, 0, 0, 0x0C, 0x04, 0x08],
        '-' => [0, 0, 0, 0x1F, 0, 0, 0],
        '!' => [0x04, 0x04, 0x04, 0x04, 0x04, 0, 0x04],
        '?' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0, 0x04],
        '\'' => [0x04, 0x04, 0x08, 0, 0, 0, 0],
        _ => return None,
    })
}

/// The characters `text_picture` can draw, for error messages.
pub const TEXT_CHARACTERS: &str = "A–Z (either case), 0–9, space and . , - ! ? '";

/// The most characters written across the UV square: at 64 each letter is 1/64 of it wide, about
/// a texel of the default mask per font pixel, and the picture stays under 15 MB.
pub const MAX_TEXT_CHARACTERS: usize = 64;

/// Checks that every character of `text` has a glyph and that the line fits
/// (`MAX_TEXT_CHARACTERS`); the error names the first character without a glyph.
pub fn check_text(text: &str) -> Result<(), String> {
    let count = text.chars().count();
    if count > MAX_TEXT_CHARACTERS {
        return Err(format!(
            "wetness.text: {count} characters; at most {MAX_TEXT_CHARACTERS} fit across the UV square legibly"
        ));
    }
    match text.chars().find(|&c| glyph(c).is_none()) {
        Some(c) => Err(format!(
            "wetness.text: no glyph for '{}' (the built-in font has {TEXT_CHARACTERS})",
            c.escape_debug()
        )),
        None if text.trim().is_empty() => Err("wetness.text: the text is empty".into()),
        None => Ok(()),
    }
}

/// A square greyscale picture of the UV square with `text` across its middle, 80 % of its width,
/// one line, white on black; row 0 is v = 0, so the text reads upright where v runs up the
/// surface. Characters without a glyph are skipped (see `check_text`).
pub fn text_picture(text: &str) -> (Vec<u8>, u32) {
    let glyphs: Vec<[u8; 7]> = text.chars().filter_map(glyph).take(MAX_TEXT_CHARACTERS).collect();
    let columns = (glyphs.len() * 6).max(1) as u32 - 1;
    // Whole pixels per font cell; the picture is as wide as the text needs plus its margins.
    let cell = 8u32;
    // At least as tall as a glyph's 7 rows with the same margin: one character is taller than wide.
    let size = ((columns.max(7) * cell) as f32 / 0.8).ceil() as u32;
    let (left, bottom) = ((size - columns * cell) / 2, (size - 7 * cell) / 2);
    let mut grey = vec![0u8; (size * size) as usize];
    for (g, rows) in glyphs.iter().enumerate() {
        for (r, bits) in rows.iter().enumerate() {
            for c in 0..5u32 {
                if bits & (0x10 >> c) == 0 {
                    continue;
                }
                let x0 = left + (g as u32 * 6 + c) * cell;
                // Glyph row 0 is the top: the highest v.
                let y0 = bottom + (6 - r as u32) * cell;
                for y in y0..y0 + cell {
                    grey[(y * size + x0) as usize..(y * size + x0 + cell) as usize].fill(255);
                }
            }
        }
    }
    (grey, size)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_draws_its_glyphs_upright_and_centred() {
        let (grey, size) = text_picture("T1");
        // 11 columns of 8 px, 80 % of the width.
        assert_eq!(size, 110);
        let lit = |x: u32, y: u32| grey[(y * size + x) as usize] == 255;
        let (left, bottom) = ((110 - 88) / 2, (110 - 56) / 2);
        // T's top bar is at the highest rows (high v), its stem runs down the middle column.
        assert!((0..5).all(|c| lit(left + c * 8 + 4, bottom + 6 * 8 + 4)));
        assert!(lit(left + 2 * 8 + 4, bottom + 4) && !lit(left + 4, bottom + 4));
        let share = grey.iter().filter(|&&g| g == 255).count() as f32 / grey.len() as f32;
        assert!(share > 0.05 && share < 0.3, "{share}");
    }

    #[test]
    fn one_character_fits_its_picture() {
        // Found by the text_picture fuzzer: a single glyph is 5 columns wide but 7 rows tall.
        for text in ["I", "1", " .", "W"] {
            let (grey, size) = text_picture(text);
            assert_eq!(grey.len(), (size * size) as usize);
            assert_eq!(grey.contains(&255), text.trim() != "", "{text:?}");
        }
    }

    #[test]
    fn unknown_characters_are_named() {
        assert!(check_text("CGI10").is_ok());
        assert!(check_text("cgi 10!").is_ok());
        let error = check_text("CGI€").unwrap_err();
        assert!(error.contains("'€'") && error.contains("A–Z"), "{error}");
        assert!(check_text("  ").is_err());
        // A line too long to draw is refused before a picture is made, and never overflows.
        let long = "A".repeat(1000);
        assert!(check_text(&long).unwrap_err().contains("1000 characters; at most 64"));
        let (grey, size) = text_picture(&long);
        assert_eq!(grey.len(), (size * size) as usize);
        assert!(size < 4000, "{size}");
        // Control characters are named escaped: one line.
        assert!(check_text("A\nB").unwrap_err().contains("'\\n'"));
    }
}

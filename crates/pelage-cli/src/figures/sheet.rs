//! A figure's contact sheet: its caption, then its panels side by side (up to four a row), each
//! labelled underneath, like the paper's figures.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// An RGBA picture.
pub struct Panel {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

const FONT: &str = "sans-serif";
const PAD: u32 = 12;
/// Height of one caption line.
const CAPTION_LINE: u32 = 26;
const LABEL: u32 = 28;
/// Panels per row unless a figure says otherwise.
pub const PER_ROW: u32 = 4;

/// Lays out `panels` `per_row` to a row in cells of `cell_w` × `cell_h` (pictures of another size are scaled to fit,
/// keeping their aspect), with the caption above and each label below its panel.
pub fn compose(
    caption: &str,
    panels: &[(String, Panel)],
    (cell_w, cell_h): (u32, u32),
    per_row: u32,
) -> Result<Panel, String> {
    // The egui font is embedded, so no system fonts are needed (as for the benchmark's plot).
    let _ = plotters::style::register_font(FONT, FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT);
    let count = panels.len().max(1) as u32;
    let columns = count.min(per_row);
    let rows = count.div_ceil(per_row);
    let width = PAD + columns * (cell_w + PAD);
    let caption_style = TextStyle::from((FONT, 20).into_font()).color(&BLACK);
    let lines = wrap(caption, &caption_style, width - 2 * PAD);
    let caption_height = 8 + CAPTION_LINE * lines.len() as u32;
    let height = caption_height + rows * (cell_h + LABEL) + PAD;
    let mut rgb = vec![255u8; (width * height * 3) as usize];
    let origin =
        |i: u32| (PAD + (i % per_row) * (cell_w + PAD), caption_height + (i / per_row) * (cell_h + LABEL));
    for (i, (_, panel)) in panels.iter().enumerate() {
        let (x, y) = origin(i as u32);
        blit_fitted(&mut rgb, width, panel, (x, y), (cell_w, cell_h));
    }
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        for (k, line) in lines.iter().enumerate() {
            let at = (PAD as i32, 8 + (k as u32 * CAPTION_LINE) as i32);
            root.draw_text(line, &caption_style, at).map_err(|e| format!("contact sheet: {e}"))?;
        }
        let label_style =
            TextStyle::from((FONT, 16).into_font()).color(&BLACK).pos(Pos::new(HPos::Center, VPos::Top));
        for (i, (label, _)) in panels.iter().enumerate() {
            let (x, y) = origin(i as u32);
            let at = ((x + cell_w / 2) as i32, (y + cell_h + 5) as i32);
            root.draw_text(label, &label_style, at).map_err(|e| format!("contact sheet: {e}"))?;
        }
        root.present().map_err(|e| format!("contact sheet: {e}"))?;
    }
    let rgba = rgb.chunks(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect();
    Ok(Panel { width, height, rgba })
}

/// Breaks `text` into lines at spaces so that each fits `width` pixels in `style`.
fn wrap(text: &str, style: &TextStyle, width: u32) -> Vec<String> {
    let fits = |line: &str| style.font.box_size(line).map_or(true, |(w, _)| w <= width);
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(line) if fits(&format!("{line} {word}")) => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// Copies `panel` into the RGB buffer, scaled (nearest texel) to fit `cell` and centred in it.
fn blit_fitted(rgb: &mut [u8], stride: u32, panel: &Panel, (x0, y0): (u32, u32), (cw, ch): (u32, u32)) {
    let scale = (cw as f32 / panel.width as f32).min(ch as f32 / panel.height as f32);
    let (w, h) = ((panel.width as f32 * scale) as u32, (panel.height as f32 * scale) as u32);
    let (ox, oy) = (x0 + (cw - w) / 2, y0 + (ch - h) / 2);
    for y in 0..h {
        let sy = ((y as f32 / scale) as u32).min(panel.height - 1);
        for x in 0..w {
            let sx = ((x as f32 / scale) as u32).min(panel.width - 1);
            let src = ((sy * panel.width + sx) * 4) as usize;
            let dst = (((oy + y) * stride + ox + x) * 3) as usize;
            rgb[dst..dst + 3].copy_from_slice(&panel.rgba[src..src + 3]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_sit_in_their_cells_with_room_for_caption_and_labels() {
        let red = Panel { width: 20, height: 10, rgba: [255, 0, 0, 255].repeat(200) };
        let mask = Panel { width: 8, height: 8, rgba: [0, 0, 255, 255].repeat(64) };
        let sheet =
            compose("Fig. 0", &[("(a)".into(), red), ("(b)".into(), mask)], (40, 20), PER_ROW).unwrap();
        const CAPTION: u32 = 8 + CAPTION_LINE;
        assert_eq!((sheet.width, sheet.height), (PAD + 2 * 52, CAPTION + 20 + LABEL + PAD));
        let at = |x: u32, y: u32| &sheet.rgba[((y * sheet.width + x) * 4) as usize..][..3];
        assert_eq!(at(PAD + 20, CAPTION + 10), [255, 0, 0], "the first panel fills its cell");
        // The square mask is scaled to the cell's height and centred: blue in the middle, white beside.
        assert_eq!(at(PAD + 52 + 20, CAPTION + 10), [0, 0, 255]);
        assert_eq!(at(PAD + 52 + 2, CAPTION + 10), [255, 255, 255]);
        let inked = |y0: u32, y1: u32| {
            (y0..y1).any(|y| (0..sheet.width).any(|x| at(x, y)[0] < 128 && at(x, y)[2] < 128))
        };
        assert!(inked(0, CAPTION), "the caption is drawn");
        assert!(inked(CAPTION + 20, CAPTION + 20 + LABEL), "the labels are drawn");
    }

    #[test]
    fn long_captions_wrap_to_the_sheet() {
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT);
        let style = TextStyle::from((FONT, 20).into_font());
        let lines = wrap(
            "Fig. 4: (a) fur under a global force, the strands in white; (b) a square in the wind",
            &style,
            300,
        );
        assert!(lines.len() >= 2, "{lines:?}");
        assert!(lines.iter().all(|l| style.font.box_size(l).unwrap().0 <= 300), "{lines:?}");
        assert_eq!(
            lines.join(" "),
            "Fig. 4: (a) fur under a global force, the strands in white; (b) a square in the wind"
        );
    }
}

//! Any text as `wetness.text`: refused by `check_text`, or a picture of the size it
//! says, with every glyph's pixels inside it and the text lit, never a panic or a runaway size.
#![no_main]
use pelage_core::fur::wetness::{check_text, text_picture};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if check_text(&text).is_err() {
        return;
    }
    let (grey, size) = text_picture(&text);
    assert_eq!(grey.len() as u64, u64::from(size) * u64::from(size));
    assert!(size <= 4096, "{size} texels a side for {} characters", text.chars().count());
    let lit = grey.iter().any(|&g| g == 255);
    assert_eq!(lit, text.chars().any(|c| !c.is_whitespace()), "{text:?}");
});

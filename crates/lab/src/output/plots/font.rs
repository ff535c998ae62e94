//! The font every plot's text is drawn with: DejaVu Sans (licence: `assets/fonts/LICENSE-DejaVu.txt`),
//! embedded in the binary and registered with plotters' ab_glyph text renderer as `sans-serif`.

use std::sync::OnceLock;

use plotters::style::{register_font, FontStyle};

/// The family name the figures ask for.
pub const FAMILY: &str = "sans-serif";

static DEJAVU_SANS: &[u8] = include_bytes!("../../../../../assets/fonts/DejaVuSans.ttf");

/// Register the embedded font once per process; later calls return the first outcome.
pub fn register() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        register_font(FAMILY, FontStyle::Normal, DEJAVU_SANS)
            .map_err(|_| "the embedded font DejaVuSans.ttf could not be read".to_string())
    })
    .clone()
}

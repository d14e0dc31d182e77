//! Why a frame could not be made, typed so an application can react (lower the resolution on
//! `OutOfMemory`, recreate the device on `DeviceLost`); every message names the fix.

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The frame exceeds what the adapter can hold; the message names the setting to lower.
    #[error("{0}")]
    Limits(String),
    #[error("the GPU refused the frame's resources: {0}")]
    Refused(String),
    #[error("not enough GPU memory for a {width}×{height} frame ({detail}); lower output.width/height, output.msaa or fur.layers")]
    OutOfMemory { width: u32, height: u32, detail: String },
    #[error("the device was lost while {doing}: {detail}")]
    DeviceLost { doing: &'static str, detail: String },
    #[error("cannot map the read-back buffer: {0}")]
    Map(String),
    /// The scene could not start (a wetness image that cannot be read, a clip the mesh lacks).
    #[error(transparent)]
    Scene(#[from] pelage_core::dynamics::SimulationError),
}

/// Command-line glue reports errors as text.
impl From<RenderError> for String {
    fn from(e: RenderError) -> String {
        e.to_string()
    }
}

//! Why a frame could not be made, typed so an application can react (lower the resolution on
//! `OutOfMemory`, recreate the device on `DeviceLost`); every message names the fix.

/// Why a frame, or the renderer for it, could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The frame exceeds what the adapter can hold; the message names the setting to lower.
    #[error("{0}")]
    Limits(String),
    /// The device refused a resource (a validation error): the message says which.
    #[error("the GPU refused the frame's resources: {0}")]
    Refused(String),
    /// The device ran out of memory making or drawing a frame of this size.
    #[error("not enough GPU memory for a {width}×{height} frame ({detail}); lower output.width/height, output.msaa or fur.layers")]
    OutOfMemory {
        /// The frame's width, pixels.
        width: u32,
        /// The frame's height, pixels.
        height: u32,
        /// The device's own words.
        detail: String,
    },
    /// The device was lost (a driver reset, a GPU removed): make a new context.
    #[error("the device was lost while {doing}: {detail}")]
    DeviceLost {
        /// What Pelage was doing then.
        doing: &'static str,
        /// The device's own words.
        detail: String,
    },
    /// The picture could not be read back from the GPU.
    #[error("cannot map the read-back buffer: {0}")]
    Map(String),
    /// The scene could not start (a wetness image that cannot be read, a clip the mesh lacks).
    #[error(transparent)]
    Scene(#[from] pelage_core::fur::dynamics::SimulationError),
}

/// Command-line glue reports errors as text.
impl From<RenderError> for String {
    fn from(e: RenderError) -> String {
        e.to_string()
    }
}

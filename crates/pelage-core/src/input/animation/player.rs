//! Which clip plays, how fast, and where in it a moment of scenario time falls.

use serde::{Deserialize, Serialize};

use super::{Clip, Rig};

/// The clip a skinned or morphing glTF plays (`pelage animate --clip`, `render --clip --time`,
/// the viewer's picker).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AnimationConfig {
    /// The clip's name; absent or "none": the rest pose (`pelage animate` plays the first clip
    /// when neither the preset nor `--clip` names one).
    pub clip: Option<String>,
    /// Playback speed: 1 = as authored, 0.5 = half speed, negative = backwards.
    pub speed: f32,
}

impl Default for AnimationConfig {
    fn default() -> Self {
        AnimationConfig { clip: None, speed: 1.0 }
    }
}

/// The word that asks for the rest pose.
pub const NO_CLIP: &str = "none";

impl AnimationConfig {
    /// The clip this asks for on `rig`: none for an absent name or "none"; an unknown name is an
    /// error that lists the clips there are.
    pub fn clip_index(&self, rig: Option<&Rig>) -> Result<Option<usize>, String> {
        match (self.clip.as_deref(), rig) {
            (None | Some(NO_CLIP), _) => Ok(None),
            (Some(name), Some(rig)) => rig.clip_index(name).map(Some),
            (Some(name), None) => {
                Err(format!("clip {name:?}: the mesh has no animations (only glTF files carry clips)"))
            }
        }
    }
}

/// The clip's own time at scenario time `t`: scaled by `speed` and looped over its duration.
pub fn clip_time(clip: &Clip, t: f32, speed: f32) -> f32 {
    let t = t * speed;
    if clip.duration > 0.0 {
        t.rem_euclid(clip.duration)
    } else {
        0.0
    }
}

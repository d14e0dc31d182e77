//! The panel's clip controls for a skinned or morphing glTF: which clip, play / pause, a timeline
//! to scrub and the speed. The fur keeps its dynamics throughout: a scrub is a motion it feels.

use egui::Ui;
use pelage::core::input::animation::NO_CLIP;

use crate::scene::ViewerScene;
use crate::widgets::tunable;

pub fn show(ui: &mut Ui, scene: &mut ViewerScene) {
    let Some(rig) = scene.rig().filter(|r| !r.clips.is_empty()) else {
        ui.label("This mesh has no clips (open a skinned or morphing glTF).");
        return;
    };
    let current = scene.config.animation.clip.clone().unwrap_or_else(|| NO_CLIP.to_string());
    egui::ComboBox::from_label("clip").selected_text(&current).show_ui(ui, |ui| {
        let mut choice = current.clone();
        ui.selectable_value(&mut choice, NO_CLIP.to_string(), "none (rest pose)");
        for clip in &rig.clips {
            ui.selectable_value(
                &mut choice,
                clip.name.clone(),
                format!("{} ({:.2} s)", clip.name, clip.duration),
            );
        }
        if choice != current {
            scene.config.animation.clip = (choice != NO_CLIP).then_some(choice);
        }
    });
    tunable(ui, &mut scene.config, "animation.speed");
    let Some(motion) = scene.simulation.skinned_mut() else { return };
    ui.horizontal(|ui| {
        let label = if motion.playing { "⏸ pause" } else { "▶ play" };
        if ui.button(label).on_hover_text("Stop or restart the clip; the fur keeps moving").clicked() {
            motion.playing = !motion.playing;
        }
        let mut seconds = motion.clip_seconds();
        let duration = motion.duration().max(1e-3);
        let scrub =
            ui.add(egui::Slider::new(&mut seconds, 0.0..=duration).text("s")).on_hover_text("Scrub the clip");
        if scrub.changed() {
            motion.seek(seconds);
        }
    });
}

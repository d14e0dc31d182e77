//! The benchmark's skinned rows: a character's own clip (Wuson) and a large shared mesh rigged
//! here with a few bones. Deformation runs once per frame on the CPU (the reference path); its time
//! and share of the whole frame — deformation, strand dynamics and drawing — are what is reported.

use std::sync::Arc;
use std::time::Instant;

use pelage::core::fur::dynamics::FurSimulation;
use pelage::core::input::animation::{rig_along_axis, Deformer, Surface};
use pelage::{Config, FurAssets, GpuContext, Mesh, OffscreenRenderer};

use super::settings::{BenchConfig, SkinnedModel};
use super::stats::median_ms;
use super::table::{Align, Markdown};

pub struct SkinnedRow {
    pub name: String,
    pub triangles: usize,
    pub joints: usize,
    pub deform_ms: f64,
    /// The GPU pass, submitted alone and waited for (none where compute is missing).
    pub gpu_deform_ms: Option<f64>,
    pub step_ms: f64,
    pub frame_ms: f64,
}

impl SkinnedRow {
    /// The CPU deformation's share of the frame: it ÷ (strand step, which includes it, + draw).
    pub fn share(&self) -> f64 {
        self.deform_ms / (self.step_ms + self.frame_ms).max(1e-9)
    }
}

/// The mesh with its rig (the file's, or one made here) and the clip to play.
fn rigged(model: &SkinnedModel, folder: &std::path::Path) -> Result<(Mesh, String), String> {
    let path = folder.join(&model.file);
    let mut mesh = Mesh::load(&path).map_err(|e| e.to_string())?;
    if let Some(bones) = model.bones {
        mesh.rig = Some(Arc::new(rig_along_axis(&mesh, bones as usize, 0.35)));
        return Ok((mesh, "swing".into()));
    }
    let rig =
        mesh.rig.as_ref().ok_or_else(|| format!("{}: has no rig; give `bones` to rig it", path.display()))?;
    let clip = model.clip.clone().or_else(|| rig.clips.first().map(|c| c.name.clone()));
    Ok((mesh, clip.ok_or_else(|| format!("{}: has no clips", path.display()))?))
}

pub fn run_row(
    ctx: &GpuContext,
    base: &Config,
    bench: &BenchConfig,
    model: &SkinnedModel,
    folder: &std::path::Path,
) -> Result<SkinnedRow, String> {
    let (mesh, clip) = rigged(model, folder)?;
    let mut config = base.clone();
    config.animation.clip = Some(clip.clone());
    let [width, height] = bench.resolutions.first().copied().unwrap_or([800, 600]);
    (config.output.width, config.output.height, config.fur.layers) = (width, height, 16);
    let assets = FurAssets::prepare(mesh, &config).map_err(|e| e.to_string())?;
    let rig = assets.mesh.rig.clone().expect("rigged above");
    let clip_index = rig.clip_index(&clip)?;
    let deformer = Deformer::new(rig.clone(), &assets.mesh);
    let mut offscreen = OffscreenRenderer::new(ctx, &assets, &config)?;
    let mut simulation = FurSimulation::new(&assets, &config)?;
    simulation.settle(&config);
    let (mut deform, mut gpu_deform, mut step, mut frame) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut surface = Surface::default();
    let start = Instant::now();
    for k in 0..bench.warmup_frames + bench.max_frames {
        let t = k as f32 / 60.0;
        let clock = Instant::now();
        deformer
            .deform(&rig.pose(Some(clip_index), t % rig.clips[clip_index].duration.max(1e-3)), &mut surface);
        let deformed = clock.elapsed();
        let clock = Instant::now();
        simulation.advance(&assets, &config, 1.0 / 60.0);
        let stepped = clock.elapsed();
        let pelage::DrawnFrame { wall, gpu, .. } = offscreen.draw(ctx, &assets, &config, &mut simulation)?;
        let clock = Instant::now();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        if offscreen.renderer.encode_deformation(&mut encoder) {
            ctx.queue.submit([encoder.finish()]);
            ctx.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| e.to_string())?;
            if k >= bench.warmup_frames {
                gpu_deform.push(clock.elapsed());
            }
        }
        if k >= bench.warmup_frames {
            deform.push(deformed);
            step.push(stepped);
            frame.push(gpu.unwrap_or(wall));
        }
        if k >= bench.warmup_frames + 3 && start.elapsed().as_secs_f32() > bench.seconds {
            break;
        }
    }
    Ok(SkinnedRow {
        name: format!("{} ({clip})", model.file),
        triangles: assets.mesh.triangle_count(),
        joints: rig.joint_count(),
        deform_ms: median_ms(&deform),
        gpu_deform_ms: (!gpu_deform.is_empty()).then(|| median_ms(&gpu_deform)),
        step_ms: median_ms(&step),
        frame_ms: median_ms(&frame),
    })
}

/// The rows as a Markdown table.
pub fn table(rows: &[SkinnedRow], adapter: &str) -> String {
    let out = format!(
        "\n## Skinned characters ({adapter}, 16 layers)\n\nCPU deformation: the reference (skinning, morphing, frames carried), which the strand step \
         runs once per frame for the strands' roots (it includes it). GPU pass: the compute pass that deforms the vertex buffer, \
         submitted alone and waited for (its share is of the draw plus it). Medians over the timed frames.\n\n"
    );
    let mut table = Markdown::new([
        ("mesh", Align::Left),
        ("triangles", Align::Right),
        ("joints", Align::Right),
        ("CPU deformation ms", Align::Right),
        ("GPU pass ms", Align::Right),
        ("strand step ms", Align::Right),
        ("draw ms", Align::Right),
        ("CPU share", Align::Right),
        ("GPU share", Align::Right),
    ]);
    for r in rows {
        table.row([
            r.name.clone(),
            r.triangles.to_string(),
            r.joints.to_string(),
            format!("{:.2}", r.deform_ms),
            r.gpu_deform_ms.map_or("none".into(), |ms| format!("{ms:.2}")),
            format!("{:.2}", r.step_ms),
            format!("{:.1}", r.frame_ms),
            format!("{:.1} %", 100.0 * r.share()),
            r.gpu_deform_ms
                .map_or("—".into(), |ms| format!("{:.1} %", 100.0 * ms / (r.frame_ms + ms).max(1e-9))),
        ]);
    }
    out + &table.render()
}

//! Criterion micro-benchmarks of the CPU hot paths: the strand substep, droplet blending
//! (Algorithm 1) and evaporation. Run with `cargo bench -p pelage-core`.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use glam::{Vec2, Vec3};
use pelage_core::fur::dynamics::{DynamicsConfig, Forcing, StrandSystem};
use pelage_core::fur::wetness::{Droplet, WetnessMask};
use pelage_core::input::mesh::{torus, TorusParams};

fn strand_substep(c: &mut Criterion) {
    let config = DynamicsConfig::default();
    let forcing = Forcing::benchmark();
    // The paper's torus and its largest model's strand count.
    for (name, major, minor) in [("9k strands", 78, 60), ("365k strands", 427, 428)] {
        let mesh = torus(&TorusParams { major_segments: major, minor_segments: minor, ..Default::default() })
            .unwrap();
        let mut strands = StrandSystem::new(&mesh, 0.05, Vec3::ZERO, &config.wind);
        c.bench_function(&format!("strand substep, {name}"), |b| {
            b.iter(|| strands.substep(&config, config.substep, &forcing))
        });
    }
}

fn droplets(c: &mut Criterion) {
    let mut mask = WetnessMask::new(256, vec![true; 256 * 256]);
    let mut i = 0u32;
    c.bench_function("blend_droplet, radius 0.05 on 256²", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            let centre = Vec2::new((i % 97) as f32 / 97.0, (i % 89) as f32 / 89.0);
            mask.blend_droplet(Droplet { center: centre, radius: 0.05, wetness: 0.3 });
        })
    });
}

fn evaporation(c: &mut Criterion) {
    let mut soaked = WetnessMask::new(256, vec![true; 256 * 256]);
    soaked.soak(0.02, 1.0, 1);
    c.bench_function("evaporate, soaked 256²", |b| {
        b.iter_batched_ref(|| soaked.clone(), |mask| mask.evaporate(0.05, 1.0 / 60.0), BatchSize::SmallInput)
    });
}

criterion_group!(benches, strand_substep, droplets, evaporation);
criterion_main!(benches);

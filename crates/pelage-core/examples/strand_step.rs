//! Times one strand substep on 365k strands (the paper's largest model), single-threaded and on all
//! cores, with every force on. Run with `cargo run --release -p pelage-core --example strand_step`.

use std::time::Instant;

use glam::Vec3;
use pelage_core::fur::dynamics::{DynamicsConfig, Forcing, StrandSystem, VertexCarry};
use pelage_core::input::mesh::{torus, TorusParams};

fn median_ms(mut run: impl FnMut(), repeats: usize) -> f64 {
    let mut times: Vec<f64> = (0..repeats)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[repeats / 2]
}

fn main() {
    let mesh =
        torus(&TorusParams { major_segments: 427, minor_segments: 428, ..Default::default() }).unwrap();
    let config = DynamicsConfig::default();
    let mut strands = StrandSystem::new(&mesh, 0.05, Vec3::ZERO, &config.wind);
    let carry = VertexCarry::new(&mesh);
    let mut tips = vec![[0.0f32; 3]; mesh.positions.len()];
    let forcing = Forcing::benchmark();
    let h = config.substep;
    let single = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let step_1 = single.install(|| median_ms(|| strands.substep(&config, h, &forcing), 31));
    let plain =
        Forcing { gusts: 0.0, angular_velocity: Vec3::ZERO, angular_acceleration: Vec3::ZERO, ..forcing };
    let step_plain = single.install(|| median_ms(|| strands.substep(&config, h, &plain), 31));
    println!("substep, gravity and steady wind only, 1 thread {step_plain:7.2} ms");
    let step_n = median_ms(|| strands.substep(&config, h, &forcing), 31);
    let carry_1 = single.install(|| median_ms(|| carry.carry(|f| strands.offset(f), 0.05, &mut tips), 15));
    let carry_n = median_ms(|| carry.carry(|f| strands.offset(f), 0.05, &mut tips), 15);
    let bytes = strands.len() * (4 * 12 + 24);
    let state: Vec<u8> = vec![1; bytes];
    let mut copy = vec![0u8; bytes];
    let memcpy = median_ms(|| copy.copy_from_slice(&state), 31);
    println!("strands: {}  threads available: {}", strands.len(), rayon::current_num_threads());
    println!("substep      1 thread {step_1:7.2} ms   all threads {step_n:7.2} ms");
    println!("carry        1 thread {carry_1:7.2} ms   all threads {carry_n:7.2} ms");
    println!(
        "memcpy of the {:.1} MB state: {memcpy:.2} ms (step / memcpy = {:.1})",
        bytes as f64 / 1e6,
        step_1 / memcpy
    );
}

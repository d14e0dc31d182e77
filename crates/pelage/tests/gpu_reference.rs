//! The GPU computes what the CPU reference says: a compute shader built from the shell
//! shader's own `common.wgsl` evaluates β, φ, the strand tangent, the clump offset (with both
//! step-1 tests), Kajiya-Kay, the wet look and the samples a slab takes for a grid of inputs on the
//! test adapter, and every value is compared with `pelage-core`'s functions.

mod common;

use bytemuck::{Pod, Zeroable};
use common::gpu;
use pelage::core::drawing::shading::{wet_look, KajiyaKay};
use pelage::core::fur::shells::{beta, curl_offset, strand_tangent, ControlPoint, Curl, StrandFrame};
use pelage::core::fur::wetness::{
    clump_offset, clump_profile, ClumpParams, ClumpTest, Contraction, Droplet, WetnessMask,
};
use pelage::core::rng::Rng;
use pelage::core::shader_interface::{
    clump_test_code, contraction_code, control_point_code, FurUniforms, ViewUniforms,
};
use pelage::core::shader_interface::{BINDING_FUR, BINDING_VIEW, BINDING_WETNESS_MASK};
use pelage::glam::{Vec2, Vec3};
use pelage::passes::shader_source;
use pelage::GpuContext;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Case {
    normal: [f32; 4],
    tangent: [f32; 4],
    bitangent: [f32; 4],
    tip_delta: [f32; 4],
    fragment: [f32; 4],
    shade_t: [f32; 4],
    shade_e: [f32; 4],
    k_color: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable, Debug)]
struct Evaluation {
    beta: [f32; 4],
    curl: [f32; 4],
    tangent: [f32; 4],
    clump: [f32; 4],
    shade: [f32; 4],
    wet: [f32; 4],
}

const MASK: u32 = 64;
const LAYERS: u32 = 16;

fn v4(v: Vec3, w: f32) -> [f32; 4] {
    [v.x, v.y, v.z, w]
}

fn unit(rng: &mut Rng) -> Vec3 {
    Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize_or(Vec3::Y)
}

/// A soaked mask with a few droplets on top (merged clumps), measured in a stretched metric.
fn test_mask() -> WetnessMask {
    let mut mask =
        WetnessMask::new(MASK, vec![true; (MASK * MASK) as usize]).with_metric(Vec2::new(1.6, 0.625));
    mask.soak(0.06, 0.8, 5);
    for (u, v, r) in [(0.3, 0.4, 0.1), (0.7, 0.6, 0.15), (0.45, 0.5, 0.08)] {
        mask.blend_droplet(Droplet { center: Vec2::new(u, v), radius: r, wetness: 0.5 });
    }
    // Dry holes: step 2 (the lookup left the wet area) fires around them.
    for (u, v, r) in [(0.1, 0.9, 0.12), (0.5, 0.2, 0.15), (0.8, 0.35, 0.1)] {
        mask.blend_droplet(Droplet { center: Vec2::new(u, v), radius: r, wetness: -1.0 });
    }
    mask
}

fn cases() -> Vec<Case> {
    let mut rng = Rng::new(42);
    let n = 96;
    (0..n * n)
        .map(|i| {
            let normal = unit(&mut rng);
            let tangent = normal.any_orthonormal_vector();
            let bitangent = normal.cross(tangent);
            let h = (1 + i % LAYERS) as f32 / LAYERS as f32;
            let fragment = (Vec2::new((i % n) as f32, (i / n) as f32) + 0.37) / n as f32;
            Case {
                normal: v4(normal, h),
                tangent: v4(tangent, rng.range(0.0, 1.0)),
                bitangent: v4(bitangent, rng.range(0.5, 3.0)),
                tip_delta: v4(unit(&mut rng) * rng.range(0.0, 0.2), 0.0),
                fragment: [fragment.x, fragment.y, h, 0.0],
                shade_t: v4(unit(&mut rng), rng.range(0.0, 12.0)),
                shade_e: v4(unit(&mut rng), rng.range(0.1, 6.0)),
                k_color: [rng.range(0.0, 1.0), rng.range(0.0, 1.0), rng.range(0.0, 1.0), 0.0],
            }
        })
        .collect()
}

fn uniforms(test: ClumpTest, contraction: Contraction) -> (FurUniforms, ViewUniforms) {
    let fur = FurUniforms {
        tiling: [5.0, 5.0],
        fur_length: 0.23,
        layer_count: LAYERS,
        curl_radius: 0.076,
        curl_frequency: 2.3,
        wetness: 0.1,
        control_point: control_point_code(ControlPoint::Midpoint),
        specular_strength: 0.4,
        specular_exponent: 30.0,
        k_shadow: 2.0,
        clump_shape: 0.7,
        clump_strength: 1.2,
        wet_look: 1,
        clump_test: clump_test_code(test),
        clump_contraction: contraction_code(contraction),
        clump_metric: [1.6, 0.625],
        sub_samples: 8,
        sub_texels: 1.0,
        sub_pixels: 0.5,
        ..Default::default()
    };
    let view = ViewUniforms {
        light_direction: Vec3::new(0.4, 0.8, 0.45).normalize().to_array(),
        ..Default::default()
    };
    (fur, view)
}

/// Runs `gpu_reference.wgsl` over `cases` with these uniforms and mask.
fn evaluate_on_gpu(
    ctx: &GpuContext,
    cases: &[Case],
    fur: &FurUniforms,
    view: &ViewUniforms,
    mask: &WetnessMask,
) -> Vec<Evaluation> {
    use wgpu::util::DeviceExt;
    let device = &ctx.device;
    let source = shader_source(include_str!("gpu_reference.wgsl"));
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("gpu reference"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let entry = |binding, ty| wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty,
        count: None,
    };
    let uniform = wgpu::BindingType::Buffer {
        ty: wgpu::BufferBindingType::Uniform,
        has_dynamic_offset: false,
        min_binding_size: None,
    };
    let storage = |read_only| wgpu::BindingType::Buffer {
        ty: wgpu::BufferBindingType::Storage { read_only },
        has_dynamic_offset: false,
        min_binding_size: None,
    };
    let texture = wgpu::BindingType::Texture {
        sample_type: wgpu::TextureSampleType::Float { filterable: false },
        view_dimension: wgpu::TextureViewDimension::D2,
        multisampled: false,
    };
    let layouts = [
        device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[
                entry(BINDING_VIEW, uniform),
                entry(BINDING_FUR, uniform),
                entry(BINDING_WETNESS_MASK, texture),
            ],
        }),
        device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[entry(0, storage(true)), entry(1, storage(false))],
        }),
    ];
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: None,
        bind_group_layouts: &[Some(&layouts[0]), Some(&layouts[1])],
        immediate_size: 0,
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("gpu reference"),
        layout: Some(&pipeline_layout),
        module: &module,
        entry_point: Some("evaluate"),
        compilation_options: Default::default(),
        cache: None,
    });
    let buffer = |contents: &[u8], usage| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: None, contents, usage })
    };
    let u = wgpu::BufferUsages::UNIFORM;
    let (view_buffer, fur_buffer) = (buffer(bytemuck::bytes_of(view), u), buffer(bytemuck::bytes_of(fur), u));
    let case_buffer = buffer(bytemuck::cast_slice(cases), wgpu::BufferUsages::STORAGE);
    let size = (cases.len() * std::mem::size_of::<Evaluation>()) as u64;
    let out = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let texture = device.create_texture_with_data(
        &ctx.queue,
        &wgpu::TextureDescriptor {
            label: None,
            size: wgpu::Extent3d { width: MASK, height: MASK, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba32Float,
            usage: wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        bytemuck::cast_slice(mask.texels()),
    );
    let mask_view = texture.create_view(&Default::default());
    let groups = [
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layouts[0],
            entries: &[
                wgpu::BindGroupEntry { binding: BINDING_VIEW, resource: view_buffer.as_entire_binding() },
                wgpu::BindGroupEntry { binding: BINDING_FUR, resource: fur_buffer.as_entire_binding() },
                wgpu::BindGroupEntry {
                    binding: BINDING_WETNESS_MASK,
                    resource: wgpu::BindingResource::TextureView(&mask_view),
                },
            ],
        }),
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layouts[1],
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: case_buffer.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: out.as_entire_binding() },
            ],
        }),
    ];
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &groups[0], &[]);
        pass.set_bind_group(1, &groups[1], &[]);
        pass.dispatch_workgroups((cases.len() as u32).div_ceil(64), 1, 1);
    }
    encoder.copy_buffer_to_buffer(&out, 0, &readback, 0, size);
    ctx.queue.submit([encoder.finish()]);
    readback.slice(..).map_async(wgpu::MapMode::Read, |r| r.expect("map the results"));
    device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
    let data = readback.slice(..).get_mapped_range().unwrap();
    bytemuck::cast_slice(&data).to_vec()
}

fn close(gpu: &[f32], cpu: Vec3, what: &str, i: usize) {
    let g = Vec3::new(gpu[0], gpu[1], gpu[2]);
    let tolerance = 1e-4 * (1.0 + cpu.length());
    assert!((g - cpu).length() <= tolerance, "case {i}: {what}: GPU {g} vs CPU {cpu}");
}

#[test]
fn the_gpu_computes_what_the_cpu_reference_says() {
    let Some(ctx) = gpu() else { return };
    let cases = cases();
    let mask = test_mask();
    let variants = [
        (ClumpTest::Displaced, Contraction::Paper),
        (ClumpTest::Undisplaced, Contraction::Paper),
        (ClumpTest::Displaced, Contraction::Linear),
    ];
    for (test, contraction) in variants {
        let (fur, view) = uniforms(test, contraction);
        let evaluations = evaluate_on_gpu(ctx, &cases, &fur, &view, &mask);
        let kk = KajiyaKay {
            specular_strength: fur.specular_strength,
            specular_exponent: fur.specular_exponent,
            k_shadow: fur.k_shadow,
        };
        let params = ClumpParams {
            layers: LAYERS,
            shape: fur.clump_shape,
            strength: fur.clump_strength,
            contraction,
            test,
        };
        let (mut kept, mut disagreements) = (0, 0);
        for (i, (c, e)) in cases.iter().zip(&evaluations).enumerate() {
            let xyz = |v: [f32; 4]| Vec3::new(v[0], v[1], v[2]);
            let frame = StrandFrame {
                normal: xyz(c.normal),
                tangent: xyz(c.tangent),
                bitangent: xyz(c.bitangent),
                tip_delta: xyz(c.tip_delta),
            };
            let (h, rho, shine) = (c.normal[3], c.tangent[3], c.bitangent[3]);
            let curl = Curl { radius: fur.curl_radius, frequency: fur.curl_frequency, wetness: rho };
            close(&e.beta, beta(h, fur.fur_length, &frame, ControlPoint::Midpoint), "β", i);
            close(&e.curl, curl_offset(h, &frame, &curl), "φ", i);
            close(
                &e.tangent,
                strand_tangent(h, fur.fur_length, &frame, &curl, ControlPoint::Midpoint),
                "strand tangent",
                i,
            );
            let shade = kk.shade(
                xyz(c.shade_t),
                Vec3::from_array(view.light_direction),
                xyz(c.shade_e),
                xyz(c.k_color),
                h,
                shine,
            );
            close(&e.shade, shade, "Kajiya-Kay", i);
            let (colour, specular) = wet_look(Vec3::splat(0.5), rho, true);
            let lod = pelage::core::drawing::lod::LodConfig {
                sub_samples: fur.sub_samples,
                sub_texels: fur.sub_texels,
                sub_pixels: fur.sub_pixels,
                ..Default::default()
            };
            let samples = pelage::core::drawing::lod::slab_samples(c.shade_t[3], c.shade_e[3], &lod) as f32;
            close(&e.wet, Vec3::new(colour.x, specular, samples), "wet look, samples a slab takes", i);
            let fragment = Vec2::new(c.fragment[0], c.fragment[1]);
            let mask_rho = mask.at(fragment)[3];
            assert!((e.tangent[3] - mask_rho.max(fur.wetness)).abs() < 1e-6, "case {i}: vertex wetness");
            assert!(
                (e.shade[3] - clump_profile(c.fragment[2], LAYERS, fur.clump_shape)).abs() < 1e-5,
                "case {i}: f(h)"
            );
            let clump = clump_offset(&mask, fragment, c.fragment[2], params);
            close(&[e.clump[0], e.clump[1], 0.0], clump.offset.extend(0.0), "clump offset d", i);
            assert_eq!(e.clump[3], mask_rho, "case {i}: ρ_mask");
            kept += usize::from(clump.keep);
            // A lookup within rounding of a clump's edge may fall either way; nothing else may.
            disagreements += usize::from((e.clump[2] == 1.0) != clump.keep);
        }
        assert!(
            disagreements <= 5,
            "{test:?}: GPU and CPU disagree on {disagreements} of {} discards",
            cases.len()
        );
        // The grid must exercise both outcomes, or the comparison proves nothing.
        let discarded = cases.len() - kept;
        eprintln!(
            "{test:?}, {contraction:?}: {kept} kept, {discarded} discarded, {disagreements} disagreements"
        );
        assert!(kept > 1000 && discarded > 100, "{test:?}: {kept} kept, {discarded} discarded");
    }
}

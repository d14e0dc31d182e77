//! The GPU resources a frame will create, sized from the assets and the configuration and checked
//! against the device's limits before any is made: a buffer or texture past a limit is refused in
//! words that name the limit and the setting to lower, instead of failing inside wgpu.

use pelage_core::shader_interface::{DeformPoint, GroomVertex, MeshVertex, StrandVertex};
use pelage_core::{Config, FurAssets};

use crate::error::RenderError;

/// One resource's size against one limit.
struct Need {
    what: String,
    size: u64,
    limit: u64,
    limit_name: &'static str,
    /// What to do about it, a phrase starting with its verb.
    fix: &'static str,
}

fn mib(bytes: u64) -> String {
    format!("{:.1} MiB", bytes as f64 / (1u64 << 20) as f64)
}

/// The vertex buffers' sizes, bytes: the mesh's vertices, the strand tips and the groom.
fn vertex_buffers(assets: &FurAssets) -> [(&'static str, u64); 3] {
    let vertices = assets.mesh.positions.len() as u64;
    [
        ("the mesh's vertex buffer", vertices * std::mem::size_of::<MeshVertex>() as u64),
        ("the strands' buffer", vertices * std::mem::size_of::<StrandVertex>() as u64),
        ("the groom's vertex buffer", vertices * std::mem::size_of::<GroomVertex>() as u64),
    ]
}

/// Whether the fins' storage bindings (edges, and the mesh, strand and groom buffers read from the
/// vertex stage) fit `limits`: a mesh too big for them draws no fins.
pub fn fins_fit(limits: &wgpu::Limits, assets: &FurAssets) -> bool {
    let edges = assets.fin_edges.len().max(1) as u64 * 16;
    let most = limits.max_storage_buffer_binding_size as u64;
    edges <= most && vertex_buffers(assets).iter().all(|&(_, size)| size <= most)
}

/// Whether the GPU deformation's storage bindings (the vertex buffer written, the rig's points
/// read) fit `limits`: else the mesh is posed on the CPU.
pub fn deformation_fits(limits: &wgpu::Limits, assets: &FurAssets) -> bool {
    let most = limits.max_storage_buffer_binding_size as u64;
    let points = assets.mesh.rig.as_ref().map_or(0, |rig| rig.bind_positions.len() as u64);
    vertex_buffers(assets)[0].1 <= most && points * std::mem::size_of::<DeformPoint>() as u64 <= most
}

/// Every resource `config` asks of `assets` against `limits`; `fins`: the device draws fins at all
/// (storage in the vertex stage).
pub fn check(
    limits: &wgpu::Limits,
    assets: &FurAssets,
    config: &Config,
    fins: bool,
) -> Result<(), RenderError> {
    let edge = limits.max_texture_dimension_2d as u64;
    let buffer = limits.max_buffer_size;
    let storage = limits.max_storage_buffer_binding_size as u64;
    let (w, h) = (config.output.width as u64, config.output.height as u64);
    let mut needs = vec![
        Need {
            what: format!("a {w}×{h} picture"),
            size: w.max(h),
            limit: edge,
            limit_name: "max_texture_dimension_2d",
            fix: "lower output.width/height",
        },
        Need {
            what: format!("the {w}×{h} picture's read-back buffer"),
            size: (w * 4).div_ceil(256) * 256 * h,
            limit: buffer,
            limit_name: "max_buffer_size",
            fix: "lower output.width/height",
        },
        Need {
            what: "the mesh's index buffer".into(),
            size: assets.mesh.indices.len() as u64 * 4,
            limit: buffer,
            limit_name: "max_buffer_size",
            fix: "use a mesh of fewer triangles (torus.major_segments/minor_segments for the torus)",
        },
    ];
    for (what, size) in vertex_buffers(assets) {
        let fix = "use a mesh of fewer vertices (torus.major_segments/minor_segments for the torus)";
        needs.push(Need { what: what.into(), size, limit: buffer, limit_name: "max_buffer_size", fix });
        if config.fins.enabled && fins {
            let what = format!("{what}, read by the fins,");
            let fix = "turn fins off (--fins off) or use a mesh of fewer vertices";
            needs.push(Need {
                what,
                size,
                limit: storage,
                limit_name: "max_storage_buffer_binding_size",
                fix,
            });
        }
    }
    let textures = [
        ("the fur tile", assets.geometry_texture.size, "lower fur.texture.size"),
        (
            "the colour texture",
            assets.color_texture.width.max(assets.color_texture.height),
            "save the colour texture smaller",
        ),
        ("the wetness mask", assets.mask_size, "lower wetness.mask_size"),
        ("the light's opacity map", assets.shadow_resolution, "lower shadows.resolution"),
    ];
    for (what, side, fix) in textures {
        let what = format!("{what} ({side} texels a side)");
        needs.push(Need {
            what,
            size: side as u64,
            limit: edge,
            limit_name: "max_texture_dimension_2d",
            fix,
        });
    }
    needs.push(Need {
        what: format!("the fur texture's {} layers", assets.geometry_texture.layers),
        size: assets.geometry_texture.layers as u64,
        limit: limits.max_texture_array_layers as u64,
        limit_name: "max_texture_array_layers",
        fix: "lower fur.layers (the texture keeps a layer per shell, 64 to 256)",
    });
    match needs.into_iter().find(|n| n.size > n.limit) {
        None => Ok(()),
        Some(n) => {
            let (size, limit) = if n.limit_name.ends_with("size") {
                (mib(n.size), mib(n.limit))
            } else {
                (n.size.to_string(), n.limit.to_string())
            };
            Err(RenderError::Limits(format!(
                "{} needs {size}, more than this adapter's {} ({limit}); {}",
                n.what, n.limit_name, n.fix
            )))
        }
    }
}

/// Refuses a frame whose GPU resources a CPU adapter cannot hold: its memory is this process's, so
/// the buffers and textures are held to what the process may still have (`settings::memory`).
/// A GPU's own memory is not checked here (wgpu reports no budget); what it cannot allocate is an
/// out-of-memory error from the device, caught where the resources are made.
pub fn check_memory(adapter: &wgpu::Adapter, assets: &FurAssets, config: &Config) -> Result<(), RenderError> {
    use pelage_core::settings::memory::{check, Footprint, Headroom};
    if adapter.get_info().device_type != wgpu::DeviceType::Cpu {
        return Ok(());
    }
    let vertices: u64 = vertex_buffers(assets).iter().map(|&(_, size)| size).sum();
    // The indices twice (both orders) and the fins' edges.
    let mesh = vertices + 2 * 4 * assets.mesh.indices.len() as u64 + 16 * assets.fin_edges.len() as u64;
    // `Footprint::of` counts each texture twice, host and device; here only the device's copy.
    let footprint = Footprint { mesh, textures: Footprint::of(config, 0).textures / 2 };
    let fix = "use a mesh of fewer triangles (torus.major_segments/minor_segments for the torus)";
    check(footprint, Headroom::now(), false, "the mesh's GPU buffers", fix).map_err(RenderError::Limits)
}

#[cfg(test)]
mod tests {
    use super::*;
    use pelage_core::input::mesh::{torus, TorusParams};

    fn assets(segments: u32, config: &Config) -> FurAssets {
        let params = TorusParams { major_segments: segments, minor_segments: segments, ..Default::default() };
        FurAssets::prepare(torus(&params).unwrap(), config).unwrap()
    }

    #[test]
    fn resources_past_a_limit_are_refused_in_words() {
        let config = Config::default();
        let limits = wgpu::Limits::default();
        let small = assets(40, &config);
        assert!(check(&limits, &small, &config, true).is_ok());
        // The fins read the mesh as storage, whose binding is smaller than a buffer may be.
        let tight = wgpu::Limits { max_storage_buffer_binding_size: 64 << 10, ..limits.clone() };
        assert!(check(&tight, &small, &config, true).is_ok(), "fins off: no storage binding asked");
        let with_fins = Config {
            fins: pelage_core::drawing::fins::FinConfig { enabled: true, ..Default::default() },
            ..config.clone()
        };
        let said = check(&tight, &small, &with_fins, true).unwrap_err().to_string();
        assert!(
            said.contains("max_storage_buffer_binding_size (0.1 MiB)") && said.contains("--fins off"),
            "{said}"
        );
        assert!(!fins_fit(&tight, &small) && fins_fit(&limits, &small));
        assert!(check(&tight, &small, &with_fins, false).is_ok(), "a device without fins draws none");
        // A picture past the largest texture, and its read-back past the largest buffer.
        let big = Config {
            output: pelage_core::settings::config::OutputConfig { width: 9000, ..config.output.clone() },
            ..config.clone()
        };
        let said = check(&limits, &small, &big, true).unwrap_err().to_string();
        assert!(
            said.contains("max_texture_dimension_2d (8192)") && said.contains("lower output.width/height"),
            "{said}"
        );
        let narrow = wgpu::Limits { max_buffer_size: 1 << 20, ..limits };
        let said = check(&narrow, &small, &config, true).unwrap_err().to_string();
        assert!(
            said.contains("read-back buffer needs 1.9 MiB") && said.contains("max_buffer_size (1.0 MiB)"),
            "{said}"
        );
    }
}

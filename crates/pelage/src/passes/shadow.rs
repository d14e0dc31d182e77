//! The light's passes (beyond the paper): before the main view, the mesh is drawn from the light three
//! times — the skin into its depth map, the fur's outer envelope (the outermost shell) into z0,
//! then `layers` shells into the four-channel optical depth behind z0 (`shadow.wgsl`). All reuse
//! the main vertex stages through the light's uniforms (`FurResources::light_bind_group`).

use super::{Attachments, Features, MeshPass, PipelineDesc};
use crate::resources::FurResources;
use crate::shadow_maps::OPACITY_FORMAT;

/// The light's shaders: the shell and skin passes' own, then the light's fragment stages.
pub const SHADOW_WGSL: &str =
    concat!(include_str!("shells.wgsl"), include_str!("base.wgsl"), include_str!("shadow.wgsl"));

const ADD: wgpu::BlendComponent = wgpu::BlendComponent {
    src_factor: wgpu::BlendFactor::One,
    dst_factor: wgpu::BlendFactor::One,
    operation: wgpu::BlendOperation::Add,
};

/// The light's fur reads no shadow of its own; it reads the groom's maps where there are some.
const LIGHT_VARIANTS: &[Features] = &[Features::NONE, Features::NONE.groomed()];

const fn light_pass(
    label: &'static str,
    entry: (&'static str, &'static str),
    depth_write: bool,
) -> PipelineDesc {
    PipelineDesc {
        label,
        topology: wgpu::PrimitiveTopology::TriangleList,
        wgsl: SHADOW_WGSL,
        entry,
        cull_mode: Some(wgpu::Face::Back),
        depth_write,
        blend: if depth_write { None } else { Some(wgpu::BlendState { color: ADD, alpha: ADD }) },
        reversed: false,
        variants: LIGHT_VARIANTS,
    }
}

pub(crate) struct ShadowPass {
    depth_skin: MeshPass,
    depth_envelope: MeshPass,
    opacity_fur: MeshPass,
}

fn depth_pass<'a>(
    encoder: &'a mut wgpu::CommandEncoder,
    label: &'static str,
    view: &'a wgpu::TextureView,
) -> wgpu::RenderPass<'a> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view,
            depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
            stencil_ops: None,
        }),
        ..Default::default()
    })
}

impl ShadowPass {
    pub fn new(device: &wgpu::Device, resources: &FurResources) -> ShadowPass {
        let depth_only = Attachments::own(None, true);
        let additive = Attachments::own(Some(OPACITY_FORMAT), false);
        let fur = [&resources.bind_group_layout];
        let with_z0 = [&resources.bind_group_layout, &resources.shadow.opacity_layout];
        let pass = |groups: &[&wgpu::BindGroupLayout], attachments, desc: &PipelineDesc| {
            MeshPass::with_groups(device, groups, attachments, desc, None)
        };
        ShadowPass {
            depth_skin: pass(
                &fur,
                depth_only,
                &light_pass("pelage shadow skin depth", ("vs_base", ""), true),
            ),
            depth_envelope: pass(
                &fur,
                depth_only,
                &light_pass("pelage shadow depth", ("vs_shell_light", ""), true),
            ),
            opacity_fur: pass(
                &with_z0,
                additive,
                &light_pass("pelage shadow opacity", ("vs_shell_light", "fs_shell_opacity"), false),
            ),
        }
    }

    /// Records the light's passes; `layers` shells go into the opacity map (the light's fur
    /// uniforms space them so, `FurUniforms::lod_layers`).
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder, resources: &FurResources, layers: u32) {
        let light = (&[&resources.light_bind_group][..], Features::NONE);
        let mut pass = depth_pass(encoder, "pelage shadow skin depth", &resources.shadow.skin_depth_view);
        self.depth_skin.draw_range(&mut pass, resources, light, 0..1);
        drop(pass);
        // The outermost layer alone: the envelope of the fur's tips.
        let mut pass = depth_pass(encoder, "pelage shadow depth", &resources.shadow.depth_view);
        self.depth_envelope.draw_range(&mut pass, resources, light, layers - 1..layers);
        drop(pass);
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("pelage shadow opacity"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &resources.shadow.opacity_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
        let with_z0 = [&resources.light_bind_group, &resources.shadow.opacity_group];
        let groomed = Features { groomed: resources.groom.maps, ..Features::NONE };
        self.opacity_fur.draw_range(&mut pass, resources, (&with_z0, groomed), 0..layers);
    }
}

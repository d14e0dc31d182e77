//! The finished picture re-encoded into a plain `Rgba8Unorm` texture, for devices that cannot view
//! one texture in two formats (WebGL2: no `VIEW_FORMATS`, and no copy between sRGB and plain).

/// A render pass into `view` alone, cleared to black: a full-screen pass or a UI over it.
pub fn cleared_colour_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &str,
    view: &wgpu::TextureView,
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// `picture_copy.wgsl`, which the shader-interface test validates.
pub const PICTURE_COPY_WGSL: &str = include_str!("picture_copy.wgsl");

/// A pipeline and bind group drawing `finished` into `copy`; made with the target (a resize makes
/// a new one).
pub(crate) struct PictureCopy {
    pipeline: wgpu::RenderPipeline,
    bind_group: wgpu::BindGroup,
    view: wgpu::TextureView,
}

impl PictureCopy {
    pub fn new(device: &wgpu::Device, finished: &wgpu::Texture, copy: &wgpu::Texture) -> PictureCopy {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("pelage picture copy"),
            source: wgpu::ShaderSource::Wgsl(PICTURE_COPY_WGSL.into()),
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("pelage picture copy"),
            layout: None,
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_full_screen"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: Default::default(),
            depth_stencil: None,
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_copy"),
                compilation_options: Default::default(),
                targets: &[Some(copy.format().into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("pelage picture copy"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(&finished.create_view(&Default::default())),
            }],
        });
        PictureCopy { pipeline, bind_group, view: copy.create_view(&Default::default()) }
    }

    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder) {
        let mut pass = cleared_colour_pass(encoder, "pelage picture copy", &self.view);
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

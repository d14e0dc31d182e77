//! What the renderer is handed between frames: the wetness mask's changes, the groom, the
//! strands' tips, a pose or a skinned surface.

use pelage_core::fur::wetness::{Rect, WetnessMask};
use pelage_core::FurAssets;

use super::FurRenderer;
use crate::passes::DeformPass;

impl FurRenderer {
    /// Re-uploads the part of the wetness mask that changed since the last upload (if any).
    pub fn upload_wetness(&self, queue: &wgpu::Queue, mask: &mut WetnessMask) {
        let Some(rect) = mask.take_dirty() else {
            return;
        };
        let size = mask.size();
        assert_eq!(
            size,
            self.resources.wetness_mask.width(),
            "the mask has the size the renderer was made with"
        );
        self.write_mask(queue, rect, mask.texels(), (rect.y0 * size + rect.x0, size));
    }

    /// Uploads `texels`, the mask's texels inside `rect` row by row (`WetnessMask::region`): what
    /// a host that copies the changed part elsewhere first (the Bevy plugin's render world) hands in.
    pub fn upload_wetness_region(&self, queue: &wgpu::Queue, rect: Rect, texels: &[[f32; 4]]) {
        let width = rect.x1 - rect.x0;
        assert_eq!(
            texels.len(),
            (width * (rect.y1 - rect.y0)) as usize,
            "one texel per texel of the rectangle"
        );
        self.write_mask(queue, rect, texels, (0, width));
    }

    /// Writes `rect` of the mask from `texels`, whose texel `first` is the rectangle's corner and
    /// whose rows are `stride` texels apart.
    fn write_mask(&self, queue: &wgpu::Queue, rect: Rect, texels: &[[f32; 4]], (first, stride): (u32, u32)) {
        let texel = std::mem::size_of::<[f32; 4]>() as u32;
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &self.resources.wetness_mask,
                mip_level: 0,
                origin: wgpu::Origin3d { x: rect.x0, y: rect.y0, z: 0 },
                aspect: wgpu::TextureAspect::All,
            },
            bytemuck::cast_slice(texels),
            wgpu::TexelCopyBufferLayout {
                offset: (first * texel) as u64,
                bytes_per_row: Some(stride * texel),
                rows_per_image: None,
            },
            wgpu::Extent3d { width: rect.x1 - rect.x0, height: rect.y1 - rect.y0, depth_or_array_layers: 1 },
        );
    }

    /// Uploads what a brush changed of the assets' groom (the colour texture: `upload_color_texture`).
    pub fn upload_groom(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        assets: &FurAssets,
        changed: pelage_core::fur::groom::Changed,
    ) {
        self.resources.write_groom(device, queue, assets, changed);
    }

    /// Uploads the coat's colour texture again (a brush painted it).
    pub fn upload_color_texture(&self, queue: &wgpu::Queue, color: &pelage_core::ColorTexture) {
        self.resources.write_color(queue, color);
    }

    /// Uploads this frame's per-vertex tip offsets p − p0 (mesh units) in one buffer write.
    pub fn set_strands(&self, queue: &wgpu::Queue, tips: &[[f32; 3]]) {
        assert_eq!(tips.len(), self.resources.vertex_count, "one tip offset per mesh vertex");
        queue.write_buffer(&self.resources.strand_buffer, 0, bytemuck::cast_slice(tips));
    }

    /// Deforms the mesh on the GPU from now on (a compute pass before the base pass): `set_pose`
    /// then replaces `set_surface`. The caller checks `DeformPass::supported` first.
    pub fn enable_gpu_deformation(
        &mut self,
        device: &wgpu::Device,
        deformer: &pelage_core::input::animation::Deformer,
    ) {
        self.deform = Some(DeformPass::new(device, deformer, &self.resources.vertex_buffer));
    }

    /// Whether the mesh is skinned and morphed on the GPU (`enable_gpu_deformation`).
    pub fn deforms_on_gpu(&self) -> bool {
        self.deform.is_some()
    }

    /// Records the deformation pass alone (the benchmark times it); false without one.
    pub fn encode_deformation(&self, encoder: &mut wgpu::CommandEncoder) -> bool {
        self.deform.as_ref().inspect(|d| d.encode(encoder)).is_some()
    }

    /// This frame's pose for the GPU deformation (`enable_gpu_deformation` first; ignored without).
    pub fn set_pose(
        &mut self,
        queue: &wgpu::Queue,
        rig: &pelage_core::input::animation::Rig,
        pose: &pelage_core::input::animation::Pose,
    ) {
        if let Some(deform) = &self.deform {
            deform.set_pose(queue, rig, pose);
            self.posed = true;
        }
    }

    /// The mesh vertex buffer as the passes read it (tests hold the GPU deformation to the CPU's).
    pub fn read_vertices(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<Vec<f32>, crate::RenderError> {
        crate::readback::read_buffer(device, queue, &self.resources.vertex_buffer)
    }

    /// Uploads this frame's deformed surface (a skinned or morphing mesh's pose,
    /// `FurSimulation::surface`); without one the rest pose stays.
    pub fn set_surface(&self, queue: &wgpu::Queue, surface: &pelage_core::input::animation::Surface) {
        self.resources.write_surface(queue, surface);
    }

    /// The strand segments `encode` draws when `output.show_strands` is on
    /// (`FurSimulation::strand_lines`).
    pub fn set_strand_lines(&mut self, queue: &wgpu::Queue, points: &[[f32; 3]]) {
        self.strand_lines.set_lines(queue, points);
    }
}

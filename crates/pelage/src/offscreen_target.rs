//! The offscreen target: colour (multisampled or not), resolve, depth, the picture a UI samples,
//! and the read-back buffer.

use pelage_core::Config;

use crate::error::RenderError;
use crate::formats::{DEPTH_FORMAT, OUTPUT_FORMAT};
use crate::passes::{PictureCopy, TargetDesc};
use crate::readback::Readback;
use crate::renderer::{FrameTarget, FurRenderer};

/// How `OffscreenTarget::picture` views the finished picture.
pub const PICTURE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Colour (multisampled or not), resolve, depth and a read-back buffer of one size.
pub struct OffscreenTarget {
    /// Pixels across.
    pub width: u32,
    /// Pixels down.
    pub height: u32,
    /// Samples per pixel (4 with MSAA).
    pub sample_count: u32,
    /// The colour format the fur is blended in: `OUTPUT_FORMAT`, or `FLOAT_FORMAT`.
    pub format: wgpu::TextureFormat,
    color: wgpu::Texture,
    resolve: Option<wgpu::Texture>,
    readback: Readback,
    /// Colour, resolve and depth views, made once.
    views: (wgpu::TextureView, Option<wgpu::TextureView>, wgpu::TextureView),
    /// The finished picture viewed as plain `Rgba8Unorm`: its bytes as they are (sRGB-encoded).
    picture: wgpu::TextureView,
    /// Where the device cannot view a texture in another format (WebGL2), or the fur is blended
    /// in floats: each frame's picture re-encoded into a plain `Rgba8Unorm` texture (the second),
    /// which `picture` views and a read-back copies.
    picture_copy: Option<(PictureCopy, wgpu::Texture)>,
}

/// The float colour format (`output.float_blending`): thin layers blend exactly, and the picture
/// is encoded to 8-bit sRGB once at the end.
pub const FLOAT_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

fn texture(
    device: &wgpu::Device,
    [width, height, samples]: [u32; 3],
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
    reinterpret: bool,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some("pelage offscreen"),
        size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: samples,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        // The single-sampled colour can also be viewed without sRGB decoding (see `picture`).
        view_formats: if reinterpret && samples == 1 && format == OUTPUT_FORMAT {
            &[PICTURE_FORMAT]
        } else {
            &[]
        },
    })
}

/// Whether `adapter` can view a texture in a format other than its own (WebGL2 cannot).
pub fn supports_view_formats(adapter: &wgpu::Adapter) -> bool {
    adapter.get_downlevel_capabilities().flags.contains(wgpu::DownlevelFlags::VIEW_FORMATS)
}

impl OffscreenTarget {
    /// Textures for a `width` × `height` picture with `sample_count` samples per pixel.
    pub fn new(device: &wgpu::Device, width: u32, height: u32, sample_count: u32) -> OffscreenTarget {
        OffscreenTarget::with_views(device, width, height, sample_count, true)
    }

    /// As `new`; without `reinterpret` (a device without `VIEW_FORMATS`), `picture` is a copy.
    pub fn with_views(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        sample_count: u32,
        reinterpret: bool,
    ) -> OffscreenTarget {
        OffscreenTarget::with_format(device, [width, height, sample_count], OUTPUT_FORMAT, reinterpret)
    }

    /// As `with_views`, blending in `format` (`OUTPUT_FORMAT` or `FLOAT_FORMAT`; the picture and
    /// the read-back are 8-bit sRGB either way).
    pub fn with_format(
        device: &wgpu::Device,
        [width, height, sample_count]: [u32; 3],
        format: wgpu::TextureFormat,
        reinterpret: bool,
    ) -> OffscreenTarget {
        use wgpu::TextureUsages as U;
        // The single-sampled picture can also be sampled: a viewer shows it in its window.
        let shown = U::RENDER_ATTACHMENT | U::COPY_SRC | U::TEXTURE_BINDING;
        let color_usage = if sample_count > 1 { U::RENDER_ATTACHMENT | U::COPY_SRC } else { shown };
        let make =
            |samples, format, usage| texture(device, [width, height, samples], format, usage, reinterpret);
        let color = make(sample_count, format, color_usage);
        let resolve = (sample_count > 1).then(|| make(1, format, shown));
        let depth = make(sample_count, DEPTH_FORMAT, U::RENDER_ATTACHMENT);
        let readback = Readback::new(device, width, height);
        let view = |t: &wgpu::Texture| t.create_view(&Default::default());
        let views = (view(&color), resolve.as_ref().map(view), view(&depth));
        let finished = resolve.as_ref().unwrap_or(&color);
        let (picture, picture_copy) = if reinterpret && format == OUTPUT_FORMAT {
            let desc = wgpu::TextureViewDescriptor { format: Some(PICTURE_FORMAT), ..Default::default() };
            (finished.create_view(&desc), None)
        } else {
            let copy = make(1, PICTURE_FORMAT, U::RENDER_ATTACHMENT | U::TEXTURE_BINDING | U::COPY_SRC);
            (view(&copy), Some((PictureCopy::new(device, finished, &copy), copy)))
        };
        OffscreenTarget {
            width,
            height,
            sample_count,
            format,
            color,
            resolve,
            readback,
            views,
            picture,
            picture_copy,
        }
    }

    /// The finished (resolved) picture for sampling, as `PICTURE_FORMAT`: texels read back
    /// sRGB-encoded, as a UI that blends in gamma space (egui) wants them.
    pub fn picture(&self) -> &wgpu::TextureView {
        &self.picture
    }

    /// What the renderer's pipelines need to know of it.
    pub fn target_desc(&self) -> TargetDesc {
        TargetDesc::new(self.format, self.sample_count)
    }

    /// Records a frame of `renderer` into this target.
    pub fn draw(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        renderer: &FurRenderer,
        config: &Config,
        timestamps: Option<wgpu::RenderPassTimestampWrites>,
    ) {
        let frame =
            FrameTarget { color: &self.views.0, resolve: self.views.1.as_ref(), depth: &self.views.2 };
        renderer.encode(encoder, &frame, config, timestamps);
        if let Some((copy, _)) = &self.picture_copy {
            copy.encode(encoder);
        }
    }

    /// Copies the (resolved) colour into the read-back buffer: the 8-bit picture itself, or its
    /// re-encoded copy where the fur blends in floats.
    pub fn copy_out(&self, encoder: &mut wgpu::CommandEncoder) {
        let encoded = self.picture_copy.as_ref().filter(|_| self.format != OUTPUT_FORMAT).map(|(_, t)| t);
        self.readback.copy_from(encoder, encoded.or(self.resolve.as_ref()).unwrap_or(&self.color));
    }

    /// Maps the read-back buffer and returns tightly packed RGBA8 (sRGB), top row first.
    pub fn read_rgba(&self, device: &wgpu::Device) -> Result<Vec<u8>, RenderError> {
        self.readback.read(device)
    }
}

//! `pelage render --reference`: the continuum limit of the fur a command line describes, to judge
//! a real-time picture against (`pelage compare`). Shells are doubled from 256 until two
//! successive references differ by less than `CONVERGED_FLIP` (or a count is fixed), each drawn
//! supersampled and averaged down (`pelage_core::drawing::reference`).

use pelage::core::drawing::reference::{downsample, reference_config, CONVERGED_FLIP, REFERENCE_LAYERS};
use pelage::core::fur::dynamics::FurSimulation;
use pelage::{Config, FurAssets, GpuContext, Mesh, RenderedImage};

/// How the reference is sampled: a fixed shell count (else doubled until converged) and the
/// supersampling.
pub struct ReferenceArgs {
    pub layers: Option<u32>,
    pub supersample: u32,
}

/// The reference picture, the shells it took and how much the last doubling changed it.
pub struct Reference {
    pub image: RenderedImage,
    pub layers: u32,
    /// FLIP against the reference with half the shells (None with a fixed count).
    pub change: Option<f64>,
    /// The last simulation (its wetness mask is the one drawn).
    pub simulation: FurSimulation,
}

/// One reference at `layers` shells, brought down to the picture's size.
fn render_at(
    ctx: &GpuContext,
    (mesh, config): (&Mesh, &Config),
    layers: u32,
    supersample: u32,
    simulate: &dyn Fn(&FurAssets, &Config) -> Result<FurSimulation, String>,
    time: f32,
) -> Result<(RenderedImage, FurSimulation), String> {
    let fine = reference_config(config, layers, supersample)?;
    let assets = crate::scene::prepare_assets(mesh.clone(), &fine)?;
    let mut simulation = simulate(&assets, &fine)?;
    let mut image =
        pelage::render_still_at(ctx, &assets, &fine, &mut simulation, time, pelage::StillFrames::One)?;
    image.rgba = downsample(image.width, image.height, &image.rgba, supersample);
    (image.width, image.height) = (image.width / supersample, image.height / supersample);
    Ok((image, simulation))
}

/// The reference of `config` on `mesh` at scenario time `time`; `simulate` makes the simulation
/// each draw starts from (the same water for every shell count).
pub fn render_reference(
    ctx: &GpuContext,
    (mesh, config): (&Mesh, &Config),
    args: &ReferenceArgs,
    simulate: &dyn Fn(&FurAssets, &Config) -> Result<FurSimulation, String>,
    time: f32,
) -> Result<Reference, String> {
    let counts: Vec<u32> = match args.layers {
        Some(layers) => vec![layers],
        None => REFERENCE_LAYERS.to_vec(),
    };
    let mut previous: Option<RenderedImage> = None;
    let mut progress = crate::progress::Progress::labelled("reference ", "references", counts.len());
    for (i, &layers) in counts.iter().enumerate() {
        let (image, simulation) = render_at(ctx, (mesh, config), layers, args.supersample, simulate, time)?;
        progress.update(i + 1);
        let change = match &previous {
            Some(coarse) => Some(flip(&image, coarse)?),
            None => None,
        };
        let done =
            args.layers.is_some() || change.is_some_and(|c| c < CONVERGED_FLIP) || i + 1 == counts.len();
        if done {
            return Ok(Reference { image, layers, change, simulation });
        }
        previous = Some(image);
    }
    unreachable!("the last count always returns")
}

/// FLIP of one rendered picture against another.
pub fn flip(test: &RenderedImage, reference: &RenderedImage) -> Result<f64, String> {
    let test = pelage_compare::Picture::new(test.width, test.height, &test.rgba)?;
    pelage_compare::flip(
        test,
        pelage_compare::Picture::new(reference.width, reference.height, &reference.rgba)?,
    )
}

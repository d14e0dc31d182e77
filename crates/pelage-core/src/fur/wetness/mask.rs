//! The wetness mask (docs/METHOD.md, "Wetness mask and droplets"): per texel the clump it belongs to, centre c
//! (UV), radius r (UV units) and wetness ρ. Droplets are blended in by Algorithm 1; wet texels dry
//! by evaporation. Texels outside every UV chart never get wet.

use glam::Vec2;

/// One droplet in UV space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Droplet {
    /// Its centre, UV.
    pub center: Vec2,
    /// Its radius, UV.
    pub radius: f32,
    /// ρ_drop; negative dries.
    pub wetness: f32,
}

/// A texel rectangle [x0, x1) × [y0, y1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    /// The first column.
    pub x0: u32,
    /// The first row.
    pub y0: u32,
    /// One past the last column.
    pub x1: u32,
    /// One past the last row.
    pub y1: u32,
}

impl Rect {
    /// All of a mask `size` texels on a side.
    pub fn covering(size: u32) -> Rect {
        Rect { x0: 0, y0: 0, x1: size, y1: size }
    }

    fn union(self, other: Rect) -> Rect {
        Rect {
            x0: self.x0.min(other.x0),
            y0: self.y0.min(other.y0),
            x1: self.x1.max(other.x1),
            y1: self.y1.max(other.y1),
        }
    }
}

/// The wetness mask (§4): per texel the clump centre's UV, and ρ, the texel's wetness.
#[derive(Debug, Clone)]
pub struct WetnessMask {
    size: u32,
    /// RGBA = (c_u, c_v, r, ρ) per texel, row 0 at v = 0.
    texels: Vec<[f32; 4]>,
    /// Texels that lie on some UV chart.
    charts: Vec<bool>,
    /// Changed since the last `take_dirty`.
    dirty: Option<Rect>,
    /// Bounds of the texels that may be wet (evaporation visits only these).
    wet: Option<Rect>,
    /// A stamp unique to this mask's current texels (see `revision`).
    revision: u64,
    /// Surface length per UV unit along U and V, normalized to a geometric mean of 1: radii are
    /// measured as ‖(p − c)·metric‖, so clumps are round on the surface, not in UV (docs/METHOD.md
    /// "Clumping"). (1, 1) measures plain UV distance.
    metric: Vec2,
}

/// Masks are equal when their contents are; the revision only tells states of one mask apart.
impl PartialEq for WetnessMask {
    fn eq(&self, other: &Self) -> bool {
        (self.size, &self.texels, &self.charts, self.dirty, self.wet, self.metric)
            == (other.size, &other.texels, &other.charts, other.dirty, other.wet, other.metric)
    }
}

/// Hands out revisions, process-wide: no two states of any masks share one.
static REVISIONS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

fn next_revision() -> u64 {
    REVISIONS.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

impl WetnessMask {
    /// A dry mask; `charts` (size × size, from `rasterize_charts`) marks where wetness may go.
    pub fn new(size: u32, charts: Vec<bool>) -> WetnessMask {
        assert_eq!(charts.len(), (size * size) as usize, "one chart flag per texel");
        let texels = vec![[0.0; 4]; (size * size) as usize];
        let revision = next_revision();
        WetnessMask { size, texels, charts, dirty: None, wet: None, revision, metric: Vec2::ONE }
    }

    /// The same mask measuring radii with `metric` (see the field; both components positive).
    pub fn with_metric(mut self, metric: Vec2) -> WetnessMask {
        if metric.x > 0.0 && metric.y > 0.0 && metric.is_finite() {
            self.metric = metric;
        }
        self
    }

    /// The metric clump radii are measured in (`FurAssets::clump_metric`).
    pub fn metric(&self) -> Vec2 {
        self.metric
    }

    /// The surface distance between two UV points, in the mask's radius units.
    pub fn distance(&self, a: Vec2, b: Vec2) -> f32 {
        ((a - b) * self.metric).length()
    }

    /// The texel rectangle that holds every point within `radius` of `center`; None if empty.
    fn footprint(&self, center: Vec2, radius: f32) -> Option<Rect> {
        let n = self.size as f32;
        let reach = Vec2::splat(radius) / self.metric;
        let lo = ((center - reach) * n).floor().max(Vec2::ZERO);
        let hi = ((center + reach) * n).ceil().min(Vec2::splat(n));
        (lo.x < hi.x && lo.y < hi.y).then(|| Rect {
            x0: lo.x as u32,
            y0: lo.y as u32,
            x1: hi.x as u32,
            y1: hi.y as u32,
        })
    }

    /// The UV of texel (x, y)'s centre.
    pub fn texel_center(&self, x: u32, y: u32) -> Vec2 {
        (Vec2::new(x as f32, y as f32) + 0.5) / self.size as f32
    }

    /// Texels along a side.
    pub fn size(&self) -> u32 {
        self.size
    }

    /// Every texel, row by row: clump centre u, v, unused, ρ.
    pub fn texels(&self) -> &[[f32; 4]] {
        &self.texels
    }

    /// Per texel, whether it lies inside a UV chart.
    pub fn charts(&self) -> &[bool] {
        &self.charts
    }

    /// The texel at column `x`, row `y`.
    pub fn texel(&self, x: u32, y: u32) -> [f32; 4] {
        self.texels[(y * self.size + x) as usize]
    }

    /// The texel holding uv (clamped to the border, as the shaders read it).
    pub fn at(&self, uv: Vec2) -> [f32; 4] {
        let max = self.size as f32 - 1.0;
        let (x, y) = (
            (uv.x * self.size as f32).floor().clamp(0.0, max),
            (uv.y * self.size as f32).floor().clamp(0.0, max),
        );
        self.texel(x as u32, y as u32)
    }

    fn mark(&mut self, rect: Rect) {
        self.dirty = Some(self.dirty.map_or(rect, |d| d.union(rect)));
        self.revision = next_revision();
    }

    /// Changes whenever any texel may have: a second consumer of the texels (a viewer's
    /// picture of the mask) redraws only when this differs from what it last drew. Unique across
    /// masks, so a replaced mask never looks unchanged.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// The rectangle changed since the last call (what the GPU copy must re-upload), and forgets it.
    pub fn take_dirty(&mut self) -> Option<Rect> {
        self.dirty.take()
    }

    /// The whole mask as a rectangle.
    pub fn whole(&self) -> Rect {
        Rect::covering(self.size)
    }

    /// The texels of `rect`, row by row (what a renderer that cannot read the mask in place
    /// uploads of a change).
    pub fn region(&self, rect: Rect) -> Vec<[f32; 4]> {
        let size = self.size as usize;
        (rect.y0 as usize..rect.y1 as usize)
            .flat_map(|y| &self.texels[y * size + rect.x0 as usize..y * size + rect.x1 as usize])
            .copied()
            .collect()
    }

    /// Algorithm 1, as docs/METHOD.md reads it: every chart texel within r_drop of c_drop either starts a clump
    /// (dry texel) or merges into its clump with weight a = ρ_drop/ρ_total. **\[choice\]** A negative
    /// droplet only lowers ρ: extrapolating centre and radius with a negative weight has no meaning.
    pub fn blend_droplet(&mut self, drop: Droplet) {
        if !(drop.radius > 0.0)
            || !drop.center.is_finite()
            || !drop.wetness.is_finite()
            || drop.wetness == 0.0
        {
            return;
        }
        let Some(rect) = self.footprint(drop.center, drop.radius) else {
            return;
        };
        let rho_drop = drop.wetness.min(1.0);
        for y in rect.y0..rect.y1 {
            for x in rect.x0..rect.x1 {
                let i = (y * self.size + x) as usize;
                let p = self.texel_center(x, y);
                if !self.charts[i] || self.distance(p, drop.center) > drop.radius {
                    continue;
                }
                let [cu, cv, r, rho] = self.texels[i];
                self.texels[i] = if rho != 0.0 {
                    let total = (rho + rho_drop).clamp(0.0, 1.0);
                    if total == 0.0 {
                        [0.0; 4]
                    } else if rho_drop > 0.0 {
                        let a = rho_drop / total;
                        let c = Vec2::new(cu, cv) * (1.0 - a) + drop.center * a;
                        [c.x, c.y, r * (1.0 - a) + drop.radius * a, total]
                    } else {
                        [cu, cv, r, total]
                    }
                } else if rho_drop > 0.0 {
                    [drop.center.x, drop.center.y, drop.radius, rho_drop]
                } else {
                    continue;
                };
            }
        }
        self.mark(rect);
        if rho_drop > 0.0 {
            self.wet = Some(self.wet.map_or(rect, |w| w.union(rect)));
        }
    }

    /// Evaporation: ρ falls by `rate · dt`; a texel that reaches 0 is dry again (all channels 0).
    pub fn evaporate(&mut self, rate: f32, dt: f32) {
        let Some(wet) = self.wet else { return };
        let loss = rate * dt;
        if !(loss > 0.0) {
            return;
        }
        let mut still_wet = false;
        for y in wet.y0..wet.y1 {
            for x in wet.x0..wet.x1 {
                let texel = &mut self.texels[(y * self.size + x) as usize];
                if texel[3] > 0.0 {
                    texel[3] -= loss;
                    if texel[3] <= 0.0 {
                        *texel = [0.0; 4];
                    } else {
                        still_wet = true;
                    }
                }
            }
        }
        self.mark(wet);
        if !still_wet {
            self.wet = None;
        }
    }

    /// Rewrites every chart texel with `texel(x, y)` (texels off the charts stay dry); a texel whose
    /// ρ is not positive becomes dry.
    pub(super) fn assign(&mut self, mut texel: impl FnMut(u32, u32) -> [f32; 4]) {
        let mut any = false;
        for y in 0..self.size {
            for x in 0..self.size {
                let i = (y * self.size + x) as usize;
                let t = if self.charts[i] { texel(x, y) } else { [0.0; 4] };
                self.texels[i] = if t[3] > 0.0 { t } else { [0.0; 4] };
                any |= t[3] > 0.0;
            }
        }
        let all = self.whole();
        self.mark(all);
        self.wet = any.then_some(all);
    }

    /// Dries every texel at once.
    pub fn dry_all(&mut self) {
        self.texels.iter_mut().for_each(|t| *t = [0.0; 4]);
        self.mark(self.whole());
        self.wet = None;
    }

    /// Whether any texel is wet (so evaporation still changes the picture).
    pub fn is_wet(&self) -> bool {
        self.wet.is_some()
    }

    /// Fraction of chart texels that are wet.
    pub fn wet_fraction(&self) -> f32 {
        let charts = self.charts.iter().filter(|&&c| c).count().max(1);
        self.texels.iter().filter(|t| t[3] > 0.0).count() as f32 / charts as f32
    }

    /// Replaces the texels (an imported mask); chart texels only.
    pub fn load_texels(&mut self, texels: Vec<[f32; 4]>) -> Result<(), String> {
        if texels.len() != self.texels.len() {
            return Err(format!("the mask has {} texels, expected {}", texels.len(), self.texels.len()));
        }
        self.texels = texels
            .into_iter()
            .zip(&self.charts)
            .map(|(t, &c)| if c && t[3] > 0.0 { t } else { [0.0; 4] })
            .collect();
        let all = self.whole();
        self.mark(all);
        self.wet = Some(all);
        Ok(())
    }

    /// Takes `other`'s water, whatever its size: each texel what `other` holds at its centre.
    /// Clump centres and radii are UV positions and lengths, so they hold at any resolution (a
    /// rebuild whose shorter fur raised the mask's size keeps the water).
    pub fn take_water(&mut self, other: &WetnessMask) {
        let size = self.size;
        let texels = (0..size * size).map(|i| other.at(self.texel_center(i % size, i / size))).collect();
        let _ = self.load_texels(texels);
    }
}

/// Rasterizes the UV triangles into a size × size chart mask (texel centres inside a triangle),
/// grown by one texel so fragments at a chart's edge still find their own texel wettable.
pub fn rasterize_charts(uvs: &[Vec2], indices: &[u32], size: u32) -> Vec<bool> {
    let mut inside = vec![false; (size * size) as usize];
    for tri in indices.chunks_exact(3) {
        let corners = [tri[0], tri[1], tri[2]].map(|i| uvs[i as usize]);
        crate::input::raster::for_each_texel(corners, size, |x, y| inside[(y * size + x) as usize] = true);
    }
    let mut grown = inside.clone();
    for y in 0..size as i32 {
        for x in 0..size as i32 {
            if inside[(y * size as i32 + x) as usize] {
                continue;
            }
            let near = (-1..=1).any(|dy| {
                (-1..=1).any(|dx| {
                    let (nx, ny) = (x + dx, y + dy);
                    nx >= 0
                        && ny >= 0
                        && nx < size as i32
                        && ny < size as i32
                        && inside[(ny * size as i32 + nx) as usize]
                })
            });
            grown[(y * size as i32 + x) as usize] = near;
        }
    }
    grown
}

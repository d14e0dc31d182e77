//! The flags every command that renders shares: the mesh, a preset, and the main fur, shading and
//! camera parameters. Flags override the preset, which overrides the defaults.

use std::path::{Path, PathBuf};

use clap::Args;
use pelage::core::config::ConfigError;
use pelage::core::mesh::torus;
use pelage::core::shells::{ControlPoint, CurlUnits};
use pelage::core::wetness::{ClumpTest, Contraction};
use pelage::{Config, Mesh};

/// Flags override the preset, which overrides the defaults.
#[derive(Args)]
pub struct SceneArgs {
    /// Mesh to render: .obj, .obj.gz, .ply, .gltf or .glb (one without UVs is unwrapped). Default: the preset's `mesh`, else the procedural torus (9,360 triangles).
    pub mesh: Option<PathBuf>,
    /// TOML preset (see presets/); keys it leaves out keep their defaults.
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    /// Set any tunable by its preset key, after the preset and before the other flags (repeat it):
    /// --set fur.layers=32 --set shading.light_direction=[1,1,0]. `--print-config` lists the keys.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Image width in pixels [default: 800].
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height in pixels [default: 600].
    #[arg(long)]
    pub height: Option<u32>,
    /// Number of shells N, 1 to 256 [default: 16].
    #[arg(long)]
    pub layers: Option<u32>,
    /// Fur length L0 as a fraction of the mesh's bounding radius [default: 0.12].
    #[arg(long)]
    pub length: Option<f32>,
    /// Repeats of the fur tile over the UV square [default: 5].
    #[arg(long)]
    pub tiling: Option<f32>,
    /// Strands per fur tile [default: 3000].
    #[arg(long)]
    pub density: Option<u32>,
    /// Strand radius at the root, in texels of the 256-texel tile [default: 1.6].
    #[arg(long)]
    pub root_radius: Option<f32>,
    /// Tip thinning, 0 (cylinders) to 1 (pointed) [default: 0.8].
    #[arg(long)]
    pub taper: Option<f32>,
    /// Shortest strand as a fraction of the fur length, 0 to 1 [default: 0.6].
    #[arg(long)]
    pub length_min: Option<f32>,
    /// Seed of the fur texture and procedural colours [default: 1].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Curl radius Kα in units of R, the mesh's bounding radius (Figure 7: 0.05 wavy, 0.039 large
    /// curls, 0.009 small curls) [default: 0].
    #[arg(long)]
    pub curl_radius: Option<f32>,
    /// What --curl-radius is measured in: bounding-radius (SPEC) or fur-length (the first reading,
    /// under which the Figure 7 styles look alike) [default: bounding-radius].
    #[arg(long, value_parser = parse_curl_units)]
    pub curl_units: Option<CurlUnits>,
    /// Curl frequency ω in radians over the strand (Figure 7: 1.0 wavy, 7.2 small curls) [default: 0].
    #[arg(long)]
    pub curl_frequency: Option<f32>,
    /// Strand Bézier control point: midpoint (even layers), literal (the paper's p0) or straight
    /// (layers shift linearly, as Lengyel 2001: the paper's Figure 6 b) [default: midpoint].
    #[arg(long, value_parser = parse_control_point)]
    pub control_point: Option<ControlPoint>,
    /// Fur colour texture, PNG or JPEG [default: the OBJ material's map_Kd, else a procedural two-tone coat].
    #[arg(long, value_name = "FILE")]
    pub color_texture: Option<PathBuf>,
    /// Direction towards the light, world space, as X,Y,Z [default: 0.4,0.8,0.45].
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub light: Option<[f32; 3]>,
    /// Specular strength K_s [default: 0.25].
    #[arg(long)]
    pub specular: Option<f32>,
    /// Specular (Phong) exponent p [default: 30].
    #[arg(long)]
    pub shininess: Option<f32>,
    /// Shadow constant K_shadow ≥ 1; inner layers are darkened by γ = (K_shadow − 1 + h)/K_shadow [default: 2].
    #[arg(long)]
    pub shadow: Option<f32>,
    /// Camera yaw about the vertical axis, degrees [default: 20].
    #[arg(long, allow_hyphen_values = true)]
    pub yaw: Option<f32>,
    /// Camera pitch above the horizon, degrees [default: 35].
    #[arg(long, allow_hyphen_values = true)]
    pub pitch: Option<f32>,
    /// Camera distance from the mesh centre, mesh units [default: frame the furry mesh].
    #[arg(long)]
    pub distance: Option<f32>,
    /// Vertical field of view, degrees [default: 35].
    #[arg(long)]
    pub fov: Option<f32>,
    /// Mipmap the fur texture: no shimmer in motion, softer silhouettes.
    #[arg(long)]
    pub mipmaps: bool,
    /// Gravity, world space, in fur lengths/s², as X,Y,Z [default: 0,-9.81,0].
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub gravity: Option<[f32; 3]>,
    /// Steady wind force per strand, world space, as X,Y,Z (direction × strength) [default: none].
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub wind: Option<[f32; 3]>,
    /// Gust amplitude relative to the wind, 0 (steady) to 1 or more [default: 0.5].
    #[arg(long)]
    pub gusts: Option<f32>,
    /// Strand spring constant k: higher is stiffer fur [default: 60].
    #[arg(long)]
    pub stiffness: Option<f32>,
    /// Strand damping c: higher settles faster [default: 6].
    #[arg(long)]
    pub damping: Option<f32>,
    /// Fur at rest: no gravity, wind or inertia (β = h·L0·n).
    #[arg(long)]
    pub no_dynamics: bool,
    /// Wetness ρ everywhere, 0 (dry) to 1 (soaked); wet fur loses its curl [default: 0].
    #[arg(long)]
    pub wetness: Option<f32>,
    /// Rain for this many seconds before the start (rate and drop sizes from [wetness.rain]).
    #[arg(long, value_name = "SECONDS")]
    pub rain_seconds: Option<f32>,
    /// Soak the whole surface to exactly this wetness ρ (0 to 1) before the start, in clumps.
    #[arg(long, value_name = "RHO")]
    pub soak: Option<f32>,
    /// Greyscale image (PNG/JPEG) painted into the wetness mask over the UV square: white = wet.
    #[arg(long, value_name = "FILE")]
    pub wetness_image: Option<PathBuf>,
    /// Text written in water across the middle of the UV square (Figure 12 c: --wetness-text CGI10);
    /// a built-in font: A–Z, 0–9, space and . , - ! ?
    #[arg(long, value_name = "TEXT")]
    pub wetness_text: Option<String>,
    /// Clump shape w: 0 = strands lean straight to the clump centre, 1 = they bend in [default: 1].
    #[arg(long)]
    pub clump_shape: Option<f32>,
    /// Scales the clump offset d [default: 1].
    #[arg(long)]
    pub clump_strength: Option<f32>,
    /// Drying: wetness ρ lost per second [default: 0.05].
    #[arg(long)]
    pub evaporation: Option<f32>,
    /// Algorithm 2's step-1 test: displaced (the lookup must stay in its clump: bundles with gaps,
    /// SPEC) or undisplaced (the first reading: soaked fur shows no clumps) [default: displaced].
    #[arg(long, value_parser = parse_clump_test)]
    pub clump_test: Option<ClumpTest>,
    /// How the clump offset contracts a clump: linear (the exact inverse of a linear contraction:
    /// bundles converge to points) or paper (Eq. 5 as printed: soaked tips half as wide) [default: linear].
    #[arg(long, value_parser = parse_contraction)]
    pub clump_contraction: Option<Contraction>,
    /// Clumps round in UV instead of on the surface (ellipses where the UV map is stretched).
    #[arg(long)]
    pub no_round_clumps: bool,
    /// Wet fur in the paper's plain colour, not darker and glossier.
    #[arg(long)]
    pub no_wet_look: bool,
    /// Draw the virtual mass-spring strands (one per triangle, root → tip) as white lines (Figure 4).
    #[arg(long)]
    pub show_strands: bool,
    /// Samples per pixel, 1 or 4; 4 falls back to 1 where unsupported [default: 4].
    #[arg(long)]
    pub msaa: Option<u32>,
    /// The glTF clip to play (`pelage info MESH` lists them; an unknown name lists them too);
    /// none = the rest pose [default: render and view none, animate the file's first].
    #[arg(long, value_name = "NAME")]
    pub clip: Option<String>,
    /// Clip playback speed: 1 as authored, 0.5 half speed, negative backwards [default: 1].
    #[arg(long, allow_hyphen_values = true)]
    pub speed: Option<f32>,
}

fn parse_vec3(text: &str) -> Result<[f32; 3], String> {
    let parts: Vec<f32> = text
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("`{text}` is not X,Y,Z"))?;
    parts.try_into().map_err(|_| format!("`{text}` needs exactly three numbers X,Y,Z"))
}

/// One of the named values, or an error that lists them ("`x` is not midpoint, literal or straight").
fn choice<T: Copy>(text: &str, options: &[(&str, T)]) -> Result<T, String> {
    options.iter().find(|(name, _)| *name == text).map(|(_, v)| *v).ok_or_else(|| {
        let names: Vec<&str> = options.iter().map(|(n, _)| *n).collect();
        let list = match names.as_slice() {
            [init @ .., last] if !init.is_empty() => format!("{} or {last}", init.join(", ")),
            _ => names.concat(),
        };
        format!("`{text}` is not {list}")
    })
}

fn parse_control_point(text: &str) -> Result<ControlPoint, String> {
    choice(
        text,
        &[
            ("midpoint", ControlPoint::Midpoint),
            ("literal", ControlPoint::Literal),
            ("straight", ControlPoint::Straight),
        ],
    )
}

fn parse_curl_units(text: &str) -> Result<CurlUnits, String> {
    choice(text, &[("bounding-radius", CurlUnits::BoundingRadius), ("fur-length", CurlUnits::FurLength)])
}

fn parse_contraction(text: &str) -> Result<Contraction, String> {
    choice(text, &[("paper", Contraction::Paper), ("linear", Contraction::Linear)])
}

fn parse_clump_test(text: &str) -> Result<ClumpTest, String> {
    choice(text, &[("displaced", ClumpTest::Displaced), ("undisplaced", ClumpTest::Undisplaced)])
}

fn set<T>(slot: &mut T, value: Option<T>) {
    if let Some(v) = value {
        *slot = v;
    }
}

impl SceneArgs {
    /// Defaults, then the preset, then the flags; validated once at the end.
    pub fn config(&self) -> Result<Config, String> {
        let mut c = match &self.preset {
            Some(path) => Config::load(path).map_err(|e| e.to_string())?,
            None => Config::default(),
        };
        for assignment in &self.set {
            c.set_key(assignment)?;
        }
        set(&mut c.output.width, self.width);
        set(&mut c.output.height, self.height);
        set(&mut c.output.msaa, self.msaa);
        c.output.show_strands |= self.show_strands;
        set(&mut c.fur.layers, self.layers);
        set(&mut c.fur.length, self.length);
        set(&mut c.fur.tiling, self.tiling);
        set(&mut c.fur.texture.density, self.density);
        set(&mut c.fur.texture.root_radius, self.root_radius);
        set(&mut c.fur.texture.taper, self.taper);
        set(&mut c.fur.texture.length_min, self.length_min);
        set(&mut c.fur.texture.seed, self.seed);
        set(&mut c.fur.curl_radius, self.curl_radius);
        set(&mut c.fur.curl_frequency, self.curl_frequency);
        set(&mut c.fur.curl_units, self.curl_units);
        set(&mut c.fur.control_point, self.control_point);
        if self.color_texture.is_some() {
            c.fur.color_texture = self.color_texture.clone();
        }
        set(&mut c.shading.light_direction, self.light);
        set(&mut c.shading.specular_strength, self.specular);
        set(&mut c.shading.specular_exponent, self.shininess);
        set(&mut c.shading.shadow, self.shadow);
        set(&mut c.camera.yaw, self.yaw);
        set(&mut c.camera.pitch, self.pitch);
        set(&mut c.camera.fov, self.fov);
        if self.distance.is_some() {
            c.camera.distance = self.distance;
        }
        c.fur.mipmaps |= self.mipmaps;
        set(&mut c.dynamics.gravity, self.gravity);
        if let Some(wind) = self.wind {
            let strength = (wind[0] * wind[0] + wind[1] * wind[1] + wind[2] * wind[2]).sqrt();
            c.dynamics.wind.strength = strength;
            if strength > 0.0 {
                c.dynamics.wind.direction = wind.map(|v| v / strength);
            }
        }
        set(&mut c.dynamics.wind.gusts, self.gusts);
        set(&mut c.dynamics.stiffness, self.stiffness);
        set(&mut c.dynamics.damping, self.damping);
        if self.no_dynamics {
            c.dynamics.enabled = false;
        }
        set(&mut c.wetness.global, self.wetness);
        if self.wetness_image.is_some() {
            c.wetness.image = self.wetness_image.clone();
        }
        if self.wetness_text.is_some() {
            c.wetness.text = self.wetness_text.clone();
        }
        set(&mut c.wetness.initial_rain, self.rain_seconds);
        set(&mut c.wetness.initial_soak, self.soak);
        set(&mut c.wetness.clump_shape, self.clump_shape);
        set(&mut c.wetness.clump_strength, self.clump_strength);
        set(&mut c.wetness.evaporation, self.evaporation);
        set(&mut c.wetness.clump_test, self.clump_test);
        set(&mut c.wetness.clump_contraction, self.clump_contraction);
        c.wetness.round_clumps &= !self.no_round_clumps;
        c.wetness.wet_look &= !self.no_wet_look;
        if self.clip.is_some() {
            c.animation.clip = self.clip.clone();
        }
        set(&mut c.animation.speed, self.speed);
        c.validate().map_err(|e| self.in_flag_terms(e))?;
        for (what, seconds) in pelage::core::work::estimates(&c) {
            if seconds > 10.0 {
                eprintln!(
                    "note: {what} will take about {} (Ctrl+C stops it)",
                    pelage::core::work::duration(seconds)
                );
            }
        }
        Ok(c)
    }

    /// The flags given on this command line and the configuration key each sets.
    fn given_flags(&self) -> Vec<(&'static str, &'static str)> {
        let flags = [
            (self.width.is_some(), "--width", "output.width"),
            (self.height.is_some(), "--height", "output.height"),
            (self.msaa.is_some(), "--msaa", "output.msaa"),
            (self.layers.is_some(), "--layers", "fur.layers"),
            (self.length.is_some(), "--length", "fur.length"),
            (self.tiling.is_some(), "--tiling", "fur.tiling"),
            (self.density.is_some(), "--density", "fur.texture.density"),
            (self.root_radius.is_some(), "--root-radius", "fur.texture.root_radius"),
            (self.taper.is_some(), "--taper", "fur.texture.taper"),
            (self.length_min.is_some(), "--length-min", "fur.texture.length_min"),
            (self.curl_radius.is_some(), "--curl-radius", "fur.curl_radius"),
            (self.curl_frequency.is_some(), "--curl-frequency", "fur.curl_frequency"),
            (self.light.is_some(), "--light", "shading.light_direction"),
            (self.specular.is_some(), "--specular", "shading.specular_strength"),
            (self.shininess.is_some(), "--shininess", "shading.specular_exponent"),
            (self.shadow.is_some(), "--shadow", "shading.shadow"),
            (self.yaw.is_some(), "--yaw", "camera.yaw"),
            (self.pitch.is_some(), "--pitch", "camera.pitch"),
            (self.distance.is_some(), "--distance", "camera.distance"),
            (self.fov.is_some(), "--fov", "camera.fov"),
            (self.gravity.is_some(), "--gravity", "dynamics.gravity"),
            (self.wind.is_some(), "--wind", "dynamics.wind.strength"),
            (self.gusts.is_some(), "--gusts", "dynamics.wind.gusts"),
            (self.stiffness.is_some(), "--stiffness", "dynamics.stiffness"),
            (self.damping.is_some(), "--damping", "dynamics.damping"),
            (self.wetness.is_some(), "--wetness", "wetness.global"),
            (self.rain_seconds.is_some(), "--rain-seconds", "wetness.initial_rain"),
            (self.soak.is_some(), "--soak", "wetness.initial_soak"),
            (self.clump_shape.is_some(), "--clump-shape", "wetness.clump_shape"),
            (self.clump_strength.is_some(), "--clump-strength", "wetness.clump_strength"),
            (self.evaporation.is_some(), "--evaporation", "wetness.evaporation"),
            (self.speed.is_some(), "--speed", "animation.speed"),
        ];
        flags.into_iter().filter(|f| f.0).map(|(_, flag, key)| (flag, key)).collect()
    }

    /// A range error names the flag the user typed, when a flag set the key, and the key too.
    fn in_flag_terms(&self, error: ConfigError) -> String {
        if let ConfigError::OutOfRange { key, value, allowed } = &error {
            if let Some((flag, _)) = self.given_flags().into_iter().find(|(_, k)| k == key) {
                return format!("{flag} {value} is out of range (allowed: {allowed}; the preset key {key})");
            }
        }
        error.to_string()
    }
}

/// Loads the mesh named on the command line, else the configuration's (saying what loading worked
/// around), or builds the default torus.
pub fn load_mesh(path: Option<&Path>, config: &Config) -> Result<Mesh, String> {
    match path.or(config.mesh.as_deref()) {
        Some(path) => {
            let bar = crate::progress::StepBar::new();
            let mesh =
                Mesh::load_with(path, &config.unwrap, &|step| bar.report(step)).map_err(|e| e.to_string())?;
            for note in &mesh.notes {
                eprintln!("note: {}: {note}", path.display());
            }
            Ok(mesh)
        }
        None => torus(&config.torus).map_err(|e| format!("torus: {e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn choices_name_every_option() {
        assert_eq!(parse_control_point("straight"), Ok(ControlPoint::Straight));
        assert_eq!(parse_control_point("bent").unwrap_err(), "`bent` is not midpoint, literal or straight");
        assert_eq!(parse_contraction("x").unwrap_err(), "`x` is not paper or linear");
    }
}

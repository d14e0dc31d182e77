//! A perspective camera auto-framed on the mesh, with yaw, pitch, distance and field of view
//! overridable. Clip space is wgpu's: right-handed view, depth in [0, 1].

use glam::{Mat4, Vec3, Vec4};

use crate::input::mesh::units::Units;
use crate::input::mesh::Bounds;

/// `[camera]`: where the picture is seen from.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraConfig {
    /// Rotation about the vertical axis, degrees (0 looks along −z); absent = face the widest
    /// side of the mesh's bounds, turned `AUTO_TURN` (`CameraConfig::facing`).
    pub yaw: Option<f32>,
    /// Elevation above the horizontal plane, degrees.
    pub pitch: f32,
    /// Distance from the mesh centre, mesh units; absent = frame the whole furry mesh.
    pub distance: Option<f32>,
    /// Vertical field of view, degrees.
    pub fov: f32,
}

/// How far round from facing the widest side the automatic yaw turns, degrees: a three-quarter
/// view, which also keeps the torus' view of earlier releases (its sides are all as wide).
pub const AUTO_TURN: f32 = 20.0;

impl CameraConfig {
    /// This configuration for a mesh loaded with `units`: `distance` is in the file's units, and
    /// a mesh of extreme scale is rescaled on load.
    pub fn in_units(&self, units: &Units) -> CameraConfig {
        CameraConfig { distance: self.distance.map(|d| units.length(d)), ..self.clone() }
    }

    /// The yaw in degrees: the configured one, or `AUTO_TURN` from −z where the mesh is unknown.
    pub fn yaw_degrees(&self) -> f32 {
        self.yaw.unwrap_or(AUTO_TURN)
    }

    /// Unit vector from the target towards the eye.
    pub fn back(&self) -> Vec3 {
        let (yaw, pitch) = (self.yaw_degrees().to_radians(), self.pitch.to_radians());
        Vec3::new(pitch.cos() * yaw.sin(), pitch.sin(), pitch.cos() * yaw.cos())
    }

    /// This configuration with its yaw settled for a mesh made of `points`: an absent yaw faces
    /// the wider of the bounds' upright sides (an animal's flank, not its tail), turned
    /// `AUTO_TURN`. The side facing ±z wins unless the other is 5 % wider, so a mesh as deep as
    /// it is wide (the torus) keeps the view from −z.
    pub fn facing(&self, points: &[Vec3]) -> CameraConfig {
        if points.is_empty() {
            return self.clone();
        }
        self.facing_bounds(&Bounds::of(points))
    }

    /// `facing` for a mesh of these bounds.
    fn facing_bounds(&self, bounds: &Bounds) -> CameraConfig {
        if self.yaw.is_some() {
            return self.clone();
        }
        let size = bounds.max - bounds.min;
        let side = if size.z > size.x * 1.05 { 90.0 } else { 0.0 };
        CameraConfig { yaw: Some(side + AUTO_TURN), ..self.clone() }
    }
}

impl Default for CameraConfig {
    fn default() -> Self {
        CameraConfig { yaw: None, pitch: 35.0, distance: None, fov: 35.0 }
    }
}

/// A perspective camera, right-handed, depth 0 (near) to 1 (far).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Where it is.
    pub eye: Vec3,
    /// What it looks at.
    pub target: Vec3,
    /// Vertical field of view, radians.
    pub fov_y: f32,
    /// Width ÷ height.
    pub aspect: f32,
    /// The near plane's distance.
    pub near: f32,
    /// The far plane's distance.
    pub far: f32,
}

impl Camera {
    /// Frames the mesh with its fur: the distance is the smallest at which every vertex, grown by
    /// the fur length, fits the field of view. The camera looks at the centre of the bounds, from
    /// its widest side unless the yaw is set (`CameraConfig::facing`).
    pub fn framing(points: &[Vec3], fur_length: f32, config: &CameraConfig, aspect: f32) -> Camera {
        let bounds = Bounds::of(points);
        let config = &config.facing_bounds(&bounds);
        let pad = fur_length.max(0.0);
        let target = bounds.center();
        let radius = (bounds.radius() + pad).max(1e-6);
        let back = config.back();
        let right = Vec3::Y.cross(back).try_normalize().unwrap_or(Vec3::X);
        let up = back.cross(right);
        let tan_y = (config.fov.to_radians() * 0.5).tan();
        let tan_x = tan_y * aspect;
        let fit = points
            .iter()
            .map(|&p| {
                let p = p - target;
                let (x, y) = (p.dot(right).abs() + pad, p.dot(up).abs() + pad);
                (x / tan_x).max(y / tan_y) + p.dot(back) + pad
            })
            .fold(0.0f32, f32::max)
            * 1.08;
        let distance = config.distance.unwrap_or(fit.max(radius * 1.01));
        Camera::orbit(target, &CameraConfig { distance: Some(distance), ..config.clone() }, aspect, radius)
    }

    /// Looks at `target` from `config`'s yaw, pitch and distance (the mesh radius when absent);
    /// near and far planes enclose a sphere of `radius` around the target.
    pub fn orbit(target: Vec3, config: &CameraConfig, aspect: f32, radius: f32) -> Camera {
        let back = config.back();
        let distance = config.distance.unwrap_or(radius * 3.0);
        Camera {
            eye: target + back * distance,
            target,
            fov_y: config.fov.to_radians(),
            aspect,
            near: (distance - radius * 1.5).max(distance * 0.01),
            far: distance + radius * 1.5,
        }
    }

    /// The ray through a pixel (x right, y down, in a `width` × `height` viewport): origin at the
    /// eye and a unit direction, in world space.
    pub fn ray(&self, x: f32, y: f32, width: f32, height: f32) -> (Vec3, Vec3) {
        let ndc = glam::Vec2::new(x / width * 2.0 - 1.0, 1.0 - y / height * 2.0);
        let inverse = self.view_projection().inverse();
        let far = inverse.project_point3(Vec3::new(ndc.x, ndc.y, 1.0));
        (self.eye, (far - self.eye).normalize_or(self.target - self.eye))
    }

    /// World → view.
    pub fn view(&self) -> Mat4 {
        let forward = (self.target - self.eye).normalize();
        let up = if forward.cross(Vec3::Y).length_squared() < 1e-8 { Vec3::Z } else { Vec3::Y };
        let side = forward.cross(up).normalize();
        let up = side.cross(forward);
        Mat4::from_cols(
            Vec4::new(side.x, up.x, -forward.x, 0.0),
            Vec4::new(side.y, up.y, -forward.y, 0.0),
            Vec4::new(side.z, up.z, -forward.z, 0.0),
            Vec4::new(-side.dot(self.eye), -up.dot(self.eye), forward.dot(self.eye), 1.0),
        )
    }

    /// View → clip.
    pub fn projection(&self) -> Mat4 {
        let f = 1.0 / (self.fov_y * 0.5).tan();
        let depth = self.far / (self.near - self.far);
        Mat4::from_cols(
            Vec4::new(f / self.aspect, 0.0, 0.0, 0.0),
            Vec4::new(0.0, f, 0.0, 0.0),
            Vec4::new(0.0, 0.0, depth, -1.0),
            Vec4::new(0.0, 0.0, self.near * depth, 0.0),
        )
    }

    /// World → clip.
    pub fn view_projection(&self) -> Mat4 {
        self.projection() * self.view()
    }

    /// What the renderer reads of this camera for a viewport `viewport_height` pixels tall (its
    /// width by the aspect).
    pub fn frame_view(&self, viewport_height: u32) -> FrameView {
        let height = viewport_height as f32;
        FrameView {
            clip_from_world: self.view_projection(),
            eye: self.eye,
            focal_y: 1.0 / (self.fov_y * 0.5).tan(),
            near: self.near,
            viewport: glam::Vec2::new(height * self.aspect, height),
        }
    }
}

/// A frame's viewpoint as the renderer and the layer LOD read it. `Camera::frame_view` makes one;
/// a host with its own camera (the Bevy plugin) fills it from its view's matrices, in whatever
/// depth convention its target's depth test agrees with (`TargetDesc::reversed_z`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameView {
    /// Clip space from world space.
    pub clip_from_world: Mat4,
    /// The eye, world space.
    pub eye: Vec3,
    /// The projection's vertical scale, 1 / tan(fov_y / 2) (`clip_from_view`'s y axis, y).
    pub focal_y: f32,
    /// The near plane's distance: the LOD never measures the fur nearer than this.
    pub near: f32,
    /// The viewport's width and height, pixels.
    pub viewport: glam::Vec2,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn framed_mesh_lands_inside_the_frustum() {
        let corners: Vec<Vec3> = (0..8)
            .map(|i| {
                Vec3::new(
                    (i & 1) as f32 * 2.0 - 1.0,
                    (i >> 1 & 1) as f32 * 2.0 - 1.0,
                    (i >> 2 & 1) as f32 * 2.0 - 1.0,
                )
            })
            .collect();
        let bounds = Bounds::of(&corners);
        let camera = Camera::framing(&corners, 0.2, &CameraConfig::default(), 4.0 / 3.0);
        let vp = camera.view_projection();
        let centre = vp.project_point3(bounds.center());
        assert!(centre.x.abs() < 1e-4 && centre.y.abs() < 1e-4 && (0.0..1.0).contains(&centre.z), "{centre}");
        let mut widest = 0.0f32;
        for &p in &corners {
            let c = vp.project_point3(p);
            assert!(c.x.abs() <= 1.0 && c.y.abs() <= 1.0 && (0.0..=1.0).contains(&c.z), "{p} -> {c}");
            widest = widest.max(c.x.abs()).max(c.y.abs());
        }
        // Tight: the widest corner reaches most of the way to the frame's edge.
        assert!(widest > 0.75, "{widest}");
        // Nearer points get smaller depth; +y is up on screen.
        let top = vp.project_point3(Vec3::Y);
        assert!(top.y > centre.y);
        let nearer = camera.target + (camera.eye - camera.target).normalize();
        assert!(vp.project_point3(nearer).z < centre.z);
    }

    /// A box `x` wide and `z` deep, one unit tall.
    fn block(x: f32, z: f32) -> Vec<Vec3> {
        vec![Vec3::new(-x, 0.0, -z), Vec3::new(x, 1.0, z)]
    }

    #[test]
    fn an_absent_yaw_faces_the_widest_side_and_a_set_one_stays() {
        let auto = CameraConfig::default();
        assert_eq!(auto.facing(&block(3.0, 1.0)).yaw, Some(AUTO_TURN), "wide along x: seen from +z");
        assert_eq!(auto.facing(&block(1.0, 3.0)).yaw, Some(90.0 + AUTO_TURN), "long along z: seen from +x");
        assert_eq!(auto.facing(&block(1.0, 1.04)).yaw, Some(AUTO_TURN), "as deep as wide: from +z");
        let torus = crate::input::mesh::torus(&Default::default()).unwrap();
        assert_eq!(auto.facing(&torus.positions).yaw, Some(20.0), "the torus keeps its view");
        let set = CameraConfig { yaw: Some(140.0), ..auto };
        assert_eq!(set.facing(&block(1.0, 3.0)).yaw, Some(140.0));
    }

    #[test]
    fn the_centre_pixel_looks_at_the_target() {
        let camera = Camera::orbit(Vec3::new(1.0, 2.0, 3.0), &CameraConfig::default(), 2.0, 1.0);
        let (origin, direction) = camera.ray(400.0, 200.0, 800.0, 400.0);
        let expected = (camera.target - camera.eye).normalize();
        assert!(origin == camera.eye && direction.dot(expected) > 0.99999, "{direction} vs {expected}");
        // A pixel right of centre looks right of the target.
        let (_, right) = camera.ray(600.0, 200.0, 800.0, 400.0);
        let side = expected.cross(Vec3::Y);
        assert!(right.dot(side) > 0.1, "{right}");
    }
}

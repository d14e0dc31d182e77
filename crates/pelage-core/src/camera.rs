//! A perspective camera auto-framed on the mesh, with yaw, pitch, distance and field of view
//! overridable. Clip space is wgpu's: right-handed view, depth in [0, 1].

use glam::{Mat4, Vec3, Vec4};

use crate::mesh::Bounds;

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraConfig {
    /// Rotation about the vertical axis, degrees (0 looks along −z).
    pub yaw: f32,
    /// Elevation above the horizontal plane, degrees.
    pub pitch: f32,
    /// Distance from the mesh centre, mesh units; absent = frame the whole furry mesh.
    pub distance: Option<f32>,
    /// Vertical field of view, degrees.
    pub fov: f32,
}

impl Default for CameraConfig {
    fn default() -> Self {
        CameraConfig {
            yaw: 20.0,
            pitch: 35.0,
            distance: None,
            fov: 35.0,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub eye: Vec3,
    pub target: Vec3,
    pub fov_y: f32,
    pub aspect: f32,
    pub near: f32,
    pub far: f32,
}

impl Camera {
    /// Frames a sphere around `bounds` grown by the fur length, so the fur tips stay in view.
    pub fn framing(bounds: &Bounds, fur_length: f32, config: &CameraConfig, aspect: f32) -> Camera {
        let radius = (bounds.radius() + fur_length).max(1e-6);
        let fov_y = config.fov.to_radians();
        let fov_x = 2.0 * ((fov_y * 0.5).tan() * aspect).atan();
        let fit = radius / (fov_y.min(fov_x) * 0.5).sin() * 1.05;
        let distance = config.distance.unwrap_or(fit);
        let (yaw, pitch) = (config.yaw.to_radians(), config.pitch.to_radians());
        let direction = Vec3::new(
            pitch.cos() * yaw.sin(),
            pitch.sin(),
            pitch.cos() * yaw.cos(),
        );
        let target = bounds.center();
        Camera {
            eye: target + direction * distance,
            target,
            fov_y,
            aspect,
            near: (distance - radius * 1.5).max(distance * 0.01),
            far: distance + radius * 1.5,
        }
    }

    pub fn view(&self) -> Mat4 {
        let forward = (self.target - self.eye).normalize();
        let up = if forward.cross(Vec3::Y).length_squared() < 1e-8 {
            Vec3::Z
        } else {
            Vec3::Y
        };
        let side = forward.cross(up).normalize();
        let up = side.cross(forward);
        Mat4::from_cols(
            Vec4::new(side.x, up.x, -forward.x, 0.0),
            Vec4::new(side.y, up.y, -forward.y, 0.0),
            Vec4::new(side.z, up.z, -forward.z, 0.0),
            Vec4::new(
                -side.dot(self.eye),
                -up.dot(self.eye),
                forward.dot(self.eye),
                1.0,
            ),
        )
    }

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

    pub fn view_projection(&self) -> Mat4 {
        self.projection() * self.view()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn framed_mesh_lands_inside_the_frustum() {
        let bounds = Bounds {
            min: Vec3::splat(-1.0),
            max: Vec3::splat(1.0),
        };
        let camera = Camera::framing(&bounds, 0.2, &CameraConfig::default(), 4.0 / 3.0);
        let vp = camera.view_projection();
        let centre = vp.project_point3(bounds.center());
        assert!(
            centre.x.abs() < 1e-4 && centre.y.abs() < 1e-4 && (0.0..1.0).contains(&centre.z),
            "{centre}"
        );
        for corner in 0..8 {
            let p = Vec3::new(
                if corner & 1 == 0 { -1.0 } else { 1.0 },
                if corner & 2 == 0 { -1.0 } else { 1.0 },
                if corner & 4 == 0 { -1.0 } else { 1.0 },
            );
            let c = vp.project_point3(p);
            assert!(
                c.x.abs() <= 1.0 && c.y.abs() <= 1.0 && (0.0..=1.0).contains(&c.z),
                "{p} -> {c}"
            );
        }
        // Nearer points get smaller depth; +y is up on screen.
        let top = vp.project_point3(Vec3::Y);
        assert!(top.y > centre.y);
        let nearer = camera.target + (camera.eye - camera.target).normalize();
        assert!(vp.project_point3(nearer).z < centre.z);
    }
}

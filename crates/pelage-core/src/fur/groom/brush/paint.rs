//! The painter: dabs, strokes, undo and redo.

use std::collections::HashMap;

use glam::{Vec2, Vec3};

use super::{
    layer_values, Brush, BrushKind, Changed, GroomEdit, LayerRef, Mirror, Open, Painter, Patch, TexelSurface,
    UNDO_DEPTH,
};
use crate::fur::groom::{Groom, MapKind, MAX_LEAN};
use crate::input::color_texture::ColorTexture;
use crate::input::mesh::Mesh;

/// The rest-pose point of a hit on a posed mesh: the same barycentric place on the same triangle.
pub fn rest_point(rest: &Mesh, posed: &[Vec3], triangle: usize, position: Vec3) -> Vec3 {
    let tri = [0, 1, 2].map(|k| rest.indices[3 * triangle + k] as usize);
    let [a, b, c] = tri.map(|i| posed[i]);
    let (e1, e2, d) = (b - a, c - a, position - a);
    let (d11, d12, d22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
    let denominator = d11 * d22 - d12 * d12;
    if denominator.abs() < 1e-30 {
        return rest.positions[tri[0]];
    }
    let v = (d22 * d.dot(e1) - d12 * d.dot(e2)) / denominator;
    let w = (d11 * d.dot(e2) - d12 * d.dot(e1)) / denominator;
    rest.positions[tri[0]] * (1.0 - v - w) + rest.positions[tri[1]] * v + rest.positions[tri[2]] * w
}

fn mirrored(v: Vec3, mirror: Mirror, centre: Vec3, is_point: bool) -> Option<Vec3> {
    let axis = mirror.axis()?;
    let mut m = v;
    m[axis] = if is_point { 2.0 * centre[axis] - v[axis] } else { -v[axis] };
    Some(m)
}

fn grow_rect(rect: &mut [u32; 4], x: u32, y: u32) {
    *rect = [rect[0].min(x), rect[1].min(y), rect[2].max(x + 1), rect[3].max(y + 1)];
}

/// The values of `rect` (row by row, all channels) out of a layer's whole array.
fn crop(values: &[f32], width: u32, channels: usize, [x0, y0, x1, y1]: [u32; 4]) -> Vec<f32> {
    (y0..y1)
        .flat_map(|y| {
            let start = (y * width + x0) as usize * channels;
            values[start..start + (x1 - x0) as usize * channels].to_vec()
        })
        .collect()
}

impl Painter {
    /// A painter for `mesh`, whose colour texture is `color`.
    pub fn new(mesh: &Mesh, color: &ColorTexture) -> Painter {
        let bounds = mesh.bounds();
        Painter {
            surfaces: HashMap::new(),
            centre: bounds.center(),
            radius: bounds.radius(),
            original_color: color.clone(),
            undo: Vec::new(),
            redo: Vec::new(),
            open: None,
        }
    }

    /// One dab of `brush` at `point` (rest-pose model space; `rest_point` maps a posed hit there),
    /// opening a stroke if none is open. The stroke's direction (what a comb follows) runs from
    /// the previous dab. Returns which maps, and whether the colour texture, changed.
    pub fn dab(
        &mut self,
        mesh: &Mesh,
        groom: &mut Groom,
        color: &mut ColorTexture,
        brush: &Brush,
        point: Vec3,
    ) -> Changed {
        let open = self.open.get_or_insert_with(|| Open {
            before: HashMap::new(),
            touched: HashMap::new(),
            last: None,
        });
        let stroke = open.last.replace(point).map(|last| point - last).filter(|d| d.length_squared() > 0.0);
        let mut dabs = vec![(point, stroke)];
        if let Some(p) = mirrored(point, brush.mirror, self.centre, true) {
            dabs.push((p, stroke.and_then(|d| mirrored(d, brush.mirror, self.centre, false))));
        }
        let (kinds, tint) = brush.kind.layers(groom);
        let layers = kinds.into_iter().map(Some).chain(tint.then_some(None));
        let mut changes = Changed::default();
        for kind in layers {
            let existed = kind.is_none_or(|k| groom.map(k).is_some());
            let mut layer = layer_values(groom, color, kind);
            let (w, h, channels) = layer.size();
            open.before.entry(kind).or_insert_with(|| {
                let values = (0..w as usize * h as usize * channels).map(|i| layer.read(i)).collect();
                (!existed, values)
            });
            let uvs = if kind.is_none() { &mesh.color_uvs } else { &mesh.uvs };
            let surface = self
                .surfaces
                .entry((w, h, kind.is_none()))
                .or_insert_with(|| TexelSurface::new(mesh, uvs, w, h));
            let radius = brush.radius * self.radius;
            let mut changed = false;
            for &(centre, direction) in &dabs {
                for &(i, p, t, b) in surface.near(centre, radius) {
                    let weight = brush.weight((p - centre).length(), radius);
                    if weight <= 0.0 {
                        continue;
                    }
                    let stroke = direction.map(|d| (d, t, b));
                    let target =
                        target(brush, kind, &layer, (i, channels, w, h), stroke, &self.original_color);
                    let Some(target) = target else { continue };
                    for (c, value) in target.into_iter().enumerate().take(channels) {
                        let now = layer.read(i * channels + c);
                        layer.write(i * channels + c, now + (value - now) * weight);
                    }
                    let (x, y) = ((i % surface.width as usize) as u32, (i / surface.width as usize) as u32);
                    grow_rect(open.touched.entry(kind).or_insert([u32::MAX, u32::MAX, 0, 0]), x, y);
                    changed = true;
                }
            }
            if changed {
                changes.add(kind);
            }
        }
        changes
    }

    /// Closes the stroke in progress, keeping what it changed for undo (a stroke that changed
    /// nothing is not kept). Clears the redo list.
    pub fn end(&mut self, groom: &mut Groom, color: &mut ColorTexture) {
        let Some(open) = self.open.take() else { return };
        let mut edit = GroomEdit::default();
        for (kind, (created, before)) in open.before {
            let Some(&rect) = open.touched.get(&kind) else {
                if created {
                    groom.replace(kind.expect("only maps are created"), None);
                }
                continue;
            };
            let layer = layer_values(groom, color, kind);
            let (w, h, channels) = layer.size();
            let after: Vec<f32> = (0..w as usize * h as usize * channels).map(|i| layer.read(i)).collect();
            edit.patches.push(Patch {
                kind,
                created,
                size: (w, h),
                rect,
                before: crop(&before, w, channels, rect),
                after: crop(&after, w, channels, rect),
            });
        }
        if !edit.patches.is_empty() {
            self.undo.push(edit);
            if self.undo.len() > UNDO_DEPTH {
                self.undo.remove(0);
            }
            self.redo.clear();
        }
    }

    /// A stroke to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// A stroke to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Undoes the last stroke; false when there is none.
    pub fn undo(&mut self, groom: &mut Groom, color: &mut ColorTexture) -> bool {
        self.end(groom, color);
        let Some(edit) = self.undo.pop() else { return false };
        for patch in edit.patches.iter().rev() {
            match (patch.created, patch.kind) {
                (true, Some(kind)) => groom.replace(kind, None),
                _ => write_patch(groom, color, patch, &patch.before),
            }
        }
        self.redo.push(edit);
        true
    }

    /// Redoes the last undone stroke; false when there is none.
    pub fn redo(&mut self, groom: &mut Groom, color: &mut ColorTexture) -> bool {
        let Some(edit) = self.redo.pop() else { return false };
        for patch in &edit.patches {
            if let (true, Some(kind)) = (patch.created, patch.kind) {
                groom.replace(
                    kind,
                    Some(crate::fur::groom::StyleMap::neutral(kind, patch.size.0, patch.size.1)),
                );
            }
            write_patch(groom, color, patch, &patch.after);
        }
        self.undo.push(edit);
        true
    }
}

fn write_patch(groom: &mut Groom, color: &mut ColorTexture, patch: &Patch, values: &[f32]) {
    let mut layer = layer_values(groom, color, patch.kind);
    let (w, _, channels) = layer.size();
    let [x0, y0, x1, y1] = patch.rect;
    let row = (x1 - x0) as usize * channels;
    for (r, y) in (y0..y1).enumerate() {
        let start = (y * w + x0) as usize * channels;
        for k in 0..row {
            layer.write(start + k, values[r * row + k]);
        }
    }
}

/// What one texel (index `i` of a `width` × `height` layer) moves toward; None: this dab leaves it.
fn target(
    brush: &Brush,
    kind: Option<MapKind>,
    layer: &LayerRef,
    (i, channels, width, height): (usize, usize, u32, u32),
    stroke: Option<(Vec3, Vec3, Vec3)>,
    original: &ColorTexture,
) -> Option<[f32; 4]> {
    let value = brush.value.clamp(0.0, 1.0);
    Some(match (brush.kind, kind) {
        (BrushKind::Comb, _) => {
            let (d, t, b) = stroke?;
            let along = Vec2::new(d.dot(t), d.dot(b)).try_normalize()? * value.min(MAX_LEAN);
            [along.x, along.y, 0.0, 0.0]
        }
        (BrushKind::Grow, _) => [1.0; 4],
        (BrushKind::Shave, _) => [0.0; 4],
        (BrushKind::Cut | BrushKind::Density | BrushKind::Curl, _) => [value; 4],
        (BrushKind::Tint, _) => {
            let [r, g, b] = brush.color;
            [r, g, b, layer.read(i * 4 + 3)]
        }
        (BrushKind::Erase, Some(k)) => {
            let n = k.neutral();
            [n[0], n[1], n[2], 0.0]
        }
        (BrushKind::Erase, None) => {
            let o = original;
            if (o.width, o.height) != (width, height) {
                return None;
            }
            [0, 1, 2, 3].map(|c| o.rgba[i * 4 + c] as f32 / 255.0)
        }
        (BrushKind::Smooth, _) => {
            let (x, y) = ((i % width as usize) as i64, (i / width as usize) as i64);
            let mut mean = [0.0; 4];
            for (dx, dy) in [(0, 0), (-1, 0), (1, 0), (0, -1), (0, 1)] {
                let j = (y + dy).rem_euclid(height as i64) * width as i64 + (x + dx).rem_euclid(width as i64);
                for (c, m) in mean.iter_mut().enumerate().take(channels) {
                    *m += layer.read(j as usize * channels + c) / 5.0;
                }
            }
            mean
        }
    })
}

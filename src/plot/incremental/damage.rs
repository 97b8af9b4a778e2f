//! Which pixels of a kept picture a new scene changes: the scene's items matched
//! against the picture's (equal items keep their triangles), and the tiles touched
//! by the triangles of the items that came or went, as a few rectangles.

use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

use crate::plot::color::Color;
use crate::plot::gpu::Shading;
use crate::plot::scene::{Anchor, Item, Scene};
use crate::plot::tessellate::{ItemMesh, Tessellator};

/// Side of the square tiles damage is counted in, in pixels: small enough that a thin
/// moving line damages little, large enough that the rectangles stay few.
const TILE_PX: u32 = 16;

/// Past this many rectangles the nearest are joined (each rectangle is a draw of
/// every item under it).
const MAX_RECTS: usize = 24;

/// Past this fraction of the canvas a whole redraw costs no more than the pieces.
const FULL_REDRAW_FRACTION: f64 = 0.6;

/// A rectangle of whole pixels, `x0..x1` by `y0..y1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PxRect {
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
}

impl PxRect {
    pub fn area(&self) -> u64 {
        u64::from(self.x1 - self.x0) * u64::from(self.y1 - self.y0)
    }

    /// Whether the pixel box `[x0, y0, x1, y1]` lies wholly inside this rectangle.
    pub fn contains(&self, bounds: &[f32; 4]) -> bool {
        bounds[0] >= self.x0 as f32
            && bounds[2] <= self.x1 as f32
            && bounds[1] >= self.y0 as f32
            && bounds[3] <= self.y1 as f32
    }

    /// Whether the pixel box `[x0, y0, x1, y1]` (fractional) touches this rectangle.
    pub fn touches(&self, bounds: &[f32; 4]) -> bool {
        bounds[0] < self.x1 as f32
            && bounds[2] > self.x0 as f32
            && bounds[1] < self.y1 as f32
            && bounds[3] > self.y0 as f32
    }
}

/// An item's triangles and the box of its vertices, one pixel wider each way (a
/// triangle edge colours the samples of the pixel it crosses); None when it has none.
#[derive(Debug)]
pub struct PlacedMesh {
    pub mesh: ItemMesh,
    pub bounds: Option<[f32; 4]>,
    /// Glyphs (text), opaque (every vertex alpha 1: drawn without blending, to the
    /// same pixels) or blended.
    pub shading: Shading,
}

impl PlacedMesh {
    fn new(mesh: ItemMesh) -> Self {
        let bounds = (!mesh.indices.is_empty()).then(|| {
            let mut b = [f32::MAX, f32::MAX, f32::MIN, f32::MIN];
            for v in &mesh.vertices {
                let [x, y] = v.position_px;
                b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
            }
            [b[0] - 1.0, b[1] - 1.0, b[2] + 1.0, b[3] + 1.0]
        });
        // A glyph's quad is blended by its coverage whatever its colour.
        let shading = if !mesh.glyphs.is_empty() {
            Shading::Glyphs
        } else if mesh.vertices.iter().all(|v| v.color[3] >= 1.0) {
            Shading::Opaque
        } else {
            Shading::Blended
        };
        Self {
            mesh,
            bounds,
            shading,
        }
    }
}

/// One item of the picture with its triangles.
#[derive(Debug)]
pub struct KeptItem {
    key: u64,
    item: Item,
    pub mesh: Arc<PlacedMesh>,
}

/// The items a picture was last drawn from, at its size and background.
#[derive(Debug)]
pub struct Picture {
    pub width_px: u32,
    pub height_px: u32,
    pub background: Color,
    pub items: Vec<KeptItem>,
}

/// What of the kept picture must be drawn again for the new scene.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Change {
    /// Everything: a new size or background, items reordered, or most of the canvas.
    Full,
    /// Only these rectangles (none: the picture stands as it is).
    Rects(Vec<PxRect>),
}

/// The new scene as a picture, reusing the triangles of `previous`'s equal items, and
/// what of `previous` it changes.
pub fn update(
    previous: Option<&Picture>,
    scene: &Scene,
    tessellator: &mut Tessellator,
) -> (Picture, Change) {
    let mut unmatched: HashMap<u64, Vec<usize>> = HashMap::new();
    let mut matched = Vec::new();
    if let Some(previous) = previous {
        // Reversed, so that pop() hands out equal items in drawing order.
        for (index, kept) in previous.items.iter().enumerate().rev() {
            unmatched.entry(kept.key).or_default().push(index);
        }
        matched = vec![false; previous.items.len()];
    }
    let mut in_order = true;
    let mut last_matched = None;
    let mut came = Vec::new();
    let mut items = Vec::with_capacity(scene.items.len());
    for item in &scene.items {
        let key = item_key(item);
        let old = previous.and_then(|p| {
            let candidates = unmatched.get_mut(&key)?;
            let at = candidates.iter().rposition(|&i| p.items[i].item == *item)?;
            Some((candidates.remove(at), p))
        });
        let mesh = match old {
            Some((index, p)) => {
                matched[index] = true;
                in_order &= last_matched.is_none_or(|last| index > last);
                last_matched = Some(index);
                Arc::clone(&p.items[index].mesh)
            }
            None => {
                let mesh = Arc::new(PlacedMesh::new(tessellator.item(item)));
                came.push(Arc::clone(&mesh));
                mesh
            }
        };
        items.push(KeptItem {
            key,
            item: item.clone(),
            mesh,
        });
    }
    let picture = Picture {
        width_px: scene.width_px,
        height_px: scene.height_px,
        background: scene.background,
        items,
    };
    let Some(previous) = previous else {
        return (picture, Change::Full);
    };
    let same_canvas = (previous.width_px, previous.height_px, previous.background)
        == (picture.width_px, picture.height_px, picture.background);
    if !same_canvas || !in_order {
        return (picture, Change::Full);
    }
    let went = (previous.items.iter().zip(&matched))
        .filter(|(_, matched)| !**matched)
        .map(|(kept, _)| &kept.mesh);
    let mut tiles = Tiles::new(picture.width_px, picture.height_px);
    for mesh in came.iter().chain(went) {
        tiles.mark(mesh);
    }
    let rects = tiles.rects();
    let area: u64 = rects.iter().map(PxRect::area).sum();
    let canvas = u64::from(picture.width_px) * u64::from(picture.height_px);
    if area as f64 > FULL_REDRAW_FRACTION * canvas as f64 {
        return (picture, Change::Full);
    }
    (picture, Change::Rects(rects))
}

/// A hash of everything an item draws; equal items hash equal (floats by their bits).
fn item_key(item: &Item) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    let points = |h: &mut std::collections::hash_map::DefaultHasher, points: &[[f64; 2]]| {
        points.len().hash(h);
        for p in points {
            p[0].to_bits().hash(h);
            p[1].to_bits().hash(h);
        }
    };
    let color = |h: &mut std::collections::hash_map::DefaultHasher, c: &Color| {
        [c.r, c.g, c.b, c.a].hash(h);
    };
    std::mem::discriminant(item).hash(&mut h);
    match item {
        Item::Stroke {
            points: p,
            closed,
            color: c,
            width_px,
            dash,
        } => {
            points(&mut h, p);
            closed.hash(&mut h);
            color(&mut h, c);
            width_px.to_bits().hash(&mut h);
            std::mem::discriminant(dash).hash(&mut h);
        }
        Item::Fill {
            points: p,
            color: c,
        } => {
            points(&mut h, p);
            color(&mut h, c);
        }
        Item::Text {
            text,
            position,
            size_px,
            anchor,
            rotation_deg,
            color: c,
        } => {
            text.hash(&mut h);
            points(&mut h, &[*position]);
            size_px.to_bits().hash(&mut h);
            rotation_deg.to_bits().hash(&mut h);
            let anchor: u8 = match anchor {
                Anchor::Start => 0,
                Anchor::Middle => 1,
                Anchor::End => 2,
            };
            anchor.hash(&mut h);
            color(&mut h, c);
        }
    }
    h.finish()
}

/// The canvas in tiles, each marked when a triangle that came or went touches it.
struct Tiles {
    width_px: u32,
    height_px: u32,
    columns: u32,
    rows: u32,
    marked: Vec<bool>,
}

impl Tiles {
    fn new(width_px: u32, height_px: u32) -> Self {
        let columns = width_px.div_ceil(TILE_PX);
        let rows = height_px.div_ceil(TILE_PX);
        Self {
            width_px,
            height_px,
            columns,
            rows,
            marked: vec![false; (columns * rows) as usize],
        }
    }

    /// Marks the tiles under each triangle's box, one pixel wider each way.
    fn mark(&mut self, mesh: &PlacedMesh) {
        if mesh.bounds.is_none() {
            return;
        }
        let vertices = &mesh.mesh.vertices;
        let tile = |v: f32, count: u32| -> u32 {
            let t = (v / TILE_PX as f32).floor();
            if t <= 0.0 {
                0
            } else {
                (t as u32).min(count - 1)
            }
        };
        for triangle in mesh.mesh.indices.chunks_exact(3) {
            let mut b = [f32::MAX, f32::MAX, f32::MIN, f32::MIN];
            for &i in triangle {
                let Some(v) = vertices.get(i as usize) else {
                    continue;
                };
                let [x, y] = v.position_px;
                b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
            }
            if b[0] > b[2] || b[2] < -1.0 || b[3] < -1.0 {
                continue;
            }
            if b[0] > self.width_px as f32 + 1.0 || b[1] > self.height_px as f32 + 1.0 {
                continue;
            }
            let (c0, c1) = (
                tile(b[0] - 1.0, self.columns),
                tile(b[2] + 1.0, self.columns),
            );
            let (r0, r1) = (tile(b[1] - 1.0, self.rows), tile(b[3] + 1.0, self.rows));
            for row in r0..=r1 {
                let start = (row * self.columns) as usize;
                self.marked[start + c0 as usize..=start + c1 as usize].fill(true);
            }
        }
    }

    /// The marked tiles as rectangles: runs along each row, runs of the same columns
    /// in successive rows joined, and the nearest joined when they are too many.
    pub(super) fn rects(&self) -> Vec<PxRect> {
        // (first column, end column, first row) of the rectangles still growing.
        let mut open: Vec<(u32, u32, u32)> = Vec::new();
        let mut done: Vec<(u32, u32, u32, u32)> = Vec::new();
        for row in 0..=self.rows {
            let mut runs = Vec::new();
            if row < self.rows {
                let line = &self.marked[(row * self.columns) as usize..][..self.columns as usize];
                let mut column = 0;
                while column < self.columns {
                    if line[column as usize] {
                        let start = column;
                        while column < self.columns && line[column as usize] {
                            column += 1;
                        }
                        runs.push((start, column));
                    } else {
                        column += 1;
                    }
                }
            }
            let mut still = Vec::new();
            for (c0, c1, r0) in open.drain(..) {
                if let Some(at) = runs.iter().position(|&run| run == (c0, c1)) {
                    runs.remove(at);
                    still.push((c0, c1, r0));
                } else {
                    done.push((c0, c1, r0, row));
                }
            }
            still.extend(runs.into_iter().map(|(c0, c1)| (c0, c1, row)));
            open = still;
        }
        let to_px = |(c0, c1, r0, r1): (u32, u32, u32, u32)| PxRect {
            x0: c0 * TILE_PX,
            y0: r0 * TILE_PX,
            x1: (c1 * TILE_PX).min(self.width_px),
            y1: (r1 * TILE_PX).min(self.height_px),
        };
        merged(done.into_iter().map(to_px).collect())
    }
}

/// `rects` joined pairwise, the pair whose bounding box adds the least area first,
/// until at most [`MAX_RECTS`] are left (a joined one may overlap others).
fn merged(mut rects: Vec<PxRect>) -> Vec<PxRect> {
    let union = |a: &PxRect, b: &PxRect| PxRect {
        x0: a.x0.min(b.x0),
        y0: a.y0.min(b.y0),
        x1: a.x1.max(b.x1),
        y1: a.y1.max(b.y1),
    };
    while rects.len() > MAX_RECTS {
        let mut best = (u64::MAX, 0, 1);
        for i in 0..rects.len() {
            for j in i + 1..rects.len() {
                let added = union(&rects[i], &rects[j])
                    .area()
                    .saturating_sub(rects[i].area() + rects[j].area());
                if added < best.0 {
                    best = (added, i, j);
                }
            }
        }
        let (_, i, j) = best;
        let joined = union(&rects[i], &rects[j]);
        rects.swap_remove(j);
        rects[i] = joined;
    }
    rects
}

/// The pixels of `rects` as rectangles that share none: bands between successive
/// rectangle edges in y, each cut where the rectangles crossing it start and end in x.
/// For drawing what must be blended once a pixel (the text) over overlapping ones.
pub fn disjoint(rects: &[PxRect]) -> Vec<PxRect> {
    let mut edges: Vec<u32> = rects.iter().flat_map(|r| [r.y0, r.y1]).collect();
    edges.sort_unstable();
    edges.dedup();
    let mut out: Vec<PxRect> = Vec::new();
    for band in edges.windows(2) {
        let (y0, y1) = (band[0], band[1]);
        let mut spans: Vec<(u32, u32)> = (rects.iter())
            .filter(|r| r.y0 <= y0 && r.y1 >= y1)
            .map(|r| (r.x0, r.x1))
            .collect();
        spans.sort_unstable();
        let mut joined: Vec<(u32, u32)> = Vec::new();
        for (x0, x1) in spans {
            match joined.last_mut() {
                Some(last) if x0 <= last.1 => last.1 = last.1.max(x1),
                _ => joined.push((x0, x1)),
            }
        }
        for (x0, x1) in joined {
            // The band below continues one above of the same span: grow it.
            match out
                .iter_mut()
                .find(|r| r.y1 == y0 && (r.x0, r.x1) == (x0, x1))
            {
                Some(r) => r.y1 = y1,
                None => out.push(PxRect { x0, y0, x1, y1 }),
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::figure::Dash;

    fn scene(items: Vec<Item>) -> Scene {
        Scene {
            width_px: 200,
            height_px: 100,
            background: Color::WHITE,
            items,
        }
    }

    fn line(x: f64) -> Item {
        Item::Stroke {
            points: vec![[x, 10.0], [x, 90.0]],
            closed: false,
            color: Color::BLACK,
            width_px: 1.0,
            dash: Dash::Solid,
        }
    }

    fn label(text: &str) -> Item {
        Item::Text {
            text: text.into(),
            position: [120.0, 50.0],
            size_px: 13.0,
            anchor: Anchor::Start,
            rotation_deg: 0.0,
            color: Color::BLACK,
        }
    }

    #[test]
    fn overlapping_rectangles_become_ones_that_share_no_pixel_and_cover_the_same() {
        let r = |x0, y0, x1, y1| PxRect { x0, y0, x1, y1 };
        let rects = [
            r(0, 0, 32, 32),
            r(16, 16, 64, 48),
            r(48, 0, 80, 16),
            r(0, 40, 8, 64),
        ];
        let parts = disjoint(&rects);
        let inside = |set: &[PxRect], x: u32, y: u32| {
            set.iter()
                .filter(|q| q.x0 <= x && x < q.x1 && q.y0 <= y && y < q.y1)
                .count()
        };
        for y in 0..70 {
            for x in 0..90 {
                let covered = usize::from(inside(&rects, x, y) > 0);
                assert_eq!(inside(&parts, x, y), covered, "pixel ({x}, {y})");
            }
        }
        // Bands of the same span grow into one rectangle: the first square's top half
        // stays whole.
        assert!(parts.contains(&r(0, 0, 32, 16)), "{parts:?}");
        assert_eq!(disjoint(&[r(0, 0, 16, 16)]), vec![r(0, 0, 16, 16)]);
    }

    #[test]
    fn a_moved_line_damages_the_tiles_it_left_and_entered_and_keeps_the_rest() {
        let mut tessellator = Tessellator::default();
        let (first, change) = update(
            None,
            &scene(vec![line(20.0), label("t = 1.0 s")]),
            &mut tessellator,
        );
        assert_eq!(change, Change::Full);
        let (second, change) = update(
            Some(&first),
            &scene(vec![line(40.0), label("t = 1.0 s")]),
            &mut tessellator,
        );
        // The line at x = 20 (x 18.5 to 21.5 with the margin: tile 1) went, the one
        // at x = 40 (tile 2) came; rows 0 to 5 (y 9 to 91 with the margin).
        assert_eq!(
            change,
            Change::Rects(vec![PxRect {
                x0: 16,
                y0: 0,
                x1: 48,
                y1: 96
            }])
        );
        // The label kept its triangles.
        assert!(Arc::ptr_eq(&first.items[1].mesh, &second.items[1].mesh));
        let (_, change) = update(
            Some(&second),
            &scene(vec![line(40.0), label("t = 1.0 s")]),
            &mut tessellator,
        );
        assert_eq!(change, Change::Rects(Vec::new()), "nothing changed");
    }

    #[test]
    fn reordered_items_or_a_new_size_redraw_everything() {
        let mut tessellator = Tessellator::default();
        let (first, _) = update(None, &scene(vec![line(20.0), label("a")]), &mut tessellator);
        let (_, change) = update(
            Some(&first),
            &scene(vec![label("a"), line(20.0)]),
            &mut tessellator,
        );
        assert_eq!(change, Change::Full);
        let mut wider = scene(vec![line(20.0), label("a")]);
        wider.width_px = 300;
        let (_, change) = update(Some(&first), &wider, &mut tessellator);
        assert_eq!(change, Change::Full);
    }

    #[test]
    fn equal_items_match_once_each_in_order() {
        let mut tessellator = Tessellator::default();
        let (first, _) = update(None, &scene(vec![label("a"), label("a")]), &mut tessellator);
        let (second, change) = update(
            Some(&first),
            &scene(vec![label("a"), label("a")]),
            &mut tessellator,
        );
        assert_eq!(change, Change::Rects(Vec::new()));
        assert!(Arc::ptr_eq(&first.items[0].mesh, &second.items[0].mesh));
        assert!(Arc::ptr_eq(&first.items[1].mesh, &second.items[1].mesh));
        // One of the two gone: its tiles (the text's) are damaged.
        let (_, change) = update(Some(&second), &scene(vec![label("a")]), &mut tessellator);
        let Change::Rects(rects) = change else {
            panic!("{change:?}");
        };
        assert_eq!(rects.len(), 1);
        assert!(rects[0].x0 <= 112 && rects[0].x1 >= 128, "{rects:?}");
    }

    #[test]
    fn marked_tiles_join_into_rectangles() {
        let mut tiles = Tiles::new(100, 100);
        for (column, row) in [(0, 0), (1, 0), (0, 1), (1, 1), (4, 1), (4, 2)] {
            tiles.marked[row * tiles.columns as usize + column] = true;
        }
        let rects = tiles.rects();
        let rect = |x0, y0, x1, y1| PxRect { x0, y0, x1, y1 };
        assert_eq!(rects, vec![rect(0, 0, 32, 32), rect(64, 16, 80, 48)]);
        // The last column and row end at the canvas.
        let mut tiles = Tiles::new(100, 100);
        let last = tiles.marked.len() - 1;
        tiles.marked[last] = true;
        assert_eq!(tiles.rects(), vec![rect(96, 96, 100, 100)]);
    }

    #[test]
    fn too_many_rectangles_join_the_nearest_first() {
        let rect = |x0, y0| PxRect {
            x0,
            y0,
            x1: x0 + 16,
            y1: y0 + 16,
        };
        // A row of tiles two apart along the top, and one far corner.
        let mut rects: Vec<PxRect> = (0..MAX_RECTS as u32).map(|i| rect(32 * i, 0)).collect();
        rects.push(rect(800, 800));
        let joined = merged(rects);
        assert_eq!(joined.len(), MAX_RECTS);
        assert!(joined.contains(&rect(800, 800)), "{joined:?}");
        let area: u64 = joined.iter().map(PxRect::area).sum();
        assert_eq!(
            area,
            (MAX_RECTS as u64 + 2) * 256,
            "one gap of 16x16 filled"
        );
    }
}

//! Anti-aliased rasteriser for the display list: non-zero scan-line fill with exact horizontal
//! span coverage and `SUB` sample rows per pixel; strokes become the union of one quad per
//! segment and an octagon at each joint (all wound the same way, so non-zero gives their union);
//! text is the bitmap font drawn cell by cell. Blending is straight alpha in sRGB values.

use crate::font;
use crate::{font_cell, Anchor, Canvas, Color, Item, Rect, Stroke};

/// Sample rows per pixel row.
const SUB: usize = 5;

struct Image {
    w: usize,
    h: usize,
    px: Vec<[f32; 3]>,
}

impl Image {
    fn blend(&mut self, x: usize, y: usize, c: Color, coverage: f32) {
        let a = coverage.min(1.0) * f32::from(c.a) / 255.0;
        if a <= 0.0 {
            return;
        }
        let p = &mut self.px[y * self.w + x];
        let src = [f32::from(c.r), f32::from(c.g), f32::from(c.b)];
        for k in 0..3 {
            p[k] = p[k] * (1.0 - a) + src[k] * a;
        }
    }
}

pub(crate) fn render(canvas: &Canvas) -> Vec<u8> {
    let (w, h) = (canvas.width as usize, canvas.height as usize);
    let bg = canvas.background;
    let mut img = Image {
        w,
        h,
        px: vec![[f32::from(bg.r), f32::from(bg.g), f32::from(bg.b)]; w * h],
    };
    let full = Rect {
        x: 0.0,
        y: 0.0,
        w: w as f64,
        h: h as f64,
    };
    let mut scratch = Scratch::default();
    for (item, clip) in &canvas.items {
        let clip = clip.map_or(full, |c| intersect(c, full));
        if clip.w <= 0.0 || clip.h <= 0.0 {
            continue;
        }
        match item {
            Item::Line { pts, stroke } => {
                stroke_polyline(&mut img, pts, *stroke, clip, &mut scratch)
            }
            Item::Fill { pts, fill, stroke } => {
                fill_contours(
                    &mut img,
                    std::slice::from_ref(pts),
                    *fill,
                    clip,
                    &mut scratch,
                );
                if let Some(s) = stroke {
                    let mut closed = pts.clone();
                    closed.push(pts[0]);
                    stroke_polyline(&mut img, &closed, *s, clip, &mut scratch);
                }
            }
            Item::Text {
                pos,
                text,
                size,
                color,
                anchor,
                vertical,
            } => draw_text(
                &mut img, *pos, text, *size, *color, *anchor, *vertical, clip,
            ),
        }
    }
    img.px
        .iter()
        .flat_map(|p| p.map(|v| v.round().clamp(0.0, 255.0) as u8))
        .collect()
}

fn intersect(a: Rect, b: Rect) -> Rect {
    let x0 = a.x.max(b.x);
    let y0 = a.y.max(b.y);
    let x1 = (a.x + a.w).min(b.x + b.w);
    let y1 = (a.y + a.h).min(b.y + b.h);
    Rect {
        x: x0,
        y: y0,
        w: (x1 - x0).max(0.0),
        h: (y1 - y0).max(0.0),
    }
}

#[derive(Clone, Copy)]
struct Edge {
    x0: f64,
    y0: f64,
    y1: f64,
    slope: f64,
    dir: i32,
}

#[derive(Default)]
struct Scratch {
    edges: Vec<Edge>,
    active: Vec<usize>,
    crossings: Vec<(f64, i32)>,
    cov: Vec<f32>,
    contours: Vec<Vec<(f64, f64)>>,
}

/// Fill the union (non-zero winding) of `contours` with `color`, inside `clip`.
fn fill_contours(
    img: &mut Image,
    contours: &[Vec<(f64, f64)>],
    color: Color,
    clip: Rect,
    s: &mut Scratch,
) {
    s.edges.clear();
    let (mut ymin, mut ymax) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut xmin, mut xmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in contours {
        for i in 0..c.len() {
            let a = c[i];
            let b = c[(i + 1) % c.len()];
            xmin = xmin.min(a.0);
            xmax = xmax.max(a.0);
            if a.1 == b.1 {
                continue;
            }
            let (top, bot, dir) = if a.1 < b.1 { (a, b, 1) } else { (b, a, -1) };
            ymin = ymin.min(top.1);
            ymax = ymax.max(bot.1);
            s.edges.push(Edge {
                x0: top.0,
                y0: top.1,
                y1: bot.1,
                slope: (bot.0 - top.0) / (bot.1 - top.1),
                dir,
            });
        }
    }
    if s.edges.is_empty() {
        return;
    }
    s.edges.sort_by(|a, b| a.y0.total_cmp(&b.y0));
    let cx0 = clip.x.max(xmin.floor());
    let cx1 = (clip.x + clip.w).min(xmax.ceil());
    if cx1 <= cx0 {
        return;
    }
    let py0 = ymin.max(clip.y).floor().max(0.0) as usize;
    let py1 = (ymax.min(clip.y + clip.h).ceil().max(0.0) as usize).min(img.h);
    let (ix0, ix1) = (cx0.floor() as usize, (cx1.ceil() as usize).min(img.w));
    s.cov.clear();
    s.cov.resize(img.w + 1, 0.0);
    s.active.clear();
    let mut next = 0;
    let weight = 1.0 / SUB as f32;
    for py in py0..py1 {
        for v in s.cov[ix0..ix1].iter_mut() {
            *v = 0.0;
        }
        for sub in 0..SUB {
            let y = py as f64 + (sub as f64 + 0.5) / SUB as f64;
            if y < clip.y || y >= clip.y + clip.h {
                continue;
            }
            while next < s.edges.len() && s.edges[next].y0 <= y {
                s.active.push(next);
                next += 1;
            }
            let edges = &s.edges;
            s.active.retain(|&i| edges[i].y1 > y);
            s.crossings.clear();
            for &i in &s.active {
                let e = &edges[i];
                if e.y0 <= y {
                    s.crossings.push((e.x0 + (y - e.y0) * e.slope, e.dir));
                }
            }
            s.crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut winding = 0;
            let mut start = 0.0;
            for &(x, d) in &s.crossings {
                let before = winding;
                winding += d;
                if before == 0 && winding != 0 {
                    start = x;
                } else if before != 0 && winding == 0 {
                    add_span(&mut s.cov, start.max(cx0), x.min(cx1), weight);
                }
            }
        }
        for x in ix0..ix1 {
            let c = s.cov[x];
            if c > 0.0 {
                img.blend(x, py, color, c);
            }
        }
    }
}

fn add_span(cov: &mut [f32], xa: f64, xb: f64, weight: f32) {
    if xb <= xa {
        return;
    }
    let ia = xa.floor() as usize;
    let ib = xb.floor() as usize;
    if ia == ib {
        cov[ia] += (xb - xa) as f32 * weight;
        return;
    }
    cov[ia] += (ia as f64 + 1.0 - xa) as f32 * weight;
    for v in &mut cov[ia + 1..ib] {
        *v += weight;
    }
    if ib < cov.len() {
        cov[ib] += (xb - ib as f64) as f32 * weight;
    }
}

fn signed_area(c: &[(f64, f64)]) -> f64 {
    (0..c.len())
        .map(|i| {
            let a = c[i];
            let b = c[(i + 1) % c.len()];
            a.0 * b.1 - b.0 * a.1
        })
        .sum::<f64>()
        / 2.0
}

fn push_oriented(out: &mut Vec<Vec<(f64, f64)>>, mut c: Vec<(f64, f64)>) {
    if signed_area(&c) < 0.0 {
        c.reverse();
    }
    out.push(c);
}

/// Split a polyline into its dashes (on, off lengths in pixels).
fn dashes(pts: &[(f64, f64)], on: f64, off: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    if on <= 0.0 {
        return out;
    }
    let period = on + off.max(0.0);
    let mut phase = 0.0; // distance into the current period
    let mut cur: Vec<(f64, f64)> = vec![pts[0]];
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let mut t = 0.0;
        while t < len {
            let drawing = phase < on;
            let to_boundary = if drawing { on - phase } else { period - phase };
            let step = to_boundary.min(len - t);
            t += step;
            phase += step;
            let p = (a.0 + (b.0 - a.0) * t / len, a.1 + (b.1 - a.1) * t / len);
            if drawing {
                cur.push(p);
            }
            if phase >= on && drawing {
                if cur.len() >= 2 {
                    out.push(std::mem::take(&mut cur));
                }
                cur.clear();
            }
            if phase >= period {
                phase -= period;
                cur = vec![p];
            }
        }
    }
    if cur.len() >= 2 && phase < on {
        out.push(cur);
    }
    out
}

fn stroke_polyline(
    img: &mut Image,
    pts: &[(f64, f64)],
    stroke: Stroke,
    clip: Rect,
    s: &mut Scratch,
) {
    let pieces = match stroke.dash {
        Some((on, off)) => dashes(pts, on, off),
        None => vec![pts.to_vec()],
    };
    let hw = stroke.width / 2.0;
    let mut contours = std::mem::take(&mut s.contours);
    contours.clear();
    for piece in &pieces {
        for w in piece.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let len = (dx * dx + dy * dy).sqrt();
            if len == 0.0 {
                continue;
            }
            let (nx, ny) = (-dy / len * hw, dx / len * hw);
            push_oriented(
                &mut contours,
                vec![
                    (a.0 + nx, a.1 + ny),
                    (b.0 + nx, b.1 + ny),
                    (b.0 - nx, b.1 - ny),
                    (a.0 - nx, a.1 - ny),
                ],
            );
        }
        if hw >= 0.75 {
            for &p in &piece[1..piece.len().saturating_sub(1)] {
                push_oriented(
                    &mut contours,
                    (0..8)
                        .map(|k| {
                            let t = k as f64 * std::f64::consts::FRAC_PI_4;
                            (p.0 + hw * t.cos(), p.1 + hw * t.sin())
                        })
                        .collect(),
                );
            }
        }
    }
    fill_contours(img, &contours, stroke.color, clip, s);
    s.contours = contours;
}

/// Exact-coverage fill of an axis-aligned rectangle [x0, x1) × [y0, y1), clipped.
fn fill_rect(img: &mut Image, x0: f64, y0: f64, x1: f64, y1: f64, color: Color, clip: Rect) {
    let x0 = x0.max(clip.x);
    let y0 = y0.max(clip.y);
    let x1 = x1.min(clip.x + clip.w);
    let y1 = y1.min(clip.y + clip.h);
    if x1 <= x0 || y1 <= y0 {
        return;
    }
    for py in (y0.floor() as usize)..(y1.ceil() as usize).min(img.h) {
        let oy = (y1.min(py as f64 + 1.0) - y0.max(py as f64)) as f32;
        for px in (x0.floor() as usize)..(x1.ceil() as usize).min(img.w) {
            let ox = (x1.min(px as f64 + 1.0) - x0.max(px as f64)) as f32;
            img.blend(px, py, color, ox * oy);
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn draw_text(
    img: &mut Image,
    pos: (f64, f64),
    text: &str,
    size: f64,
    color: Color,
    anchor: Anchor,
    vertical: bool,
    clip: Rect,
) {
    let cell = font_cell(size);
    let width = Canvas::text_width(text, size);
    let shift = match anchor {
        Anchor::Start => 0.0,
        Anchor::Middle => (width / 2.0).round(),
        Anchor::End => width,
    };
    let (bx, by) = (pos.0.round(), pos.1.round());
    for (i, ch) in text.chars().enumerate() {
        for (col, row) in font::cells(ch) {
            // u: along the text from its anchor; v: height above the baseline of the cell's top
            let u = (i * font::ADVANCE + col) as f64 * cell - shift;
            let v = (font::GLYPH_H as f64 - row as f64) * cell;
            let (x, y) = if vertical {
                (bx - v, by - u - cell)
            } else {
                (bx + u, by - v)
            };
            fill_rect(img, x, y, x + cell, y + cell, color, clip);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coverage_sum(c: &Canvas) -> f64 {
        // total darkness on a white background, in pixels of full black
        c.to_rgb()
            .chunks(3)
            .map(|p| (255.0 - f64::from(p[0])) / 255.0)
            .sum()
    }

    #[test]
    fn a_filled_square_covers_its_area() {
        // a 10.5 × 7.25 px black rectangle at fractional position: area within 1 %
        let mut c = Canvas::new(40, 30);
        c.rect(
            Rect {
                x: 3.3,
                y: 4.6,
                w: 10.5,
                h: 7.25,
            },
            Color::BLACK,
            None,
        );
        let s = coverage_sum(&c);
        assert!((s - 10.5 * 7.25).abs() / (10.5 * 7.25) < 0.01, "{s}");
    }

    #[test]
    fn a_circle_covers_pi_r_squared() {
        let mut c = Canvas::new(60, 60);
        c.circle((30.0, 30.0), 20.0, Color::BLACK, None);
        let s = coverage_sum(&c);
        // 48-gon area = 0.5·48·r²·sin(2π/48)
        let expect = 0.5 * 48.0 * 400.0 * (std::f64::consts::TAU / 48.0).sin();
        assert!((s - expect).abs() / expect < 0.01, "{s} vs {expect}");
    }

    #[test]
    fn overlapping_contours_are_a_union_not_a_sum() {
        // two strokes crossing: the crossing is not darker than either line
        let mut c = Canvas::new(50, 50);
        let st = Stroke::new(Color::BLACK.with_alpha(0.5), 6.0);
        c.polyline(&[(5.0, 25.0), (45.0, 25.0), (25.0, 5.0), (25.0, 45.0)], st);
        let rgb = c.to_rgb();
        let at = |x: usize, y: usize| rgb[(y * 50 + x) * 3];
        // one polyline with a self-crossing at (25, 25) and a joint: same shade everywhere inside
        assert_eq!(at(10, 25), at(25, 40));
        assert!((i32::from(at(25, 25)) - i32::from(at(10, 25))).abs() <= 1);
    }

    #[test]
    fn a_horizontal_line_has_its_width_in_ink() {
        let mut c = Canvas::new(100, 20);
        c.line((10.0, 10.0), (90.0, 10.0), Stroke::new(Color::BLACK, 2.0));
        let s = coverage_sum(&c);
        assert!((s - 160.0).abs() < 2.0, "{s}");
    }

    #[test]
    fn dashes_halve_the_ink() {
        let mut c = Canvas::new(120, 20);
        c.line(
            (10.0, 10.0),
            (110.0, 10.0),
            Stroke::new(Color::BLACK, 2.0).dashed(5.0, 5.0),
        );
        let s = coverage_sum(&c);
        assert!((s - 100.0).abs() < 3.0, "{s}");
    }

    #[test]
    fn clip_keeps_ink_inside() {
        let mut c = Canvas::new(40, 40);
        c.set_clip(Some(Rect {
            x: 10.0,
            y: 10.0,
            w: 20.0,
            h: 20.0,
        }));
        c.circle((20.0, 20.0), 30.0, Color::BLACK, None);
        let s = coverage_sum(&c);
        assert!((s - 400.0).abs() < 1.0, "{s}");
    }

    #[test]
    fn text_draws_the_glyph_cells() {
        // "1" has 10 inked cells; at cap height 14 px a cell is 2 × 2 px
        let mut c = Canvas::new(30, 30);
        c.text((5.0, 20.0), "1", 14.0, Color::BLACK, Anchor::Start);
        assert!((coverage_sum(&c) - 40.0).abs() < 1e-6);
        let mut v = Canvas::new(30, 30);
        v.text_vertical((20.0, 25.0), "1", 14.0, Color::BLACK, Anchor::Middle);
        assert!((coverage_sum(&v) - 40.0).abs() < 1e-6);
    }
}

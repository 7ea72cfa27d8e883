//! x–y charts: axes with ticks and grid, series clipped to the plot area, a legend.

use crate::ticks::{format_tick, nice_step, nice_ticks};
use crate::{Anchor, Canvas, Color, Item, Rect, Stroke};

/// Cap height of titles, labels and tick labels, in pixels (two font cells).
pub(crate) const TEXT_PX: f64 = 14.0;
/// Cap height of tick labels and legend entries (two cells as well: one cell, 7 px, is too small to read).
pub(crate) const SMALL_PX: f64 = 14.0;

/// One axis: label (with its unit) and the data range shown.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub label: String,
    pub min: f64,
    pub max: f64,
}

impl Axis {
    pub fn new(label: &str, min: f64, max: f64) -> Self {
        let (min, max) = sane_range(min, max);
        Axis {
            label: label.to_string(),
            min,
            max,
        }
    }
    /// A range covering every finite value with 5 % padding on each side.
    pub fn fit(label: &str, values: impl IntoIterator<Item = f64>) -> Self {
        let Some((lo, hi)) = finite_range(values) else {
            return Axis::new(label, 0.0, 1.0);
        };
        let pad = 0.05 * (hi - lo);
        Axis::new(label, lo - pad, hi + pad)
    }
    /// Like [`Axis::fit`] but starting at zero (for costs, counts, distances).
    pub fn from_zero(label: &str, values: impl IntoIterator<Item = f64>) -> Self {
        let (lo, hi) = finite_range(values).unwrap_or((0.0, 1.0));
        Axis::new(label, lo.min(0.0), hi.max(0.0) * 1.05)
    }
}

fn finite_range(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    (lo <= hi).then_some((lo, hi))
}

/// A finite, increasing range: a degenerate one is widened by ±1 (or ±|v|/10).
fn sane_range(min: f64, max: f64) -> (f64, f64) {
    match (min.is_finite(), max.is_finite()) {
        (true, true) if max > min => (min, max),
        (true, true) => {
            let d = if min == 0.0 { 1.0 } else { min.abs() / 10.0 };
            (min - d, min + d)
        }
        _ => (0.0, 1.0),
    }
}

#[derive(Debug, Clone)]
pub(crate) enum Swatch {
    Line(Stroke),
    Fill(Color),
    Marker(Color),
}

/// Legend entries, drawn as a framed box.
#[derive(Debug, Clone, Default)]
pub(crate) struct Legend {
    entries: Vec<(String, Swatch)>,
}

impl Legend {
    pub(crate) fn add(&mut self, label: Option<&str>, swatch: Swatch) {
        if let Some(l) = label {
            self.entries.push((l.to_string(), swatch));
        }
    }
    /// Width of the drawn box in pixels (0 without entries).
    pub(crate) fn width(&self) -> f64 {
        if self.entries.is_empty() {
            return 0.0;
        }
        let text_w = self
            .entries
            .iter()
            .map(|(l, _)| Canvas::text_width(l, SMALL_PX))
            .fold(0.0, f64::max);
        8.0 + 24.0 + 6.0 + text_w + 8.0
    }

    /// Draw with the box's top-right corner at `(right, top)`.
    pub(crate) fn draw(&self, c: &mut Canvas, right: f64, top: f64) {
        if self.entries.is_empty() {
            return;
        }
        let row = SMALL_PX + 8.0;
        let w = self.width();
        let h = 6.0 + row * self.entries.len() as f64;
        let x = right - w;
        c.rect(
            Rect { x, y: top, w, h },
            Color::WHITE.with_alpha(0.85),
            Some(Stroke::new(Color::GREY, 1.0)),
        );
        for (i, (label, sw)) in self.entries.iter().enumerate() {
            let mid = top + 3.0 + row * (i as f64 + 0.5);
            match sw {
                Swatch::Line(s) => c.line((x + 8.0, mid), (x + 32.0, mid), *s),
                Swatch::Fill(col) => c.rect(
                    Rect {
                        x: x + 8.0,
                        y: mid - 6.0,
                        w: 24.0,
                        h: 12.0,
                    },
                    *col,
                    None,
                ),
                Swatch::Marker(col) => c.circle((x + 20.0, mid), 4.0, *col, None),
            }
            c.text(
                (x + 38.0, mid + SMALL_PX / 2.0),
                label,
                SMALL_PX,
                Color::BLACK,
                Anchor::Start,
            );
        }
    }
}

/// An x–y chart. Set the ranges (and [`Chart::equal_aspect`]) first, then add series in data
/// coordinates, then [`Chart::finish`] into a [`Canvas`].
#[derive(Debug, Clone)]
pub struct Chart {
    width: u32,
    height: u32,
    title: String,
    x: Axis,
    y: Axis,
    area: Rect,
    series: Vec<(Item, Option<Rect>)>,
    legend: Legend,
}

impl Chart {
    pub fn new(width: u32, height: u32, title: &str, x: Axis, y: Axis) -> Self {
        let mut c = Chart {
            width,
            height,
            title: title.to_string(),
            x,
            y,
            area: Rect {
                x: 0.0,
                y: 0.0,
                w: 1.0,
                h: 1.0,
            },
            series: Vec::new(),
            legend: Legend::default(),
        };
        c.layout();
        c
    }

    fn y_ticks(&self) -> (Vec<f64>, f64) {
        let target = ((f64::from(self.height) - 100.0) / 60.0).clamp(2.0, 10.0) as usize;
        (
            nice_ticks(self.y.min, self.y.max, target),
            nice_step(self.y.min, self.y.max, target),
        )
    }

    fn x_ticks(&self) -> (Vec<f64>, f64) {
        let target = ((f64::from(self.width) - 120.0) / 100.0).clamp(2.0, 10.0) as usize;
        (
            nice_ticks(self.x.min, self.x.max, target),
            nice_step(self.x.min, self.x.max, target),
        )
    }

    /// Margins from the widest y tick label.
    fn layout(&mut self) {
        let (ticks, step) = self.y_ticks();
        let label_w = ticks
            .iter()
            .map(|v| Canvas::text_width(&format_tick(*v, step), SMALL_PX))
            .fold(0.0, f64::max);
        let left = label_w + 14.0 + TEXT_PX + 18.0;
        // room for half of the last x tick label, which is centred on the right edge
        let (xt, xs) = self.x_ticks();
        let last_w = xt
            .last()
            .map_or(0.0, |v| Canvas::text_width(&format_tick(*v, xs), SMALL_PX));
        let right = (last_w / 2.0 + 6.0).max(20.0);
        let (top, bottom) = (TEXT_PX + 22.0, SMALL_PX + TEXT_PX + 34.0);
        self.area = Rect {
            x: left,
            y: top,
            w: (f64::from(self.width) - left - right).max(1.0),
            h: (f64::from(self.height) - top - bottom).max(1.0),
        };
    }

    /// The plot area in pixels.
    pub fn area(&self) -> Rect {
        self.area
    }

    /// Widen the x or the y range so that one data unit has the same length on both axes (tracks
    /// and maps). Call before adding series.
    pub fn equal_aspect(&mut self) {
        let sx = self.area.w / (self.x.max - self.x.min);
        let sy = self.area.h / (self.y.max - self.y.min);
        if sx > sy {
            let half = self.area.w / sy / 2.0;
            let mid = (self.x.min + self.x.max) / 2.0;
            self.x.min = mid - half;
            self.x.max = mid + half;
        } else {
            let half = self.area.h / sx / 2.0;
            let mid = (self.y.min + self.y.max) / 2.0;
            self.y.min = mid - half;
            self.y.max = mid + half;
        }
        self.layout();
    }

    /// Data point to pixel.
    pub fn to_px(&self, p: (f64, f64)) -> (f64, f64) {
        let a = self.area;
        (
            a.x + (p.0 - self.x.min) / (self.x.max - self.x.min) * a.w,
            a.y + (1.0 - (p.1 - self.y.min) / (self.y.max - self.y.min)) * a.h,
        )
    }

    fn mapped(&self, pts: &[(f64, f64)]) -> Vec<(f64, f64)> {
        pts.iter().map(|&p| self.to_px(p)).collect()
    }

    fn push_from(&mut self, scratch: Canvas) {
        self.series.extend(scratch.items);
    }

    fn scratch(&self) -> Canvas {
        let mut c = Canvas::new(self.width, self.height);
        c.set_clip(Some(self.area));
        c
    }

    /// A solid line of `width` px.
    pub fn line(&mut self, pts: &[(f64, f64)], color: Color, width: f64, label: Option<&str>) {
        self.line_styled(pts, Stroke::new(color, width), label);
    }

    pub fn line_styled(&mut self, pts: &[(f64, f64)], stroke: Stroke, label: Option<&str>) {
        let mut c = self.scratch();
        c.polyline(&self.mapped(pts), stroke);
        self.push_from(c);
        self.legend.add(label, Swatch::Line(stroke));
    }

    /// A filled region (non-zero rule).
    pub fn fill(&mut self, pts: &[(f64, f64)], color: Color, label: Option<&str>) {
        let mut c = self.scratch();
        c.polygon(&self.mapped(pts), color, None);
        self.push_from(c);
        self.legend.add(label, Swatch::Fill(color));
    }

    /// Round markers of `radius` px.
    pub fn markers(&mut self, pts: &[(f64, f64)], color: Color, radius: f64, label: Option<&str>) {
        let mut c = self.scratch();
        for p in self.mapped(pts) {
            if p.0.is_finite() && p.1.is_finite() {
                c.circle(p, radius, color, None);
            }
        }
        self.push_from(c);
        self.legend.add(label, Swatch::Marker(color));
    }

    /// Text at a data point.
    pub fn annotate(&mut self, at: (f64, f64), text: &str, color: Color) {
        let mut c = self.scratch();
        c.text(self.to_px(at), text, SMALL_PX, color, Anchor::Start);
        self.push_from(c);
    }

    /// Axes, grid, series, frame, ticks, labels, title and legend, in that order.
    pub fn finish(self) -> Canvas {
        let mut c = Canvas::new(self.width, self.height);
        let a = self.area;
        let (xt, xs) = self.x_ticks();
        let (yt, ys) = self.y_ticks();
        let grid = Stroke::new(Color::LIGHT_GREY, 1.0);
        for &v in &xt {
            let x = self.to_px((v, self.y.min)).0;
            c.line((x, a.y), (x, a.y + a.h), grid);
        }
        for &v in &yt {
            let y = self.to_px((self.x.min, v)).1;
            c.line((a.x, y), (a.x + a.w, y), grid);
        }
        c.items.extend(self.series.iter().cloned());
        let frame = Stroke::new(Color::BLACK, 1.0);
        c.polyline(
            &[
                (a.x, a.y),
                (a.x + a.w, a.y),
                (a.x + a.w, a.y + a.h),
                (a.x, a.y + a.h),
                (a.x, a.y),
            ],
            frame,
        );
        for &v in &xt {
            let x = self.to_px((v, self.y.min)).0;
            c.line((x, a.y + a.h), (x, a.y + a.h + 5.0), frame);
            c.text(
                (x, a.y + a.h + 10.0 + SMALL_PX),
                &format_tick(v, xs),
                SMALL_PX,
                Color::BLACK,
                Anchor::Middle,
            );
        }
        for &v in &yt {
            let y = self.to_px((self.x.min, v)).1;
            c.line((a.x - 5.0, y), (a.x, y), frame);
            c.text(
                (a.x - 9.0, y + SMALL_PX / 2.0),
                &format_tick(v, ys),
                SMALL_PX,
                Color::BLACK,
                Anchor::End,
            );
        }
        c.text(
            (a.x + a.w / 2.0, f64::from(self.height) - 8.0),
            &self.x.label,
            TEXT_PX,
            Color::BLACK,
            Anchor::Middle,
        );
        c.text_vertical(
            (8.0 + TEXT_PX, a.y + a.h / 2.0),
            &self.y.label,
            TEXT_PX,
            Color::BLACK,
            Anchor::Middle,
        );
        c.text(
            (a.x + a.w / 2.0, 8.0 + TEXT_PX),
            &self.title,
            TEXT_PX,
            Color::BLACK,
            Anchor::Middle,
        );
        self.legend.draw(&mut c, a.x + a.w - 6.0, a.y + 6.0);
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_maps_onto_the_plot_area() {
        let ch = Chart::new(
            600,
            400,
            "t",
            Axis::new("x", 0.0, 10.0),
            Axis::new("y", -1.0, 1.0),
        );
        let a = ch.area();
        assert_eq!(ch.to_px((0.0, -1.0)), (a.x, a.y + a.h));
        assert_eq!(ch.to_px((10.0, 1.0)), (a.x + a.w, a.y));
    }

    #[test]
    fn equal_aspect_gives_one_scale() {
        let mut ch = Chart::new(
            800,
            400,
            "track",
            Axis::new("east (m)", 0.0, 100.0),
            Axis::new("north (m)", 0.0, 100.0),
        );
        ch.equal_aspect();
        let (x0, y0) = ch.to_px((0.0, 0.0));
        let (x1, y1) = ch.to_px((50.0, 50.0));
        assert!(((x1 - x0) - (y0 - y1)).abs() < 1e-9);
        // the original range stays visible
        let a = ch.area();
        assert!(x0 >= a.x - 1e-9 && y0 <= a.y + a.h + 1e-9);
    }

    #[test]
    fn degenerate_ranges_are_widened() {
        let a = Axis::fit("v", [3.0, 3.0, f64::NAN]);
        assert!(a.min < 3.0 && a.max > 3.0);
        let b = Axis::fit("v", []);
        assert_eq!((b.min, b.max), (0.0, 1.0));
        let z = Axis::from_zero("cost", [5.0, 10.0]);
        assert_eq!(z.min, 0.0);
        assert!(z.max > 10.0);
    }

    #[test]
    fn a_chart_renders_series_legend_and_labels() {
        let mut ch = Chart::new(
            640,
            400,
            "Best cost vs evaluations",
            Axis::new("evaluations", 0.0, 1000.0),
            Axis::from_zero("cost", [12000.0]),
        );
        ch.line(
            &[(0.0, 12000.0), (500.0, 4000.0), (1000.0, 3000.0)],
            Color::BLUE,
            2.0,
            Some("portfolio"),
        );
        ch.fill(
            &[(0.0, 0.0), (100.0, 0.0), (100.0, 1000.0)],
            Color::GREEN.with_alpha(0.3),
            Some("region"),
        );
        ch.markers(&[(1000.0, 3000.0)], Color::RED, 4.0, Some("best"));
        let canvas = ch.finish();
        let svg = canvas.to_svg();
        for s in [
            "Best cost vs evaluations",
            "evaluations",
            ">cost<",
            "portfolio",
            ">10000<",
            ">400<",
        ] {
            assert!(svg.contains(s), "missing {s}");
        }
        let png = canvas.to_png().unwrap();
        assert!(png.len() > 1000);
        // the blue series is drawn somewhere in the raster
        let rgb = canvas.to_rgb();
        assert!(rgb.chunks(3).any(|p| p == [31, 119, 180]));
    }
}

//! Compass-rose charts: angle clockwise from north (up), radius outwards, for quantities given by
//! direction such as a limiting wind speed against the direction the wind comes from.

use crate::chart::{Legend, Swatch, SMALL_PX, TEXT_PX};
use crate::ticks::{format_tick, nice_step, nice_ticks};
use crate::{Anchor, Canvas, Color, Item, Stroke};

/// A polar chart of radius 0..`r_max`. Add series as (angle_deg, r) pairs, then [`Polar::finish`].
#[derive(Debug, Clone)]
pub struct Polar {
    size: u32,
    title: String,
    r_label: String,
    r_max: f64,
    center: (f64, f64),
    radius_px: f64,
    series: Vec<(Item, Option<crate::Rect>)>,
    legend: Legend,
}

impl Polar {
    /// A square chart of `size` px; `r_label` names the radius and its unit.
    pub fn new(size: u32, title: &str, r_label: &str, r_max: f64) -> Self {
        let s = f64::from(size);
        let top = TEXT_PX + 24.0;
        let bottom = TEXT_PX + 20.0;
        let radius_px = ((s - top - bottom) / 2.0 - SMALL_PX - 12.0).max(1.0);
        Polar {
            size,
            title: title.to_string(),
            r_label: r_label.to_string(),
            r_max: if r_max.is_finite() && r_max > 0.0 {
                r_max
            } else {
                1.0
            },
            center: (s / 2.0, top + (s - top - bottom) / 2.0),
            radius_px,
            series: Vec::new(),
            legend: Legend::default(),
        }
    }

    /// (angle clockwise from north in degrees, radius) to pixel.
    pub fn to_px(&self, angle_deg: f64, r: f64) -> (f64, f64) {
        let t = angle_deg.to_radians();
        let rr = r / self.r_max * self.radius_px;
        (self.center.0 + rr * t.sin(), self.center.1 - rr * t.cos())
    }

    fn mapped(&self, pts: &[(f64, f64)]) -> Vec<(f64, f64)> {
        pts.iter().map(|&(a, r)| self.to_px(a, r)).collect()
    }

    pub fn line(&mut self, pts: &[(f64, f64)], color: Color, width: f64, label: Option<&str>) {
        let stroke = Stroke::new(color, width);
        let mut c = Canvas::new(self.size, self.size);
        c.polyline(&self.mapped(pts), stroke);
        self.series.extend(c.items);
        self.legend.add(label, Swatch::Line(stroke));
    }

    /// A filled region bounded by (angle, r) points, e.g. the in-lane region out to the limit.
    pub fn fill(&mut self, pts: &[(f64, f64)], color: Color, label: Option<&str>) {
        let mut c = Canvas::new(self.size, self.size);
        c.polygon(&self.mapped(pts), color, None);
        self.series.extend(c.items);
        self.legend.add(label, Swatch::Fill(color));
    }

    pub fn markers(&mut self, pts: &[(f64, f64)], color: Color, radius: f64, label: Option<&str>) {
        let mut c = Canvas::new(self.size, self.size);
        for p in self.mapped(pts) {
            if p.0.is_finite() && p.1.is_finite() {
                c.circle(p, radius, color, None);
            }
        }
        self.series.extend(c.items);
        self.legend.add(label, Swatch::Marker(color));
    }

    /// Rings with radius labels, spokes every 30° (N, E, S, W named), series, title, and the
    /// legend in a column to the right of the rose (the canvas grows by its width).
    pub fn finish(self) -> Canvas {
        let legend_w = self.legend.width();
        let width = if legend_w > 0.0 {
            self.size + (legend_w + 12.0).ceil() as u32
        } else {
            self.size
        };
        let mut c = Canvas::new(width, self.size);
        let grid = Stroke::new(Color::LIGHT_GREY, 1.0);
        let ticks: Vec<f64> = nice_ticks(0.0, self.r_max, 4)
            .into_iter()
            .filter(|v| *v > 0.0)
            .collect();
        let step = nice_step(0.0, self.r_max, 4);
        let ring = |r: f64| -> Vec<(f64, f64)> {
            (0..=96)
                .map(|k| self.to_px(f64::from(k) * 3.75, r))
                .collect()
        };
        for &r in &ticks {
            c.polyline(&ring(r), grid);
        }
        for k in 0..12 {
            let a = f64::from(k) * 30.0;
            c.line(self.to_px(a, 0.0), self.to_px(a, self.r_max), grid);
        }
        c.items.extend(self.series.iter().cloned());
        c.polyline(&ring(self.r_max), Stroke::new(Color::BLACK, 1.0));
        for &r in &ticks {
            let (x, y) = self.to_px(22.5, r);
            c.text(
                (x + 3.0, y),
                &format_tick(r, step),
                SMALL_PX,
                Color::GREY,
                Anchor::Start,
            );
        }
        for k in 0..12 {
            let a = f64::from(k) * 30.0;
            let label = match k {
                0 => "N".to_string(),
                3 => "E".to_string(),
                6 => "S".to_string(),
                9 => "W".to_string(),
                _ => format!("{}°", k * 30),
            };
            let (x, y) = self.to_px(a, self.r_max * (1.0 + (SMALL_PX + 4.0) / self.radius_px));
            c.text(
                (x, y + SMALL_PX / 2.0),
                &label,
                SMALL_PX,
                Color::BLACK,
                Anchor::Middle,
            );
        }
        c.text(
            (f64::from(self.size) / 2.0, 8.0 + TEXT_PX),
            &self.title,
            TEXT_PX,
            Color::BLACK,
            Anchor::Middle,
        );
        c.text(
            (f64::from(self.size) / 2.0, f64::from(self.size) - 8.0),
            &format!("radius: {}", self.r_label),
            TEXT_PX,
            Color::BLACK,
            Anchor::Middle,
        );
        self.legend
            .draw(&mut c, f64::from(width) - 6.0, 6.0 + TEXT_PX + 16.0);
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compass_angles_go_clockwise_from_north() {
        let p = Polar::new(500, "t", "wind (kn)", 40.0);
        let c = p.to_px(0.0, 0.0);
        let n = p.to_px(0.0, 40.0);
        let e = p.to_px(90.0, 40.0);
        assert!((n.0 - c.0).abs() < 1e-9 && n.1 < c.1, "north is up");
        assert!(e.0 > c.0 && (e.1 - c.1).abs() < 1e-9, "east is right");
        let half = p.to_px(180.0, 20.0);
        assert!(((half.1 - c.1) - (c.1 - n.1) / 2.0).abs() < 1e-9);
    }

    #[test]
    fn a_polar_chart_renders() {
        let mut p = Polar::new(480, "Limiting wind", "wind speed (kn)", 50.0);
        let pts: Vec<(f64, f64)> = (0..=12).map(|k| (f64::from(k) * 30.0, 30.0)).collect();
        p.fill(&pts, Color::GREEN.with_alpha(0.3), Some("in lane"));
        p.line(&pts, Color::GREEN, 2.0, Some("limit"));
        let c = p.finish();
        let svg = c.to_svg();
        for s in [">N<", ">E<", ">30°<", "in lane", "radius: wind speed (kn)"] {
            assert!(svg.contains(s), "missing {s}");
        }
        assert!(c.to_png().unwrap().len() > 1000);
    }
}

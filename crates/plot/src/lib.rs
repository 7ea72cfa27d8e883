//! Charts for shiproute's outputs, written as SVG or PNG without a plotting dependency.
//!
//! The pipeline is plain data: a [`Canvas`] is a display list of shapes in pixel coordinates
//! (origin top left, y down); [`Chart`] (x–y axes) and [`Polar`] (compass-rose axes, angles
//! clockwise from north) map data onto a canvas and draw their axes, ticks, grid and legend.
//! [`Canvas::to_svg`] writes the list as SVG text; [`Canvas::to_png`] rasterises it with the
//! crate's own anti-aliased scan-line filler and built-in 5 × 7 bitmap font, and encodes it with
//! the `png` crate. Nothing here touches a file: callers write the bytes (atomically) themselves.
//!
//! ```
//! use plot::{Axis, Chart, Color};
//! let mut chart = Chart::new(640, 400, "Cost vs evaluations",
//!     Axis::new("evaluations", 0.0, 100.0), Axis::new("cost", 0.0, 10.0));
//! chart.line(&[(0.0, 9.0), (50.0, 4.0), (100.0, 3.5)], Color::BLUE, 2.0, Some("HJ"));
//! let png = chart.finish().to_png().unwrap();
//! assert_eq!(&png[1..4], b"PNG");
//! ```

mod chart;
mod font;
mod polar;
mod raster;
mod svg;
mod ticks;

pub use chart::{Axis, Chart};
pub use polar::Polar;
pub use ticks::{format_tick, nice_step, nice_ticks};

/// A colour with straight (not premultiplied) alpha.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Color {
    pub r: u8,
    pub g: u8,
    pub b: u8,
    pub a: u8,
}

impl Color {
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Color { r, g, b, a: 255 }
    }
    /// The same colour with opacity `alpha` in [0, 1].
    pub fn with_alpha(self, alpha: f64) -> Self {
        Color {
            a: (alpha.clamp(0.0, 1.0) * 255.0).round() as u8,
            ..self
        }
    }
    pub const WHITE: Color = Color::rgb(255, 255, 255);
    pub const BLACK: Color = Color::rgb(0, 0, 0);
    pub const GREY: Color = Color::rgb(128, 128, 128);
    pub const LIGHT_GREY: Color = Color::rgb(225, 225, 225);
    pub const BLUE: Color = Color::rgb(31, 119, 180);
    pub const ORANGE: Color = Color::rgb(255, 127, 14);
    pub const GREEN: Color = Color::rgb(44, 160, 44);
    pub const RED: Color = Color::rgb(214, 39, 40);
    pub const PURPLE: Color = Color::rgb(148, 103, 189);
    pub const BROWN: Color = Color::rgb(140, 86, 75);

    /// A qualitative palette of ten colours for series `i` (wraps around).
    pub fn series(i: usize) -> Color {
        const P: [Color; 10] = [
            Color::BLUE,
            Color::ORANGE,
            Color::GREEN,
            Color::RED,
            Color::PURPLE,
            Color::BROWN,
            Color::rgb(227, 119, 194),
            Color::rgb(127, 127, 127),
            Color::rgb(188, 189, 34),
            Color::rgb(23, 190, 207),
        ];
        P[i % P.len()]
    }

    fn svg(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }
}

/// How a line is drawn: colour, width in pixels, and an optional dash pattern (on, off) in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    pub color: Color,
    pub width: f64,
    pub dash: Option<(f64, f64)>,
}

impl Stroke {
    pub fn new(color: Color, width: f64) -> Self {
        Stroke {
            color,
            width,
            dash: None,
        }
    }
    pub fn dashed(self, on: f64, off: f64) -> Self {
        Stroke {
            dash: Some((on, off)),
            ..self
        }
    }
}

/// Horizontal anchoring of a text item at its position.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

/// An axis-aligned rectangle in pixels (x, y of the top-left corner, width, height).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

/// One entry of the display list.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Item {
    /// An open polyline (broken at non-finite points by the caller).
    Line {
        pts: Vec<(f64, f64)>,
        stroke: Stroke,
    },
    /// A filled polygon (non-zero winding rule), optionally outlined.
    Fill {
        pts: Vec<(f64, f64)>,
        fill: Color,
        stroke: Option<Stroke>,
    },
    /// Text whose baseline-left (for `Anchor::Start`) is at `pos`; `size` is the cap height in
    /// pixels (the bitmap font scales in whole cells of `size / 7`); `vertical` turns it 90° anticlockwise.
    Text {
        pos: (f64, f64),
        text: String,
        size: f64,
        color: Color,
        anchor: Anchor,
        vertical: bool,
    },
}

/// A display list with an optional clip rectangle per item.
#[derive(Debug, Clone, PartialEq)]
pub struct Canvas {
    width: u32,
    height: u32,
    background: Color,
    items: Vec<(Item, Option<Rect>)>,
    clip: Option<Rect>,
}

/// Why a canvas could not be encoded.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error("image size {width} x {height} px is outside 1..=8192 px per side")]
    Size { width: u32, height: u32 },
    #[error("PNG encoding failed: {0}")]
    Png(#[from] png::EncodingError),
}

/// Largest side of a canvas in pixels (keeps a raster at most 256 MiB).
pub const MAX_SIDE_PX: u32 = 8192;

impl Canvas {
    /// An empty canvas of `width` × `height` pixels on a white background.
    pub fn new(width: u32, height: u32) -> Self {
        Canvas {
            width,
            height,
            background: Color::WHITE,
            items: Vec::new(),
            clip: None,
        }
    }
    pub fn width(&self) -> u32 {
        self.width
    }
    pub fn height(&self) -> u32 {
        self.height
    }
    pub fn set_background(&mut self, c: Color) {
        self.background = c;
    }
    /// Clip the items added from now on to `r` (`None` clears the clip).
    pub fn set_clip(&mut self, r: Option<Rect>) {
        self.clip = r;
    }
    /// A polyline through `pts`; a non-finite point breaks it into separate pieces.
    pub fn polyline(&mut self, pts: &[(f64, f64)], stroke: Stroke) {
        for piece in finite_pieces(pts) {
            if piece.len() >= 2 && stroke.width > 0.0 {
                self.items
                    .push((Item::Line { pts: piece, stroke }, self.clip));
            }
        }
    }
    pub fn line(&mut self, a: (f64, f64), b: (f64, f64), stroke: Stroke) {
        self.polyline(&[a, b], stroke);
    }
    /// A filled polygon (closed implicitly); non-finite points are dropped.
    pub fn polygon(&mut self, pts: &[(f64, f64)], fill: Color, stroke: Option<Stroke>) {
        let pts: Vec<(f64, f64)> = pts
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        if pts.len() >= 3 {
            self.items
                .push((Item::Fill { pts, fill, stroke }, self.clip));
        }
    }
    pub fn rect(&mut self, r: Rect, fill: Color, stroke: Option<Stroke>) {
        let pts = [
            (r.x, r.y),
            (r.x + r.w, r.y),
            (r.x + r.w, r.y + r.h),
            (r.x, r.y + r.h),
        ];
        self.polygon(&pts, fill, stroke);
    }
    /// A circle of radius `r` pixels, as a 48-gon.
    pub fn circle(&mut self, c: (f64, f64), r: f64, fill: Color, stroke: Option<Stroke>) {
        let pts: Vec<(f64, f64)> = (0..48)
            .map(|i| {
                let t = i as f64 * std::f64::consts::TAU / 48.0;
                (c.0 + r * t.cos(), c.1 + r * t.sin())
            })
            .collect();
        self.polygon(&pts, fill, stroke);
    }
    /// Text at `pos` (see [`Anchor`]); `size` is the cap height in pixels.
    pub fn text(&mut self, pos: (f64, f64), text: &str, size: f64, color: Color, anchor: Anchor) {
        self.push_text(pos, text, size, color, anchor, false);
    }
    /// Text turned 90° anticlockwise (reading upwards), anchored along its own direction.
    pub fn text_vertical(
        &mut self,
        pos: (f64, f64),
        text: &str,
        size: f64,
        color: Color,
        anchor: Anchor,
    ) {
        self.push_text(pos, text, size, color, anchor, true);
    }
    fn push_text(
        &mut self,
        pos: (f64, f64),
        text: &str,
        size: f64,
        color: Color,
        anchor: Anchor,
        vertical: bool,
    ) {
        if !text.is_empty() && pos.0.is_finite() && pos.1.is_finite() {
            self.items.push((
                Item::Text {
                    pos,
                    text: text.to_string(),
                    size,
                    color,
                    anchor,
                    vertical,
                },
                self.clip,
            ));
        }
    }
    /// Width in pixels the bitmap font gives `text` at cap height `size` (the PNG's layout; the
    /// SVG uses a monospace font of about the same advance).
    pub fn text_width(text: &str, size: f64) -> f64 {
        let cell = font_cell(size);
        let n = text.chars().count();
        if n == 0 {
            0.0
        } else {
            (n * font::ADVANCE - 1) as f64 * cell
        }
    }

    /// The canvas as an SVG document.
    pub fn to_svg(&self) -> String {
        svg::render(self)
    }

    /// The canvas rasterised and encoded as an 8-bit RGB PNG.
    pub fn to_png(&self) -> Result<Vec<u8>, PlotError> {
        let (w, h) = (self.width, self.height);
        if w == 0 || h == 0 || w > MAX_SIDE_PX || h > MAX_SIDE_PX {
            return Err(PlotError::Size {
                width: w,
                height: h,
            });
        }
        let rgb = raster::render(self);
        let mut out = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut out, w, h);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            let mut writer = enc.write_header()?;
            writer.write_image_data(&rgb)?;
            writer.finish()?;
        }
        Ok(out)
    }

    /// The raw RGB raster (row-major, 3 bytes per pixel), for tests and callers that encode
    /// images themselves.
    pub fn to_rgb(&self) -> Vec<u8> {
        raster::render(self)
    }
}

/// Size of one font cell in pixels for cap height `size` (whole pixels so the glyphs stay crisp).
pub(crate) fn font_cell(size: f64) -> f64 {
    (size / font::GLYPH_H as f64).round().max(1.0)
}

fn finite_pieces(pts: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for &p in pts {
        if p.0.is_finite() && p.1.is_finite() {
            out.last_mut().expect("never empty").push(p);
        } else if !out.last().expect("never empty").is_empty() {
            out.push(Vec::new());
        }
    }
    out.retain(|p| !p.is_empty());
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_points_split_a_polyline() {
        let mut c = Canvas::new(10, 10);
        c.polyline(
            &[
                (0.0, 0.0),
                (1.0, 1.0),
                (f64::NAN, 0.0),
                (2.0, 2.0),
                (3.0, 3.0),
            ],
            Stroke::new(Color::BLACK, 1.0),
        );
        assert_eq!(c.items.len(), 2);
    }

    #[test]
    fn png_rejects_empty_and_huge_canvases() {
        assert!(matches!(
            Canvas::new(0, 10).to_png(),
            Err(PlotError::Size { .. })
        ));
        assert!(matches!(
            Canvas::new(10, MAX_SIDE_PX + 1).to_png(),
            Err(PlotError::Size { .. })
        ));
    }

    #[test]
    fn png_header_and_size_round_trip() {
        let mut c = Canvas::new(37, 21);
        c.rect(
            Rect {
                x: 5.0,
                y: 5.0,
                w: 10.0,
                h: 5.0,
            },
            Color::RED,
            None,
        );
        let png = c.to_png().unwrap();
        let dec = png::Decoder::new(std::io::Cursor::new(png));
        let mut reader = dec.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (37, 21));
        // pixel (7, 7) is inside the red rectangle, (1, 1) is background
        let px = |x: usize, y: usize| &buf[(y * 37 + x) * 3..(y * 37 + x) * 3 + 3];
        assert_eq!(px(7, 7), &[214, 39, 40]);
        assert_eq!(px(1, 1), &[255, 255, 255]);
    }
}

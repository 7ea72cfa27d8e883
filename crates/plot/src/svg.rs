//! SVG writer for the display list (clip rectangles become `clipPath`s).

use std::fmt::Write;

use crate::{Anchor, Canvas, Color, Item, Rect, Stroke};

fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn points(pts: &[(f64, f64)]) -> String {
    let mut s = String::with_capacity(pts.len() * 12);
    for (i, p) in pts.iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        let _ = write!(s, "{},{}", num(p.0), num(p.1));
    }
    s
}

fn opacity(attr: &str, c: Color) -> String {
    if c.a == 255 {
        String::new()
    } else {
        format!(" {attr}=\"{}\"", num(f64::from(c.a) / 255.0))
    }
}

fn stroke_attrs(s: &Stroke) -> String {
    let mut a = format!(
        " stroke=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\"{}",
        s.color.svg(),
        num(s.width),
        opacity("stroke-opacity", s.color)
    );
    if let Some((on, off)) = s.dash {
        let _ = write!(a, " stroke-dasharray=\"{},{}\"", num(on), num(off));
    }
    a
}

pub(crate) fn render(c: &Canvas) -> String {
    let mut clips: Vec<Rect> = Vec::new();
    for (_, clip) in &c.items {
        if let Some(r) = clip {
            if !clips.contains(r) {
                clips.push(*r);
            }
        }
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">",
        w = c.width,
        h = c.height
    );
    if !clips.is_empty() {
        s.push_str("<defs>\n");
        for (i, r) in clips.iter().enumerate() {
            let _ = writeln!(
                s,
                "<clipPath id=\"clip{i}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
                num(r.x),
                num(r.y),
                num(r.w),
                num(r.h)
            );
        }
        s.push_str("</defs>\n");
    }
    let _ = writeln!(
        s,
        "<rect width=\"100%\" height=\"100%\" fill=\"{}\"/>",
        c.background.svg()
    );
    for (item, clip) in &c.items {
        let clip_attr = clip
            .and_then(|r| clips.iter().position(|x| *x == r))
            .map(|i| format!(" clip-path=\"url(#clip{i})\""))
            .unwrap_or_default();
        match item {
            Item::Line { pts, stroke } => {
                let _ = writeln!(
                    s,
                    "<polyline points=\"{}\" fill=\"none\"{}{clip_attr}/>",
                    points(pts),
                    stroke_attrs(stroke)
                );
            }
            Item::Fill { pts, fill, stroke } => {
                let st = stroke.as_ref().map(stroke_attrs).unwrap_or_default();
                let _ = writeln!(
                    s,
                    "<polygon points=\"{}\" fill=\"{}\"{}{st}{clip_attr}/>",
                    points(pts),
                    fill.svg(),
                    opacity("fill-opacity", *fill)
                );
            }
            Item::Text {
                pos,
                text,
                size,
                color,
                anchor,
                vertical,
            } => {
                let anchor = match anchor {
                    Anchor::Start => "start",
                    Anchor::Middle => "middle",
                    Anchor::End => "end",
                };
                let rotate = if *vertical {
                    format!(" transform=\"rotate(-90 {} {})\"", num(pos.0), num(pos.1))
                } else {
                    String::new()
                };
                // a monospace font's cap height is about 0.7 of its size
                let _ = writeln!(
                    s,
                    "<text x=\"{}\" y=\"{}\" font-family=\"monospace\" font-size=\"{}\" text-anchor=\"{anchor}\" fill=\"{}\"{}{rotate}{clip_attr}>{}</text>",
                    num(pos.0),
                    num(pos.1),
                    num(size / 0.7),
                    color.svg(),
                    opacity("fill-opacity", *color),
                    escape(text)
                );
            }
        }
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use crate::{Canvas, Color, Rect, Stroke};

    #[test]
    fn svg_has_each_item_and_escapes_text() {
        let mut c = Canvas::new(100, 50);
        c.set_clip(Some(Rect {
            x: 1.0,
            y: 2.0,
            w: 50.0,
            h: 40.0,
        }));
        c.polyline(
            &[(0.0, 0.0), (10.5, 20.25)],
            Stroke::new(Color::RED, 1.5).dashed(4.0, 2.0),
        );
        c.set_clip(None);
        c.polygon(
            &[(0.0, 0.0), (5.0, 0.0), (5.0, 5.0)],
            Color::BLUE.with_alpha(0.5),
            None,
        );
        c.text(
            (3.0, 4.0),
            "a < b & c",
            14.0,
            Color::BLACK,
            crate::Anchor::End,
        );
        let s = c.to_svg();
        assert!(s.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\""));
        assert!(
            s.contains("<clipPath id=\"clip0\"><rect x=\"1\" y=\"2\" width=\"50\" height=\"40\"/>")
        );
        assert!(s.contains("points=\"0,0 10.5,20.25\""));
        assert!(s.contains("stroke-dasharray=\"4,2\""));
        assert!(s.contains("clip-path=\"url(#clip0)\""));
        assert!(s.contains("fill=\"#1f77b4\" fill-opacity=\"0.5\""));
        assert!(s.contains(">a &lt; b &amp; c</text>"));
        assert!(s.contains("text-anchor=\"end\""));
        assert!(s.trim_end().ends_with("</svg>"));
    }
}

//! Polar plot of an envelope through the `plot` crate (SVG and PNG, no plotting dependency):
//! wind direction (from) around, north up and clockwise, limiting wind speed as the radius,
//! the in-lane region (inside the boundary) shaded. One picture per (ship, passage, current).

use ::plot::{Canvas, Color, Polar};

use crate::{EnvelopeResult, LineResult};

/// Side of the square rose \[px\] (the legend widens the picture).
const SIZE: u32 = 560;

/// `(file stem, canvas)` for every (ship, passage, current) of `res`, in line order; the
/// radius runs from 0 to `wind_max_kn`. The stem is `polar_SHIP_PASSAGE_cCURRENT`.
pub fn polar_charts(res: &EnvelopeResult, wind_max_kn: f64) -> Vec<(String, Canvas)> {
    let mut keys: Vec<(String, String, f64)> = Vec::new();
    for l in &res.lines {
        let k = (l.ship.clone(), l.passage.clone(), l.current_kn);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys.into_iter()
        .map(|(ship, passage, cur)| {
            let lines: Vec<&LineResult> = res
                .lines
                .iter()
                .filter(|l| l.ship == ship && l.passage == passage && l.current_kn == cur)
                .collect();
            // Short enough for the rose's width in the plot crate's font.
            let title = format!("{ship} {passage}, current {cur} kn");
            let stem = format!(
                "polar_{}_{}_c{}",
                front::source::file_stem(&ship),
                front::source::file_stem(&passage),
                front::source::file_stem(&cur.to_string())
            );
            (stem, polar(&title, &lines, wind_max_kn))
        })
        .collect()
}

/// The chart of one set of lines (one per wind direction).
pub fn polar(title: &str, lines: &[&LineResult], wind_max_kn: f64) -> Canvas {
    let top = if wind_max_kn.is_finite() && wind_max_kn > 0.0 {
        wind_max_kn
    } else {
        1.0
    };
    let mut p = Polar::new(SIZE, title, "limiting wind from there (kn)", top);
    let mut sorted: Vec<&LineResult> = lines.to_vec();
    sorted.sort_by(|a, b| a.wind_from_deg.total_cmp(&b.wind_from_deg));
    // A direction out of the lane at the lowest wind contributes the centre.
    let at = |l: &LineResult| (l.wind_from_deg, l.limit_wind_kn.unwrap_or(0.0).min(top));
    let green = Color::GREEN;
    if sorted.len() >= 3 {
        let mut ring: Vec<(f64, f64)> = sorted.iter().map(|l| at(l)).collect();
        ring.push(ring[0]);
        p.fill(&ring, green.with_alpha(0.25), Some("in the lane"));
        p.line(&ring, green, 2.0, None);
    } else {
        for (i, l) in sorted.iter().enumerate() {
            let (a, r) = at(l);
            let label = (i == 0).then_some("in the lane");
            p.line(&[(a, 0.0), (a, r)], green.with_alpha(0.4), 6.0, label);
        }
    }
    let pick = |f: &dyn Fn(&LineResult) -> bool| -> Vec<(f64, f64)> {
        sorted.iter().filter(|l| f(l)).map(|l| at(l)).collect()
    };
    let bounded = pick(&|l| l.limit_wind_kn.is_some() && l.first_out_wind_kn.is_some());
    let to_top = pick(&|l| l.first_out_wind_kn.is_none());
    let never = pick(&|l| l.limit_wind_kn.is_none());
    if !bounded.is_empty() {
        p.markers(&bounded, green, 4.5, Some("limit inside the range"));
    }
    if !to_top.is_empty() {
        p.markers(&to_top, Color::BLUE, 4.5, Some("in the lane to the top"));
    }
    if !never.is_empty() {
        p.markers(&never, Color::RED, 4.5, Some("out at the lowest wind"));
    }
    p.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(dir: f64, limit: Option<f64>, out: Option<f64>) -> LineResult {
        LineResult {
            ship: "kvlcc2".into(),
            passage: "N".into(),
            current_kn: 3.0,
            wind_from_deg: dir,
            limit_wind_kn: limit,
            first_out_wind_kn: out,
            monotone: None,
            points: 1,
        }
    }

    /// The three kinds of line are drawn in their colours at their radius; SVG and PNG render.
    #[test]
    fn a_rose_of_three_kinds_of_line() {
        let ls = [
            line(0.0, Some(20.0), Some(21.0)),
            line(90.0, Some(40.0), None),
            line(180.0, None, Some(0.0)),
            line(270.0, Some(10.0), Some(11.0)),
        ];
        let refs: Vec<&LineResult> = ls.iter().collect();
        let c = polar("t", &refs, 40.0);
        let svg = c.to_svg();
        for s in [
            "in the lane",
            "limit inside the range",
            "in the lane to the top",
            "out at the lowest wind",
            ">N<",
        ] {
            assert!(svg.contains(s), "missing {s}");
        }
        let png = c.to_png().unwrap();
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
    }
}

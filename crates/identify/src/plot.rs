//! Plots of measured vs simulated tracks and headings, per trial, drawn with the `plot` crate
//! (PNG and SVG from the same chart): the track (east right, north up, equal scales) and the
//! heading over time, the measured samples as grey dots and each model as a line with its RMS
//! error in the legend.

use ::plot::{Axis, Canvas, Chart, Color, Stroke};

use crate::trial::Trial;
use crate::validate::Prediction;

/// One model drawn over the measured samples: label, prediction, colour, dashed.
pub type Series<'a> = (&'a str, &'a Prediction, Color, bool);

fn finite(pts: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    pts.filter(|p| p.0.is_finite() && p.1.is_finite()).collect()
}

fn stroke(color: Color, dashed: bool) -> Stroke {
    let s = Stroke::new(color, 2.0);
    if dashed {
        s.dashed(8.0, 5.0)
    } else {
        s
    }
}

/// The track chart: antenna positions, east (m) right, north (m) up.
pub fn track_chart(trial: &Trial, models: &[Series]) -> Canvas {
    let measured = finite(trial.y.iter().copied().zip(trial.x.iter().copied()));
    let mut all = measured.clone();
    for (_, p, _, _) in models {
        all.extend(finite(p.y.iter().copied().zip(p.x.iter().copied())));
    }
    let mut chart = Chart::new(
        640,
        560,
        &format!("{}: track (antenna)", trial.name),
        Axis::fit("east [m]", all.iter().map(|p| p.0)),
        Axis::fit("north [m]", all.iter().map(|p| p.1)),
    );
    chart.equal_aspect();
    chart.markers(&measured, Color::GREY, 1.5, Some("measured"));
    for (name, p, color, dashed) in models {
        let pts = finite(p.y.iter().copied().zip(p.x.iter().copied()));
        let label = format!("{name}: RMS {:.1} m", p.rms_position);
        chart.line_styled(&pts, stroke(*color, *dashed), Some(&label));
    }
    chart.finish()
}

/// The heading chart: heading (deg, unwrapped) over time (s).
pub fn heading_chart(trial: &Trial, models: &[Series]) -> Canvas {
    let deg =
        |t: &[f64], psi: &[f64]| finite(t.iter().copied().zip(psi.iter().map(|v| v.to_degrees())));
    let measured = deg(&trial.t, &trial.psi);
    let mut all = measured.clone();
    for (_, p, _, _) in models {
        if p.psi.len() == trial.len() {
            all.extend(deg(&trial.t, &p.psi));
        }
    }
    let mut chart = Chart::new(
        640,
        400,
        &format!("{}: heading", trial.name),
        Axis::fit("time [s]", all.iter().map(|p| p.0)),
        Axis::fit("heading [deg]", all.iter().map(|p| p.1)),
    );
    chart.markers(&measured, Color::GREY, 1.5, Some("measured"));
    for (name, p, color, dashed) in models {
        if p.psi.len() != trial.len() {
            continue;
        }
        let label = format!("{name}: RMS {:.2} deg", p.rms_heading.to_degrees());
        chart.line_styled(
            &deg(&trial.t, &p.psi),
            stroke(*color, *dashed),
            Some(&label),
        );
    }
    chart.finish()
}

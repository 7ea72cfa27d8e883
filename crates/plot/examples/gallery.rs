//! Writes a line chart and a polar chart as PNG and SVG into a folder (default `out/plot`), to
//! look at what the renderer draws: `cargo run -p plot --example gallery -- out/plot`.

use plot::{Axis, Chart, Color, Polar, Stroke};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args().nth(1).unwrap_or_else(|| "out/plot".into());
    std::fs::create_dir_all(&dir)?;
    let evals: Vec<f64> = (0..=100).map(|i| f64::from(i) * 400.0).collect();
    let mut ch = Chart::new(
        800,
        480,
        "Best cost vs evaluations (N ideal ±35°)",
        Axis::new("evaluations", 0.0, 40000.0),
        Axis::from_zero("best cost", [12000.0]),
    );
    for (k, name) in ["HJ", "CMA-ES", "ILS"].iter().enumerate() {
        let pts: Vec<(f64, f64)> = evals
            .iter()
            .map(|&e| {
                (
                    e,
                    2800.0 + 9000.0 * (-(e / (3000.0 * (k as f64 + 1.0)))).exp(),
                )
            })
            .collect();
        ch.line(&pts, Color::series(k), 2.0, Some(name));
    }
    ch.line_styled(
        &[(0.0, 2766.0), (40000.0, 2766.0)],
        Stroke::new(Color::BLACK, 1.0).dashed(6.0, 4.0),
        Some("10x budget best"),
    );
    let c = ch.finish();
    std::fs::write(format!("{dir}/chart.png"), c.to_png()?)?;
    std::fs::write(format!("{dir}/chart.svg"), c.to_svg())?;

    let mut p = Polar::new(
        560,
        "KVLCC2 northbound, current 3 kn",
        "limiting wind (kn)",
        50.0,
    );
    let lim: Vec<(f64, f64)> = (0..=24)
        .map(|k| {
            let a = f64::from(k) * 15.0;
            (a, 30.0 + 12.0 * a.to_radians().cos())
        })
        .collect();
    let mut region = lim.clone();
    region.push((0.0, 0.0));
    p.fill(&region, Color::GREEN.with_alpha(0.25), Some("in lane"));
    p.line(&lim, Color::GREEN, 2.0, Some("limit"));
    p.markers(&[(45.0, 35.0)], Color::RED, 5.0, Some("seed case"));
    let c = p.finish();
    std::fs::write(format!("{dir}/polar.png"), c.to_png()?)?;
    std::fs::write(format!("{dir}/polar.svg"), c.to_svg())?;
    Ok(())
}

//! Cost of the held-order helmsman's own schedule for a grid of gains, per case.
use std::path::Path;

use optim::{BeamSearch, Bounds, Grid, Sequential, Staged, Tail};
use passage::objective::{Checkpoint, Passage};

struct Tuned<'a, 'b> {
    p: &'b Passage<'a>,
    k: f64,
    td: f64,
    look: f64,
    cog: bool,
}
impl Staged for Tuned<'_, '_> {
    type Checkpoint = Checkpoint;
    fn stages(&self) -> usize {
        self.p.stages()
    }
    fn initial(&self) -> Checkpoint {
        self.p.initial()
    }
    fn advance(&self, cp: &mut Checkpoint, k: usize, x: &[f64]) -> bool {
        self.p.advance(cp, k, x)
    }
    fn finish(&self, cp: &Checkpoint) -> f64 {
        self.p.finish(cp)
    }
}
impl Sequential for Tuned<'_, '_> {
    fn base_decision(&self, cp: &Checkpoint, _k: usize, _policy: usize) -> f64 {
        self.p
            .helm_with(cp.state(), self.k, self.td, self.look, self.cog)
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let sc = passage::Scenario::load(Path::new("scenarios/bosporus.toml"))?;
    let lattice = sc.raw.control.lattice_deg;
    let width: usize = std::env::args()
        .nth(1)
        .map_or(0, |s| s.parse().unwrap_or(0));
    for case in &sc.cases {
        let p = sc.passage(case);
        let n = p.orders();
        let max = case.rudder_max_deg;
        let g = Grid::new(&Bounds::uniform(n, -max, max)?, lattice)?;
        let mut rows = Vec::new();
        for cog in [false, true] {
            for k in [0.5, 1.0, 1.5] {
                for td in [20.0, 40.0, 80.0] {
                    for look in [2.0, 4.0, 8.0] {
                        let t = Tuned {
                            p: &p,
                            k,
                            td,
                            look,
                            cog,
                        };
                        let r = BeamSearch {
                            width: width.max(1),
                            tail: Tail::Policy,
                            max_evals: if width == 0 { 1 } else { 1_000_000 },
                            ..BeamSearch::default()
                        }
                        .minimize(&t, &g, &[])?;
                        rows.push((r.f, k, td, look, cog));
                    }
                }
            }
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        print!("{:<14}", case.name);
        for r in rows.iter().take(4) {
            print!(
                " {:>8.0} (K{} T{} L{} {})",
                r.0,
                r.1,
                r.2,
                r.3,
                if r.4 { "cog" } else { "hdg" }
            );
        }
        println!();
    }
    Ok(())
}

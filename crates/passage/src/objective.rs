//! The passage objective of seed 000 §4: a ship at constant propeller rpm sails a lane of a
//! traffic separation scheme under held rudder orders; the cost is the time-integrated
//! absolute cross-track distance of its centre of gravity from the lane centre line, plus a
//! penalty for leaving the lane.
//!
//! cost = ∫ |XTE_G(t)| dt + w ∫ d_out,G(t) dt   \[m s\]
//!
//! where XTE_G is the signed distance of the centre of gravity from the centre line and
//! d_out,G its distance outside the lane polygon (0 inside), both integrated by the trapezoidal
//! rule at the integration step; w = `outside_lane_weight` (default 10: a metre outside the lane
//! costs as much as ten metres off the centre line inside it). A trajectory that stops being
//! finite costs +∞.
//!
//! An optional rudder-activity term adds `rudder_change_weight · Σ_k |δ_k − δ_{k−1}|` (orders
//! in degrees, δ_{−1} = the initial rudder angle, i.e. amidships); its weight defaults to 0 so
//! that the default cost is seed 000's.
//!
//! The objective is [`Staged`]: order k acts from the k-th hold on, so
//! [`optim::StagedCache`] can resume a trial from the state stored at its first changed hold
//! (bit-identical costs; see `tests/prefix_cache.rs`).

use optim::{Sequential, Staged};
use shipdyn::environment::Uniform;
use shipdyn::integrate::{step, step_memo, StepMemo};
use shipdyn::trajectory::Trajectory;
use shipdyn::{Orders, Ship, ShipState};
use waterway::{HullOutline, Land, Lane, Pose, Vec2};

/// Everything one evaluation needs; shared read-only by all threads.
#[derive(Debug, Clone)]
pub struct Passage<'a> {
    /// The ship (rudder rate already overridden where the scenario says so).
    pub ship: &'a Ship,
    /// Lane kept.
    pub lane: &'a Lane,
    /// Land polygons (for reporting clearance).
    pub land: &'a Land,
    /// Hull outline (body frame, origin midship).
    pub hull: HullOutline,
    /// Uniform conditions.
    pub env: Uniform,
    /// Initial state (on the centre line, on its course, at speed, at the passage rpm).
    pub init: ShipState,
    /// Propeller speed held \[rev/s\].
    pub n: f64,
    /// Hold time of each order \[s\].
    pub hold: f64,
    /// Integration step \[s\].
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// Penalty weight w.
    pub outside_weight: f64,
    /// Weight of the rudder activity term \[m s per degree of order change\] (0: seed 000's
    /// cost).
    pub rudder_change_weight: f64,
    /// Cell sizes of the state features of [`optim::StateBeam`]
    /// ([`Sequential::state_features`]); default [`STATE_CELLS`].
    pub state_cells: [f64; 7],
    /// Horizon of the cost-to-go estimate of [`optim::StateBeam`]
    /// ([`Sequential::cost_to_go`]) \[s\]; default [`COST_TO_GO_S`].
    pub cost_to_go_s: f64,
    /// The lane-aware cost-to-go model ([`TurnModel`], [`Passage::turn_model`]); `None`
    /// (default): the straight-course estimate over `cost_to_go_s`.
    pub turn_model: Option<TurnModel>,
}

/// A cheap kinematic model of the ship steering back to the lane, for the cost-to-go estimate
/// of [`optim::StateBeam`] ([`Sequential::cost_to_go`]).
///
/// The ship keeps its speed through the water and its drift angle (so wind and current set it
/// as at the checkpoint), and a pursuit helmsman turns its course over ground toward the
/// centre-line point `look_m` ahead: the commanded yaw rate is the course error over
/// `aim_s`, at most `max_rate`, and the yaw rate follows it with the first-order lag
/// `lag_s`. With `aim_s` = 2 `lag_s` (the default) the heading loop T ṙ + r = e/(2T) has
/// damping ratio 1/√2 (a response without overshoot to speak of). `max_rate` and `lag_s` are the
/// ship's own ([`Passage::turn_model`]: its yaw rate under the hardest rudder order), so the
/// model turns no faster than the ship can: a prefix that approaches a bend on the centre line
/// too fast to make it is charged the overshoot the straight-course estimate cannot see, and
/// one that swings wide first is charged its smaller excursion. The cost is the passage's
/// integrand |XTE| + w·d_out by the trapezoidal rule at `step_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurnModel {
    /// Horizon \[s\] (at most the rest of the passage).
    pub horizon_s: f64,
    /// Largest yaw rate \[rad/s\].
    pub max_rate: f64,
    /// Yaw-rate lag \[s\] (> 0).
    pub lag_s: f64,
    /// Look-ahead of the pursuit along the centre line \[m\].
    pub look_m: f64,
    /// The pursuit's commanded yaw rate is the course error over this time \[s\] (> 0).
    pub aim_s: f64,
    /// Integration step \[s\] (> 0).
    pub step_s: f64,
}

/// Everything the rest of a passage needs at a hold boundary (the [`Staged`] checkpoint):
/// the ship state, the partial path cost, the last cross-track sample and the activity sum.
#[derive(Debug, Clone, Copy)]
pub struct Checkpoint {
    state: ShipState,
    cost: f64,
    prev_xte: f64,
    prev_out: f64,
    activity_deg: f64,
    prev_order_deg: f64,
    /// Trigonometry shared by consecutive steps (bit-identical whatever it holds).
    memo: StepMemo,
}

/// Per-step record of a simulated passage (for reporting and output).
#[derive(Debug, Clone, Default)]
pub struct PassageRecord {
    /// Ship time history (midship).
    pub trajectory: Trajectory,
    /// Signed cross-track distance of the centre of gravity \[m\], positive to starboard.
    pub xte: Vec<f64>,
    /// Distance of the centre of gravity outside the lane \[m\].
    pub cg_outside: Vec<f64>,
    /// Largest distance of a hull vertex outside the lane \[m\].
    pub hull_outside: Vec<f64>,
    /// Whether the whole hull is inside the lane.
    pub hull_inside: Vec<bool>,
    /// Hull clearance to land \[m\] (capped at 2 km).
    pub land_clearance: Vec<f64>,
}

impl Checkpoint {
    /// The ship state at the hold boundary.
    pub fn state(&self) -> &ShipState {
        &self.state
    }
}

/// Gains (K_ψ, T_d \[s\], look-ahead \[L\], course over ground) of the rollout helmsmen
/// ([`Passage::helm_with`]): the best of the gain grid in disturbed conditions, in calm water,
/// and the pilot start's own law.
const ROLLOUT_POLICIES: [(f64, f64, f64, bool); 3] = [
    (1.5, 80.0, 2.0, true),
    (1.0, 40.0, 4.0, true),
    (1.5, 20.0, 4.0, false),
];

impl Passage<'_> {
    /// Number of rudder orders (decision variables).
    pub fn orders(&self) -> usize {
        ((self.steps as f64 * self.dt) / self.hold).ceil() as usize
    }

    #[inline]
    fn cg(&self, s: &ShipState) -> Vec2 {
        self.cg_memo(s, &mut StepMemo::default())
    }

    /// [`Passage::cg`] with sin ψ and cos ψ through `memo`, where the next step's first stage
    /// finds them (bit-identical).
    #[inline]
    fn cg_memo(&self, s: &ShipState, memo: &mut StepMemo) -> Vec2 {
        let xg = self.ship.particulars.xg;
        let (sn, c) = memo.sin_cos_psi(s.psi);
        Vec2::new(s.x + xg * c, s.y + xg * sn)
    }

    /// The cost of the rudder orders `rudder_deg` \[deg\]. Allocation-free.
    pub fn cost(&self, rudder_deg: &[f64]) -> f64 {
        self.run(rudder_deg, None)
    }

    /// Steps per hold.
    #[inline]
    pub fn steps_per_hold(&self) -> usize {
        ((self.hold / self.dt).round() as usize).max(1)
    }

    /// Σ_k |δ_k − δ_{k−1}| \[deg\] from the initial rudder angle (the activity term's sum).
    pub fn total_order_change_deg(&self, rudder_deg: &[f64]) -> f64 {
        let mut prev = self.init.delta.to_degrees();
        let mut sum = 0.0;
        for &d in rudder_deg {
            sum += (d - prev).abs();
            prev = d;
        }
        sum
    }

    /// Number of rudder reversals: sign changes between consecutive non-zero orders.
    pub fn reversals(rudder_deg: &[f64]) -> usize {
        let mut last = 0.0f64;
        let mut n = 0;
        for &d in rudder_deg {
            if d != 0.0 {
                if last != 0.0 && d.signum() != last.signum() {
                    n += 1;
                }
                last = d;
            }
        }
        n
    }

    /// Simulates and records everything for the report.
    pub fn record(&self, rudder_deg: &[f64]) -> (f64, PassageRecord) {
        let mut rec = PassageRecord {
            trajectory: Trajectory::with_capacity(self.steps + 1),
            ..Default::default()
        };
        let c = self.run(rudder_deg, Some(&mut rec));
        (c, rec)
    }

    fn run(&self, rudder_deg: &[f64], mut rec: Option<&mut PassageRecord>) -> f64 {
        let centre = self.lane.centre_line();
        let poly = self.lane.polygon();
        let mut s = self.init;
        let per_hold = (self.hold / self.dt).round() as usize;
        let mut memo = StepMemo::default();
        let ix = self.lane;
        let sample = |s: &ShipState, memo: &mut StepMemo| {
            let g = self.cg_memo(s, memo);
            (ix.cross_track(g).abs(), ix.outside_distance(g))
        };
        let (mut prev_xte, mut prev_out) = sample(&s, &mut memo);
        let mut cost = 0.0;
        for k in 0..=self.steps {
            let idx = (k / per_hold).min(rudder_deg.len().saturating_sub(1));
            let orders = Orders {
                rudder: rudder_deg.get(idx).copied().unwrap_or(0.0).to_radians(),
                n: self.n,
            };
            if let Some(r) = rec.as_deref_mut() {
                let g = self.cg_memo(&s, &mut memo);
                let hp = self.hull.place(Pose::new(s.x, s.y, s.psi));
                let fit = self.lane.hull_fit(&hp);
                r.trajectory.push(&s, &orders);
                r.xte.push(centre.cross_track(g));
                r.cg_outside.push(poly.outside_distance(g));
                r.hull_outside.push(fit.max_outside);
                r.hull_inside.push(fit.inside);
                r.land_clearance
                    .push(self.land.hull_clearance_capped(&hp, 2000.0).distance);
            }
            if k == self.steps {
                break;
            }
            s = step_memo(self.ship, &self.env, &s, &orders, self.dt, &mut memo);
            s.t = self.init.t + (k + 1) as f64 * self.dt;
            if !s.is_finite() {
                return f64::INFINITY;
            }
            let (xte, out) = sample(&s, &mut memo);
            cost += 0.5 * self.dt * (prev_xte + xte + self.outside_weight * (prev_out + out));
            prev_xte = xte;
            prev_out = out;
        }
        if self.rudder_change_weight != 0.0 {
            cost += self.rudder_change_weight * self.total_order_change_deg(rudder_deg);
        }
        cost
    }

    /// The look-ahead helmsman's order \[deg\] in state `s` (unrounded, unclamped):
    /// δ = −K_ψ (ψ − ψ_d) − K_r T r toward the centre-line point 4 L ahead of the centre of
    /// gravity (K_ψ = 1.5, T = 20 s).
    pub fn helm_deg(&self, s: &ShipState) -> f64 {
        let centre = self.lane.centre_line();
        let look = 4.0 * self.ship.particulars.lpp;
        let pos = centre.locate(self.cg(s));
        let target = centre.point_at(pos.chainage + look);
        let d = Vec2::new(target.x - s.x, target.y - s.y);
        let psi_d = d.y.atan2(d.x);
        let e = shipdyn::units::wrap_pi(s.psi - psi_d);
        -1.5 * e.to_degrees() - 1.5 * 20.0 * s.r.to_degrees()
    }

    /// A look-ahead helmsman's order \[deg\] in state `s` (unrounded, unclamped):
    /// δ = −K_ψ e − K_ψ T_d r with e the angle from the line of sight (centre of gravity to the
    /// centre-line point `look_l` ship lengths ahead) to the heading, or with `cog` to the
    /// **course over ground** (heading plus the drift angle from sway and current, so that the
    /// helmsman holds a crab angle in a cross set).
    pub fn helm_with(&self, s: &ShipState, k_psi: f64, t_d: f64, look_l: f64, cog: bool) -> f64 {
        let centre = self.lane.centre_line();
        let look = look_l * self.ship.particulars.lpp;
        let g = self.cg(s);
        let pos = centre.locate(g);
        let target = centre.point_at(pos.chainage + look);
        let psi_d = (target.y - g.y).atan2(target.x - g.x);
        let chi = if cog {
            let c = &self.env.0;
            let (sn, cs) = s.psi.sin_cos();
            let vn = s.u * cs - s.v * sn + c.current_north;
            let ve = s.u * sn + s.v * cs + c.current_east;
            ve.atan2(vn)
        } else {
            s.psi
        };
        let e = shipdyn::units::wrap_pi(chi - psi_d);
        -k_psi * e.to_degrees() - k_psi * t_d * s.r.to_degrees()
    }

    /// The ship's [`TurnModel`] for orders up to ±`rudder_max_deg` over `horizon_s`: from the
    /// initial state (straight, at speed) it holds the hardest starboard order for 600 s;
    /// `max_rate` is the largest yaw rate reached and `lag_s` the time to reach
    /// 1 − 1/e of it (a Nomoto-like time constant, the rudder's travel included). The
    /// look-ahead is 2 ship lengths (the shortest of the rollout helmsmen's) and the step 5 s.
    pub fn turn_model(&self, rudder_max_deg: f64, horizon_s: f64) -> TurnModel {
        let orders = Orders {
            rudder: rudder_max_deg.abs().to_radians(),
            n: self.n,
        };
        let mut s = self.init;
        let steps = (600.0 / self.dt).round().max(1.0) as usize;
        let mut max_rate = 0.0f64;
        let mut t_of = Vec::with_capacity(steps);
        for j in 0..steps {
            s = step(self.ship, &self.env, &s, &orders, self.dt);
            if !s.is_finite() {
                break;
            }
            max_rate = max_rate.max(s.r.abs());
            t_of.push(((j + 1) as f64 * self.dt, s.r.abs()));
        }
        let target = (1.0 - (-1.0f64).exp()) * max_rate;
        let lag_s = t_of
            .iter()
            .find(|&&(_, r)| r >= target)
            .map_or(self.hold, |&(t, _)| t)
            .max(self.dt);
        TurnModel {
            horizon_s,
            max_rate,
            lag_s,
            look_m: 2.0 * self.ship.particulars.lpp,
            aim_s: 2.0 * lag_s,
            step_s: 5.0,
        }
    }

    /// The [`TurnModel`] estimate of the cost still to come from `cp` (see there).
    pub fn turning_cost_to_go(&self, cp: &Checkpoint, m: &TurnModel) -> f64 {
        let s = &cp.state;
        let left = self.steps as f64 * self.dt - (s.t - self.init.t);
        let tau = m.horizon_s.min(left);
        if tau.is_nan() || tau <= 0.0 {
            return 0.0;
        }
        let centre = self.lane.centre_line();
        let c = &self.env.0;
        let (sn, cs) = s.psi.sin_cos();
        // Velocity through the water (north, east), its speed and its drift from the heading.
        let wn = s.u * cs - s.v * sn;
        let we = s.u * sn + s.v * cs;
        let speed = wn.hypot(we);
        let drift = we.atan2(wn) - s.psi;
        let mut psi = s.psi;
        let mut r = s.r;
        let mut g = self.cg(s);
        let (mut vn, mut ve) = (wn + c.current_north, we + c.current_east);
        let steps = (tau / m.step_s).ceil().max(1.0);
        let h = tau / steps;
        let decay = (-h / m.lag_s).exp();
        let w = self.outside_weight;
        let mut pos = self.lane.locate(g);
        let mut prev = pos.cross_track.abs() + w * self.lane.outside_distance(g);
        let mut sum = 0.0;
        for _ in 0..steps as usize {
            let aim = centre.point_at(pos.chainage + m.look_m);
            let err = shipdyn::units::wrap_pi((aim.y - g.y).atan2(aim.x - g.x) - ve.atan2(vn));
            let rc = (err / m.aim_s).clamp(-m.max_rate, m.max_rate);
            r = rc + (r - rc) * decay;
            psi += r * h;
            let (sn, cs) = (psi + drift).sin_cos();
            vn = speed * cs + c.current_north;
            ve = speed * sn + c.current_east;
            g = Vec2::new(g.x + vn * h, g.y + ve * h);
            pos = self.lane.locate(g);
            let now = pos.cross_track.abs() + w * self.lane.outside_distance(g);
            sum += 0.5 * h * (prev + now);
            prev = now;
        }
        sum
    }

    /// Start point from a look-ahead helmsman: every `hold` seconds he orders
    /// δ = −K_ψ (ψ − ψ_d) − K_r T r toward the centre-line point 4 L ahead (K_ψ = 1.5,
    /// T = 20 s), snapped to `lattice` and clamped to ±`max`; simulated closed loop, so the
    /// orders are a feasible held schedule.
    pub fn pilot_start(&self, lattice: f64, max: f64) -> Vec<f64> {
        let n_orders = self.orders();
        let per_hold = (self.hold / self.dt).round() as usize;
        let mut out = Vec::with_capacity(n_orders);
        let mut s = self.init;
        let mut order = 0.0;
        for k in 0..self.steps {
            if k % per_hold == 0 {
                order = ((self.helm_deg(&s) / lattice).round() * lattice).clamp(-max, max);
                out.push(order);
            }
            s = step(
                self.ship,
                &self.env,
                &s,
                &Orders {
                    rudder: order.to_radians(),
                    n: self.n,
                },
                self.dt,
            );
            if !s.is_finite() {
                break;
            }
        }
        out.resize(n_orders, 0.0);
        out
    }
}

/// The base policies of [`optim::BeamSearch`]'s rollouts: held-order helmsmen
/// ([`Passage::helm_with`]) deciding from the state at the start of the hold; the search rounds
/// the order to the lattice and clamps it to the rudder limit. The gains are the three best of
/// a 54-point grid (K_ψ 0.5/1/1.5, T_d 20/40/80 s, look-ahead 2/4/8 L, heading or course over
/// ground) by the cost of the helmsman's own schedule over the default matrix
/// (`cargo run --release -p passage --example helm_gains`): none is good on its own (3–10× the
/// best schedules' cost), they only complete the beam's prefixes.
impl Sequential for Passage<'_> {
    fn policies(&self) -> usize {
        ROLLOUT_POLICIES.len()
    }

    fn base_decision(&self, cp: &Checkpoint, _k: usize, policy: usize) -> f64 {
        let (k, td, look, cog) = ROLLOUT_POLICIES[policy];
        self.helm_with(&cp.state, k, td, look, cog)
    }

    fn features(&self) -> usize {
        STATE_CELLS.len()
    }

    /// The state cells of [`optim::StateBeam`]: what the rest of the passage depends on, in
    /// units of [`STATE_CELLS`]. All prefixes of a stage are at the same time, so the state is
    /// where the ship is relative to the lane, where it points and how it moves:
    ///
    /// 0. chainage of the centre of gravity along the centre line (cell 20 m: the holds cover
    ///    ≈ 150 m, and the prefixes of a stage spread over a few hundred metres along track);
    /// 1. signed cross-track distance of the centre of gravity (cell 4 m: the best schedules
    ///    keep a mean |XTE| of 5–8 m, and the cost is the integral of |XTE|);
    /// 2. heading (cell 1°; the heading itself rather than its error to the segment's course,
    ///    which jumps at every vertex of the centre line and would split equal states);
    /// 3. yaw rate (cell 0.05 °/s: at 0.05 °/s the heading drifts 1.5° in a 30 s hold);
    /// 4. sway velocity (cell 0.1 m/s, ≈ 3 m of drift in a hold);
    /// 5. surge velocity (cell 0.1 m/s, ≈ 3 m of progress in a hold);
    /// 6. actual rudder angle (cell 5°, the order lattice: at 2.32 °/s the rudder may still be
    ///    moving at a hold boundary).
    ///
    /// The cells are [`Passage::state_cells`] (default [`STATE_CELLS`]); the search's
    /// `cell_scale` coarsens all of them together.
    fn state_features(&self, cp: &Checkpoint, out: &mut [f64]) {
        let s = &cp.state;
        let pos = self.lane.locate(self.cg(s));
        let raw = [
            pos.chainage,
            pos.cross_track,
            s.psi.to_degrees(),
            s.r.to_degrees(),
            s.v,
            s.u,
            s.delta.to_degrees(),
        ];
        for ((o, v), c) in out.iter_mut().zip(raw).zip(self.state_cells) {
            *o = v / c;
        }
    }

    fn partial_cost(&self, cp: &Checkpoint) -> f64 {
        self.finish(cp)
    }

    /// ∫ |XTE| dt over the next `cost_to_go_s` seconds (at most the rest of the passage) if
    /// the ship kept its speed over ground, its yaw rate and its drift: the cross-track
    /// distance grows at SOG · sin(χ − course of the lane), χ the course over ground turning
    /// at the yaw rate; 10 rectangle steps. It ranks a prefix that ends heading off the line
    /// behind one that ends heading along it. With a [`Passage::turn_model`] set, the
    /// lane-aware [`TurnModel`] estimate instead.
    fn cost_to_go(&self, cp: &Checkpoint) -> f64 {
        match &self.turn_model {
            Some(m) => self.turning_cost_to_go(cp, m),
            None => self.straight_cost_to_go(cp, self.cost_to_go_s),
        }
    }

    /// [`Sequential::cost_to_go`] over `stages` holds instead of its own horizon.
    fn cost_to_go_over(&self, cp: &Checkpoint, stages: f64) -> f64 {
        let horizon_s = stages * self.hold;
        match &self.turn_model {
            Some(m) => self.turning_cost_to_go(cp, &TurnModel { horizon_s, ..*m }),
            None => self.straight_cost_to_go(cp, horizon_s),
        }
    }
}

impl Passage<'_> {
    /// The straight-course estimate of [`Sequential::cost_to_go`] over `horizon_s`.
    pub fn straight_cost_to_go(&self, cp: &Checkpoint, horizon_s: f64) -> f64 {
        let s = &cp.state;
        let left = self.steps as f64 * self.dt - (s.t - self.init.t);
        let tau = horizon_s.min(left);
        if tau <= 0.0 {
            return 0.0;
        }
        let pos = self.lane.locate(self.cg(s));
        let c = &self.env.0;
        let (sn, cs) = s.psi.sin_cos();
        let vn = s.u * cs - s.v * sn + c.current_north;
        let ve = s.u * sn + s.v * cs + c.current_east;
        let sog = vn.hypot(ve);
        let mut e = ve.atan2(vn) - pos.course;
        let mut x = pos.cross_track;
        let h = tau / 10.0;
        let mut sum = 0.0;
        for _ in 0..10 {
            x += sog * e.sin() * h;
            e += s.r * h;
            sum += x.abs() * h;
        }
        sum
    }
}

/// Default horizon of the passage's cost-to-go estimate \[s\] (two holds).
pub const COST_TO_GO_S: f64 = 60.0;

/// Cell sizes of the state features ([`Passage::state_features`](Sequential::state_features)):
/// chainage 20 m, cross-track 4 m, heading 1°, yaw rate 0.05 °/s, sway 0.1 m/s, surge 0.1 m/s,
/// rudder angle 5°.
pub const STATE_CELLS: [f64; 7] = [20.0, 4.0, 1.0, 0.05, 0.1, 0.1, 5.0];

impl Staged for Passage<'_> {
    type Checkpoint = Checkpoint;

    fn stages(&self) -> usize {
        self.orders()
    }

    fn initial(&self) -> Checkpoint {
        let mut memo = StepMemo::default();
        let g = self.cg_memo(&self.init, &mut memo);
        Checkpoint {
            state: self.init,
            cost: 0.0,
            prev_xte: self.lane.cross_track(g).abs(),
            prev_out: self.lane.outside_distance(g),
            activity_deg: 0.0,
            prev_order_deg: self.init.delta.to_degrees(),
            memo,
        }
    }

    /// The steps of hold `k`, performing exactly the floating-point operations of
    /// [`Passage::cost`] for those steps (so that cached and plain costs are bit-identical).
    fn advance(&self, cp: &mut Checkpoint, k: usize, x: &[f64]) -> bool {
        // The lane's grid index answers as its centre line and polygon do, bit for bit.
        let ix = self.lane;
        let per_hold = self.steps_per_hold();
        let order = x[k];
        let orders = Orders {
            rudder: order.to_radians(),
            n: self.n,
        };
        let first = k * per_hold;
        let last = ((k + 1) * per_hold).min(self.steps);
        for j in first..last {
            let mut s = step_memo(
                self.ship,
                &self.env,
                &cp.state,
                &orders,
                self.dt,
                &mut cp.memo,
            );
            s.t = self.init.t + (j + 1) as f64 * self.dt;
            if !s.is_finite() {
                return false;
            }
            let g = self.cg_memo(&s, &mut cp.memo);
            let xte = ix.cross_track(g).abs();
            let out = ix.outside_distance(g);
            cp.cost +=
                0.5 * self.dt * (cp.prev_xte + xte + self.outside_weight * (cp.prev_out + out));
            cp.prev_xte = xte;
            cp.prev_out = out;
            cp.state = s;
        }
        cp.activity_deg += (order - cp.prev_order_deg).abs();
        cp.prev_order_deg = order;
        true
    }

    fn finish(&self, cp: &Checkpoint) -> f64 {
        if self.rudder_change_weight != 0.0 {
            cp.cost + self.rudder_change_weight * cp.activity_deg
        } else {
            cp.cost
        }
    }

    /// The cost so far: every step adds `dt/2 · (|XTE| + |XTE'| + w · (out + out'))` and every
    /// hold `rudder_change_weight · |Δ order|`, none negative while both weights are `>= 0`
    /// (the scenario boundary holds them there); otherwise no bound.
    fn lower_bound(&self, cp: &Checkpoint) -> f64 {
        if self.outside_weight >= 0.0 && self.rudder_change_weight >= 0.0 {
            self.finish(cp)
        } else {
            f64::NEG_INFINITY
        }
    }

    fn cost_plain(&self, x: &[f64]) -> f64 {
        self.cost(x)
    }
}

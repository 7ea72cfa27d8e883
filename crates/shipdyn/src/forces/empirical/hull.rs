//! The hull force model of seed 000 (eqs. 2–11): derivatives from [`super::clarke`] and
//! [`super::lee`], resistance from [`super::holtrop`].

use super::check_finite;
use super::clarke::ClarkeDerivatives;
use super::holtrop::{EmpiricalHullFile, HullForm};
use super::lee::AnkudinovLeeDerivatives;
use crate::error::{Error, Result};
use crate::forces::{Forces, HullModel, Motion};
use crate::ship::{AddedMasses, Particulars};

/// The paper's hydrodynamic derivatives, non-dimensional in its prime system (L² scaling for
/// forces, L³ for moments; see the module doc), computed from L = L_pp, B, T, C_B only.
/// Each field states its formula (paper equation) and, where the typeset formula had to be
/// reconstructed, the decision taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EmpiricalDerivatives {
    /// X'_u̇ = 0.55 C_B (B/L) Y'_v̇ (eq. 3; ½ρL³).
    ///
    /// Decision: the extracted text reads "X'_a = 0.55 C_B B/L Y'_v". The subscript is the
    /// surge acceleration (it multiplies u̇ in eq. 2), and the dot over the v of Y'_v̇ was lost
    /// in extraction, as it demonstrably was in eq. 9 ("(m − ½ρL³Y'_v) v̇"): an added mass is
    /// built from an added mass, m_x/m_y = 0.55 C_B B/L (8 % for KVLCC2, m_x = 6.7 % of the
    /// mass; the MMG set has 7.5 %).
    pub x_udot: f64,
    /// Y'_v̇ = −π(T/L)² [1 + 0.16 C_B B/T − 5.1 (B/L)²] (eq. 3 = Clarke et al. 1983, PMM; ½ρL³).
    pub y_vdot: f64,
    /// Y'_ṙ = −π(T/L)² [0.67 B/L − 0.0033 (B/T)²] (eq. 3 = Clarke; ½ρL⁴). Not used by the
    /// equations of motion of `dynamics.rs` (see [`EmpiricalHull::cross_added_masses`]).
    pub y_rdot: f64,
    /// N'_v̇ = −π(T/L)² [1.1 B/L − 0.041 B/T] (eq. 3 = Clarke; ½ρL⁴). Not used, as Y'_ṙ.
    pub n_vdot: f64,
    /// N'_ṙ = −π(T/L)² [1/12 + 0.017 C_B B/T − 0.33 B/L] (Clarke; ½ρL⁵).
    ///
    /// Decision: the paper prints 1/60 and 1/3 for Clarke's 0.017 and 0.33, a rounding of the
    /// cited source (−2.2 % on N'_ṙ for KVLCC2); the published Clarke coefficients are used.
    pub n_rdot: f64,
    /// Y'_v = −π(T/L)² [1 + 0.40 C_B B/T] (eq. 5 = Clarke, rotating arm).
    pub y_v: f64,
    /// Y'_r = π(T/L)² [1/2 − 2.2 B/L + 0.080 B/T] (eq. 5; Clarke writes
    /// −π(T/L)²[−1/2 + 2.2 B/L − 0.080 B/T], the same). A purely hydrodynamic derivative: the
    /// centripetal −m u r is separate (eq. 10).
    pub y_r: f64,
    /// N'_v = −π(T/L)² [1/2 + 2.4 T/L] (eq. 5 = Clarke).
    pub n_v: f64,
    /// N'_r = −π(T/L)² [1/4 + 0.039 B/T − 0.56 B/L] (eq. 5 = Clarke).
    pub n_r: f64,
    /// X'_vv = 12 · 0.07 (B/L)² (T/L) [1 + 0.8 T/B]² (eq. 6, Ankudinov; as printed, positive).
    ///
    /// Decision: kept as printed. Its magnitude (0.0030, i.e. 0.046 in MMG units) is that of
    /// the measured KVLCC2 value (−0.040 MMG) but of the other sign; a positive X'_vv (forward
    /// component of the hull's lift exceeding its induced drag) is physically possible and
    /// regressions such as Yoshimura's give it for full hulls, so there is no ground to flip
    /// it. Consequence: a little less speed loss in turns than the MMG set.
    pub x_vv: f64,
    /// X'_vr = −C_B Y'_v̇ [1 + 0.28 (1.7 − √(C_B B/T))] (eq. 6, Ankudinov; reconstructed).
    ///
    /// Decisions: (i) as in X'_u̇, "Y'_v" is read Y'_v̇ (the added mass): the term carries the
    /// potential-flow surge force m_y v r, which in the paper's eq. 10 appears only through
    /// (m + ½ρL³X'_vr) v r. (ii) The sign: potential theory gives X_vr = −Y_v̇ = +m_y,
    /// Inoue/Kijima's regression gives X'_vr = (1.11 C_B − 0.07) m'_y (+0.83 m'_y for KVLCC2)
    /// and the MMG set for KVLCC2 implies +1.01 m'_y, whereas the printed form is negative
    /// for every hull and would nearly cancel the centrifugal speed loss of a turn. The minus
    /// sign is restored: X'_vr = +0.855 m'_y for KVLCC2.
    pub x_vr: f64,
    /// X'_rr = −0.07 (B/L)² (T/L) [1 + 0.8 T/B]² (eq. 6, Ankudinov; as printed).
    pub x_rr: f64,
    /// Y'_vvv = −(1.281 T/L + 0.031) (eq. 7, Lee et al. 2003).
    ///
    /// Scaling decision for all of eq. 7: Lee et al.'s values are taken in the same L² prime
    /// system as Clarke's. Their magnitudes then agree with the MMG KVLCC2 set converted by
    /// d/L (e.g. Y'_vvr 0.026 vs 0.025), whereas in the MMG L·d scaling they would be 15 times
    /// too small.
    pub y_vvv: f64,
    /// Y'_vvr = 0.628 C_B B/L − 0.066 (eq. 7, Lee et al.).
    pub y_vvr: f64,
    /// Y'_vrr = Y'_v / 2.5 (eq. 6, Ankudinov; as printed).
    pub y_vrr: f64,
    /// Y'_rrr = 0.029 C_B B/L − 0.004 (eq. 7, Lee et al.).
    pub y_rrr: f64,
    /// N'_vvv = 0.188 T/L − 0.01 (eq. 7, Lee et al.).
    pub n_vvv: f64,
    /// N'_vvr = 0.178 C_B B/L − 0.037 (eq. 7, Lee et al.).
    pub n_vvr: f64,
    /// N'_vrr = −0.5 N'_v (eq. 6, Ankudinov; **sign restored**, the seed prints 0.5 N'_v).
    ///
    /// Decision: as printed the term is negative (N'_v < 0), and then in a turn (v' < 0,
    /// r' > 0) it turns the bow further into the turn, growing with r'²: it removes yaw
    /// damping exactly where the ship needs it. No convention flips it (both sides are odd in
    /// v). The measured KVLCC2 value is +0.055 (MMG units) and Lee et al.'s own regression
    /// (seed ref. 24) gives a positive value too; with the sign restored it is +0.0044, i.e.
    /// +0.067 in MMG units, between the two. The printed magnitude is kept; only the sign is
    /// set by the physics (yaw damping in a turn requires N'_vrr ≥ 0 in these axes).
    pub n_vrr: f64,
    /// N'_rrr = min(−(0.014 C_B B/L − 0.002), 0) (eq. 7, Lee et al.; **clamped**).
    ///
    /// Decision: the regression changes sign at C_B B/L = 0.143; below (slender hulls such as
    /// container300, C_B B/L = 0.083) it would be positive, i.e. a yaw moment growing like
    /// r'³ into the turn — with the prime-system U² r'³ = r³L³/U this runs away as the ship
    /// slows in a hard-over turn (the container300 divergence). Yaw damping requires
    /// N'_rrr ≤ 0; the regression is fitted on full hulls, so its zero crossing is read as the
    /// edge of its range and the value is clamped at 0 there (KVLCC2, 0.147: −5.5·10⁻⁵, as
    /// printed).
    pub n_rrr: f64,
}

impl EmpiricalDerivatives {
    /// All derivatives from length `l` (L_pp), beam `b`, draught `t` \[m\] and block
    /// coefficient `cb` (on L_pp); formulas on the fields.
    pub fn new(l: f64, b: f64, t: f64, cb: f64) -> EmpiricalDerivatives {
        let c = ClarkeDerivatives::new(l, b, t, cb);
        let n = AnkudinovLeeDerivatives::new(l, b, t, cb, &c);
        EmpiricalDerivatives {
            x_udot: c.x_udot,
            y_vdot: c.y_vdot,
            y_rdot: c.y_rdot,
            n_vdot: c.n_vdot,
            n_rdot: c.n_rdot,
            y_v: c.y_v,
            y_r: c.y_r,
            n_v: c.n_v,
            n_r: c.n_r,
            x_vv: n.x_vv,
            x_vr: n.x_vr,
            x_rr: n.x_rr,
            y_vvv: n.y_vvv,
            y_vvr: n.y_vvr,
            y_vrr: n.y_vrr,
            y_rrr: n.y_rrr,
            n_vvv: n.n_vvv,
            n_vvr: n.n_vvr,
            n_vrr: n.n_vrr,
            n_rrr: n.n_rrr,
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Hull model
// ---------------------------------------------------------------------------------------------

/// The paper's hull model (eqs. 2–11) with dimensional factors precomputed at build time.
///
/// Forces about midship (SI), with U = √(u² + v²), v' = v/U, r' = rL/U:
/// ```text
/// X_H = −R(u) + ½ρL² X'_vv v² + ½ρL³ (X'_vr − m'_y) v r + ½ρL⁴ X'_rr r²
/// Y_H = ½ρL² Y'_v U v + ½ρL³ (Y'_r + m'_x) U r
///       + ½ρL²U² (Y'_vvv v'³ + Y'_vvr v'² r' + Y'_vrr v' r'² + Y'_rrr r'³)
/// N_H = ½ρL³ N'_v U v + ½ρL⁴ N'_r U r
///       + ½ρL³U² (N'_vvv v'³ + N'_vvr v'² r' + N'_vrr v' r'² + N'_rrr r'³)
/// ```
/// with m'_x = −X'_u̇, m'_y = −Y'_v̇ (½ρL³).
///
/// Reconstruction decisions:
/// - The paper's cubic terms are dimensionally inconsistent as typeset ("½ρL² Y'_vvv v³",
///   "½ρL³ Y'_vrr v r r", "½ρL⁴ Y'_rrr r³"): they are read in the standard prime-system form
///   above, i.e. divided by U (and with one more power of L for the terms in r²), so that
///   every term is ∝ U².
/// - The linear terms are written with the speed U where the paper prints u (Y'_v u v,
///   Y'_r u r, ...), as in its own prime system (v' = v/U, r' = rL/U) and in MMG. The two
///   agree for ahead motion at small drift (u = U cos β); with u, all linear sway and yaw
///   damping vanishes when a ship slides broadside in a hard-over turn and reverses sign once
///   it moves astern, which made container300 diverge. On the standard KVLCC2 manoeuvres the
///   choice changes the tactical diameter by 0.05 L and the overshoots by < 0.3°.
/// - (X'_vr − m'_y) and (Y'_r + m'_x): the paper's equations of motion (eqs. 9–10) carry only
///   the rigid-body m v r and −m u r, while `dynamics.rs` adds (m + m_y) v r and −(m + m_x) u r;
///   subtracting the added-mass parts here makes the total identical to the paper's
///   (m + ½ρL³X'_vr) v r and (½ρL³Y'_r − m) u r. No Munk-moment term appears in either
///   (Clarke's N'_v, measured, includes it).
/// - R(u): see [`EmpiricalHull::resistance`].
#[derive(Debug, Clone)]
pub struct EmpiricalHull {
    /// The derivatives.
    pub d: EmpiricalDerivatives,
    /// Hull form (Holtrop–Mennen).
    pub form: HullForm,
    lpp: f64,
    q2: f64,
    q3: f64,
    q4: f64,
    /// ½ρS, for the resistance.
    half_rho_s: f64,
    /// ½ρL³ (X'_vr − m'_y).
    c_vr: f64,
    /// ½ρL³ (Y'_r + m'_x).
    c_yur: f64,
    added: AddedMasses,
}

impl EmpiricalHull {
    /// Derivatives from the particulars, form data from the `[hull]` block.
    pub fn new(f: &EmpiricalHullFile, p: &Particulars) -> Result<EmpiricalHull> {
        let form = HullForm::new(f, p)?;
        let d = EmpiricalDerivatives::new(p.lpp, p.beam, p.draft, p.cb);
        check_finite(
            "hull (empirical derivatives)",
            &[
                ("x_udot", d.x_udot),
                ("y_vdot", d.y_vdot),
                ("n_rdot", d.n_rdot),
                ("y_v", d.y_v),
                ("n_r", d.n_r),
            ],
        )?;
        for (name, v) in [
            ("X'_udot", d.x_udot),
            ("Y'_vdot", d.y_vdot),
            ("N'_rdot", d.n_rdot),
        ] {
            if v >= 0.0 {
                return Err(Error::invalid(
                    &format!("hull (empirical {name})"),
                    v,
                    "the regression gives a non-negative acceleration derivative for these proportions",
                ));
            }
        }
        let l = p.lpp;
        let q2 = 0.5 * p.rho * l * l;
        let q3 = q2 * l;
        let q4 = q3 * l;
        let q5 = q4 * l;
        let added = AddedMasses {
            mx: -q3 * d.x_udot,
            my: -q3 * d.y_vdot,
            jz: -q5 * d.n_rdot,
        };
        Ok(EmpiricalHull {
            d,
            form,
            lpp: l,
            q2,
            q3,
            q4,
            half_rho_s: 0.5 * p.rho * form.wetted_surface,
            c_vr: q3 * (d.x_vr + d.y_vdot),
            c_yur: q3 * (d.y_r - d.x_udot),
            added,
        })
    }

    /// Added masses (dimensional): m_x = −½ρL³X'_u̇, m_y = −½ρL³Y'_v̇, J_z = −½ρL⁵N'_ṙ.
    pub fn added_masses(&self) -> AddedMasses {
        self.added
    }

    /// The cross added masses the rigid-body equations of `dynamics.rs` cannot take:
    /// (−½ρL⁴Y'_ṙ \[kg m\], −½ρL⁴N'_v̇ \[kg m\]), the paper's eq. 11 off-diagonal additions.
    pub fn cross_added_masses(&self) -> (f64, f64) {
        (-self.q4 * self.d.y_rdot, -self.q4 * self.d.n_vdot)
    }

    /// Surge force X_H = −R(u) + ½ρL² X'_vv v² + ½ρL³ (X'_vr − m'_y) v r + ½ρL⁴ X'_rr r² \[N\]
    /// (finite for every state: quadratic in v, r).
    #[inline]
    pub fn surge_force(&self, u: f64, v: f64, r: f64) -> f64 {
        let d = &self.d;
        -self.resistance(u)
            + self.q2 * d.x_vv * v * v
            + self.c_vr * v * r
            + self.q4 * d.x_rr * r * r
    }

    /// Straight-ahead resistance R(u) = ½ρ S u|u| [(1 + k₁) C_F(Re) + C_A], Re = |u| L_WL/ν
    /// \[N\], positive for u > 0.
    ///
    /// Decision: the paper's hull equations (4, 8, 10) contain no X(u) term and it names no
    /// resistance method; a hull without resistance would accelerate without bound. The
    /// standard estimate allowed for this is used: ITTC-1957 friction with the Holtrop–Mennen
    /// (1982) form factor and correlation allowance, the same reference the paper gives for
    /// w and t. Wave, bulb, transom and appendage resistance are left out (small for KVLCC2 at
    /// Fn 0.14; for container300 at Fn 0.24 the total is under-estimated, typically by 10–20 %).
    /// This is the *full-scale* resistance; the MMG set's R'_0 = 0.022 is a model-scale value
    /// (2.6 times larger for KVLCC2 at full scale), which matters for propeller loading.
    #[inline]
    pub fn resistance(&self, u: f64) -> f64 {
        self.half_rho_s * u * u.abs() * self.form.c_v(u)
    }
}

impl HullModel for EmpiricalHull {
    #[inline]
    fn hull_forces(&self, u: f64, v: f64, r: f64) -> Forces {
        self.hull_forces_motion(&Motion::new(u, v, r, self.lpp))
    }

    #[inline]
    fn hull_forces_motion(&self, m: &Motion) -> Forces {
        // U, v', r' of the prime system, with the speed floored at |r| L / R'_max for very
        // tight turns at low speed (see `Motion::hull_scaling`).
        let Some(s) = m.hull_scaling() else {
            return Forces::default();
        };
        let d = &self.d;
        let (u, v, r) = (m.u, m.v, m.r);
        let vp = s.v_prime;
        let rp = s.r_prime;
        let v2 = vp * vp;
        let r2 = rp * rp;
        let uu2 = s.speed * s.speed;
        let x = self.surge_force(u, v, r);
        let uu = s.speed;
        let y = self.q2 * d.y_v * uu * v
            + self.c_yur * uu * r
            + self.q2
                * uu2
                * (d.y_vvv * v2 * vp + d.y_vvr * v2 * rp + d.y_vrr * vp * r2 + d.y_rrr * r2 * rp);
        let n = self.q3 * d.n_v * uu * v
            + self.q4 * d.n_r * uu * r
            + self.q3
                * uu2
                * (d.n_vvv * v2 * vp + d.n_vvr * v2 * rp + d.n_vrr * vp * r2 + d.n_rrr * r2 * rp);
        Forces { x, y, n }
    }
}

/// Inverse of the paper's full sway–yaw mass matrix (eq. 11, about midship),
/// \[\[m + m_y, m x_G − ½ρL⁴Y'_ṙ\], \[m x_G − ½ρL⁴N'_v̇, I_zG + m x_G² + J_z\]\], row-major,
/// in the layout of [`crate::ship::Inertia::sway_yaw_inverse`]. `dynamics.rs` uses the matrix
/// without the Y'_ṙ, N'_v̇ terms; this is for measuring what they change.
pub fn coupled_sway_yaw_inverse(hull: &EmpiricalHull, p: &Particulars) -> [f64; 4] {
    let mass = p.rho * p.displacement;
    let izg = mass * (p.kzz_over_lpp * p.lpp).powi(2);
    let (myr, nvd) = hull.cross_added_masses();
    let a = mass + hull.added.my;
    let b = p.xg * mass + myr;
    let c = p.xg * mass + nvd;
    let dd = izg + p.xg * p.xg * mass + hull.added.jz;
    let det = a * dd - b * c;
    [dd / det, -b / det, -c / det, a / det]
}

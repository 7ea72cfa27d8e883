"""shiproute against shipmmg (PyPI, scipy solve_ivp), in one process.

(a) The KVLCC2 7 m model 35° starboard turn to 360° with the MMG coefficients of
    ships/kvlcc2.toml both ways; each side at the coarsest step (ours: RK4 dt) or tolerance
    (shipmmg: RK45 rtol) whose advance, transfer and tactical diameter are within 0.1 % of its
    own converged reference (ours: RK4 at dt = default/64; shipmmg: RK45 at rtol 1e-10). The two
    converged references differ by the models themselves (shipmmg's wake fraction is
    w_P0 exp(-4 β_P²), ours the MMG C1/C2 form; its v is taken at the centre of gravity): that
    difference is printed for information, it is not an integration error.
(b) The same optimiser (scipy Powell, and cma's CMA-ES) with the same evaluation budget driving
    (i) shiproute's Passage.cost of the Bosporus case N-ideal-35 and (ii) a shipmmg-based cost in
    Python of a simplified Bosporus-like passage (see `mmg_passage_cost`): time per evaluation.
(c) 1 000 turning circles (rudder ±10…35°, 1.5…3.0 kn, model scale) through
    shiproute.turning_circles against a Python loop over shipmmg at the tolerances of (a).

Usage: python compare.py [--quick] [--json OUT]   (see run.sh, which makes the venv).
Times are wall-clock minima over repeats; the load average is printed with them.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
import tomllib
from pathlib import Path

import numpy as np
import scipy
import scipy.optimize
from scipy.interpolate import CubicSpline
from scipy.integrate import solve_ivp

import cma
import shiproute
from shipmmg.mmg_3dof import (
    Mmg3DofBasicParams,
    Mmg3DofManeuveringParams,
    simulate_mmg_3dof,
)

ROOT = Path(__file__).resolve().parents[2]
TOL = 1e-3  # 0.1 % on every turning index


def load():
    return os.getloadavg()


def best_time(fn, repeat=5, min_total=0.5):
    """Minimum wall time of fn() over `repeat` runs (at least `min_total` s in all)."""
    best = math.inf
    total = 0.0
    n = 0
    out = None
    while n < repeat or total < min_total:
        t0 = time.perf_counter()
        out = fn()
        el = time.perf_counter() - t0
        best = min(best, el)
        total += el
        n += 1
        if n >= 50:
            break
    return best, out


# --------------------------------------------------------------------------- shipmmg set-up


def shipmmg_params(scale="model"):
    """The KVLCC2 MMG coefficients of ships/kvlcc2.toml in shipmmg's dataclasses (SI)."""
    f = tomllib.loads((ROOT / "ships" / "kvlcc2.toml").read_text())
    p = f["scales"][scale]
    h, pr, ru = f["hull"], f["propeller"], f["rudder"]
    rho = p["rho_kg_m3"]
    L, d = p["lpp_m"], p["draft_m"]
    m = rho * p["displacement_m3"]
    q = 0.5 * rho * L * L * d
    basic = Mmg3DofBasicParams(
        L_pp=L,
        B=p["beam_m"],
        d=d,
        x_G=p["xg_m"],
        D_p=p["prop_diameter_m"],
        m=m,
        I_zG=m * (p["kzz_over_lpp"] * L) ** 2,
        A_R=p["rudder_area_m2"],
        η=p["prop_diameter_m"] / p["rudder_span_m"],
        m_x=h["mx_prime"] * q,
        m_y=h["my_prime"] * q,
        J_z=h["jz_prime"] * q * L * L,
        f_α=ru["f_alpha"],
        ϵ=ru["epsilon"],
        t_R=ru["t_r"],
        x_R=ru["xr_prime"] * L,
        a_H=ru["a_h"],
        x_H=ru["xh_prime"] * L,
        γ_R_minus=ru["gamma_r_beta_neg"],
        γ_R_plus=ru["gamma_r_beta_pos"],
        l_R=ru["lr_prime"],
        κ=ru["kappa"],
        t_P=pr["t_p"],
        w_P0=pr["w_p0"],
        x_P=pr["xp_prime"],
    )
    k = pr["k_t"]
    man = Mmg3DofManeuveringParams(
        k_0=k[0],
        k_1=k[1],
        k_2=k[2],
        R_0_dash=h["r0_prime"],
        X_vv_dash=h["x_vv"],
        X_vr_dash=h["x_vr"],
        X_rr_dash=h["x_rr"],
        X_vvvv_dash=h["x_vvvv"],
        Y_v_dash=h["y_v"],
        Y_r_dash=h["y_r"],
        Y_vvv_dash=h["y_vvv"],
        Y_vvr_dash=h["y_vvr"],
        Y_vrr_dash=h["y_vrr"],
        Y_rrr_dash=h["y_rrr"],
        N_v_dash=h["n_v"],
        N_r_dash=h["n_r"],
        N_vvv_dash=h["n_vvv"],
        N_vvr_dash=h["n_vvr"],
        N_vrr_dash=h["n_vrr"],
        N_rrr_dash=h["n_rrr"],
    )
    return basic, man, p, rho


def rudder_series(t, orders_rad, hold_s, rate_rad_s):
    """Rate-limited rudder angle at the times t for orders held `hold_s` each from t = 0 (the
    rudder moves toward each order at `rate_rad_s` and stops there), vectorised per hold."""
    t = np.asarray(t, float)
    out = np.empty_like(t)
    d = 0.0
    for k, o in enumerate(orders_rad):
        t0 = k * hold_s
        last = k == len(orders_rad) - 1
        m = (t >= t0) & ((t < t0 + hold_s) | last)
        out[m] = d + np.sign(o - d) * np.minimum(rate_rad_s * (t[m] - t0), abs(o - d))
        d = d + np.sign(o - d) * min(rate_rad_s * hold_s, abs(o - d))
    return out


def time_grid(t_max, t_ramp, n=400):
    """Sample times for shipmmg's input splines: dense over the first rudder ramp, then even."""
    return np.unique(np.concatenate([np.linspace(0.0, t_ramp, 40), np.linspace(t_ramp, t_max, n)]))


def shipmmg_turn(basic, man, rho, u0, nps, rudder_rad, rate, rtol, atol_scale=1e-3):
    """A shipmmg turning circle to 360° (terminal event); returns (advance, transfer,
    tactical diameter) [m] and the number of RHS evaluations."""
    t_max = 100.0 * basic.L_pp / u0
    t = time_grid(t_max, abs(rudder_rad) / rate)
    delta = rudder_series(t, [rudder_rad], t_max + 1.0, rate)
    sign = 1.0 if rudder_rad > 0 else -1.0

    def ev(target):
        def f(_t, X):
            return sign * X[5] - target

        f.terminal = target >= 2.0 * math.pi
        f.direction = 1.0
        return f

    sol = simulate_mmg_3dof(
        basic,
        man,
        t,
        delta,
        np.full_like(t, nps),
        u0=u0,
        ρ=rho,
        method="RK45",
        events=[ev(math.pi / 2), ev(math.pi), ev(2.0 * math.pi)],
        rtol=rtol,
        atol=rtol * atol_scale,
    )
    y90 = sol.y_events[0][0]
    y180 = sol.y_events[1][0]
    return (y90[3], abs(y90[4]), abs(y180[4])), sol.nfev


# --------------------------------------------------------------------------- (a)


def rel_err(a, ref):
    return max(abs(x - r) / abs(r) for x, r in zip(a, ref))


def part_a(quick):
    ship = shiproute.Ship("kvlcc2", scale="model")
    basic, man, p, rho = shipmmg_params("model")
    L = basic.L_pp
    ref_turn = shiproute.turning_circle(ship, 35.0, "stbd")
    default_dt = ref_turn["dt_s"]
    u0 = ref_turn["approach_speed_kn"] * 1852.0 / 3600.0
    nps = ref_turn["propeller_rpm"] / 60.0
    rate = math.radians(p["rudder_rate_deg_s"])
    idx = lambda r: (r["advance_L"] * L, r["transfer_L"] * L, r["tactical_diameter_L"] * L)

    # Ours: the coarsest dt within 0.1 % of dt -> 0 (RK4 at default/64).
    ours_ref = idx(shiproute.turning_circle(ship, 35.0, "stbd", dt_s=default_dt / 64))
    ours = []
    for k in [1, 2, 4, 8, 16, 32, 64, 128]:
        dt = default_dt * k
        try:
            e = rel_err(idx(shiproute.turning_circle(ship, 35.0, "stbd", dt_s=dt)), ours_ref)
        except shiproute.ShipRouteError:
            break
        ours.append((dt, e))
    dt_ok = max(dt for dt, e in ours if e <= TOL)
    t_ours, r = best_time(lambda: shiproute.turning_circle(ship, 35.0, "stbd", dt_s=dt_ok))
    e_ours = rel_err(idx(r), ours_ref)
    t_ours_default, _ = best_time(lambda: shiproute.turning_circle(ship, 35.0, "stbd"))
    t_ours_batch1, rb = best_time(
        lambda: shiproute.turning_circles(ship, rudder_deg=[35.0], dt_s=dt_ok)
    )

    # shipmmg: the loosest rtol within 0.1 % of rtol 1e-10.
    mmg_ref, _ = shipmmg_turn(basic, man, rho, u0, nps, math.radians(35.0), rate, 1e-10)
    mmg = []
    for rtol in [1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6]:
        ind, nfev = shipmmg_turn(basic, man, rho, u0, nps, math.radians(35.0), rate, rtol)
        mmg.append((rtol, rel_err(ind, mmg_ref), nfev))
    rtol_ok = max(rt for rt, e, _ in mmg if e <= TOL)
    t_mmg, (ind, nfev) = best_time(
        lambda: shipmmg_turn(basic, man, rho, u0, nps, math.radians(35.0), rate, rtol_ok),
        repeat=3,
    )
    e_mmg = rel_err(ind, mmg_ref)
    return {
        "ours_dt_study": ours,
        "ours_dt_s": dt_ok,
        "ours_default_dt_s": default_dt,
        "ours_time_s": t_ours,
        "ours_time_default_dt_s": t_ours_default,
        "ours_batch_of_one_time_s": t_ours_batch1,
        "ours_rel_error": e_ours,
        "ours_reference_indices_m": ours_ref,
        "shipmmg_rtol_study": mmg,
        "shipmmg_rtol": rtol_ok,
        "shipmmg_time_s": t_mmg,
        "shipmmg_rhs_evaluations": nfev,
        "shipmmg_rel_error": e_mmg,
        "shipmmg_reference_indices_m": mmg_ref,
        "model_difference_rel": rel_err(mmg_ref, ours_ref),
        "ratio_turning_circle": t_mmg / t_ours,
        "ratio_turning_circles_batch_of_one": t_mmg / t_ours_batch1,
        "u0_mps": u0,
        "nps": nps,
    }


# --------------------------------------------------------------------------- (b)


class MmgPassage:
    """A simplified Bosporus-like passage cost with shipmmg (Python): KVLCC2 full scale at
    10 kn (self-propulsion rpm of shiproute), 18 rudder orders held 30 s each (rate 2.34°/s),
    through a 38° starboard bend of radius 2 000 m that starts 600 m ahead; the cost is
    ∫ |cross-track distance| dt [m s] over 540 s (1 s samples of the dense output), plus 10×
    the part beyond a 400 m half-width lane. Not the Bosporus geometry or weather of
    shiproute's Passage: a cost of the same shape and the same simulation length."""

    def __init__(self, rtol):
        self.basic, self.man, p, self.rho = shipmmg_params("full")
        ship = shiproute.Ship("kvlcc2")
        r = shiproute.turning_circles(ship, rudder_deg=[35.0], speed_kn=[10.0])
        self.nps = r["propeller_rpm"][0] / 60.0
        self.u0 = 10.0 * 1852.0 / 3600.0
        self.rate = math.radians(2.34)
        self.rtol = rtol
        self.t = np.linspace(0.0, 540.0, 541)
        self.ts = np.arange(0.0, 540.0 + 1e-9, 1.0)
        # Centreline: straight 600 m north, then an arc of radius R = 2 km turning 38° to
        # starboard (centre 2 km east of its start), then straight on.
        self.R, self.a = 2000.0, math.radians(38.0)
        self.evals = 0

    def xte(self, x, y):
        """Distance [m] of the points (x north, y east) from the centreline (closed form)."""
        R, a = self.R, self.a
        d1 = np.hypot(np.maximum(x - 600.0, 0.0) + np.minimum(x, 0.0), y)  # first leg
        cx, cy = 600.0, R
        ang = np.arctan2(x - cx, cy - y)  # 0 at the arc's start, growing along it
        on_arc = (ang >= 0.0) & (ang <= a)
        d2 = np.where(on_arc, np.abs(np.hypot(x - cx, y - cy) - R), np.inf)
        ex, ey = cx + R * math.sin(a), cy - R * math.cos(a)
        ux, uy = math.cos(a), math.sin(a)
        s = np.maximum((x - ex) * ux + (y - ey) * uy, 0.0)
        d3 = np.hypot(x - ex - s * ux, y - ey - s * uy)
        return np.minimum(np.minimum(d1, d2), d3)

    def cost(self, x_deg):
        self.evals += 1
        orders = np.radians(np.clip(np.asarray(x_deg, float), -35.0, 35.0))
        delta = rudder_series(self.t, orders, 30.0, self.rate)
        sol = simulate_mmg_3dof(
            self.basic,
            self.man,
            self.t,
            delta,
            np.full_like(self.t, self.nps),
            u0=self.u0,
            ρ=self.rho,
            method="RK45",
            rtol=self.rtol,
            atol=self.rtol * 1e-3,
        )
        X = sol.sol(self.ts)
        d = self.xte(X[3], X[4])
        return float(np.sum(d + 10.0 * np.maximum(d - 400.0, 0.0)))


def drive(cost, n, budget, seed=1):
    """Powell and CMA-ES on `cost` with `budget` evaluations each; time per evaluation."""
    out = {}
    x0 = np.zeros(n)
    calls = [0]

    def f(x):
        calls[0] += 1
        return cost(x)

    calls[0] = 0
    t0 = time.perf_counter()
    scipy.optimize.minimize(
        f, x0, method="Powell", bounds=[(-35, 35)] * n, options={"maxfev": budget, "xtol": 1e-9, "ftol": 1e-12}
    )
    el = time.perf_counter() - t0
    out["powell"] = {"evaluations": calls[0], "time_s": el, "per_eval_s": el / calls[0]}
    calls[0] = 0
    t0 = time.perf_counter()
    es = cma.CMAEvolutionStrategy(
        x0, 10.0, {"bounds": [-35, 35], "maxfevals": budget, "seed": seed, "verbose": -9}
    )
    while not es.stop():
        xs = es.ask()
        es.tell(xs, [f(x) for x in xs])
    el = time.perf_counter() - t0
    out["cma"] = {"evaluations": calls[0], "time_s": el, "per_eval_s": el / calls[0]}
    return out


def part_b(rtol, quick):
    budget = 40 if quick else 100
    p = shiproute.Passage(str(ROOT / "scenarios" / "bosporus.toml"), "N-ideal-35")
    ours = drive(p.cost, p.orders, budget)
    mp = MmgPassage(rtol)
    mmg = drive(mp.cost, 18, budget)
    return {
        "budget": budget,
        "ours": ours,
        "shipmmg": mmg,
        "ratio_powell": mmg["powell"]["per_eval_s"] / ours["powell"]["per_eval_s"],
        "ratio_cma": mmg["cma"]["per_eval_s"] / ours["cma"]["per_eval_s"],
        "shipmmg_rtol": rtol,
    }


# --------------------------------------------------------------------------- (c)


def part_c(a, quick):
    n = 1000
    rng = np.random.default_rng(1)
    rudder = rng.uniform(10.0, 35.0, n) * rng.choice([-1.0, 1.0], n)
    speed = rng.uniform(1.5, 3.0, n)
    ship = shiproute.Ship("kvlcc2", scale="model")
    dt = a["ours_dt_s"]
    threads = os.cpu_count()
    t_batch, out = best_time(
        lambda: shiproute.turning_circles(ship, rudder_deg=rudder, speed_kn=speed, dt_s=dt),
        repeat=3,
    )
    t_batch1, _ = best_time(
        lambda: shiproute.turning_circles(
            ship, rudder_deg=rudder, speed_kn=speed, dt_s=dt, threads=1
        ),
        repeat=3,
    )
    basic, man, p, rho = shipmmg_params("model")
    rate = math.radians(p["rudder_rate_deg_s"])
    m = 100 if quick else n
    t0 = time.perf_counter()
    for i in range(m):
        shipmmg_turn(
            basic,
            man,
            rho,
            speed[i] * 1852.0 / 3600.0,
            out["propeller_rpm"][i] / 60.0,
            math.radians(rudder[i]),
            rate,
            a["shipmmg_rtol"],
        )
    t_loop = (time.perf_counter() - t0) * n / m
    return {
        "n": n,
        "shipmmg_turns_timed": m,
        "ours_batch_time_s": t_batch,
        "ours_batch_threads": threads,
        "ours_batch_1_thread_time_s": t_batch1,
        "shipmmg_loop_time_s": t_loop,
        "ratio": t_loop / t_batch,
        "ratio_1_thread": t_loop / t_batch1,
        "parallel_efficiency": t_batch1 / (t_batch * threads),
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    info = {
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "cma": cma.__version__,
        "shiproute": shiproute.__version__,
        "cpu": platform.processor() or platform.machine(),
        "cores": os.cpu_count(),
        "load_before": load(),
    }
    res = {"info": info}
    res["a"] = part_a(args.quick)
    info["load_after_a"] = load()
    a = res["a"]
    print(f"(a) 35° turn, KVLCC2 model, load {info['load_after_a'][0]:.1f}")
    print(
        f"    ours   : dt {a['ours_dt_s']:.3g} s, error {a['ours_rel_error']:.2e}, "
        f"{a['ours_time_s'] * 1e3:.3f} ms (turning_circle; default dt {a['ours_default_dt_s']} s: "
        f"{a['ours_time_default_dt_s'] * 1e3:.3f} ms; batch of one {a['ours_batch_of_one_time_s'] * 1e3:.3f} ms)"
    )
    print(
        f"    shipmmg: rtol {a['shipmmg_rtol']:.0e}, error {a['shipmmg_rel_error']:.2e}, "
        f"{a['shipmmg_time_s'] * 1e3:.2f} ms ({a['shipmmg_rhs_evaluations']} RHS evaluations)"
    )
    print(
        f"    ratio {a['ratio_turning_circle']:.0f}x (turning_circle), "
        f"{a['ratio_turning_circles_batch_of_one']:.0f}x (turning_circles of one); "
        f"converged models differ by {a['model_difference_rel'] * 100:.2f} %"
    )
    res["b"] = part_b(a["shipmmg_rtol"], args.quick)
    info["load_after_b"] = load()
    b = res["b"]
    print(f"(b) optimiser-driven cost, budget {b['budget']}, load {info['load_after_b'][0]:.1f}")
    for k in ["powell", "cma"]:
        print(
            f"    {k:6s}: ours {b['ours'][k]['per_eval_s'] * 1e3:.3f} ms/eval, "
            f"shipmmg {b['shipmmg'][k]['per_eval_s'] * 1e3:.1f} ms/eval, "
            f"ratio {b['ratio_' + k]:.0f}x"
        )
    res["c"] = part_c(a, args.quick)
    info["load_after_c"] = load()
    c = res["c"]
    print(f"(c) {c['n']} turning circles, load {info['load_after_c'][0]:.1f}")
    print(
        f"    ours batch: {c['ours_batch_time_s']:.3f} s on {c['ours_batch_threads']} threads "
        f"({c['ours_batch_1_thread_time_s']:.3f} s on 1, efficiency {c['parallel_efficiency'] * 100:.0f} %)"
    )
    print(
        f"    shipmmg loop: {c['shipmmg_loop_time_s']:.1f} s "
        f"({c['shipmmg_turns_timed']} timed), ratio {c['ratio']:.0f}x ({c['ratio_1_thread']:.0f}x vs 1 thread)"
    )
    if args.json:
        args.json.write_text(json.dumps(res, indent=2, default=float))


if __name__ == "__main__":
    main()

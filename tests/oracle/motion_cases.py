#!/usr/bin/env python3
"""Independent oracle for the vehicle-motion extensions: initial roll, drag segments, roll marks.

It generates randomized case files under tests/it/data/motion/ and the roots
(ejection times whose predicted rest position is the documented one) at every
parameter corner, in tests/it/data/motion/expected.json; --check re-reads the
case files as a user's files, recomputes everything and compares.

The vehicle-motion rules (all under `vehicle:`, SI internally):

1. `initial_roll` (default 0) is theta(0) = theta_0; `rolls` / `roll_angle` is
   the total roll at rest counted from upright.  Without roll marks
   theta(t) = theta_0 + theta_p(t), theta_p from eqs. 5 to 7 with theta_roll
   replaced by theta_roll - theta_0.
2. `drag_factor` may be a list of segments `{to, drag_factor}`; segment i covers
   (x_{i-1}, x_i] with deceleration f_i g; the speed is zero at rest and is
   worked backwards (v_{i-1}^2 = v_i^2 + 2 f_i g (x_i - x_{i-1})).  A plain
   value or `[low, high]` is one segment (eqs. 1 to 4).
3. `roll_marks` `{x | t, roll}` (roll an absolute roll number): x marks become
   times through the corner's translation; theta(t) is SciPy's
   PchipInterpolator through (0, theta_0), the marks, (t_roll, theta_roll);
   omega is its derivative.
4. Corners: the drag factor of each segment, then launch radius, then slide
   friction, low before high; one code letter each (L, H, or - for a single value).
5. The occupant model (eqs. 9 to 21) is the paper's, as in evidence_cases.py.

The roots are found by a dense scan (SCAN_POINTS samples uniform in
s = sqrt(t / t_roll) per corner, vectorized with NumPy) and bisection of every
sign change to full double precision.

Python 3.11 with PyYAML, NumPy and SciPy (`pip install pyyaml numpy scipy`).
From the repository root:

    python3 tests/oracle/motion_cases.py --generate   # rewrite the cases and expected.json
    python3 tests/oracle/motion_cases.py --check      # recompute from the yaml and compare
"""

import argparse
import itertools
import json
import math
import random
import re
import sys
import time
from pathlib import Path
from types import SimpleNamespace as Record

import numpy as np
import yaml
from scipy.interpolate import PchipInterpolator

sys.dont_write_bytecode = True  # no __pycache__ beside the oracles
sys.path.insert(0, str(Path(__file__).resolve().parent))
import evidence_cases as base  # noqa: E402  (the paper's base model; units and eqs. 1-21)

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "it" / "data" / "motion"
EXPECTED = "expected.json"

SEED = 20070416
CASE_COUNT = 12
SCAN_POINTS = 400_001  # residual samples per corner, uniform in s = sqrt(t / t_roll)
CHECK_TOLERANCE = 1e-9  # s: --check compares times (and t_roll) to this
EXPECTED_TOLERANCE = 1e-6  # s: written to expected.json for the Rust test
MAX_CORNERS = 1024

# Generation acceptance: what makes a root fragile to compare
MIN_ROOT_GAP = 1e-3  # s between two roots of one corner
MIN_SLOPE = 0.05  # m/s, |dF/dt| on both sides of every root
MIN_EDGE_GAP = 1e-3  # s between a root and t = 0 or t = t_roll
MIN_NEAR_MISS = 0.05  # m: |F| at a local extremum of F that does not cross zero
SLOPE_STEP = 1e-7  # s, one-sided differences for dF/dt

FOOT, INCH = base.FOOT, base.INCH


# ==== Case files

VEHICLE_KEYS = {"roll_distance", "rolls", "roll_angle", "drag_factor", "heading_change",
                "initial_roll", "roll_marks"}


def time_value(value, where):
    return base.dimensional(value, "time", where)


def load_case(path):
    """The case file as the rules read it; SI units."""
    raw = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    v = raw["vehicle"]
    unknown = set(v) - VEHICLE_KEYS
    if unknown:
        raise ValueError(f"{path}: vehicle: unknown keys {sorted(unknown)}")
    if ("rolls" in v) == ("roll_angle" in v):
        raise ValueError(f"{path}: vehicle: give exactly one of rolls and roll_angle")
    if base.optional(v, "heading_change", base.angle, 0.0) != 0.0:
        raise ValueError(f"{path}: this oracle handles straight paths only")
    roll_distance = base.length(v["roll_distance"], "vehicle.roll_distance")
    if "rolls" in v:
        total_roll = base.rolls(v["rolls"], "vehicle.rolls") * math.tau
    else:
        total_roll = base.angle(v["roll_angle"], "vehicle.roll_angle")
    initial_roll = base.optional(v, "initial_roll", base.angle, 0.0)

    drag = v["drag_factor"]
    if isinstance(drag, list) and drag and all(isinstance(s, dict) for s in drag):
        segments = []
        for i, s in enumerate(drag):
            where = f"vehicle.drag_factor[{i}]"
            if set(s) != {"to", "drag_factor"}:
                raise ValueError(f"{path}: {where}: keys must be `to` and `drag_factor`")
            segments.append(Record(to=base.length(s["to"], where + ".to"),
                                   drag=base.bracket(s["drag_factor"], base.plain,
                                                     where + ".drag_factor")))
        ends_at = [s.to for s in segments]
        if any(b <= a for a, b in zip([0.0] + ends_at, ends_at)):
            raise ValueError(f"{path}: drag segments: `to` must increase strictly from 0")
        if ends_at[-1] != roll_distance:
            raise ValueError(f"{path}: drag segments: the last `to` must be the roll distance")
    else:
        segments = [Record(to=roll_distance,
                           drag=base.bracket(drag, base.plain, "vehicle.drag_factor"))]

    marks = []
    for i, m in enumerate(v.get("roll_marks") or []):
        where = f"vehicle.roll_marks[{i}]"
        if set(m) not in ({"x", "roll"}, {"t", "roll"}):
            raise ValueError(f"{path}: {where}: a mark is {{x, roll}} or {{t, roll}}")
        kind = "x" if "x" in m else "t"
        at = base.length(m["x"], where + ".x") if kind == "x" else time_value(m["t"], where + ".t")
        marks.append(Record(kind=kind, at=at,
                            theta=base.rolls(m["roll"], where + ".roll") * math.tau))

    case = Record(
        gravity=base.optional(raw, "gravity",
                              lambda x, w: base.dimensional(x, "acceleration", w),
                              base.PAPER_GRAVITY),
        roll_distance=roll_distance, total_roll=total_roll, initial_roll=initial_roll,
        segments=segments, marks=marks, occupants=[])
    for o in raw["occupants"]:
        rest = o["rest_position"]
        if isinstance(rest, dict):
            raise ValueError(f"{path}: occupant {o['id']}: scalar rest positions only")
        case.occupants.append(Record(
            id=str(o["id"]).strip(),
            portal_angle=base.optional(o, "portal_angle", base.angle,
                                       base.PORTAL_ANGLE[o["side"]]),
            launch_radius=base.bracket(o["launch_radius"], base.length, "launch_radius"),
            slide_friction=base.bracket(o["slide_friction"], base.plain, "slide_friction"),
            rest=base.length(rest, "rest_position")))
    return case


# ==== Vehicle motion (rules 1 to 3)

class Motion:
    """The vehicle state (x_cg, v_cg, theta, omega) of one vehicle corner."""

    def __init__(self, case, drag_factors):
        g = case.gravity
        n = len(case.segments)
        self.xs = [0.0] + [s.to for s in case.segments]  # x_0 .. x_n
        self.decel = [None] + [f * g for f in drag_factors]  # a_1 .. a_n (index 1-based)
        self.vs = [0.0] * (n + 1)  # v_0 .. v_n; v_n = 0 at rest
        for i in range(n, 0, -1):
            self.vs[i - 1] = math.sqrt(self.vs[i] ** 2
                                       + 2.0 * self.decel[i] * (self.xs[i] - self.xs[i - 1]))
        self.ts = [0.0]  # t_0 .. t_n, cumulative segment times
        for i in range(1, n + 1):
            self.ts.append(self.ts[-1] + (self.vs[i - 1] - self.vs[i]) / self.decel[i])
        self.v_init = self.vs[0]
        self.t_roll = self.ts[-1]
        self.theta0, self.total = case.initial_roll, case.total_roll
        self.ts_array = np.array(self.ts)
        self.pchip = self.rate = None
        self.knots = None
        if case.marks:
            times = [m.at if m.kind == "t" else self.time_at(m.at) for m in case.marks]
            knots_t = [0.0] + times + [self.t_roll]
            knots_theta = [self.theta0] + [m.theta for m in case.marks] + [self.total]
            if any(b <= a for a, b in zip(knots_t, knots_t[1:])):
                raise ValueError(f"roll marks are not strictly increasing in time inside "
                                 f"(0, t_roll) at drag factors {drag_factors}: {knots_t}")
            if any(b <= a for a, b in zip(knots_theta, knots_theta[1:])):
                raise ValueError("roll marks are not strictly increasing in roll between "
                                 "the initial and the total roll")
            self.knots = (knots_t, knots_theta)
            self.pchip = PchipInterpolator(np.array(knots_t), np.array(knots_theta))
            self.rate = self.pchip.derivative()
        else:
            self.peak_rate = 3.0 * (self.total - self.theta0) / (2.0 * self.t_roll)

    def segment_of_x(self, x):
        """Index i of the segment (x_{i-1}, x_i] holding x (x = 0: segment 1)."""
        for i in range(1, len(self.xs)):
            if x <= self.xs[i]:
                return i
        raise ValueError(f"x = {x} m is beyond the roll distance")

    def time_at(self, x):
        """The time at which x_cg = x (0 < x <= roll distance)."""
        if not 0.0 < x <= self.xs[-1]:
            raise ValueError(f"an x mark at {x} m is not inside the roll distance")
        i = self.segment_of_x(x)
        dx, v, a = x - self.xs[i - 1], self.vs[i - 1], self.decel[i]
        # x_{i-1} + v tau - a tau^2 / 2 = x, the smaller root, written without cancellation
        return self.ts[i - 1] + 2.0 * dx / (v + math.sqrt(max(v * v - 2.0 * a * dx, 0.0)))

    def translation(self, t):
        """x_cg(t), v_cg(t) for an array of times; segment i covers (t_{i-1}, t_i]."""
        t = np.asarray(t, dtype=float)
        n = len(self.xs) - 1
        i = np.clip(np.searchsorted(self.ts_array, t, side="left"), 1, n)
        x0 = np.array(self.xs)[i - 1]
        v0 = np.array(self.vs)[i - 1]
        a = np.array([0.0] + self.decel[1:])[i]
        tau = t - self.ts_array[i - 1]
        return x0 + v0 * tau - a * tau * tau / 2.0, v0 - a * tau

    def rotation(self, t):
        """theta(t), omega(t) for an array of times."""
        t = np.asarray(t, dtype=float)
        if self.pchip is not None:
            return self.pchip(t), self.rate(t)
        u = t / self.t_roll
        theta = self.theta0 + 4.0 * self.peak_rate * self.t_roll * (
            2.0 * u ** 1.5 / 3.0 - u * u / 2.0)
        return theta, 4.0 * self.peak_rate * (np.sqrt(u) - u)


# ==== The occupant model (eqs. 9 to 21), vectorized; base.eject is the scalar original

def rest_position(motion, g, portal_angle, radius, friction, t):
    """Eq. 21: x_rest(t) for an array of ejection times (and theta at those times)."""
    x_cg, v_cg = motion.translation(t)
    theta, omega = motion.rotation(t)
    release = theta + portal_angle  # theta + phi
    x0 = x_cg - radius * np.cos(release)  # eq. 9
    z0 = radius * (1.0 + np.sin(release))  # eq. 10
    vx = v_cg + omega * radius * np.sin(release)  # eq. 11
    vz = omega * radius * np.cos(release)  # eq. 12
    h = z0 + vz * vz / (2.0 * g)  # eq. 13
    land_vz = np.sqrt(2.0 * g * h)  # eq. 14
    t_air = vz / g + np.sqrt(2.0 * h / g)  # eq. 16
    land_x = x0 + vx * t_air  # eqs. 15, 17, 18
    loss = np.minimum(friction * land_vz, np.abs(vx))  # eq. 19, limited to |v_x|
    left = np.abs(vx) - loss
    slide = np.copysign(left * left / (2.0 * friction * g), vx)  # eq. 20, signed
    return land_x + slide, theta


# ==== Corners and roots

def ends(low_high):
    low, high = low_high
    return [("L", low), ("H", high)] if low != high else [("-", low)]


def vehicle_corners(case):
    """(code, drag factors) for every combination of the segments' drag factor ends."""
    for combo in itertools.product(*(ends(s.drag) for s in case.segments)):
        yield "".join(c for c, _ in combo), [f for _, f in combo]


def corners(case, occupant):
    """Drag factor of segment 1..n, launch radius, slide friction; low before high."""
    dims = [ends(s.drag) for s in case.segments]
    dims += [ends(occupant.launch_radius), ends(occupant.slide_friction)]
    for combo in itertools.product(*dims):
        code = "".join(c for c, _ in combo)
        values = [v for _, v in combo]
        yield code, values[:-2], values[-2], values[-1]


def bisect_all(f, lo, hi, f_lo):
    """Bisects every bracket [lo_k, hi_k] (f changes sign) at once, to full precision."""
    lo, hi, f_lo = lo.copy(), hi.copy(), f_lo.copy()
    for _ in range(1100):
        mid = 0.5 * (lo + hi)
        active = (lo < mid) & (mid < hi)
        if not active.any():
            break
        f_mid = f(mid)
        exact = active & (f_mid == 0.0)
        lo[exact] = hi[exact] = mid[exact]
        left = active & ~exact & ((f_mid > 0.0) == (f_lo > 0.0))
        right = active & ~exact & ~left
        lo[left], f_lo[left] = mid[left], f_mid[left]
        hi[right] = mid[right]
    return 0.5 * (lo + hi)


def solve_corner(motion, g, occupant, radius, friction):
    """(roots, diagnostics) of x_rest(t) - R over [0, t_roll]."""

    def f(t):
        return rest_position(motion, g, occupant.portal_angle, radius, friction, t)[0] \
            - occupant.rest

    s = np.linspace(0.0, 1.0, SCAN_POINTS)
    t = motion.t_roll * s * s
    t[-1] = motion.t_roll
    values = f(t)
    zero = values == 0.0
    change = (values[:-1] != 0.0) & (values[1:] != 0.0) & \
        ((values[:-1] > 0.0) != (values[1:] > 0.0))
    k = np.nonzero(change)[0]
    roots = np.concatenate([t[zero], bisect_all(f, t[k], t[k + 1], values[k])])
    roots.sort()
    theta = rest_position(motion, g, occupant.portal_angle, radius, friction, roots)[1]

    # Diagnostics for fragility: slopes at the roots, gaps, near-miss extrema
    h = SLOPE_STEP
    f0 = f(roots)
    slope_right = (f(np.minimum(roots + h, motion.t_roll)) - f0) / h
    slope_left = (f0 - f(np.maximum(roots - h, 0.0))) / h
    slopes = np.minimum(np.abs(slope_right), np.abs(slope_left))
    same_side = np.sign(slope_right) == np.sign(slope_left)
    d = np.diff(values)
    turn = np.nonzero(np.sign(d[:-1]) != np.sign(d[1:]))[0] + 1  # interior extrema
    miss = [abs(values[i]) for i in turn
            if values[i - 1] * values[i + 1] > 0.0 and values[i] * values[i - 1] > 0.0]
    diag = Record(
        min_slope=float(slopes.min()) if len(roots) else math.inf,
        kinks_ok=bool(same_side.all()),
        min_gap=float(np.diff(roots).min()) if len(roots) > 1 else math.inf,
        edge_gap=float(min(roots[0], motion.t_roll - roots[-1])) if len(roots) else math.inf,
        ends_miss=float(min(abs(values[0]), abs(values[-1]))),
        near_miss=float(min(miss)) if miss else math.inf)
    return [(float(r), float(th / math.tau)) for r, th in zip(roots, theta)], diag


def solve_case(case):
    """{occupant id: {corner code: record}}, and the worst diagnostics."""
    g = case.gravity
    motions = {tuple(f): Motion(case, f) for _, f in vehicle_corners(case)}
    out, worst = {}, Record(min_slope=math.inf, min_gap=math.inf, edge_gap=math.inf,
                            ends_miss=math.inf, near_miss=math.inf, kinks_ok=True,
                            corners=0, roots=0, min_roots=math.inf)
    for occupant in case.occupants:
        table = out[occupant.id] = {}
        listed = list(corners(case, occupant))
        if len(listed) > MAX_CORNERS:
            raise ValueError(f"occupant {occupant.id}: {len(listed)} corners (at most "
                             f"{MAX_CORNERS})")
        for code, factors, radius, friction in listed:
            motion = motions[tuple(factors)]
            roots, diag = solve_corner(motion, g, occupant, radius, friction)
            table[code] = {"drag_factors": factors, "launch_radius_m": radius,
                           "slide_friction": friction, "t_roll_s": motion.t_roll,
                           "roots": [{"t": t, "roll": roll} for t, roll in roots]}
            for key in ("min_slope", "min_gap", "edge_gap", "ends_miss", "near_miss"):
                setattr(worst, key, min(getattr(worst, key), getattr(diag, key)))
            worst.kinks_ok = worst.kinks_ok and diag.kinks_ok
            worst.corners += 1
            worst.roots += len(roots)
            worst.min_roots = min(worst.min_roots, len(roots))
    return out, worst


def fragile(worst):
    """Why a case's roots are fragile to compare, or None."""
    if worst.min_roots < 1:
        return "a corner without roots"
    if worst.min_gap < MIN_ROOT_GAP:
        return f"roots {worst.min_gap:.2e} s apart"
    if worst.min_slope < MIN_SLOPE or not worst.kinks_ok:
        return f"|dF/dt| = {worst.min_slope:.3f} m/s at a root"
    if worst.edge_gap < MIN_EDGE_GAP:
        return "a root at an end of [0, t_roll]"
    if worst.ends_miss < MIN_NEAR_MISS or worst.near_miss < MIN_NEAR_MISS:
        return f"a near miss of {min(worst.ends_miss, worst.near_miss):.3f} m"
    return None


# ==== Random cases

def fmt(x, digits):
    text = f"{x:.{digits}f}".rstrip("0").rstrip(".")
    return text if text not in ("", "-0") else "0"


class Writer:
    """Lengths in ft or m (the case's units); the numbers as written are the truth."""

    def __init__(self, si):
        self.si = si

    def length(self, feet):
        return f"{fmt(feet * FOOT, 3)} m" if self.si else f"{fmt(feet, 2)} ft"

    def radius(self, inches):
        return f"{fmt(inches * 2.54, 1)} cm" if self.si else f"{fmt(inches, 2)} in"


def plain_range(values):
    if len(values) == 1:
        return fmt(values[0], 3)
    return f"[{fmt(values[0], 3)}, {fmt(values[1], 3)}]"


def draw_factor(rng, ranged):
    low = rng.uniform(0.3, 0.55)
    if not ranged:
        return [round(low + rng.uniform(0.0, 0.15), 3)]
    return [round(low, 3), round(min(0.7, low + rng.uniform(0.08, 0.2)), 3)]


def draw_case_text(rng, name, kind, si):
    """One random case file as text: kind is initial, segments, marks or all."""
    w = Writer(si)
    d_ft = round(rng.uniform(80.0, 200.0), 2)
    n_rolls = round(rng.uniform(2.0, 5.0), 2)
    with_initial = kind in ("initial", "all")
    theta0_deg = round(rng.uniform(5.0, 60.0), 1) if with_initial else 0.0
    lines = [f"# Generated by tests/oracle/motion_cases.py --generate ({kind}); do not edit:",
             "# expected.json holds the roots computed from this text.",
             f"title: Motion oracle {name} ({kind})",
             f"units: {'si' if si else 'us'}"]
    if si and rng.random() < 0.5:
        lines.append("gravity: 9.80665 m/s^2")
    lines += ["vehicle:", f"  roll_distance: {w.length(d_ft)}"]
    if rng.random() < 0.2:
        lines.append(f"  roll_angle: {fmt(n_rolls * 360.0, 1)} deg")
    else:
        lines.append(f"  rolls: {fmt(n_rolls, 2)}")
    if with_initial:
        lines.append(f"  initial_roll: {fmt(theta0_deg, 1)} deg")

    if kind in ("segments", "all"):
        n = rng.choice((2, 3))
        while True:
            cuts = sorted(round(rng.uniform(0.1, 0.9) * d_ft, 2) for _ in range(n - 1))
            edges = [0.0] + cuts + [d_ft]
            if all(b - a >= 0.12 * d_ft for a, b in zip(edges, edges[1:])):
                break
        ranged = [rng.random() < 0.6 for _ in range(n)]
        if not any(ranged):
            ranged[rng.randrange(n)] = True
        if all(ranged) and rng.random() < 0.5:
            ranged[rng.randrange(n)] = False
        lines.append("  drag_factor:")
        for i in range(n):
            to = w.length(edges[i + 1]) if i + 1 < n else w.length(d_ft)
            lines.append(f"    - {{to: {to}, drag_factor: "
                         f"{plain_range(draw_factor(rng, ranged[i]))}}}")
    else:
        lines.append(f"  drag_factor: {plain_range(draw_factor(rng, True))}")

    if kind in ("marks", "all"):
        # Mark positions first; the times and rolls depend on the motion, so the
        # mark block is filled in by `add_marks` once the vehicle is known.
        lines.append("  roll_marks: MARKS")

    occupants = [("1L", "leading"), ("2R", "trailing")]
    count = rng.choice((1, 2, 2))
    chosen = occupants if count == 2 else [rng.choice(occupants)]
    lines.append("occupants:")
    for oid, side in chosen:
        lines += [f"  - id: {oid}", f"    side: {side}"]
        if rng.random() < 0.25:
            base_angle = 130.0 if side == "leading" else 35.0
            lines.append(f"    portal_angle: {fmt(base_angle + rng.uniform(-15, 15), 1)} deg")
        low = rng.uniform(20.0, 36.0)
        if rng.random() < 0.85:
            lines.append(f"    launch_radius: [{w.radius(round(low, 2))}, "
                         f"{w.radius(round(low + rng.uniform(3.0, 6.0), 2))}]")
        else:
            lines.append(f"    launch_radius: {w.radius(round(low, 2))}")
        mu = rng.uniform(0.5, 0.65)
        if rng.random() < 0.7:
            lines.append(f"    slide_friction: [{fmt(mu, 3)}, "
                         f"{fmt(min(0.8, mu + rng.uniform(0.08, 0.15)), 3)}]")
        else:
            lines.append(f"    slide_friction: {fmt(mu, 3)}")
        lines.append(f"    rest_position: REST_{oid}")  # chosen by `add_rest`
    return "\n".join(lines) + "\n", Record(d_ft=d_ft, rolls=n_rolls, theta0_deg=theta0_deg, si=si)


def add_marks(rng, text, facts):
    """Replaces the MARKS placeholder with 1 to 3 marks valid at every vehicle corner;
    None if the draw fails."""
    w = Writer(facts.si)
    text_ok = re.sub(r"REST_\w+", w.length(facts.d_ft + 50.0), text)
    probe = load_case_text(text_ok.replace("  roll_marks: MARKS\n", ""))
    motions = [Motion(probe, f) for _, f in vehicle_corners(probe)]
    shortest = min(m.t_roll for m in motions)
    reference = motions[0]
    count = rng.choice((1, 2, 3))
    kinds = [rng.choice("xt") for _ in range(count)]
    if count >= 2 and len(set(kinds)) == 1:
        kinds[rng.randrange(count)] = "t" if kinds[0] == "x" else "x"
    drawn = []
    for kind in kinds:
        if kind == "x":
            x_ft = round(rng.uniform(0.08, 0.92) * facts.d_ft, 2)
            drawn.append(("x", x_ft, reference.time_at(x_ft * FOOT)))
        else:
            t = round(rng.uniform(0.08, 0.92) * shortest, 3)
            drawn.append(("t", t, t))
    drawn.sort(key=lambda m: m[2])
    # Rolls near what the prescribed function gives at the reference corner, jittered
    theta_p = reference.rotation(np.array([m[2] for m in drawn]))[0] / math.tau
    start, total = facts.theta0_deg / 360.0, facts.rolls
    marks_rolls = [round(float(r) + rng.uniform(-0.35, 0.35), 3) for r in theta_p]
    entries = []
    for (kind, at, _), roll in zip(drawn, marks_rolls):
        where = w.length(at) if kind == "x" else (
            f"{fmt(at * 1000.0, 0)} ms" if rng.random() < 0.2 else f"{fmt(at, 3)} s")
        roll_text = f'"{fmt(roll, 3)} rolls"' if rng.random() < 0.2 else fmt(roll, 3)
        entries.append(f"    - {{{kind}: {where}, roll: {roll_text}}}")
    full = text.replace("  roll_marks: MARKS\n", "  roll_marks:\n" + "\n".join(entries) + "\n")
    case = load_case_text(re.sub(r"REST_\w+", w.length(facts.d_ft + 50.0), full))
    # Margins: 0.05 rolls between successive knots, 0.02 s between knot times
    knot_rolls = [start] + [m.theta / math.tau for m in case.marks] + [total]
    if any(b - a < 0.05 for a, b in zip(knot_rolls, knot_rolls[1:])):
        return None
    for _, f in vehicle_corners(case):
        try:
            m = Motion(case, f)
        except ValueError:
            return None
        if any(b - a < 0.02 for a, b in zip(m.knots[0], m.knots[0][1:])):
            return None
    return full


def add_rest(rng, text, facts):
    """Replaces each REST_<id> placeholder with a rest position 20 to 100 ft beyond
    the roll distance that every corner reaches (so that every corner has a root),
    the best of a few random levels by the number of crossings; None if none."""
    w = Writer(facts.si)
    dummy = w.length(facts.d_ft + 50.0)
    case = load_case_text(re.sub(r"REST_\w+", dummy, text))
    g = case.gravity
    motions = {tuple(f): Motion(case, f) for _, f in vehicle_corners(case)}
    s = np.linspace(0.0, 1.0, 20001)
    for occupant in case.occupants:
        curves = []
        for _, factors, radius, friction in corners(case, occupant):
            m = motions[tuple(factors)]
            curves.append(rest_position(m, g, occupant.portal_angle, radius, friction,
                                        m.t_roll * s * s)[0] / FOOT)
        low = max(max(c.min() for c in curves), facts.d_ft + 20.0) + 0.5
        high = min(min(c.max() for c in curves), facts.d_ft + 100.0) - 0.5
        if low >= high:
            return None
        best = None
        for _ in range(8):
            level = round(rng.uniform(low, high), 2)
            counts = [int(np.count_nonzero(np.diff(np.sign(c - level)))) for c in curves]
            score = (min(counts), sum(counts))
            if best is None or score > best[0]:
                best = (score, level)
        text = text.replace(f"REST_{occupant.id}\n", w.length(best[1]) + "\n")
    return text


def load_case_text(text):
    """load_case on text (through a temporary file name-free path)."""
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(text)
    try:
        return load_case(f.name)
    finally:
        Path(f.name).unlink()


KINDS = ["initial", "initial", "segments", "segments", "segments", "marks", "marks",
         "marks", "all", "all", "all", "all"]
SI_CASES = {4, 10}  # 1-based indices written in metres


def generate():
    rng = random.Random(SEED)
    DATA.mkdir(parents=True, exist_ok=True)
    expected = {"tolerance_s": EXPECTED_TOLERANCE, "cases": {}}
    for index, kind in enumerate(KINDS, start=1):
        name = f"case-{index:02d}.yaml"
        for attempt in range(1, 5001):
            text, facts = draw_case_text(rng, name, kind, index in SI_CASES)
            if "MARKS" in text:
                text = add_marks(rng, text, facts)
                if text is None:
                    continue
            text = add_rest(rng, text, facts)
            if text is None:
                continue
            case = load_case_text(text)
            table, worst = solve_case(case)
            why = fragile(worst)
            if why is None and worst.roots < 2 * worst.corners:
                why = "fewer than two roots per corner on average"
            if why is None:
                break
        else:
            raise SystemExit(f"{name}: no acceptable draw")
        (DATA / name).write_text(text, encoding="utf-8")
        expected["cases"][name] = {"occupants": table}
        print(f"{name}: {kind}, attempt {attempt}, {worst.corners} corners, "
              f"{worst.roots} roots (min {worst.min_roots}/corner); min gap "
              f"{worst.min_gap:.4f} s, min |dF/dt| {worst.min_slope:.3f} m/s, "
              f"near miss {min(worst.near_miss, worst.ends_miss):.3f} m", flush=True)
    (DATA / EXPECTED).write_text(json.dumps(expected, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {len(KINDS)} cases and {DATA / EXPECTED}")


# ==== Self-test

def self_test():
    """One segment, zero initial roll, no marks equals the paper's eqs. 1 to 7 (and the
    base oracle's eqs. 9 to 21); segment speeds and positions are continuous."""
    problems = []

    def close(a, b, what, tol=1e-12):
        if not abs(a - b) <= tol * max(1.0, abs(a), abs(b)):
            problems.append(f"{what}: {a!r} != {b!r}")

    paper = load_case_text("title: t\nvehicle:\n  roll_distance: 106 ft\n  rolls: 4\n"
                           "  drag_factor: [0.3, 0.5]\noccupants:\n  - id: 1L\n"
                           "    side: leading\n    launch_radius: [48 in, 54 in]\n"
                           "    slide_friction: [0.5, 0.7]\n    rest_position: 191 ft\n")
    old = base.load_case(ROOT / "cases" / "evidence-glazing.yaml")  # same vehicle
    for code, factors in vehicle_corners(paper):
        m = Motion(paper, factors)
        v = base.Vehicle(old, factors[0])
        close(m.v_init, v.v_init, f"{code} v_init (eq. 1)")
        close(m.t_roll, v.t_roll, f"{code} t_roll (eq. 2)")
        ts = np.linspace(0.0, m.t_roll, 57)
        x, vel = m.translation(ts)
        theta, omega = m.rotation(ts)
        for k, t in enumerate(ts):
            t = float(t)
            close(x[k], base.eq4_cg_position(v.v_init, v.deceleration, t), f"x_cg({t}) eq. 4")
            close(vel[k], base.eq3_cg_speed(v.v_init, v.deceleration, t), f"v_cg({t}) eq. 3")
            close(theta[k], base.eq6_roll_angle(v.peak_rate, t, v.t_roll), f"theta({t}) eq. 6")
            close(omega[k], base.eq5_roll_rate(v.peak_rate, t, v.t_roll), f"omega({t}) eq. 5")
        close(float(m.rotation(np.array([m.t_roll]))[0][0]), 4 * math.tau, "theta(t_roll)")
        occ = paper.occupants[0]
        for radius in occ.launch_radius:
            for mu in occ.slide_friction:
                rest = rest_position(m, paper.gravity, occ.portal_angle, radius, mu, ts)[0]
                for k, t in enumerate(ts):
                    e = base.eject(v, occ.portal_angle, radius, mu, float(t))
                    close(rest[k], e.rest_x, f"x_rest({float(t)}) eqs. 9-21", 1e-11)

    segmented = load_case_text(
        "title: t\ngravity: 9.80665 m/s^2\nvehicle:\n  roll_distance: 150 ft\n  rolls: 3\n"
        "  initial_roll: 30 deg\n  drag_factor:\n    - {to: 40 ft, drag_factor: [0.5, 0.7]}\n"
        "    - {to: 100 ft, drag_factor: 0.35}\n    - {to: 150 ft, drag_factor: [0.4, 0.6]}\n"
        "  roll_marks:\n    - {x: 30 ft, roll: 0.6}\n    - {t: 1.2 s, roll: 1.5}\n"
        "occupants:\n  - id: 1L\n    side: leading\n    launch_radius: 30 in\n"
        "    slide_friction: 0.6\n    rest_position: 200 ft\n")
    for code, factors in vehicle_corners(segmented):
        m = Motion(segmented, factors)
        close(m.vs[-1], 0.0, f"{code} speed at rest")
        for i in range(1, len(m.xs) - 1):  # interior boundaries
            tb = m.ts[i]
            before = m.xs[i - 1] + m.vs[i - 1] * (tb - m.ts[i - 1]) \
                - m.decel[i] * (tb - m.ts[i - 1]) ** 2 / 2.0
            close(before, m.xs[i], f"{code} x continuous at boundary {i}")
            close(m.vs[i - 1] - m.decel[i] * (tb - m.ts[i - 1]), m.vs[i],
                  f"{code} v continuous at boundary {i}")
            xl, vl = m.translation(np.array([tb - 1e-9, tb + 1e-9]))
            close(xl[0], xl[1], f"{code} x across boundary {i}", 1e-7)
            close(vl[0], vl[1], f"{code} v across boundary {i}", 1e-7)
        x_end, v_end = m.translation(np.array([m.t_roll]))
        close(float(x_end[0]), segmented.roll_distance, f"{code} x(t_roll) = roll distance")
        close(float(v_end[0]), 0.0, f"{code} v(t_roll) = 0")
        close(float(m.translation(np.array([m.time_at(30 * FOOT)]))[0][0]), 30 * FOOT,
              f"{code} x mark inversion")
        theta_knots = m.rotation(np.array(m.knots[0]))[0]
        for a, b in zip(theta_knots, m.knots[1]):
            close(float(a), b, f"{code} PCHIP through its knots")
        close(float(m.rotation(np.array([0.0]))[0][0]), math.radians(30), f"{code} theta(0)")
        tt = np.linspace(0.01, m.t_roll - 0.01, 200)
        th_r, om_r = m.rotation(tt)
        fd = (m.rotation(tt + 1e-6)[0] - m.rotation(tt - 1e-6)[0]) / 2e-6
        if not np.all(np.abs(fd - om_r) < 1e-5 * (1 + np.abs(om_r))):
            problems.append(f"{code} omega is not d theta / dt")
        if not np.all(np.diff(th_r) > 0):
            problems.append(f"{code} PCHIP of increasing marks does not increase")
    # Prescribed with an initial roll: theta(0) = theta0, theta(t_roll) = total
    nomarks = load_case_text(
        "title: t\nvehicle:\n  roll_distance: 106 ft\n  rolls: 4\n  initial_roll: 45 deg\n"
        "  drag_factor: 0.4\noccupants:\n  - id: 1L\n    side: leading\n"
        "    launch_radius: 51 in\n    slide_friction: 0.6\n    rest_position: 191 ft\n")
    m = Motion(nomarks, [0.4])
    th, om = m.rotation(np.array([0.0, m.t_roll]))
    close(float(th[0]), math.pi / 4, "theta(0) = initial roll")
    close(float(th[1]), 4 * math.tau, "theta(t_roll) = total roll")
    close(float(om[1]), 0.0, "omega(t_roll) = 0")
    close(m.peak_rate, 3 * (4 * math.tau - math.pi / 4) / (2 * m.t_roll), "omega_max")
    return problems


# ==== Check

def check():
    started = time.perf_counter()
    problems = self_test()
    for p in problems:
        print(f"self-test: {p}")
    print(f"self-test: {'passed' if not problems else f'{len(problems)} FAILED'}")
    ok = not problems
    expected = json.loads((DATA / EXPECTED).read_text(encoding="utf-8"))
    files = sorted(p.name for p in DATA.glob("*.yaml"))
    if sorted(expected["cases"]) != files:
        print(f"case files {files} and expected.json {sorted(expected['cases'])} differ")
        ok = False
    totals = Record(cases=0, corners=0, roots=0)
    for name in files:
        if name not in expected["cases"]:
            continue
        table, worst = solve_case(load_case(DATA / name))
        want = expected["cases"][name]["occupants"]
        failures = []
        if list(want) != list(table):
            failures.append(f"occupants {list(want)} != {list(table)}")
        for oid in set(want) & set(table):
            if list(want[oid]) != list(table[oid]):
                failures.append(f"{oid}: corner codes {list(want[oid])} != {list(table[oid])}")
                continue
            for code, w in want[oid].items():
                g = table[oid][code]
                if len(w["roots"]) != len(g["roots"]):
                    failures.append(f"{oid} {code}: {len(w['roots'])} roots expected, "
                                    f"{len(g['roots'])} computed")
                    continue
                for key in ("launch_radius_m", "slide_friction"):
                    if w[key] != g[key]:
                        failures.append(f"{oid} {code}: {key} {w[key]!r} != {g[key]!r}")
                if w["drag_factors"] != g["drag_factors"]:
                    failures.append(f"{oid} {code}: drag factors differ")
                if abs(w["t_roll_s"] - g["t_roll_s"]) > CHECK_TOLERANCE:
                    failures.append(f"{oid} {code}: t_roll {w['t_roll_s']!r} != "
                                    f"{g['t_roll_s']!r}")
                for a, b in zip(w["roots"], g["roots"]):
                    if abs(a["t"] - b["t"]) > CHECK_TOLERANCE or \
                            abs(a["roll"] - b["roll"]) > CHECK_TOLERANCE:
                        failures.append(f"{oid} {code}: root {a} != computed {b}")
        for failure in failures:
            print(f"  {name}: {failure}")
        why = fragile(worst)
        print(f"{name}: {worst.corners} corners, {worst.roots} roots, "
              f"{'agrees' if not failures else f'{len(failures)} DIFFERENCES'}"
              f"{'' if why is None else f' (warning: {why})'}", flush=True)
        ok = ok and not failures
        totals.cases += 1
        totals.corners += worst.corners
        totals.roots += worst.roots
    print(f"{'all cases agree' if ok else 'CASES DISAGREE'}: {totals.cases} cases, "
          f"{totals.corners} corners, {totals.roots} roots in "
          f"{time.perf_counter() - started:.0f} s")
    sys.exit(0 if ok else 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--generate", action="store_true",
                       help="write the random cases and expected.json (fixed seed)")
    group.add_argument("--check", action="store_true",
                       help="recompute from the case files and compare with expected.json")
    args = parser.parse_args()
    if args.generate:
        generate()
    else:
        check()


if __name__ == "__main__":
    main()

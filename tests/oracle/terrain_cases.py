#!/usr/bin/env python3
"""Independent oracle for terrain: the ground elevation along the path.

It generates randomized case files under tests/it/data/terrain/ and the roots
(ejection times whose predicted rest position is the documented one) at every
parameter corner, with what each root predicts, in
tests/it/data/terrain/expected.json; --check re-reads the case files as a
user's files, recomputes everything and compares.

The terrain rules (SI internally; x on the paper's x axis, z up):

1. `terrain:` is a list of ground points `{x, z}` (lengths with units), x
   strictly increasing, at least one point.  The ground z_g(x) is linear
   between points and constant beyond the first and the last; no `terrain`
   is flat at z = 0.  The slope z_g'(x) is that of the segment ahead at a
   vertex (x in [x_i, x_{i+1}) uses segment i), 0 before the first point and
   from the last point on.  The two constant extensions are segments too.
2. The vehicle is the paper's (eqs. 1 to 7, one drag factor).  Its CG rides
   at z_g(x_cg) + r (r the corner's launch radius) with vertical velocity
   v_cg z_g'(x_cg).  Launch (release angle theta + phi):
   x_L = x_cg - r cos, z_L = z_g(x_cg) + r (1 + sin),
   v_x = v_cg + omega r sin, v_z = omega r cos + v_cg z_g'(x_cg).
3. Flight: the parabola until the first tau > 0 at which it meets the ground
   (the quadratic per segment, roots kept if their x lies in the segment's
   closed interval; the smallest positive one; a tangential touch lands).
   A launch at or below the ground at x_L lands at once (tau = 0, at x_L with
   the launch velocity; `launched_below`; throw, max height, fall height 0).
   throw = x_land - x_L; max height = z_L - z_g(x_L) (+ v_z^2 / 2g if v_z > 0);
   fall height = z_L (+ v_z^2 / 2g if v_z > 0) - z_g(x_land).
4. Landing on the segment in the direction of horizontal travel (at a vertex:
   ahead if v_x >= 0, behind if v_x < 0), slope angle alpha:
   v_t = v . (cos a, sin a), v_n = v . (-sin a, cos a),
   u = max(0, |v_t| - mu |v_n|), the slide going the way of sign(v_t).
5. Slide, segment by segment with E = u^2 / 2: beta the slope angle in the
   direction of travel (uphill positive), a = g (mu cos beta + sin beta),
   L = (horizontal length left on the segment) / cos beta.  If a > 0 and
   E <= a L the occupant stops (E / a) cos beta further on horizontally;
   otherwise E -= a L and it goes on to the next segment.
   `rest_beyond_terrain`: the rest x lies outside [x_first, x_last].
6. F(t) = x_rest(t) - rest_position.  F jumps (the CG crossing a vertex steps
   v_z, a flight grazing a convex edge, a launch point emerging from the
   ground): a sign change is a root only if |F| < 1e-6 m at both ends of the
   bisected bracket.
7. Corners: drag factor, launch radius, slide friction, low before high; one
   code letter each (L, H, or - for a single value).

The roots are found by a dense scan (SCAN_POINTS samples uniform in
s = sqrt(t / t_roll) per corner, vectorized with NumPy) and bisection of every
sign change to full double precision.

Python 3.11 with PyYAML and NumPy (`pip install pyyaml numpy`).
From the repository root:

    python3 tests/oracle/terrain_cases.py --generate   # rewrite the cases and expected.json
    python3 tests/oracle/terrain_cases.py --check      # recompute from the yaml and compare
    python3 tests/oracle/terrain_cases.py --selftest   # the model's own checks only
"""

import argparse
import json
import math
import random
import sys
import time
from pathlib import Path
from types import SimpleNamespace as Record

import numpy as np
import yaml

sys.dont_write_bytecode = True  # no __pycache__ beside the oracles
sys.path.insert(0, str(Path(__file__).resolve().parent))
import evidence_cases as base  # noqa: E402  (the paper's base model; units and eqs. 1-21)

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "it" / "data" / "terrain"
EXPECTED = "expected.json"
GENERATOR = "tests/oracle/terrain_cases.py"

SEED = 20070417
SCAN_POINTS = 200_001  # residual samples per corner, uniform in s = sqrt(t / t_roll)
CHUNK = 25_000  # samples evaluated at once
JUMP_RESIDUAL = 1e-6  # m: a bisected sign change is a root only if |F| is below this
CHECK_TOLERANCE = 1e-9  # s (times, t_roll, roll numbers) and m (lengths), for --check
EXPECTED_TOLERANCE = 1e-6  # s: written to expected.json for the Rust test
REST_TOLERANCE = 0.003048  # m (0.01 ft): written to expected.json for the Rust test
INTERVAL_SLACK = 1e-9  # m: a flight root's x may lie this far outside its segment

# Generation acceptance: what makes a root fragile to compare
MIN_ROOT_GAP = 1e-3  # s between two roots of one corner
MIN_EDGE_GAP = 1e-3  # s between a root and t = 0 or t = t_roll
MIN_KINK_GAP = 1e-3  # s between a root and a change of regime (a kink of F)
MIN_JUMP_GAP = 5e-3  # s between a root and a jump of F
MIN_SLOPE = 0.05  # m/s, |dF/dt| on both sides of every root
MIN_NEAR_MISS = 0.05  # m: |F| at t = 0, t_roll, non-crossing extrema and both sides of jumps
MIN_VERTEX_GAP = 1.0 * base.FOOT  # m between a rest position and a terrain vertex
SLOPE_STEP = 1e-7  # s, one-sided differences for dF/dt
COARSE_POINTS = 20_001  # samples per corner when choosing rest positions
MIN_ROOTS_PER_CORNER = 3.0  # on average over a case's corners

FOOT, INCH = base.FOOT, base.INCH


# ==== Case files

VEHICLE_KEYS = {"roll_distance", "rolls", "roll_angle", "drag_factor", "heading_change"}
NOT_HANDLED = {"initial_roll", "roll_marks"}


def load_case(path):
    """The case file as the rules read it; SI units."""
    return parse_case(yaml.safe_load(Path(path).read_text(encoding="utf-8")), str(path))


def load_case_text(text):
    return parse_case(yaml.safe_load(text), "<generated>")


def parse_case(raw, where):
    v = raw["vehicle"]
    if set(v) & NOT_HANDLED:
        raise ValueError(f"{where}: this oracle handles the paper's vehicle model only "
                         f"(no {sorted(set(v) & NOT_HANDLED)})")
    unknown = set(v) - VEHICLE_KEYS
    if unknown:
        raise ValueError(f"{where}: vehicle: unknown keys {sorted(unknown)}")
    if ("rolls" in v) == ("roll_angle" in v):
        raise ValueError(f"{where}: vehicle: give exactly one of rolls and roll_angle")
    if base.optional(v, "heading_change", base.angle, 0.0) != 0.0:
        raise ValueError(f"{where}: this oracle handles straight paths only")
    drag = v["drag_factor"]
    if isinstance(drag, list) and any(isinstance(s, dict) for s in drag):
        raise ValueError(f"{where}: this oracle handles one drag segment only")
    if "rolls" in v:
        total_roll = base.rolls(v["rolls"], "vehicle.rolls") * math.tau
    else:
        total_roll = base.angle(v["roll_angle"], "vehicle.roll_angle")

    points = None
    if "terrain" in raw:
        listed = raw["terrain"]
        if not isinstance(listed, list) or not listed:
            raise ValueError(f"{where}: terrain: a list of at least one point {{x, z}}")
        points = []
        for i, p in enumerate(listed):
            at = f"terrain[{i}]"
            if not isinstance(p, dict) or set(p) != {"x", "z"}:
                raise ValueError(f"{where}: {at}: a point is {{x, z}}")
            points.append((base.length(p["x"], at + ".x"), base.length(p["z"], at + ".z")))
        if any(b[0] <= a[0] for a, b in zip(points, points[1:])):
            raise ValueError(f"{where}: terrain: x must increase strictly")

    case = Record(
        gravity=base.optional(raw, "gravity",
                              lambda x, w: base.dimensional(x, "acceleration", w),
                              base.PAPER_GRAVITY),
        roll_distance=base.length(v["roll_distance"], "vehicle.roll_distance"),
        total_roll=total_roll,
        drag_factor=base.bracket(drag, base.plain, "vehicle.drag_factor"),
        terrain=Terrain(points or []), occupants=[])
    for o in raw["occupants"]:
        rest = o["rest_position"]
        if isinstance(rest, dict):
            raise ValueError(f"{where}: occupant {o['id']}: scalar rest positions only")
        case.occupants.append(Record(
            id=str(o["id"]).strip(),
            portal_angle=base.optional(o, "portal_angle", base.angle,
                                       base.PORTAL_ANGLE[o["side"]]),
            launch_radius=base.bracket(o["launch_radius"], base.length, "launch_radius"),
            slide_friction=base.bracket(o["slide_friction"], base.plain, "slide_friction"),
            rest=base.length(rest, "rest_position")))
    return case


# ==== The ground (rule 1)

class Terrain:
    """Segments k = 0 .. n for n points: k = 0 is (-inf, x_0], k = 1 .. n-1 is
    [x_{k-1}, x_k], k = n is [x_{n-1}, inf).  No points: one flat segment at z = 0."""

    def __init__(self, points):
        self.points = list(points)
        xs = [float(x) for x, _ in self.points]
        zs = [float(z) for _, z in self.points]
        n = len(xs)
        self.xs = np.array(xs)
        self.count = n + 1
        self.left = np.array([-math.inf] + xs)
        self.right = np.array(xs + [math.inf])
        self.slope = np.array([0.0] + [(zs[k] - zs[k - 1]) / (xs[k] - xs[k - 1])
                                       for k in range(1, n)] + ([0.0] if n else []))
        self.anchor_x = np.array([xs[max(k - 1, 0)] if n else 0.0 for k in range(n + 1)])
        self.anchor_z = np.array([zs[max(k - 1, 0)] if n else 0.0 for k in range(n + 1)])
        # cos and sin of the slope angle, from the slope (no atan round trip)
        self.secant = np.sqrt(1.0 + self.slope * self.slope)

    def ahead(self, x):
        """Index of the segment ahead of x (x in [x_i, x_{i+1}) is segment i + 1)."""
        return np.searchsorted(self.xs, x, side="right")

    def behind(self, x):
        """Index of the segment behind x (x in (x_i, x_{i+1}] is segment i + 1)."""
        return np.searchsorted(self.xs, x, side="left")

    def line(self, k, x):
        """The line of segment k at x (extended beyond the segment)."""
        return self.anchor_z[k] + self.slope[k] * (x - self.anchor_x[k])

    def height(self, x):
        return self.line(self.ahead(x), x)

    def beyond(self, x):
        if len(self.xs) == 0:
            return np.zeros(np.shape(x), dtype=bool)
        return (x < self.xs[0]) | (x > self.xs[-1])


# ==== The vehicle (eqs. 1 to 7, vectorized) and the launch (rule 2)

class Vehicle:
    """Eqs. 1, 2 and 7 for one drag factor (base.Vehicle), and eqs. 3 to 6 on arrays."""

    def __init__(self, case, drag_factor):
        self.paper = base.Vehicle(case, drag_factor)
        self.g = case.gravity
        self.deceleration = self.paper.deceleration
        self.v_init, self.t_roll = self.paper.v_init, self.paper.t_roll
        self.peak_rate = self.paper.peak_rate

    def state(self, t):
        t = np.asarray(t, dtype=float)
        u = t / self.t_roll
        x = self.v_init * t - self.deceleration * t * t / 2.0  # eq. 4
        v = self.v_init - self.deceleration * t  # eq. 3
        theta = 4.0 * self.peak_rate * self.t_roll * (2.0 * u ** 1.5 / 3.0 - u * u / 2.0)  # eq. 6
        omega = 4.0 * self.peak_rate * (np.sqrt(u) - u)  # eq. 5
        return x, v, theta, omega


def launch(vehicle, terrain, portal_angle, radius, t):
    """Rule 2: the launch state for an array of ejection times."""
    x_cg, v_cg, theta, omega = vehicle.state(t)
    release = theta + portal_angle
    cg_segment = terrain.ahead(x_cg)
    cg_slope = terrain.slope[cg_segment]
    cos, sin = np.cos(release), np.sin(release)
    return Record(
        theta=theta, x_cg=x_cg, cg_segment=cg_segment, cg_slope=cg_slope,
        x=x_cg - radius * cos,  # eq. 9
        z=terrain.line(cg_segment, x_cg) + radius * (1.0 + sin),  # eq. 10 over z_g(x_cg)
        vx=v_cg + omega * radius * sin,  # eq. 11
        vz=omega * radius * cos + v_cg * cg_slope)  # eq. 12 plus the CG's climb


# ==== Flight, landing and slide (rules 3 to 5), vectorized

def trajectory(terrain, g, friction, x0, z0, vx, vz):
    """Everything rules 3 to 5 predict from launch states (arrays)."""
    x0, z0, vx, vz = (np.atleast_1d(np.asarray(a, dtype=float)) for a in (x0, z0, vx, vz))
    ground0 = terrain.height(x0)
    below = z0 <= ground0

    # Flight: (g/2) tau^2 - b tau - c = 0 per segment, b = v_z - s v_x, c = z0 - line(x0)
    k = np.arange(terrain.count)
    c = z0[:, None] - terrain.line(k[None, :], x0[:, None])
    b = vz[:, None] - terrain.slope[None, :] * vx[:, None]
    disc = b * b + 2.0 * g * c
    with np.errstate(invalid="ignore", divide="ignore"):
        root = np.sqrt(disc)
        q = 0.5 * (b + np.where(b >= 0.0, root, -root))  # no cancellation
        taus = np.stack([2.0 * q / g, -c / q])  # (2, samples, segments)
        xs = x0[None, :, None] + vx[None, :, None] * taus
        valid = (disc[None] >= 0.0) & (taus > 0.0) & np.isfinite(taus) \
            & (xs >= terrain.left[None, None, :] - INTERVAL_SLACK) \
            & (xs <= terrain.right[None, None, :] + INTERVAL_SLACK)
    taus = np.where(valid, taus, math.inf).min(axis=0)  # (samples, segments)
    flight_segment = taus.argmin(axis=1)
    tau = taus[np.arange(len(x0)), flight_segment]
    if not np.all(np.isfinite(tau) | below):
        raise AssertionError("a flight above the ground that never lands")
    tau = np.where(below, 0.0, tau)
    flight_segment = np.where(below, -1, flight_segment)
    land_x = x0 + vx * tau
    land_vx, land_vz = vx, vz - g * tau
    up = vz > 0.0
    peak = np.where(up, z0 + vz * vz / (2.0 * g), z0)
    throw = np.where(below, 0.0, land_x - x0)
    max_height = np.where(below, 0.0, peak - ground0)
    fall_height = np.where(below, 0.0, peak - terrain.height(land_x))

    # Landing: the segment in the direction of horizontal travel
    forward = land_vx >= 0.0
    land_segment = np.where(forward, terrain.ahead(land_x), terrain.behind(land_x))
    s = terrain.slope[land_segment]
    sec = terrain.secant[land_segment]
    v_t = (land_vx + land_vz * s) / sec  # v . (cos a, sin a)
    v_n = (land_vz - land_vx * s) / sec  # v . (-sin a, cos a)
    u = np.maximum(0.0, np.abs(v_t) - friction * np.abs(v_n))
    direction = np.sign(v_t)

    # Slide: segment by segment in the direction of v_t
    energy = 0.5 * u * u
    x = land_x.copy()
    segment = np.where(direction >= 0.0, terrain.ahead(land_x), terrain.behind(land_x))
    rest_x = np.where(direction == 0.0, land_x, math.nan)
    touched = np.ones(len(x0), dtype=int)
    rest_segment = np.where(direction == 0.0, land_segment, -1)
    moving = direction != 0.0
    for _ in range(terrain.count + 1):
        if not moving.any():
            break
        slope, sec = terrain.slope[segment], terrain.secant[segment]
        cos_b, sin_b = 1.0 / sec, direction * slope / sec
        a = g * (friction * cos_b + sin_b)
        with np.errstate(invalid="ignore"):
            left = np.where(direction > 0.0, terrain.right[segment] - x,
                            x - terrain.left[segment])
            length = left * sec
            stops = moving & (a > 0.0) & (energy <= a * length)
            rest_x = np.where(stops, x + direction * (energy / a) * cos_b, rest_x)
            rest_segment = np.where(stops, segment, rest_segment)
            on = moving & ~stops
            energy = np.where(on, energy - a * length, energy)
        x = np.where(on, np.where(direction > 0.0, terrain.right[segment],
                                  terrain.left[segment]), x)
        segment = np.where(on, segment + direction.astype(int), segment)
        touched = np.where(on, touched + 1, touched)
        moving = on
    if moving.any():
        raise AssertionError("a slide that does not stop")
    return Record(below=below, tau=tau, flight_segment=flight_segment, land_x=land_x,
                  land_vx=land_vx, land_vz=land_vz, throw=throw, max_height=max_height,
                  fall_height=fall_height, land_segment=land_segment, v_t=v_t, v_n=v_n,
                  u=u, direction=direction, rest_x=rest_x, rest_segment=rest_segment,
                  slide_segments=touched, beyond=terrain.beyond(rest_x))


def eject(vehicle, terrain, portal_angle, radius, friction, t):
    """The launch and the trajectory for an array of ejection times (in chunks of
    CHUNK samples: the same numbers, faster)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    if len(t) > CHUNK:
        parts = [eject(vehicle, terrain, portal_angle, radius, friction, t[i:i + CHUNK])
                 for i in range(0, len(t), CHUNK)]

        def join(records):
            return Record(**{k: join([getattr(r, k) for r in records])
                             if isinstance(v, Record) else np.concatenate(
                                 [getattr(r, k) for r in records])
                             for k, v in vars(records[0]).items()})
        return join(parts)
    lift = launch(vehicle, terrain, portal_angle, radius, t)
    out = trajectory(terrain, vehicle.g, friction, lift.x, lift.z, lift.vx, lift.vz)
    out.launch = lift
    return out


def regime(e):
    """One integer per sample naming the smooth piece of F it lies on: F is smooth
    while none of these change (a change is a kink or a jump of F)."""
    code = e.launch.cg_segment.astype(np.int64)
    for part, size in ((e.below, 2), (e.flight_segment + 1, 16), (e.land_segment, 16),
                       (e.direction + 1, 3), (e.u > 0.0, 2), (e.rest_segment + 1, 16),
                       (e.v_n > 0.0, 2)):
        code = code * size + np.asarray(part, dtype=np.int64)
    return code


# ==== Corners and roots

def corners(case, occupant):
    """Drag factor, launch radius, slide friction (in that order); low before high."""
    return base.corners(case, occupant)


def bisect_all(f, lo, hi, f_lo):
    """Bisects every bracket [lo_k, hi_k] (f changes sign) at once, to full precision;
    the final (lo, hi)."""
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
    return lo, hi


def solve_corner(vehicle, terrain, occupant, radius, friction, points=SCAN_POINTS):
    """(roots, diagnostics) of x_rest(t) - R over [0, t_roll]."""

    def run(t):
        return eject(vehicle, terrain, occupant.portal_angle, radius, friction, t)

    def f(t):
        return run(t).rest_x - occupant.rest

    s = np.linspace(0.0, 1.0, points)
    t = vehicle.t_roll * s * s
    t[-1] = vehicle.t_roll
    e = run(t)
    values = e.rest_x - occupant.rest
    zero = values == 0.0
    change = (values[:-1] != 0.0) & (values[1:] != 0.0) & \
        ((values[:-1] > 0.0) != (values[1:] > 0.0))
    k = np.nonzero(change)[0]
    lo, hi = bisect_all(f, t[k], t[k + 1], values[k])
    f_lo, f_hi = f(lo), f(hi)
    real = np.maximum(np.abs(f_lo), np.abs(f_hi)) < JUMP_RESIDUAL
    at = np.where(np.abs(f_lo) <= np.abs(f_hi), lo, hi)
    roots = np.sort(np.concatenate([t[zero], at[real]]))
    jumps_crossed = int(np.count_nonzero(~real))
    r = run(roots)

    # Diagnostics for fragility
    h = SLOPE_STEP
    f0 = r.rest_x - occupant.rest
    slope_right = (f(np.minimum(roots + h, vehicle.t_roll)) - f0) / h
    slope_left = (f0 - f(np.maximum(roots - h, 0.0))) / h
    slopes = np.minimum(np.abs(slope_right), np.abs(slope_left))
    same_side = np.sign(slope_right) == np.sign(slope_left)
    codes = regime(e)
    events = np.nonzero(codes[:-1] != codes[1:])[0]  # between samples i and i + 1
    d = np.diff(values)
    neighbour = np.maximum(np.abs(d[np.maximum(events - 1, 0)]),
                           np.abs(d[np.minimum(events + 1, len(d) - 1)]))
    is_jump = np.abs(d[events]) > 1e-3 + 10.0 * neighbour
    kinks = events[~is_jump]
    # Jumps: at a change of regime, or a step much larger than its neighbours anywhere
    # (a discontinuity no regime names would still be seen)
    step = np.abs(d)
    around = np.maximum(np.concatenate([[0.0], step[:-1]]), np.concatenate([step[1:], [0.0]]))
    jumps = np.union1d(events[is_jump], np.nonzero(step > 1e-3 + 10.0 * around)[0])

    def gap(idx):
        if not len(idx) or not len(roots):
            return math.inf
        near = np.minimum(np.abs(roots[:, None] - t[idx][None, :]),
                          np.abs(roots[:, None] - t[idx + 1][None, :]))
        return float(near.min())

    turn = np.nonzero(np.sign(d[:-1]) != np.sign(d[1:]))[0] + 1  # interior extrema
    miss = [abs(values[i]) for i in turn
            if values[i - 1] * values[i + 1] > 0.0 and values[i] * values[i - 1] > 0.0]
    if len(jumps):
        miss.append(float(np.minimum(np.abs(values[jumps]), np.abs(values[jumps + 1])).min()))
    vertex_gap = float(np.abs(terrain.xs - occupant.rest).min()) if len(terrain.xs) else math.inf
    diag = Record(
        min_slope=float(slopes.min()) if len(roots) else math.inf,
        kinks_ok=bool(same_side.all()),
        min_gap=float(np.diff(roots).min()) if len(roots) > 1 else math.inf,
        edge_gap=float(min(roots[0], vehicle.t_roll - roots[-1])) if len(roots) else math.inf,
        kink_gap=gap(kinks), jump_gap=gap(jumps),
        ends_miss=float(min(abs(values[0]), abs(values[-1]))),
        near_miss=float(min(miss)) if miss else math.inf,
        vertex_gap=vertex_gap, jumps=int(len(jumps)), jumps_crossed=jumps_crossed,
        multi=int(np.count_nonzero(r.slide_segments >= 2)),
        sloped=int(np.count_nonzero(r.launch.cg_slope != 0.0)),
        below=int(np.count_nonzero(r.below)),
        beyond=int(np.count_nonzero(r.beyond)),
        roots=len(roots))
    rows = [{"t": float(roots[i]), "roll": float(r.launch.theta[i] / math.tau),
             "rest_x_m": float(r.rest_x[i]), "landing_x_m": float(r.land_x[i]),
             "throw_m": float(r.throw[i]), "max_height_m": float(r.max_height[i]),
             "fall_height_m": float(r.fall_height[i]), "launched_below": bool(r.below[i]),
             "rest_beyond_terrain": bool(r.beyond[i]),
             "slide_segments": int(r.slide_segments[i])} for i in range(len(roots))]
    return rows, diag


WORST_MIN = ("min_slope", "min_gap", "edge_gap", "kink_gap", "jump_gap", "ends_miss",
             "near_miss", "vertex_gap")
TOTALS = ("jumps", "jumps_crossed", "multi", "sloped", "below", "beyond", "roots")


def solve_case(case, points=SCAN_POINTS):
    """{occupant id: {corner code: record}}, and the worst diagnostics."""
    vehicles = {}
    out = {}
    worst = Record(kinks_ok=True, corners=0, min_roots=math.inf,
                   **{k: math.inf for k in WORST_MIN}, **{k: 0 for k in TOTALS})
    for occupant in case.occupants:
        table = out[occupant.id] = {}
        for code, drag, radius, friction in corners(case, occupant):
            vehicle = vehicles.setdefault(drag, Vehicle(case, drag))
            rows, diag = solve_corner(vehicle, case.terrain, occupant, radius, friction, points)
            table[code] = {"t_roll_s": vehicle.t_roll, "roots": rows}
            for key in WORST_MIN:
                setattr(worst, key, min(getattr(worst, key), getattr(diag, key)))
            for key in TOTALS:
                setattr(worst, key, getattr(worst, key) + getattr(diag, key))
            worst.kinks_ok = worst.kinks_ok and diag.kinks_ok
            worst.corners += 1
            worst.min_roots = min(worst.min_roots, diag.roots)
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
    if worst.kink_gap < MIN_KINK_GAP:
        return f"a root {worst.kink_gap:.2e} s from a kink"
    if worst.jump_gap < MIN_JUMP_GAP:
        return f"a root {worst.jump_gap:.2e} s from a jump"
    if worst.ends_miss < MIN_NEAR_MISS or worst.near_miss < MIN_NEAR_MISS:
        return f"a near miss of {min(worst.ends_miss, worst.near_miss):.3f} m"
    if worst.vertex_gap < MIN_VERTEX_GAP:
        return "a rest position at a terrain vertex"
    return None


# ==== Random cases

def fmt(x, digits):
    text = f"{x:.{digits}f}".rstrip("0").rstrip(".")
    return text if text not in ("", "-0") else "0"


class Writer:
    """Lengths in ft or m (the case's units); the numbers as written are the truth."""

    def __init__(self, si, inches=False):
        self.si, self.inches = si, inches

    def length(self, feet):
        return f"{fmt(feet * FOOT, 3)} m" if self.si else f"{fmt(feet, 2)} ft"

    def height(self, feet):
        if self.si:
            return f"{fmt(feet * 30.48, 1)} cm" if self.inches else f"{fmt(feet * FOOT, 3)} m"
        return f"{fmt(feet * 12.0, 1)} in" if self.inches else f"{fmt(feet, 2)} ft"

    def radius(self, inches):
        return f"{fmt(inches * 2.54, 1)} cm" if self.si else f"{fmt(inches, 2)} in"


def slope(rng, low=0.12, high=0.55):
    """A grade (rise over run) up to about 29 deg."""
    return rng.uniform(low, high)


def draw_terrain(rng, kind, d):
    """Ground points (x ft, z ft) for a roll distance d ft."""
    if kind == "ditch":
        x = rng.uniform(0.5, 1.0) * d
        depth = rng.uniform(2.5, 8.0)
        a = x + depth / slope(rng)
        b = a + rng.uniform(4.0, 25.0)
        pts = [(x, 0.0), (a, -depth), (b, -depth), (b + depth / slope(rng), 0.0)]
    elif kind == "wide-ditch":  # starts before 0, ends beyond the rest positions
        x = rng.uniform(0.2, 0.7) * d
        depth = rng.uniform(3.0, 8.0)
        a = x + depth / slope(rng)
        b = a + rng.uniform(10.0, 30.0)
        c = b + depth / slope(rng)
        pts = [(-rng.uniform(10.0, 40.0), 0.0), (x, 0.0), (a, -depth), (b, -depth),
               (c, 0.0), (max(c, d) + rng.uniform(150.0, 220.0), 0.0)]
    elif kind == "down":
        x = rng.uniform(0.3, 0.8) * d
        h = rng.uniform(4.0, 14.0)
        a = x + h / slope(rng, 0.2)
        pts = [(x, 0.0), (a, -h), (a + rng.uniform(20.0, 60.0), -h - rng.uniform(0.5, 3.0))]
    elif kind == "up":
        x = rng.uniform(0.4, 1.0) * d
        h = rng.uniform(3.0, 10.0)
        a = x + h / slope(rng, 0.15, 0.5)
        pts = [(x, 0.0), (a, h), (a + rng.uniform(15.0, 50.0), h + rng.uniform(-2.0, 2.0))]
    elif kind == "berm":  # up then down
        x = rng.uniform(0.5, 1.0) * d
        h = rng.uniform(2.0, 6.0)
        a = x + h / slope(rng, 0.2)
        b = a + rng.uniform(3.0, 15.0)
        pts = [(-rng.uniform(5.0, 30.0), 0.0), (x, 0.0), (a, h), (b, h),
               (b + h / slope(rng, 0.2), 0.0)]
    elif kind == "slope-down":  # the roll starts on a down slope (the CG on it)
        h = rng.uniform(5.0, 14.0)
        x = rng.uniform(0.35, 0.9) * d
        start = -rng.uniform(5.0, 30.0)
        pts = [(start, h), (x, 0.0), (x + rng.uniform(30.0, 80.0), rng.uniform(-2.0, 1.0))]
    elif kind == "slope-up":  # the roll starts on an up slope
        x = rng.uniform(0.35, 0.9) * d
        start = -rng.uniform(5.0, 30.0)
        h = (x - start) * slope(rng, 0.08, 0.3)
        pts = [(start, -h), (x, 0.0), (x + rng.uniform(30.0, 80.0), rng.uniform(-3.0, 0.5))]
    else:  # "multi": a random walk of 5 or 6 points over the path and beyond
        n = rng.choice((5, 6))
        x = rng.uniform(-30.0, 0.3 * d)
        z = rng.uniform(-3.0, 3.0)
        pts = [(x, z)]
        for _ in range(n - 1):
            x += rng.uniform(12.0, 45.0)
            grade = rng.choice((-1.0, 1.0)) * rng.uniform(0.06, 0.55)
            z += grade * (x - pts[-1][0])
            pts.append((x, z))
        if kind == "multi-long":  # a last long, gentle segment beyond the rest positions
            x += rng.uniform(150.0, 250.0)
            pts.append((x, z + rng.uniform(-0.03, 0.03) * (x - pts[-1][0])))
    return pts


def draw_case_text(rng, name, kind, si, inches):
    """One random case file as text, rest positions still placeholders."""
    w = Writer(si, inches)
    d_ft = round(rng.uniform(80.0, 160.0), 2)
    n_rolls = round(rng.uniform(2.0, 5.0), 2)
    lines = [f"# Generated by {GENERATOR} --generate ({kind}); do not edit:",
             "# expected.json holds the roots computed from this text.",
             f"title: Terrain oracle {name} ({kind})",
             f"units: {'si' if si else 'us'}"]
    if si and rng.random() < 0.5:
        lines.append("gravity: 9.80665 m/s^2")
    lines += ["vehicle:", f"  roll_distance: {w.length(d_ft)}"]
    if rng.random() < 0.2:
        lines.append(f"  roll_angle: {fmt(n_rolls * 360.0, 1)} deg")
    else:
        lines.append(f"  rolls: {fmt(n_rolls, 2)}")
    low = rng.uniform(0.3, 0.5)
    if rng.random() < 0.85:
        lines.append(f"  drag_factor: [{fmt(low, 3)}, "
                     f"{fmt(min(0.6, low + rng.uniform(0.06, 0.15)), 3)}]")
    else:
        lines.append(f"  drag_factor: {fmt(low, 3)}")
    lines.append("terrain:")
    for x, z in draw_terrain(rng, kind, d_ft):
        lines.append(f"  - {{x: {w.length(round(x, 2))}, z: {w.height(round(z, 2))}}}")

    occupants = [("1L", "leading"), ("2R", "trailing")]
    count = rng.choice((1, 2, 2))
    chosen = occupants if count == 2 else [rng.choice(occupants)]
    lines.append("occupants:")
    for oid, side in chosen:
        lines += [f"  - id: {oid}", f"    side: {side}"]
        if rng.random() < 0.25:
            base_angle = 130.0 if side == "leading" else 35.0
            lines.append(f"    portal_angle: {fmt(base_angle + rng.uniform(-15, 15), 1)} deg")
        low = rng.uniform(36.0, 54.0)
        if rng.random() < 0.8:
            lines.append(f"    launch_radius: [{w.radius(round(low, 2))}, "
                         f"{w.radius(round(min(60.0, low + rng.uniform(3.0, 6.0)), 2))}]")
        else:
            lines.append(f"    launch_radius: {w.radius(round(low, 2))}")
        mu = rng.uniform(0.4, 0.68)
        if rng.random() < 0.75:
            lines.append(f"    slide_friction: [{fmt(mu, 3)}, "
                         f"{fmt(min(0.8, mu + rng.uniform(0.06, 0.15)), 3)}]")
        else:
            lines.append(f"    slide_friction: {fmt(mu, 3)}")
        lines.append(f"    rest_position: REST_{oid}")  # chosen by `add_rest`
    return "\n".join(lines) + "\n", Record(d_ft=d_ft, si=si, below=kind.startswith("slope"))


def add_rest(rng, text, facts):
    """Replaces each REST_<id> placeholder with a rest position that every corner
    reaches, at least MIN_VERTEX_GAP from every vertex, the best of a few random
    levels by the number of crossings (with facts.below, first by the number of
    crossings launched below the ground); None if there is none."""
    w = Writer(facts.si)
    case = load_case_text(text.replace("REST_1L", "0 m").replace("REST_2R", "0 m"))
    vertices = case.terrain.xs / FOOT
    s = np.linspace(0.0, 1.0, COARSE_POINTS)
    for occupant in case.occupants:
        curves, below = [], []
        for _, drag, radius, friction in corners(case, occupant):
            v = Vehicle(case, drag)
            e = eject(v, case.terrain, occupant.portal_angle, radius, friction, v.t_roll * s * s)
            curves.append(e.rest_x / FOOT)
            below.append(e.below[:-1] & e.below[1:])
        nearest = 0.4 * facts.d_ft if facts.below else facts.d_ft + 10.0
        low = max(max(c.min() for c in curves), nearest) + 0.5
        high = min(min(c.max() for c in curves), facts.d_ft + 110.0) - 0.5
        if low >= high:
            return None
        # With facts.below, half the candidates are rest positions some corner reaches
        # from a launch below the ground
        reached = np.concatenate([c[1:][b] for c, b in zip(curves, below)]) if facts.below \
            else np.array([])
        reached = reached[(reached > low) & (reached < high)]
        best = None
        for i in range(24 if facts.below else 12):
            if i % 2 and len(reached):
                level = round(float(reached[rng.randrange(len(reached))]), 2)
            else:
                level = round(rng.uniform(low, high), 2)
            if len(vertices) and np.abs(vertices - level).min() < MIN_VERTEX_GAP / FOOT + 0.05:
                continue
            crossings = [np.diff(np.sign(c - level)) != 0 for c in curves]
            counts = [int(np.count_nonzero(x)) for x in crossings]
            score = (min(counts), sum(counts))
            if facts.below:
                score = (min(min(counts), 2),
                         sum(int(np.count_nonzero(x & b)) for x, b in zip(crossings, below)))\
                    + score
            if best is None or score > best[0]:
                best = (score, level)
        if best is None:
            return None
        text = text.replace(f"REST_{occupant.id}\n", w.length(best[1]) + "\n")
    return text


# (kind, SI units, heights in in / cm)
KINDS = [("ditch", False, False), ("ditch", True, False), ("wide-ditch", False, False),
         ("wide-ditch", True, True), ("down", False, False), ("slope-down", True, False),
         ("up", False, True), ("slope-up", False, False), ("berm", False, False),
         ("multi", False, False), ("multi", True, False), ("multi-long", False, False)]
MIN_BELOW = 4  # roots launched below the ground, in each slope-* case


def generate():
    rng = random.Random(SEED)
    DATA.mkdir(parents=True, exist_ok=True)
    expected = {"generator": GENERATOR, "seed": SEED, "tolerance_s": EXPECTED_TOLERANCE,
                "rest_tolerance_m": REST_TOLERANCE, "cases": {}}
    grand = Record(**{k: 0 for k in TOTALS}, corners=0)
    for index, (kind, si, inches) in enumerate(KINDS, start=1):
        name = f"case-{index:02d}.yaml"
        started = time.perf_counter()
        for attempt in range(1, 2001):
            text, facts = draw_case_text(rng, name, kind, si, inches)
            text = add_rest(rng, text, facts)
            if text is None:
                continue
            case = load_case_text(text)
            _, rough = solve_case(case, COARSE_POINTS * 2 + 1)
            if fragile(rough) is not None or rough.roots < MIN_ROOTS_PER_CORNER * rough.corners \
                    or (facts.below and rough.below < MIN_BELOW):
                continue
            table, worst = solve_case(case)
            why = fragile(worst)
            if why is None and worst.roots < MIN_ROOTS_PER_CORNER * worst.corners:
                why = f"fewer than {MIN_ROOTS_PER_CORNER} roots per corner on average"
            if why is None and facts.below and worst.below < MIN_BELOW:
                why = "too few roots launched below the ground"
            if why is None:
                break
        else:
            raise SystemExit(f"{name}: no acceptable draw")
        (DATA / name).write_text(text, encoding="utf-8")
        expected["cases"][name] = {"occupants": table}
        for key in TOTALS:
            setattr(grand, key, getattr(grand, key) + getattr(worst, key))
        grand.corners += worst.corners
        print(f"{name}: {kind}, attempt {attempt}, {worst.corners} corners, "
              f"{worst.roots} roots (min {worst.min_roots}/corner), {worst.multi} multi-segment "
              f"slides, {worst.sloped} sloped launches, {worst.below} below; min gap "
              f"{worst.min_gap:.4f} s, kink {worst.kink_gap:.4f} s, jump {worst.jump_gap:.4f} s, "
              f"min |dF/dt| {worst.min_slope:.3f} m/s, near miss "
              f"{min(worst.near_miss, worst.ends_miss):.3f} m "
              f"({time.perf_counter() - started:.0f} s)", flush=True)
    (DATA / EXPECTED).write_text(json.dumps(expected, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {len(KINDS)} cases and {DATA / EXPECTED}: {grand.corners} corners, "
          f"{grand.roots} roots, {grand.multi} multi-segment slides, {grand.sloped} sloped "
          f"launches, {grand.below} launched below, {grand.beyond} beyond the terrain")


# ==== Self-test

def self_test():
    """(a) constant terrain equals the paper (base.eject); (b) hand-computed slides over
    several segments; (c) a landing exactly on a vertex; (d) a launch below ground;
    (e) random launches against brute force; (f) the ground's conventions."""
    problems = []

    def close(a, b, what, tol=1e-12):
        a, b = float(a), float(b)
        if not abs(a - b) <= tol * max(1.0, abs(a), abs(b)):
            problems.append(f"{what}: {a!r} != {b!r}")

    def same(a, b, what):
        if a != b:
            problems.append(f"{what}: {a!r} != {b!r}")

    # (a) Flat ground at any constant height, with or without points, is eqs. 9 to 21.
    paper = load_case_text("title: t\nvehicle:\n  roll_distance: 106 ft\n  rolls: 4\n"
                           "  drag_factor: [0.3, 0.5]\noccupants:\n  - id: 1L\n"
                           "    side: leading\n    launch_radius: [48 in, 54 in]\n"
                           "    slide_friction: [0.5, 0.7]\n    rest_position: 191 ft\n"
                           "  - id: 1R\n    side: trailing\n    launch_radius: 41 in\n"
                           "    slide_friction: 0.6\n    rest_position: 143 ft\n")
    flat = [paper.terrain, Terrain([(5.0, 0.0)]),
            Terrain([(-10.0, -2.0), (30.0, -2.0), (60.0, -2.0)]),
            Terrain([(0.0, 3.5 * FOOT), (200.0, 3.5 * FOOT)])]
    for terrain in flat:
        for occupant in paper.occupants:
            for code, drag, radius, mu in corners(paper, occupant):
                vehicle = Vehicle(paper, drag)
                ts = np.linspace(0.0, vehicle.t_roll, 241)[1:]
                e = eject(vehicle, terrain, occupant.portal_angle, radius, mu, ts)
                where = f"(a) {len(terrain.xs)} points, {occupant.id} {code}"
                for i, t in enumerate(ts):
                    p = base.eject(vehicle.paper, occupant.portal_angle, radius, mu, float(t))
                    if p.z0 == 0.0:
                        continue  # at the ground: launched below by rule 3
                    same(bool(e.below[i]), False, f"{where} t={t} launched below")
                    close(e.rest_x[i], p.rest_x, f"{where} t={t} rest x (eq. 21)")
                    close(e.land_x[i], p.land_x, f"{where} t={t} landing x (eq. 18)")
                    close(e.throw[i], p.throw, f"{where} t={t} throw (eq. 17)")
                    close(e.tau[i], p.time_in_air, f"{where} t={t} time in air (eq. 16)")
                    close(e.land_vx[i], p.land_vx, f"{where} t={t} landing v_x (eq. 15)")
                    close(-e.land_vz[i], p.land_vz, f"{where} t={t} landing v_z (eq. 14)")
                    # eq. 13 for an upward launch; a downward one reports its launch height
                    up = p.vz > 0.0
                    close(e.max_height[i], p.max_height if up else p.z0,
                          f"{where} t={t} max height")
                    close(e.fall_height[i], p.max_height if up else p.z0,
                          f"{where} t={t} fall height")
                    close(e.launch.x[i], p.x0, f"{where} t={t} launch x (eq. 9)")
                    close(e.launch.vz[i], p.vz, f"{where} t={t} launch v_z (eq. 12)")
                    if not len(terrain.xs):  # (points make segments, even collinear)
                        same(int(e.slide_segments[i]), 1, f"{where} t={t} slide segments")

    g = 8.0  # exact arithmetic in the hand examples below
    # (b1) Terrain (0, 0), (10, 0), (20, 5): flat, then uphill at grade 1/2.
    #      Launch at (0, 4) with v = (9, 0), g = 8, mu = 1/2: tau = 1, landing at x = 9,
    #      v = (9, -8) on the flat: u = 9 - 4 = 5, E = 12.5.  Flat 1 m left: a = 4,
    #      a L = 4 < 12.5, E = 8.5 at x = 10.  Uphill: cos b = 2/sqrt5, sin b = 1/sqrt5,
    #      a = 8 (1/sqrt5 + 1/sqrt5) = 16/sqrt5, L = 5 sqrt5, a L = 80 > 8.5: it stops
    #      E/a = 8.5 sqrt5/16 along the ground, 8.5/8 = 1.0625 horizontally: rest 11.0625,
    #      two segments.
    r = trajectory(Terrain([(0.0, 0.0), (10.0, 0.0), (20.0, 5.0)]), g, 0.5, 0.0, 4.0, 9.0, 0.0)
    close(r.tau[0], 1.0, "(b1) time in air")
    close(r.land_x[0], 9.0, "(b1) landing x")
    close(r.u[0], 5.0, "(b1) slide speed")
    close(r.rest_x[0], 11.0625, "(b1) rest x")
    same(int(r.slide_segments[0]), 2, "(b1) slide segments")
    close(r.fall_height[0], 4.0, "(b1) fall height")
    # (b2) Terrain (0, 0), (10, 0), (12, -2), (20, -2): the same landing, then a 45 deg
    #      drop steeper than the friction angle: a = 8 (0.5 - 1)/sqrt2 = -2 sqrt2,
    #      L = 2 sqrt2, E = 8.5 + 8 = 16.5 at x = 12; flat: a = 4, L = 8, a L = 32 > 16.5:
    #      16.5/4 = 4.125 on: rest 16.125, three segments, within the terrain.
    ditch = [(0.0, 0.0), (10.0, 0.0), (12.0, -2.0), (20.0, -2.0)]
    r = trajectory(Terrain(ditch), g, 0.5, 0.0, 4.0, 9.0, 0.0)
    close(r.rest_x[0], 16.125, "(b2) rest x")
    same(int(r.slide_segments[0]), 3, "(b2) slide segments")
    same(bool(r.beyond[0]), False, "(b2) rest beyond terrain")
    # (b3) The mirror image of (b2), travelling towards -x: rest at -16.125.
    r = trajectory(Terrain([(-x, z) for x, z in reversed(ditch)]), g, 0.5, 0.0, 4.0, -9.0, 0.0)
    close(r.rest_x[0], -16.125, "(b3) rest x (mirrored)")
    same(int(r.slide_segments[0]), 3, "(b3) slide segments")
    close(r.throw[0], -9.0, "(b3) throw (signed)")

    # (c) Terrain (10, 0), (20, -5): flat to x = 10, then downhill at grade -1/2.
    #     Launch at (0, 4), v = (10, 0), g = 8: tau = 1 exactly, landing exactly on the
    #     vertex x = 10 with v = (10, -8); travelling +x, the slope is the segment ahead:
    #     cos a = 2/sqrt5, sin a = -1/sqrt5, v_t = 28/sqrt5, v_n = -6/sqrt5.  mu = 3/4:
    #     u = 23.5/sqrt5, E = 55.225.  Downhill: a = 8 (1.5 - 1)/sqrt5 = 4/sqrt5,
    #     L = 5 sqrt5, a L = 20: E = 35.225 at x = 20, then the flat extension: a = 6,
    #     35.225/6 on: rest 25.8708333..., two segments, beyond the terrain.  (Taking the
    #     flat segment behind would give u = 4 and rest 11.333...)
    r = trajectory(Terrain([(10.0, 0.0), (20.0, -5.0)]), g, 0.75, 0.0, 4.0, 10.0, 0.0)
    same(float(r.land_x[0]), 10.0, "(c) landing exactly on the vertex")
    close(r.v_t[0], 28.0 / math.sqrt(5.0), "(c) tangential landing speed")
    close(r.v_n[0], -6.0 / math.sqrt(5.0), "(c) normal landing speed")
    close(r.u[0], 23.5 / math.sqrt(5.0), "(c) slide speed")
    close(r.rest_x[0], 20.0 + 35.225 / 6.0, "(c) rest x")
    same(int(r.slide_segments[0]), 2, "(c) slide segments")
    same(bool(r.beyond[0]), True, "(c) rest beyond terrain")
    close(r.fall_height[0], 4.0, "(c) fall height")
    # (c2) The mirror image of (c), travelling -x: terrain (-20, -5), (-10, 0), launch at
    #     (0, 4) with v = (-10, 0).  It lands exactly on the vertex x = -10, and going -x
    #     the slope is the segment behind (downhill towards -x): rest -25.8708333...
    r = trajectory(Terrain([(-20.0, -5.0), (-10.0, 0.0)]), g, 0.75, 0.0, 4.0, -10.0, 0.0)
    same(float(r.land_x[0]), -10.0, "(c2) landing exactly on the vertex, going -x")
    close(r.rest_x[0], -20.0 - 35.225 / 6.0, "(c2) rest x")

    # (d) Terrain (0, 0), (10, 5): uphill at grade 1/2.  Launch at (4, 1), below the
    #     ground (2 there), v = (6, 2), g = 8, mu = 1/2: lands at once at x = 4 with the
    #     launch velocity; v_t = 14/sqrt5, v_n = -2/sqrt5, u = 13/sqrt5, E = 16.9; uphill
    #     a = 16/sqrt5, 6 m left: L = 3 sqrt5, a L = 48 > 16.9: 16.9/8 = 2.1125 on:
    #     rest 6.1125; throw, max height and fall height 0.
    hill = Terrain([(0.0, 0.0), (10.0, 5.0)])
    r = trajectory(hill, g, 0.5, 4.0, 1.0, 6.0, 2.0)
    same(bool(r.below[0]), True, "(d) launched below")
    same(float(r.tau[0]), 0.0, "(d) time in air")
    same(float(r.land_x[0]), 4.0, "(d) landing x")
    same((float(r.throw[0]), float(r.max_height[0]), float(r.fall_height[0])),
         (0.0, 0.0, 0.0), "(d) throw, max height, fall height")
    close(r.rest_x[0], 6.1125, "(d) rest x")
    same(int(r.slide_segments[0]), 1, "(d) slide segments")
    r = trajectory(hill, g, 0.5, 4.0, 2.0, 6.0, 2.0)  # exactly at the ground: below too
    same(bool(r.below[0]), True, "(d) launched at the ground")
    # ... and through the vehicle: an occupant released downward on a down slope
    down = Terrain([(0.0, 0.0), (40.0, -20.0)])
    vehicle = Vehicle(paper, 0.4)
    ts = np.linspace(0.0, vehicle.t_roll, 20001)
    e = eject(vehicle, down, base.PORTAL_ANGLE["trailing"], 1.2, 0.6, ts)
    if not e.below.any():
        problems.append("(d) no launch below the ground on a slope")
    zg = down.height(e.launch.x)
    same(bool(np.all(e.below == (e.launch.z <= zg))), True, "(d) below means z_L <= z_g(x_L)")
    same(bool(np.all(e.throw[e.below] == 0.0)), True, "(d) no throw when below")
    # The CG follows the ground: on the slope z_L - r (1 + sin) = z_g(x_cg)
    lift = e.launch
    release = lift.theta + base.PORTAL_ANGLE["trailing"]
    close(float(np.max(np.abs(lift.z - 1.2 * (1 + np.sin(release)) - down.height(lift.x_cg)))),
          0.0, "(d) CG at z_g(x_cg) + r", 1e-12)

    # (e) Random terrains and launch states against a brute-force solution: the first
    #     sign change of z(tau) - z_g(x(tau)) over dense samples, bisected, and a slide
    #     walked in short steps (np.interp is the ground; the segment conventions at a
    #     vertex are rule 4's).
    rng = random.Random(SEED + 1)
    worst_land = worst_rest = 0.0
    for trial in range(150):
        x, z = rng.uniform(-20.0, 10.0), rng.uniform(-3.0, 3.0)
        pts = [(x, z)]
        for _ in range(rng.randint(0, 5)):
            x += rng.uniform(2.0, 20.0)
            z += rng.uniform(-0.6, 0.6) * (x - pts[-1][0])
            pts.append((x, z))
        terrain = Terrain(pts)
        px, pz = np.array([p[0] for p in pts]), np.array([p[1] for p in pts])

        def ground(xx):
            return np.interp(xx, px, pz)

        g, mu = base.PAPER_GRAVITY, rng.uniform(0.4, 0.8)
        x0 = rng.uniform(-25.0, 40.0)
        z0 = float(ground(x0)) + rng.uniform(-0.5, 6.0)
        vx, vz = rng.uniform(-15.0, 25.0), rng.uniform(-10.0, 10.0)
        r = trajectory(terrain, g, mu, x0, z0, vx, vz)
        if z0 <= ground(x0):
            same(bool(r.below[0]), True, f"(e) trial {trial} launched below")
            land, land_vz = x0, vz
        else:
            tau = np.linspace(0.0, 10.0, 200_001)[1:]
            i = int(np.argmax(z0 + vz * tau - g * tau * tau / 2.0 - ground(x0 + vx * tau) <= 0.0))
            lo, hi = float(tau[i - 1]) if i else 0.0, float(tau[i])
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                if z0 + vz * mid - g * mid * mid / 2.0 - ground(x0 + vx * mid) <= 0.0:
                    hi = mid
                else:
                    lo = mid
            land, land_vz = x0 + vx * hi, vz - g * hi
            worst_land = max(worst_land, abs(land - float(r.land_x[0])))

        def slope_towards(xx, d):
            return float(terrain.slope[terrain.ahead(xx) if d > 0 else terrain.behind(xx)])

        s_land = slope_towards(land, 1 if vx >= 0.0 else -1)
        cos_a, sin_a = 1.0 / math.hypot(1.0, s_land), s_land / math.hypot(1.0, s_land)
        v_t, v_n = vx * cos_a + land_vz * sin_a, -vx * sin_a + land_vz * cos_a
        energy = max(0.0, abs(v_t) - mu * abs(v_n)) ** 2 / 2.0
        d, xx = (1.0 if v_t > 0.0 else -1.0), land
        while v_t != 0.0:
            sl = slope_towards(xx, d)
            sec = math.hypot(1.0, sl)
            a = g * (mu + d * sl) / sec
            ahead = [v for v in pts if (v[0] - xx) * d > 0.0]
            room = min(abs(v[0] - xx) for v in ahead) if ahead else math.inf
            step = min(0.25, room)
            if a > 0.0 and energy <= a * step * sec:
                xx += d * energy / a / sec
                break
            energy -= a * step * sec
            xx = xx + d * step if step < room else min(ahead, key=lambda v: abs(v[0] - xx))[0]
        worst_rest = max(worst_rest, abs(xx - float(r.rest_x[0])))
    if worst_land > 1e-9 or worst_rest > 1e-8:
        problems.append(f"(e) brute force: landing x within {worst_land:.2e} m, "
                        f"rest x within {worst_rest:.2e} m")

    # (f) The ground itself: continuous, at the points' heights, the slope of the
    #     segment ahead at a vertex and 0 on the extensions.
    t3 = Terrain([(0.0, 1.0), (10.0, 3.0), (30.0, -1.0)])
    same(list(t3.height(np.array([-5.0, 0.0, 5.0, 10.0, 20.0, 30.0, 99.0]))),
         [1.0, 1.0, 2.0, 3.0, 1.0, -1.0, -1.0], "(f) heights")
    same(list(t3.slope[t3.ahead(np.array([-1.0, 0.0, 10.0, 30.0]))]), [0.0, 0.2, -0.2, 0.0],
         "(f) slopes ahead")
    same(list(t3.slope[t3.behind(np.array([0.0, 10.0, 30.0, 31.0]))]), [0.0, 0.2, -0.2, 0.0],
         "(f) slopes behind")
    return problems


def run_self_test():
    problems = self_test()
    for p in problems[:40]:
        print(f"self-test: {p}")
    print(f"self-test: {'passed' if not problems else f'{len(problems)} FAILED'}")
    return not problems


# ==== Check

def check():
    started = time.perf_counter()
    ok = run_self_test()
    expected = json.loads((DATA / EXPECTED).read_text(encoding="utf-8"))
    files = sorted(p.name for p in DATA.glob("*.yaml"))
    if sorted(expected["cases"]) != files:
        print(f"case files {files} and expected.json {sorted(expected['cases'])} differ")
        ok = False
    grand = Record(cases=0, corners=0, **{k: 0 for k in TOTALS})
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
                if abs(w["t_roll_s"] - g["t_roll_s"]) > CHECK_TOLERANCE:
                    failures.append(f"{oid} {code}: t_roll {w['t_roll_s']!r} != "
                                    f"{g['t_roll_s']!r}")
                if len(w["roots"]) != len(g["roots"]):
                    failures.append(f"{oid} {code}: {len(w['roots'])} roots expected, "
                                    f"{len(g['roots'])} computed")
                    continue
                for a, b in zip(w["roots"], g["roots"]):
                    if list(a) != list(b):
                        failures.append(f"{oid} {code}: keys {list(a)} != {list(b)}")
                        continue
                    for key, value in a.items():
                        if isinstance(value, bool) or isinstance(value, int):
                            bad = value != b[key] or type(value) is not type(b[key])
                        else:
                            bad = not abs(value - b[key]) <= CHECK_TOLERANCE
                        if bad:
                            failures.append(f"{oid} {code} t = {a['t']}: {key} {value!r} != "
                                            f"computed {b[key]!r}")
        for failure in failures[:20]:
            print(f"  {name}: {failure}")
        why = fragile(worst)
        print(f"{name}: {worst.corners} corners, {worst.roots} roots, "
              f"{'agrees' if not failures else f'{len(failures)} DIFFERENCES'}"
              f"{'' if why is None else f' (warning: {why})'}", flush=True)
        ok = ok and not failures
        grand.cases += 1
        grand.corners += worst.corners
        for key in TOTALS:
            setattr(grand, key, getattr(grand, key) + getattr(worst, key))
    print(f"roots with a slide over two or more segments: {grand.multi}; launched with the CG "
          f"on a slope: {grand.sloped}; launched below the ground: {grand.below}; at rest beyond "
          f"the terrain: {grand.beyond}; sign changes across jumps (not roots): "
          f"{grand.jumps_crossed}")
    print(f"{'all cases agree' if ok else 'CASES DISAGREE'}: {grand.cases} cases, "
          f"{grand.corners} corners, {grand.roots} roots in "
          f"{time.perf_counter() - started:.0f} s")
    sys.exit(0 if ok else 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--generate", action="store_true",
                       help="write the random cases and expected.json (fixed seed)")
    group.add_argument("--check", action="store_true",
                       help="recompute from the case files and compare with expected.json")
    group.add_argument("--selftest", action="store_true",
                       help="run the model's self-test only")
    args = parser.parse_args()
    if args.generate:
        generate()
    elif args.selftest:
        sys.exit(0 if run_self_test() else 1)
    else:
        check()


if __name__ == "__main__":
    main()

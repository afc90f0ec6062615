#!/usr/bin/env python3
"""Independent oracle for terrain: the ground elevation along the path.

It generates randomized case files under tests/it/data/terrain/ and the roots
(ejection times whose predicted rest position is the documented one) at every
parameter corner, with what each root predicts, in
tests/it/data/terrain/expected.json; --check re-reads the case files as a
user's files, recomputes everything and compares.

The terrain rules (SI internally; x on the paper's x axis, z up; g gravity, mu the
corner's slide friction, r its launch radius):

1. `terrain:` is a list of ground points `{x, z}` (lengths with units), x
   strictly increasing, at least one point.  The ground z_g(x) is linear
   between points and constant beyond the first and the last; no `terrain`
   is flat at z = 0.  The slope z_g'(x) is that of the segment ahead at a
   vertex (x in [x_i, x_{i+1}) uses segment i), 0 before the first point and
   from the last point on.  The two constant extensions are segments too.
2. The CG on the ground's offset.  The vehicle is the paper's (eqs. 1 to 7,
   one drag factor).  At horizontal position x its CG rides at z_cg(x), the
   maximum over every feature valid at x of:
   - each segment k (extensions included; slope s_k, sec_k = sqrt(1 + s_k^2),
     sin b_k = s_k / sec_k): the offset line line_k(x) + r sec_k, valid where
     the foot of the normal x + r sin b_k lies in the segment's closed interval,
     i.e. x in [left_k - r sin b_k, right_k - r sin b_k] (infinite bounds for
     the extensions);
   - each terrain point j: the arc z_j + sqrt(r^2 - (x - x_j)^2), valid where
     |x - x_j| <= r.
   (The lowest centre of a disc of radius r that does not penetrate the
   ground.)  Its slope z_cg'(x) is the winning feature's (a line: s_k; an arc:
   -(x - x_j) / sqrt(r^2 - (x - x_j)^2)); where features tie in value, the one
   with the larger slope wins (the one that wins just ahead, towards +x).  A
   terrain with no points, or all points at one z, is flat: z_cg = that z + r
   and z_cg' = 0 (the paper's model exactly).  Launch (release angle
   theta + phi, CG speed v_cg along x, roll rate omega):
   x_L = x_cg - r cos(theta+phi), z_L = z_cg(x_cg) + r sin(theta+phi),
   v_x = v_cg + omega r sin(theta+phi),
   v_z = omega r cos(theta+phi) + v_cg z_cg'(x_cg).
3. Flight: the parabola until the first tau > 0 at which it meets the ground
   (the quadratic per segment, roots kept if their x lies in the segment's
   closed interval; the smallest positive one; a tangential touch lands).
   A launch at or below the ground at x_L (z_L <= z_g(x_L)) lands at once
   (tau = 0, at x_L with the launch velocity; `launched_below`).
   throw = x_land - x_L (0 when launched below).
3b. Heights, with v_z,land = v_z - g tau:
   - max height = v_z,land^2 / 2g (eq. 13/14's h_max on flat ground, upward
     and downward launches alike; also when launched below, v_z,land = v_z);
   - apex height = the maximum over 0 <= tau' <= tau of z(tau') - z_g(x(tau')),
     the flight's greatest height above the ground beneath it (taken at
     tau' = 0, tau' = tau, a segment's stationary point (v_z - s_k v_x) / g
     whose x lies on that segment, or a vertex crossing); 0 when launched below;
   - fall height = z_L - z_g(x_land); 0 when launched below.
4. Landing on the segment in the direction of horizontal travel (at a vertex:
   ahead if v_x >= 0, behind if v_x < 0), slope angle alpha:
   v_t = v . (cos a, sin a), v_n = v . (-sin a, cos a),
   u = max(0, |v_t| - mu |v_n|), the slide going the way of sign(v_t).  If
   u = 0 the occupant is at rest at the landing point and rule 5's at-rest
   check applies, with d the direction of horizontal travel (+1 if v_x >= 0).
5. Slide, with static friction and concave-turn losses.  State: x, direction
   d = +-1, E = v^2 / 2, the segment k it moves on (from a vertex: the segment
   in direction d).  Repeat:
   - On segment k: beta = atan(d s_k) (uphill positive), a = g (mu cos beta +
     sin beta), L = (horizontal length left on k in direction d) / cos beta.
   - If a > 0 and E <= a L, the motion stops at x_s = x + d (E / a) cos beta:
     if |s_k| <= mu the occupant rests at x_s; otherwise it reverses
     (x = x_s, d = -d, E = 0, same segment; one reversal) and goes on.
   - Otherwise E -= a L, x = the segment's end, k = the next segment in
     direction d (one vertex crossing).  With beta' = atan(d s_k') of the new
     segment, if delta = beta' - beta > 0 (a concave turn): v = sqrt(2E),
     v' = max(v cos delta - mu v sin delta, 0), E = v'^2 / 2 (one concave
     turn); a convex turn (delta <= 0) loses nothing.
   - Trap: on arriving at vertex j (after the turn's loss), if both of its
     segments rise away from j steeper than friction (d s_ahead > mu and
     -d s_behind > mu) and E < a_ahead L_ahead and E < a_behind L_behind (a
     and L for climbing each whole segment away from j), it rests at x_j.
   - Otherwise, if E = 0 after the turn, the at-rest check at the vertex.
   - At rest (a landing with u = 0, or E = 0 at a vertex): strictly inside a
     segment it rests if |s_k| <= mu, else it starts sliding downhill from
     rest (d = -sign(s_k), E = 0).  At a vertex: if the segment in direction d
     descends away from it steeper than friction (d s < -mu) it slides that
     way; else if the segment in -d does (-d s < -mu) it slides that way
     (d = -d); else it rests at the vertex.
   - More than MAX_SLIDE_STEPS steps is an assertion failure.
   slide_segments = 1 + the vertex crossings (reversals do not count),
   slide_reversals = the reversals, concave_turns = the crossings with
   delta > 0.  `rest_beyond_terrain`: the rest x lies outside
   [x_first, x_last].
6. F(t) = x_rest(t) - rest_position.  F jumps (the CG passing a concave offset
   intersection steps v_z, a flight grazing a convex edge, a slide just
   failing to climb over a steep segment's top, a trap): a sign change is a
   root only if |F| < 1e-6 m at both ends of the bisected bracket.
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
MAX_SLIDE_STEPS = 10_000  # rule 5's safety cap (an assertion failure, not a stop)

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
        self.sine = self.slope / self.secant
        self.zs = np.array(zs)
        self.width = self.right - self.left  # horizontal; inf for the extensions
        self.flat = n == 0 or all(z == zs[0] for z in zs)
        self.flat_z = zs[0] if n else 0.0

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

    def cg(self, x, r):
        """Rule 2: (z_cg, z_cg', winning feature) at x for launch radius r; the
        features are the offset lines 0 .. n and the arcs n + 1 .. 2n."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if self.flat:
            return (np.full(x.shape, self.flat_z + r), np.zeros(x.shape),
                    np.zeros(x.shape, dtype=np.int64))
        k = np.arange(self.count)
        lines = self.line(k[None, :], x[:, None]) + r * self.secant[None, :]
        foot = x[:, None] + r * self.sine[None, :]
        line_ok = (foot >= self.left[None, :]) & (foot <= self.right[None, :])
        dx = x[:, None] - self.xs[None, :]
        arc_ok = np.abs(dx) <= r
        with np.errstate(invalid="ignore", divide="ignore"):
            rise = np.sqrt(np.maximum(r * r - dx * dx, 0.0))
            arcs = self.zs[None, :] + rise
            arc_slope = -dx / rise
        values = np.concatenate([np.where(line_ok, lines, -math.inf),
                                 np.where(arc_ok, arcs, -math.inf)], axis=1)
        slopes = np.concatenate([np.broadcast_to(self.slope[None, :], lines.shape),
                                 arc_slope], axis=1)
        top = values.max(axis=1)
        tie = values == top[:, None]  # the larger slope among equal values
        pick = np.where(tie, slopes, -math.inf).argmax(axis=1)
        rows = np.arange(len(x))
        return top, slopes[rows, pick], pick.astype(np.int64)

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
    z_cg, cg_slope, cg_feature = terrain.cg(x_cg, radius)
    cos, sin = np.cos(release), np.sin(release)
    return Record(
        theta=theta, x_cg=x_cg, z_cg=z_cg, cg_feature=cg_feature, cg_slope=cg_slope,
        ground_slope=terrain.slope[terrain.ahead(x_cg)],
        x=x_cg - radius * cos,  # eq. 9
        z=z_cg + radius * sin,  # eq. 10 over the CG's offset height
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
    throw = np.where(below, 0.0, land_x - x0)

    # Heights (rule 3b).  The clearance c + b tau - g tau^2 / 2 is concave on each
    # segment: its greatest value is at tau = 0, at the landing (0), at a segment's
    # stationary point b / g lying on that segment, or at a vertex crossing.
    max_height = land_vz * land_vz / (2.0 * g)
    stationary = b / g
    with np.errstate(invalid="ignore"):
        x_star = x0[:, None] + vx[:, None] * stationary
        on_segment = (stationary >= 0.0) & (stationary <= tau[:, None]) \
            & (x_star >= terrain.left[None, :]) & (x_star <= terrain.right[None, :])
    apex = np.maximum(z0 - ground0, 0.0)
    apex = np.maximum(apex, np.where(on_segment, c + b * b / (2.0 * g), -math.inf).max(axis=1))
    if len(terrain.xs):
        with np.errstate(invalid="ignore", divide="ignore"):
            t_vertex = (terrain.xs[None, :] - x0[:, None]) / vx[:, None]
            crossing = (vx[:, None] != 0.0) & (t_vertex >= 0.0) & (t_vertex <= tau[:, None])
            at_vertex = z0[:, None] + vz[:, None] * t_vertex \
                - 0.5 * g * t_vertex * t_vertex - terrain.zs[None, :]
        apex = np.maximum(apex, np.where(crossing, at_vertex, -math.inf).max(axis=1))
    apex_height = np.where(below, 0.0, apex)
    fall_height = np.where(below, 0.0, z0 - terrain.height(land_x))

    # Landing: the segment in the direction of horizontal travel
    forward = land_vx >= 0.0
    land_segment = np.where(forward, terrain.ahead(land_x), terrain.behind(land_x))
    s = terrain.slope[land_segment]
    sec = terrain.secant[land_segment]
    v_t = (land_vx + land_vz * s) / sec  # v . (cos a, sin a)
    v_n = (land_vz - land_vx * s) / sec  # v . (-sin a, cos a)
    u = np.maximum(0.0, np.abs(v_t) - friction * np.abs(v_n))
    moving = u > 0.0
    direction = np.where(moving, np.sign(v_t), np.where(forward, 1.0, -1.0))
    segment = np.where(direction > 0.0, terrain.ahead(land_x), terrain.behind(land_x))
    vertex = np.searchsorted(terrain.xs, land_x)  # the point at land_x, if any
    on_vertex = (vertex < len(terrain.xs)) & \
        (terrain.xs[np.minimum(vertex, max(len(terrain.xs) - 1, 0))] == land_x) \
        if len(terrain.xs) else np.zeros(len(x0), dtype=bool)
    out = slide(terrain, g, friction, land_x, direction, 0.5 * u * u,
                np.where(moving, segment, land_segment), ~moving,
                np.where(~moving & on_vertex, vertex, -1))
    return Record(below=below, tau=tau, flight_segment=flight_segment, land_x=land_x,
                  land_vx=land_vx, land_vz=land_vz, throw=throw, max_height=max_height,
                  apex_height=apex_height, fall_height=fall_height,
                  land_segment=land_segment, v_t=v_t, v_n=v_n, u=u, direction=direction,
                  rest_x=out.rest_x, rest_segment=out.rest_segment,
                  slide_segments=out.touched, reversals=out.reversals,
                  concave_turns=out.turns, trapped=out.trapped, final_direction=out.d,
                  beyond=terrain.beyond(out.rest_x))


def slide(terrain, g, mu, x, d, energy, segment, check, vertex):
    """Rule 5 for arrays of start states: x, direction d, E, segment k, whether the
    at-rest check comes first (check) and at which vertex (vertex, -1 inside a
    segment).  Only the unfinished samples are carried from step to step."""
    n = len(x)
    rest_x = np.full(n, math.nan)
    rest_segment = np.full(n, -1, dtype=np.int64)
    touched = np.ones(n, dtype=np.int64)
    reversals = np.zeros(n, dtype=np.int64)
    turns = np.zeros(n, dtype=np.int64)
    trapped = np.zeros(n, dtype=bool)
    final_d = np.zeros(n)
    idx = np.arange(n)
    X, D, E = (np.asarray(a, dtype=float).copy() for a in (x, d, energy))
    K, C, V = np.asarray(segment).astype(np.int64), np.asarray(check).copy(), \
        np.asarray(vertex).astype(np.int64)
    slope, sec, xs = terrain.slope, terrain.secant, terrain.xs

    def finish(mask, where_x, seg):
        rest_x[idx[mask]] = where_x[mask]
        rest_segment[idx[mask]] = seg[mask]
        final_d[idx[mask]] = D[mask]

    for _ in range(MAX_SLIDE_STEPS):
        if not len(idx):
            break
        done = np.zeros(len(idx), dtype=bool)
        # At rest inside a segment: stays if the segment holds, else slides downhill
        inside = C & (V < 0)
        s_k = slope[K]
        holds = inside & (np.abs(s_k) <= mu)
        finish(holds, X, K)
        done |= holds
        starts = inside & ~holds
        D = np.where(starts, -np.sign(s_k), D)
        # At rest at a vertex: the way d, else the way -d, if steeper than friction
        at = C & (V >= 0)
        j = np.maximum(V, 0)
        top = terrain.count - 1
        ahead = np.minimum(np.where(D > 0.0, j + 1, j), top)
        behind = np.minimum(np.where(D > 0.0, j, j + 1), top)
        first = at & (D * slope[ahead] < -mu)
        second = at & ~first & (-D * slope[behind] < -mu)
        stays = at & ~first & ~second
        if stays.any():
            finish(stays, xs[j] if len(xs) else X, ahead)
        done |= stays
        K = np.where(first, ahead, np.where(second, behind, K))
        D = np.where(second, -D, D)
        X = np.where(first | second, xs[j] if len(xs) else X, X)
        E = np.where(C, 0.0, E)
        C = np.zeros(len(idx), dtype=bool)
        V = np.full(len(idx), -1, dtype=np.int64)

        # One step on segment K
        go = ~done
        s_k, sec_k = slope[K], sec[K]
        cos_b, sin_b = 1.0 / sec_k, D * s_k / sec_k
        a = g * (mu * cos_b + sin_b)
        with np.errstate(invalid="ignore", divide="ignore"):
            room = np.where(D > 0.0, terrain.right[K] - X, X - terrain.left[K])
            length = room * sec_k
            stops = go & (a > 0.0) & (E <= a * length)
            x_stop = X + D * (E / a) * cos_b
        steep = np.abs(s_k) > mu
        rests = stops & ~steep
        finish(rests, x_stop, K)
        done |= rests
        back = stops & steep
        X = np.where(back, x_stop, X)
        D = np.where(back, -D, D)
        E = np.where(back, 0.0, E)
        reversals[idx[back]] += 1
        on = go & ~stops
        with np.errstate(invalid="ignore"):
            E = np.where(on, E - a * length, E)
        X = np.where(on, np.where(D > 0.0, terrain.right[K], terrain.left[K]), X)
        j = np.where(D > 0.0, K, K - 1)  # the vertex reached
        nxt = np.where(on, K + D.astype(np.int64), K)
        touched[idx[on]] += 1
        delta = np.arctan(D * slope[nxt]) - np.arctan(D * s_k)
        concave = on & (delta > 0.0)
        with np.errstate(invalid="ignore"):
            v = np.sqrt(2.0 * np.maximum(E, 0.0))
            v_after = np.maximum(v * np.cos(delta) - mu * v * np.sin(delta), 0.0)
        E = np.where(concave, 0.5 * v_after * v_after, E)
        turns[idx[concave]] += 1
        # Trap: both segments at the vertex rise away from it steeper than friction,
        # and E climbs neither whole
        s_ahead, s_behind = slope[nxt], s_k
        with np.errstate(invalid="ignore"):
            climb_ahead = g * (mu + D * s_ahead) * terrain.width[nxt]
            climb_behind = g * (mu - D * s_behind) * terrain.width[K]
            trap = on & (D * s_ahead > mu) & (-D * s_behind > mu) & \
                (E < climb_ahead) & (E < climb_behind)
        if trap.any():
            finish(trap, X, nxt)
            trapped[idx[trap]] = True
        done |= trap
        zero = on & ~trap & (E == 0.0)
        C = zero
        V = np.where(zero, j, -1)
        K = nxt

        keep = ~done
        idx, X, D, E, K, C, V = (arr[keep] for arr in (idx, X, D, E, K, C, V))
    if len(idx):
        raise AssertionError(f"a slide that does not stop in {MAX_SLIDE_STEPS} steps")
    return Record(rest_x=rest_x, rest_segment=rest_segment, touched=touched,
                  reversals=reversals, turns=turns, trapped=trapped, d=final_d)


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
    while none of these change (a change is a kink or a jump of F).  The CG's winning
    feature, launched below or not, the flight's segment, the landing segment, the
    slide's start direction, sliding or not, the rest segment, the sign of v_n, the
    counts of vertex crossings, reversals and concave turns, a trap, and the final
    direction."""
    code = np.asarray(e.launch.cg_feature, dtype=np.int64)
    for part, size in ((e.below, 2), (e.flight_segment + 1, 32), (e.land_segment, 32),
                       (e.direction + 1, 3), (e.u > 0.0, 2), (e.rest_segment + 1, 32),
                       (e.v_n > 0.0, 2), (np.minimum(e.slide_segments, 63), 64),
                       (np.minimum(e.reversals, 63), 64), (np.minimum(e.concave_turns, 63), 64),
                       (e.trapped, 2), (e.final_direction + 1, 3)):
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
        reversing=int(np.count_nonzero(r.reversals >= 1)),
        turning=int(np.count_nonzero(r.concave_turns >= 1)),
        trapped=int(np.count_nonzero(r.trapped)),
        from_rest=int(np.count_nonzero(r.u == 0.0)),
        sloped=int(np.count_nonzero(r.launch.cg_slope != 0.0)),
        below=int(np.count_nonzero(r.below)),
        beyond=int(np.count_nonzero(r.beyond)),
        roots=len(roots))
    rows = [{"t": float(roots[i]), "roll": float(r.launch.theta[i] / math.tau),
             "rest_x_m": float(r.rest_x[i]), "landing_x_m": float(r.land_x[i]),
             "throw_m": float(r.throw[i]), "max_height_m": float(r.max_height[i]),
             "apex_height_m": float(r.apex_height[i]),
             "fall_height_m": float(r.fall_height[i]), "launched_below": bool(r.below[i]),
             "rest_beyond_terrain": bool(r.beyond[i]),
             "slide_segments": int(r.slide_segments[i]),
             "slide_reversals": int(r.reversals[i]),
             "concave_turns": int(r.concave_turns[i])} for i in range(len(roots))]
    return rows, diag


WORST_MIN = ("min_slope", "min_gap", "edge_gap", "kink_gap", "jump_gap", "ends_miss",
             "near_miss", "vertex_gap")
TOTALS = ("jumps", "jumps_crossed", "multi", "reversing", "turning", "trapped", "from_rest",
          "sloped", "below", "beyond", "roots")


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
    elif kind == "backslope":  # flat, a steep rise (1:1 to 1:1.5), flat on top
        x = d + rng.uniform(25.0, 70.0)
        h = rng.uniform(5.0, 12.0)
        a = x + h / rng.uniform(0.67, 1.0)
        pts = [(x, 0.0), (a, h), (a + rng.uniform(20.0, 50.0), h)]
    elif kind == "drop":  # a steep drop (grade 0.7 to 1.5 down), then flat
        x = rng.uniform(0.6, 1.2) * d
        h = rng.uniform(4.0, 10.0)
        a = x + h / rng.uniform(0.7, 1.5)
        pts = [(-rng.uniform(5.0, 30.0), 0.0), (x, 0.0), (a, -h),
               (a + rng.uniform(40.0, 100.0), -h)]
    elif kind == "crest":  # a rise to a crest, then a fall: flights graze the crest
        x = rng.uniform(0.6, 1.1) * d
        h = rng.uniform(3.0, 7.0)
        a = x + h / slope(rng, 0.15, 0.4)
        low = rng.uniform(-2.0, 1.0)
        b = a + (h - low) / slope(rng, 0.3, 0.8)
        pts = [(x, 0.0), (a, h), (b, low), (b + rng.uniform(20.0, 60.0), low)]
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
        steep = kind in STEEP_KINDS  # friction below the steep pieces' grades
        mu = rng.uniform(0.4, 0.55) if steep else rng.uniform(0.4, 0.68)
        if rng.random() < 0.75:
            high = min(0.65, mu + rng.uniform(0.06, 0.12)) if steep \
                else min(0.8, mu + rng.uniform(0.06, 0.15))
            lines.append(f"    slide_friction: [{fmt(mu, 3)}, {fmt(high, 3)}]")
        else:
            lines.append(f"    slide_friction: {fmt(mu, 3)}")
        lines.append(f"    rest_position: REST_{oid}")  # chosen by `add_rest`
    return "\n".join(lines) + "\n", Record(d_ft=d_ft, si=si, near=kind.startswith("slope"),
                                          reversals=kind == "backslope")


def add_rest(rng, text, facts):
    """Replaces each REST_<id> placeholder with a rest position that every corner
    reaches, at least MIN_VERTEX_GAP from every vertex and not on a segment steeper
    than the friction of any corner (no root can rest there), the best of a few
    random levels by the number of crossings (with facts.reversals, first by the
    number of crossings after a reversal, half the levels drawn among the rest
    positions reached after one); None if there is none."""
    w = Writer(facts.si)
    case = load_case_text(text.replace("REST_1L", "0 m").replace("REST_2R", "0 m"))
    terrain = case.terrain
    vertices = terrain.xs / FOOT
    s = np.linspace(0.0, 1.0, COARSE_POINTS)
    for occupant in case.occupants:
        curves, frictions, wanted = [], [], []
        for _, drag, radius, friction in corners(case, occupant):
            v = Vehicle(case, drag)
            e = eject(v, terrain, occupant.portal_angle, radius, friction, v.t_roll * s * s)
            curves.append(e.rest_x / FOOT)
            frictions.append(friction)
            wanted.append((e.reversals[:-1] > 0) & (e.reversals[1:] > 0))
        nearest = 0.4 * facts.d_ft if facts.near else facts.d_ft + 10.0
        low = max(max(c.min() for c in curves), nearest) + 0.5
        high = min(min(c.max() for c in curves), facts.d_ft + 110.0) - 0.5
        if low >= high:
            return None
        reached = np.concatenate([c[1:][w] for c, w in zip(curves, wanted)]) \
            if facts.reversals else np.array([])
        reached = reached[(reached > low) & (reached < high)]
        best = None
        for i in range(24 if facts.reversals else 12):
            if i % 2 and len(reached):
                level = round(float(reached[rng.randrange(len(reached))]), 2)
            else:
                level = round(rng.uniform(low, high), 2)
            if len(vertices) and np.abs(vertices - level).min() < MIN_VERTEX_GAP / FOOT + 0.05:
                continue
            grade = abs(float(terrain.slope[terrain.ahead(np.array([level * FOOT]))][0]))
            if grade > min(frictions):
                continue
            crossings = [np.diff(np.sign(c - level)) != 0 for c in curves]
            counts = [int(np.count_nonzero(x)) for x in crossings]
            score = (min(counts), sum(counts))
            if facts.reversals:
                score = (min(min(counts), 2),
                         sum(int(np.count_nonzero(x & w)) for x, w in zip(crossings, wanted)))\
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
         ("multi", False, False), ("multi", True, False), ("multi-long", False, False),
         ("backslope", False, False), ("backslope", True, False),
         ("drop", False, True), ("drop", True, False), ("crest", False, False),
         ("crest", True, True)]
STEEP_KINDS = {"backslope", "drop", "crest"}  # slide friction 0.4 to 0.65
MIN_REVERSING = 3  # roots that slide up a backslope and back, in each backslope case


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
                    or (facts.reversals and rough.reversing < MIN_REVERSING):
                continue
            table, worst = solve_case(case)
            why = fragile(worst)
            if why is None and worst.roots < MIN_ROOTS_PER_CORNER * worst.corners:
                why = f"fewer than {MIN_ROOTS_PER_CORNER} roots per corner on average"
            if why is None and facts.reversals and worst.reversing < MIN_REVERSING:
                why = "too few roots after a reversal"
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
              f"slides, {worst.reversing} reversing, {worst.turning} concave turns, "
              f"{worst.trapped} trapped, {worst.sloped} sloped launches, {worst.below} below; min gap "
              f"{worst.min_gap:.4f} s, kink {worst.kink_gap:.4f} s, jump {worst.jump_gap:.4f} s, "
              f"min |dF/dt| {worst.min_slope:.3f} m/s, near miss "
              f"{min(worst.near_miss, worst.ends_miss):.3f} m "
              f"({time.perf_counter() - started:.0f} s)", flush=True)
    (DATA / EXPECTED).write_text(json.dumps(expected, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {len(KINDS)} cases and {DATA / EXPECTED}: {grand.corners} corners, "
          f"{grand.roots} roots, {grand.multi} multi-segment slides, {grand.reversing} with a "
          f"reversal, {grand.turning} with a concave turn, {grand.trapped} trapped, "
          f"{grand.sloped} sloped launches, {grand.below} launched below, {grand.beyond} beyond "
          f"the terrain")


# ==== Self-test

def self_test():
    """(a) constant terrain equals the paper (base.eject); (b) hand-computed slides with
    concave and convex turns; (c) a landing exactly on a vertex; (d) a launch below the
    ground, and launches from the CG's offset never below it; (g) reversals, traps,
    starts from rest; (h) the CG's offset height: a slope, a convex arc, a concave
    intersection and its tie; (e) random launches and offsets against brute force;
    (f) the ground's conventions."""
    problems = []

    def close(a, b, what, tol=1e-12):
        a, b = float(a), float(b)
        if not abs(a - b) <= tol * max(1.0, abs(a), abs(b)):
            problems.append(f"{what}: {a!r} != {b!r}")

    def same(a, b, what):
        if a != b:
            problems.append(f"{what}: {a!r} != {b!r}")

    def counts(r, segments, reversals, turns, what, trapped=False):
        same((int(r.slide_segments[0]), int(r.reversals[0]), int(r.concave_turns[0]),
              bool(r.trapped[0])), (segments, reversals, turns, trapped),
             f"{what} (segments, reversals, concave turns, trapped)")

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
        same(terrain.flat, True, "(a) a constant terrain is flat")
        lift = terrain.flat_z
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
                    # eq. 13 for upward and downward launches alike
                    close(e.max_height[i], p.max_height, f"{where} t={t} max height (eq. 13)")
                    up = p.vz > 0.0
                    close(e.apex_height[i], p.max_height if up else p.z0,
                          f"{where} t={t} apex height")
                    close(e.fall_height[i], p.z0, f"{where} t={t} fall height")
                    close(e.launch.x[i], p.x0, f"{where} t={t} launch x (eq. 9)")
                    close(e.launch.z[i] - lift, p.z0, f"{where} t={t} launch z (eq. 10)")
                    close(e.launch.vz[i], p.vz, f"{where} t={t} launch v_z (eq. 12)")
                    same((int(e.reversals[i]), int(e.concave_turns[i]), bool(e.trapped[i])),
                         (0, 0, False), f"{where} t={t} no reversal, turn or trap")
                    if not len(terrain.xs):  # (points make segments, even collinear)
                        same(int(e.slide_segments[i]), 1, f"{where} t={t} slide segments")

    g = 8.0  # exact arithmetic in the hand examples below
    # (b1) A concave turn.  Terrain (0, 0), (10, 0), (20, 5): flat, then uphill at
    #      grade 1/2.  Launch at (0, 4) with v = (9, 0), g = 8, mu = 1/2: tau = 1,
    #      landing at x = 9, v = (9, -8) on the flat: u = 9 - 4 = 5, E = 12.5.  Flat 1 m
    #      left: a = 4, a L = 4 < 12.5, E = 8.5 at x = 10.  The turn: delta = atan(1/2),
    #      cos = 2/sqrt5, sin = 1/sqrt5: v' = v (2 - 1/2)/sqrt5, E = 8.5 * 2.25/5 = 3.825.
    #      Uphill: a = 16/sqrt5, a L = 80 > 3.825: it stops 3.825/8 = 0.478125
    #      horizontally on, where |s| = 1/2 <= mu holds it: rest 10.478125, two segments,
    #      one concave turn.  Max height v_z,land^2/2g = 4, apex 4, fall 4.
    r = trajectory(Terrain([(0.0, 0.0), (10.0, 0.0), (20.0, 5.0)]), g, 0.5, 0.0, 4.0, 9.0, 0.0)
    close(r.tau[0], 1.0, "(b1) time in air")
    close(r.land_x[0], 9.0, "(b1) landing x")
    close(r.u[0], 5.0, "(b1) slide speed")
    close(r.rest_x[0], 10.478125, "(b1) rest x")
    counts(r, 2, 0, 1, "(b1)")
    close(r.fall_height[0], 4.0, "(b1) fall height")
    close(r.max_height[0], 4.0, "(b1) max height")
    close(r.apex_height[0], 4.0, "(b1) apex height")
    # (b2) Terrain (0, 0), (10, 0), (12, -2), (20, -2): the same landing, a convex turn
    #      at x = 10 (nothing lost), a 45 deg drop steeper than the friction angle:
    #      a = 8 (0.5 - 1)/sqrt2 = -2 sqrt2, L = 2 sqrt2, E = 8.5 + 8 = 16.5 at x = 12;
    #      the concave turn of 45 deg there: v' = v (1 - 1/2)/sqrt2, E = 16.5/8 = 2.0625;
    #      flat: a = 4: 2.0625/4 = 0.515625 on: rest 12.515625, three segments, one
    #      concave turn, within the terrain.
    ditch = [(0.0, 0.0), (10.0, 0.0), (12.0, -2.0), (20.0, -2.0)]
    r = trajectory(Terrain(ditch), g, 0.5, 0.0, 4.0, 9.0, 0.0)
    close(r.rest_x[0], 12.515625, "(b2) rest x")
    counts(r, 3, 0, 1, "(b2)")
    same(bool(r.beyond[0]), False, "(b2) rest beyond terrain")
    # (b3) The mirror image of (b2), travelling towards -x: rest at -12.515625.
    r = trajectory(Terrain([(-x, z) for x, z in reversed(ditch)]), g, 0.5, 0.0, 4.0, -9.0, 0.0)
    close(r.rest_x[0], -12.515625, "(b3) rest x (mirrored)")
    counts(r, 3, 0, 1, "(b3)")
    close(r.throw[0], -9.0, "(b3) throw (signed)")

    # (c) Terrain (10, 0), (20, -5): flat to x = 10, then downhill at grade -1/2.
    #     Launch at (0, 4), v = (10, 0), g = 8: tau = 1 exactly, landing exactly on the
    #     vertex x = 10 with v = (10, -8); travelling +x, the slope is the segment ahead:
    #     cos a = 2/sqrt5, sin a = -1/sqrt5, v_t = 28/sqrt5, v_n = -6/sqrt5.  mu = 3/4:
    #     u = 23.5/sqrt5, E = 55.225.  Downhill: a = 8 (1.5 - 1)/sqrt5 = 4/sqrt5,
    #     L = 5 sqrt5, a L = 20: E = 35.225 at x = 20; onto the flat extension a concave
    #     turn of atan(1/2): v' = v (2 - 3/4)/sqrt5, E = 35.225 * 1.5625/5 = 11.0078125;
    #     a = 6: 11.0078125/6 on: rest 21.834635416..., two segments, beyond the
    #     terrain.  (Taking the flat segment behind would give u = 4 and rest 11.333...)
    r = trajectory(Terrain([(10.0, 0.0), (20.0, -5.0)]), g, 0.75, 0.0, 4.0, 10.0, 0.0)
    same(float(r.land_x[0]), 10.0, "(c) landing exactly on the vertex")
    close(r.v_t[0], 28.0 / math.sqrt(5.0), "(c) tangential landing speed")
    close(r.v_n[0], -6.0 / math.sqrt(5.0), "(c) normal landing speed")
    close(r.u[0], 23.5 / math.sqrt(5.0), "(c) slide speed")
    close(r.rest_x[0], 20.0 + 11.0078125 / 6.0, "(c) rest x")
    counts(r, 2, 0, 1, "(c)")
    same(bool(r.beyond[0]), True, "(c) rest beyond terrain")
    close(r.fall_height[0], 4.0, "(c) fall height")
    # (c2) The mirror image of (c), travelling -x: terrain (-20, -5), (-10, 0), launch at
    #     (0, 4) with v = (-10, 0).  It lands exactly on the vertex x = -10, and going -x
    #     the slope is the segment behind (downhill towards -x): rest -21.834635416...
    r = trajectory(Terrain([(-20.0, -5.0), (-10.0, 0.0)]), g, 0.75, 0.0, 4.0, -10.0, 0.0)
    same(float(r.land_x[0]), -10.0, "(c2) landing exactly on the vertex, going -x")
    close(r.rest_x[0], -20.0 - 11.0078125 / 6.0, "(c2) rest x")

    # (d) Terrain (0, 0), (10, 5): uphill at grade 1/2.  Launch at (4, 1), below the
    #     ground (2 there), v = (6, 2), g = 8, mu = 1/2: lands at once at x = 4 with the
    #     launch velocity; v_t = 14/sqrt5, v_n = -2/sqrt5, u = 13/sqrt5, E = 16.9; uphill
    #     a = 16/sqrt5, 6 m left: L = 3 sqrt5, a L = 48 > 16.9: 16.9/8 = 2.1125 on:
    #     rest 6.1125; throw, apex height and fall height 0, max height 2^2/16 = 0.25.
    hill = Terrain([(0.0, 0.0), (10.0, 5.0)])
    r = trajectory(hill, g, 0.5, 4.0, 1.0, 6.0, 2.0)
    same(bool(r.below[0]), True, "(d) launched below")
    same(float(r.tau[0]), 0.0, "(d) time in air")
    same(float(r.land_x[0]), 4.0, "(d) landing x")
    same((float(r.throw[0]), float(r.apex_height[0]), float(r.fall_height[0])),
         (0.0, 0.0, 0.0), "(d) throw, apex height, fall height")
    close(r.max_height[0], 0.25, "(d) max height")
    close(r.rest_x[0], 6.1125, "(d) rest x")
    counts(r, 1, 0, 0, "(d)")
    r = trajectory(hill, g, 0.5, 4.0, 2.0, 6.0, 2.0)  # exactly at the ground: below too
    same(bool(r.below[0]), True, "(d) launched at the ground")
    # ... and through the vehicle: with the CG on the ground's offset, no launch point
    # is below the ground but by rounding, on a down slope and over a V and a crest
    for pts in ([(0.0, 0.0), (40.0, -20.0)], [(0.0, 0.0), (20.0, -8.0), (30.0, 5.0)],
                [(10.0, 0.0), (15.0, 3.0), (21.0, -4.0), (60.0, -4.0)]):
        terrain = Terrain(pts)
        vehicle = Vehicle(paper, 0.4)
        ts = np.linspace(0.0, vehicle.t_roll, 20001)
        for side in ("leading", "trailing"):
            e = eject(vehicle, terrain, base.PORTAL_ANGLE[side], 1.2, 0.6, ts)
            clearance = e.launch.z - terrain.height(e.launch.x)
            if clearance.min() < -1e-12:
                problems.append(f"(d) a launch {clearance.min():.3e} m below the ground")
            lift = e.launch
            release = lift.theta + base.PORTAL_ANGLE[side]
            close(float(np.max(np.abs(lift.z - 1.2 * np.sin(release) - lift.z_cg))), 0.0,
                  "(d) z_L = z_cg + r sin", 1e-12)

    # (g1) A reversal on a steep backslope.  Terrain (0, 0), (10, 0), (14, 4), (30, 4):
    #      a 45 deg wall 4 high.  The landing of (b1), E = 8.5 at x = 10; the concave turn
    #      of 45 deg: v' = v (1 - 1/2)/sqrt2, E = 8.5/8 = 1.0625.  Up the wall:
    #      a = 8 (1/2 + 1)/sqrt2 = 6 sqrt2, a L = 48: it stops 1.0625/12 horizontally on;
    #      |s| = 1 > mu, so it reverses there (E = 0) and slides back down: a = -2 sqrt2
    #      over 1.0625/12 sqrt2: E = 1.0625/3 at x = 10; the concave turn (going -x, from
    #      -45 deg to 0) leaves E = 1.0625/24; flat a = 4: 1.0625/96 back from x = 10.
    #      Rest 10 - 1.0625/96, three segments (two crossings), one reversal, two turns.
    wall = Terrain([(0.0, 0.0), (10.0, 0.0), (14.0, 4.0), (30.0, 4.0)])
    r = trajectory(wall, g, 0.5, 0.0, 4.0, 9.0, 0.0)
    close(r.rest_x[0], 10.0 - 1.0625 / 96.0, "(g1) rest x after a reversal")
    counts(r, 3, 1, 2, "(g1)")
    same(float(r.final_direction[0]), -1.0, "(g1) resting going -x")
    # (g2) A V-shaped trap.  Terrain (-10, 5), (0, 0), (10, 5): grades -1/2 and +1/2,
    #      mu = 0.4 < 1/2, g = 8.  Launch at (-2, 2) with v = (0, 0): tau = 1/2, landing
    #      at x = -2 (ground 1) with v = (0, -4); sec = sqrt5/2: v_t = 4/sqrt5,
    #      v_n = -8/sqrt5, u = 0.8/sqrt5, E = 0.064, sliding +x downhill: a = -1.6/sqrt5,
    #      L = sqrt5: E = 1.664 at x = 0.  The concave turn delta = 2 atan(1/2):
    #      cos = 0.6, sin = 0.8: v' = v (0.6 - 0.32), E = 1.664 * 0.0784 = 0.1304576.
    #      Both sides rise steeper than friction and E < 8 (0.4 + 0.5) 10 = 72 climbs
    #      neither: it rests at x = 0 (trapped), two segments, one concave turn.
    vee = Terrain([(-10.0, 5.0), (0.0, 0.0), (10.0, 5.0)])
    r = trajectory(vee, g, 0.4, -2.0, 2.0, 0.0, 0.0)
    close(r.u[0], 0.8 / math.sqrt(5.0), "(g2) slide speed")
    same(float(r.rest_x[0]), 0.0, "(g2) trapped at the bottom of the V")
    counts(r, 2, 0, 1, "(g2)", trapped=True)
    # ... and with friction 0.6 the V's sides hold: E = 0.064 -> u^2/2 with
    #     u = 4/sqrt5 - 0.6 * 8/sqrt5 < 0: no slide, at rest on a side that holds it
    r = trajectory(vee, g, 0.6, -2.0, 2.0, 0.0, 0.0)
    same((float(r.u[0]), float(r.rest_x[0])), (0.0, -2.0), "(g2) at rest on a side")
    # (g3) A start from rest on a steep piece.  Terrain (0, 0), (10, 10): grade 1,
    #      mu = 1/2, g = 8.  Launch at (3, 6) with v = (4, 0): tau = 1/2, landing at
    #      x = 5 (ground 5) with v = (4, -4), normal to the slope: v_t = 0, u = 0.  At
    #      rest inside a segment steeper than friction it slides down from rest:
    #      a = -2 sqrt2 over 5 sqrt2: E = 20 at x = 0; the concave turn of 45 deg:
    #      E = 20/8 = 2.5; flat a = 4: 0.625 on: rest -0.625, beyond the terrain, two
    #      segments, one concave turn.
    r = trajectory(Terrain([(0.0, 0.0), (10.0, 10.0)]), g, 0.5, 3.0, 6.0, 4.0, 0.0)
    close(r.land_x[0], 5.0, "(g3) landing x")
    same(float(r.u[0]), 0.0, "(g3) no slide speed")
    close(r.rest_x[0], -0.625, "(g3) rest x after a start from rest")
    counts(r, 2, 0, 1, "(g3)")
    same(bool(r.beyond[0]), True, "(g3) rest beyond terrain")
    # (g4) A start from rest at a vertex.  Terrain (0, 0), (10, 0), (14, -4), (30, -4):
    #      launch at (6, 4) with v = (4, 0): tau = 1, landing exactly on x = 10 with
    #      v = (4, -8); going +x the segment ahead (45 deg down): v_t = 12/sqrt2,
    #      v_n = -4/sqrt2, mu = 3: u = 0.  The segment ahead descends steeper than
    #      friction?  -1 < -3 no; behind (flat) neither: it rests at x = 10.
    #      With mu = 1/2 on the same landing u = 10/sqrt2 > 0 (a slide, no start
    #      from rest): E = 25 going down, a = -2 sqrt2 over 4 sqrt2: E = 41 at x = 14,
    #      the concave turn: E = 41/8; flat a = 4: rest 14 + 41/32.
    step = Terrain([(0.0, 0.0), (10.0, 0.0), (14.0, -4.0), (30.0, -4.0)])
    r = trajectory(step, g, 3.0, 6.0, 4.0, 4.0, 0.0)
    same((float(r.land_x[0]), float(r.u[0]), float(r.rest_x[0])), (10.0, 0.0, 10.0),
         "(g4) at rest on the vertex")
    r = trajectory(step, g, 0.5, 6.0, 4.0, 4.0, 0.0)
    close(r.rest_x[0], 14.0 + 41.0 / 32.0, "(g4) rest x over the edge")
    counts(r, 2, 0, 1, "(g4)")
    # (g5) Terrain (0, 0), (10, 4), (14, 0), (30, 0), mu = 0.9, an occupant starting at
    #      rest at the crest x = 10 (slide's own entry, d = +1): the segment ahead (grade
    #      -1) descends steeper than friction: a = 8 (0.9 - 1)/sqrt2 over 4 sqrt2:
    #      E = 3.2 at x = 14; the concave turn of 45 deg: v' = v (1 - 0.9)/sqrt2,
    #      E = 3.2 * 0.01/2 = 0.016; flat a = 7.2: rest 14 + 0.016/7.2.
    crest = Terrain([(0.0, 0.0), (10.0, 4.0), (14.0, 0.0), (30.0, 0.0)])
    out = slide(crest, g, 0.9, np.array([10.0]), np.array([1.0]), np.array([0.0]),
                np.array([2]), np.array([True]), np.array([1]))
    close(out.rest_x[0], 14.0 + 0.016 / 7.2, "(g5) rest x from rest at a crest", 1e-10)
    same((int(out.touched[0]), int(out.turns[0])), (2, 1), "(g5) segments, turns")
    #      ... and going -x from the same vertex (d = -1): the segment in -x (grade 0.4
    #      up towards +x) rises 0.4 away going -x? -(-1)(0.4) = 0.4: no; the segment in
    #      +x (-d s = -1 < -0.9) descends: it turns round and goes the same way.
    out = slide(crest, g, 0.9, np.array([10.0]), np.array([-1.0]), np.array([0.0]),
                np.array([1]), np.array([True]), np.array([1]))
    close(out.rest_x[0], 14.0 + 0.016 / 7.2, "(g5) rest x turning round", 1e-10)

    # (h1) The CG on a slope: terrain (0, 0), (100, 75), grade 3/4, sec 5/4, r = 1: at
    #      x = 50 (foot of the normal at 50.6, on the segment) z_cg = 37.5 + 1.25 with
    #      slope 3/4.  Launch with x_cg = 50, v_cg = 4, theta + phi = 90 deg, omega = 2:
    #      x_L = 50, z_L = 39.75, v_x = 4 + 2 = 6, v_z = 0 + 4 * 3/4 = 3.
    ramp = Terrain([(0.0, 0.0), (100.0, 75.0)])
    z, sl, _ = ramp.cg(np.array([50.0]), 1.0)
    close(z[0], 38.75, "(h1) z_cg on a slope")
    same(float(sl[0]), 0.75, "(h1) z_cg' on a slope")
    stub = Record(state=lambda t: (np.array([50.0]), np.array([4.0]), np.array([0.0]),
                                   np.array([2.0])))
    lift = launch(stub, ramp, math.pi / 2.0, 1.0, np.array([0.0]))
    close(lift.x[0], 50.0, "(h1) launch x")
    close(lift.z[0], 39.75, "(h1) launch z")
    close(lift.vx[0], 6.0, "(h1) launch v_x")
    close(lift.vz[0], 3.0, "(h1) launch v_z")
    # (h2) Over a convex vertex: terrain (0, 0), (10, 0), (20, -10), r = 1.  At x = 10.5
    #      the flat's offset ends at x = 10, the 45 deg fall's starts at 10 + 1/sqrt2:
    #      only the arc about (10, 0) is valid: z_cg = sqrt(1 - 1/4) = sqrt3/2, slope
    #      -0.5/(sqrt3/2) = -1/sqrt3.  At x = 11 the fall's line: -1 + sqrt2 (the arc:
    #      0, lower), slope -1; at x = 9.5 the flat: 1, slope 0.
    edge = Terrain([(0.0, 0.0), (10.0, 0.0), (20.0, -10.0)])
    z, sl, feature = edge.cg(np.array([10.5, 11.0, 9.5]), 1.0)
    close(z[0], math.sqrt(3.0) / 2.0, "(h2) z_cg on the arc")
    close(sl[0], -1.0 / math.sqrt(3.0), "(h2) z_cg' on the arc")
    same(int(feature[0]), edge.count + 1, "(h2) the arc about the second point wins")
    close(z[1], math.sqrt(2.0) - 1.0, "(h2) z_cg past the arc")
    same((float(sl[1]), float(z[2]), float(sl[2])), (-1.0, 1.0, 0.0), "(h2) lines")
    # (h3) At a concave intersection: terrain (0, 0), (10, 0), (14, 3), (40, 3), grade
    #      3/4 (sec 5/4), r = 3.  The flat's offset z = 3 on [0, 10]; the rise's
    #      0.75 (x - 10) + 3.75 on [10 - 1.8, 14 - 1.8]: they meet at x = 9 exactly
    #      (the arc about (10, 0) is sqrt8 < 3 there).  At the tie z_cg = 3 and the larger
    #      slope wins (3/4, the rise's, which wins ahead); at 8.9 the flat (slope 0), at
    #      9.1 the rise: 3.075, slope 3/4.  The CG's v_z steps there by v_cg 3/4.
    notch = Terrain([(0.0, 0.0), (10.0, 0.0), (14.0, 3.0), (40.0, 3.0)])
    z, sl, feature = notch.cg(np.array([9.0, 8.9, 9.1]), 3.0)
    same((float(z[0]), float(sl[0]), int(feature[0])), (3.0, 0.75, 2), "(h3) the tie at x = 9")
    same((float(z[1]), float(sl[1])), (3.0, 0.0), "(h3) before the intersection")
    close(z[2], 3.075, "(h3) after the intersection")
    same(float(sl[2]), 0.75, "(h3) slope after the intersection")

    # (e) Random terrains and launch states against a brute-force solution: the first
    #     sign change of z(tau) - z_g(x(tau)) over dense samples, bisected; the apex
    #     from dense samples of the clearance; a slide walked in steps of at most
    #     0.25 m, one sample at a time (np.interp is the ground; the segment conventions
    #     at a vertex are rule 4's); and z_cg as the highest point of a disc resting on
    #     densely sampled ground.
    rng = random.Random(SEED + 1)
    worst_land = worst_rest = worst_apex = worst_cg = worst_cg_slope = 0.0
    seen = Record(reversals=0, turns=0, trapped=0, from_rest=0)
    for trial in range(300):
        x, z = rng.uniform(-20.0, 10.0), rng.uniform(-3.0, 3.0)
        pts = [(x, z)]
        for _ in range(rng.randint(0, 5)):
            x += rng.uniform(2.0, 20.0)
            z += rng.choice((rng.uniform(-0.6, 0.6), rng.uniform(-1.5, 1.5))) * (x - pts[-1][0])
            pts.append((x, z))
        terrain = Terrain(pts)
        px, pz = np.array([p[0] for p in pts]), np.array([p[1] for p in pts])

        def ground(xx):
            return np.interp(xx, px, pz)

        g, mu = base.PAPER_GRAVITY, rng.uniform(0.3, 0.8)
        x0 = rng.uniform(-25.0, 40.0)
        z0 = float(ground(x0)) + rng.uniform(-0.5, 6.0)
        vx, vz = rng.uniform(-15.0, 25.0), rng.uniform(-10.0, 10.0)
        r = trajectory(terrain, g, mu, x0, z0, vx, vz)
        if z0 <= ground(x0):
            same(bool(r.below[0]), True, f"(e) trial {trial} launched below")
            land, land_vz, apex = x0, vz, 0.0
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
            tt = np.linspace(0.0, hi, 400_001)
            if vx != 0.0:  # and the vertex crossings, where the clearance has corners
                crossings = (px - x0) / vx
                tt = np.union1d(tt, crossings[(crossings > 0.0) & (crossings < hi)])
            apex = float(np.max(z0 + vz * tt - g * tt * tt / 2.0 - ground(x0 + vx * tt)))
        worst_apex = max(worst_apex, abs(apex - float(r.apex_height[0])))
        close(r.max_height[0], land_vz * land_vz / (2.0 * g), f"(e) trial {trial} max height",
              1e-6)

        def toward(xx, d):
            return int(terrain.ahead(xx) if d > 0 else terrain.behind(xx))

        def slope_towards(xx, d):
            return float(terrain.slope[toward(xx, d)])

        s_land = slope_towards(land, 1 if vx >= 0.0 else -1)
        cos_a, sin_a = 1.0 / math.hypot(1.0, s_land), s_land / math.hypot(1.0, s_land)
        v_t, v_n = vx * cos_a + land_vz * sin_a, -vx * sin_a + land_vz * cos_a
        energy = max(0.0, abs(v_t) - mu * abs(v_n)) ** 2 / 2.0
        resting = energy == 0.0
        d, xx = (1.0 if (v_t > 0.0 if not resting else vx >= 0.0) else -1.0), land
        flips = bends = 0
        for _ in range(200_000):
            vertex_here = bool(np.any(px == xx))
            if resting:
                if vertex_here:
                    if d * slope_towards(xx, d) < -mu:
                        resting = False
                    elif d * slope_towards(xx, -d) > mu:
                        d, resting = -d, False
                    else:
                        break
                else:
                    s_here = slope_towards(xx, 1)
                    if abs(s_here) <= mu:
                        break
                    d, resting = -math.copysign(1.0, s_here), False
                energy = 0.0
                continue
            sl = slope_towards(xx, d)
            sec = math.hypot(1.0, sl)
            a = g * (mu + d * sl) / sec
            ahead = [v for v in pts if (v[0] - xx) * d > 0.0]
            room = min(abs(v[0] - xx) for v in ahead) if ahead else math.inf
            step = min(0.25, room)
            if a > 0.0 and energy <= a * step * sec:
                xx += d * energy / a / sec
                if abs(sl) <= mu:
                    break
                d, energy, flips = -d, 0.0, flips + 1
                continue
            energy -= a * step * sec
            if step < room:
                xx += d * step
                continue
            old_k = toward(xx, d)
            xx = min(ahead, key=lambda v: abs(v[0] - xx))[0]
            new = slope_towards(xx, d)
            bend = math.atan(d * new) - math.atan(d * sl)
            if bend > 0.0:
                v = math.sqrt(2.0 * energy)
                energy = max(v * math.cos(bend) - mu * v * math.sin(bend), 0.0) ** 2 / 2.0
                bends += 1
            new_k = toward(xx, d)
            if d * new > mu and -d * sl > mu \
                    and energy < g * (mu + d * new) * float(terrain.width[new_k]) \
                    and energy < g * (mu - d * sl) * float(terrain.width[old_k]):
                seen.trapped += 1
                break
            if energy == 0.0:
                resting = True
        else:
            problems.append(f"(e) trial {trial}: the brute-force slide does not stop")
        seen.reversals += flips > 0
        seen.turns += bends > 0
        seen.from_rest += float(r.u[0]) == 0.0
        same((int(r.reversals[0]), int(r.concave_turns[0])), (flips, bends),
             f"(e) trial {trial} reversals and concave turns")
        worst_rest = max(worst_rest, abs(xx - float(r.rest_x[0])))

        # The CG's offset: the lowest centre of a disc of radius rr above the ground
        rr = rng.uniform(0.8, 1.6)
        for xc in np.linspace(px[0] - 3.0, px[-1] + 3.0, 7):
            u = np.union1d(np.linspace(xc - rr, xc + rr, 200_001),
                           px[np.abs(px - xc) <= rr])
            lowest = float(np.max(ground(u) + np.sqrt(np.maximum(rr * rr - (u - xc) ** 2, 0.0))))
            zc, sc, _ = terrain.cg(np.array([xc, xc - 1e-5, xc + 1e-5]), rr)
            worst_cg = max(worst_cg, abs(lowest - float(zc[0])))
            if abs(sc[1] - sc[2]) < 1e-3:  # no corner of z_cg within 1e-5
                worst_cg_slope = max(worst_cg_slope,
                                     abs((zc[2] - zc[1]) / 2e-5 - float(sc[0])))
    if worst_land > 1e-9 or worst_rest > 1e-8 or worst_apex > 1e-8:
        problems.append(f"(e) brute force: landing x within {worst_land:.2e} m, "
                        f"rest x within {worst_rest:.2e} m, apex within {worst_apex:.2e} m")
    if worst_cg > 1e-7 or worst_cg_slope > 1e-4:
        problems.append(f"(e) brute force: z_cg within {worst_cg:.2e} m, "
                        f"z_cg' within {worst_cg_slope:.2e}")
    if min(seen.reversals, seen.turns, seen.trapped, seen.from_rest) < 3:
        problems.append(f"(e) the random trials exercise too little: {vars(seen)}")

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
    print(f"roots with a slide over two or more segments: {grand.multi}; with a reversal: "
          f"{grand.reversing}; with a concave turn: {grand.turning}; trapped: {grand.trapped}; "
          f"landing with no slide speed (u = 0): {grand.from_rest}; launched with the CG on a "
          f"slope: {grand.sloped}; launched below the ground: {grand.below}; at rest beyond the "
          f"terrain: {grand.beyond}; sign changes across jumps (not roots): "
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

#!/usr/bin/env python3
"""Independent oracle for the posterior masses of ejection scenarios.

For one occupant of one case and one parameter point p = (drag factor f_d,
launch radius r, slide friction mu) it computes, over the ejection time
t in [0, T], T = t_roll(p) (eq. 2):

* F(t), the rest-position residual of `evidence_cases.rest_miss`: predicted
  minus documented rest position along the vehicle's heading at ejection
  (x_rest(t) - R on a straight path);
* sigma, the occupant's `rest_sd`, else the case's `uncertainty.rest_sd`,
  else 1 ft (`units: us`) or 0.3 m (`units: si`);
* the prior pi(t): 1/T for `uncertainty.prior: time` (the default), or
  omega(t)/theta_roll (eq. 5) for `prior: roll`;
* keep(t) = 1 unless an evidence rule of `evidence_cases.reasons` excludes
  an ejection at t (the run-over flag does not exclude);
* the density g(t) = pi(t) exp(-F^2 / 2 sigma^2) / (sigma sqrt(2 pi)) keep(t),
  in 1/(m s), not renormalised;
* the scenarios: [0, T] cut at the local extrema of F into monotone runs.  A
  rising run (`+`) belongs to the local maximum at its right end (T if it
  ends at T), a falling run (`-`) to the local maximum at its left end (0 if
  it starts at 0).  With a = theta(t_peak) + phi,
  rev = floor((a - 225 deg)/360 deg) - floor((phi - 225 deg)/360 deg) + 1 and
  the name is `R{rev}{sign}`; a name met again later in time gets `#2`, `#3`;
* the mass m(S) = integral of g over the t of scenario S (1/m), the total
  M = sum of m(S), and the kept roots: the scenarios holding a sign change
  t* of F with keep(t*) = 1 (judged by `evidence_cases.reasons` itself).

It writes tests/it/data/posterior_oracle.json: ten randomized case files
(fixed seed; the YAML text is stored in the JSON and is the truth, the
numbers are computed from the text as parsed back) and, for each occupant,
six parameter points (the middle of the box and five uniform draws).  Per
point: drag_factor, launch_radius_m, slide_friction, roll_time_s,
total_mass_per_m, masses_per_m (scenarios with mass > 0, in time order),
kept_roots (time order) and, beyond that, roots: every sign change of F with
its time t_s, scenario and kept flag.  The top level also holds cut_sigma
and grid.

How it computes (nothing is shared with the Rust code; the units, the
paper's eqs. 1 to 21, the curving path and the rules come from
`evidence_cases.py`, which is imported, and the model is rewritten with
NumPy and checked against it):

1. The model is evaluated on GRID points uniform in s = sqrt(t/T) (in s the
   roll angle and speeds are polynomials), with forward-mode dual numbers,
   so dF/ds is exact.
2. Break points, each bisected to full double precision: the local extrema
   of F (sign changes of dF/ds), the kinks of F (release angle through
   270 deg mod 360, where h_max = 0; the eq. 19 loss reaching |v_x|), and
   the switches of keep(t) (a vectorized copy of the rules, whose verdicts
   are compared with `evidence_cases.reasons` 1e-9 on either side of every
   switch and at every root).
3. On each piece between break points F is smooth and monotone and keep is
   constant.  The piece is clipped to |F| <= 9 sigma (the part left out
   weighs below exp(-40.5)/(sigma sqrt(2 pi)) = 1e-18/sigma in all) and
   integrated in s (dt = 2 T s ds) with composite 16-point Gauss-Legendre,
   doubling the panels (from 16) until two results agree to 1e-13 relative
   (or 1e-15/sigma absolute).
4. Roots: one bisection per monotone run whose ends differ in sign.

How we know it is accurate to better than 1e-6 relative on M (`--selftest`,
about 1 min): every piece is smooth, so the Gauss-Legendre error is far
below the 1e-13 doubling criterion; the break points are exact to rounding;
and the self-tests bound the rest, chiefly what the grid could miss:

* the NumPy model equals `evidence_cases.eject` / `rest_miss` (3e-13 m),
  dF/ds equals a central difference, and the vectorized keep equals
  `evidence_cases.reasons` at 1,020 sampled times;
* both priors integrate to 1 (1e-16);
* delta limit: with sigma = 0.01 ft and no evidence, M equals the sum over
  roots of pi(t*)/|F'(t*)| to 3e-5 relative (28 points).  That difference is
  the O(sigma^2) Laplace term: extrapolating from 0.01 ft and 0.005 ft leaves
  1e-9.  The generated points with their evidence and sigma = 0.01 ft agree
  with the sum over their kept roots to 3e-5 (77 points with roots far from
  keep switches and extrema);
* doubling the grid (20,001 -> 40,001 samples) changes M by < 1e-7 relative
  for every generated point, and no scenario name or kept root.  In fact M
  is the same bit for bit: the grid only locates the break points, which are
  then bisected to full precision;
* a brute-force midpoint sum over 2,000,000 cells in s, with the cells at
  each step of keep(t) summed again over 2,000 sub-cells, agrees with M to
  1e-11 relative without evidence and 1e-7 with it (40 points);
* the masses sum to M (2e-16).

--check recomputes every point from the YAML text and parameters stored in
the JSON (about 10 s) and compares every number to 1e-9 relative, every
name and flag exactly.  Generation takes about 35 s: draws whose numbers sit
near a discontinuity are redrawn (|F| >= 1 mm at every extremum and end,
peaks >= 2 deg from a 225 deg revolution boundary, roots >= 0.1 ms from a
keep switch, extrema >= 2e-3 and keep switches >= 5e-4 apart in s, every
scenario's closest approach >= 0.5 sigma from the 9 sigma cut).  The margins
reached are printed.

Python 3.11+, NumPy and PyYAML.  From the repository root:

    python3 tests/oracle/posterior_cases.py             # write tests/it/data/posterior_oracle.json
    python3 tests/oracle/posterior_cases.py --check     # recompute from the file's YAML; exit 1 on a difference
    python3 tests/oracle/posterior_cases.py --selftest  # the self-checks above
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

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import evidence_cases as ev  # noqa: E402

ROOT = HERE.parents[1]
OUTPUT = ROOT / "tests" / "it" / "data" / "posterior_oracle.json"
SEED = 20260517
GRID = 20_001          # samples uniform in s = sqrt(t/T) over [0, 1]
CUT = 9.0              # |F| > CUT sigma is left out
GL_X, GL_W = np.polynomial.legendre.leggauss(16)
QUAD_REL, QUAD_ABS_SIGMA = 1e-13, 1e-15
CHECK_REL = 1e-9
TAU, DEG = 2.0 * math.pi, math.pi / 180.0
DEFAULT_SD = {"us": ev.FOOT, "si": 0.3}


# ==== Dual numbers: values and exact derivatives d/ds, vectorized

class Dual:
    __slots__ = ("v", "d")

    def __init__(self, v, d):
        self.v, self.d = v, d

    def __add__(self, o):
        if isinstance(o, Dual):
            return Dual(self.v + o.v, self.d + o.d)
        return Dual(self.v + o, self.d)

    __radd__ = __add__

    def __sub__(self, o):
        if isinstance(o, Dual):
            return Dual(self.v - o.v, self.d - o.d)
        return Dual(self.v - o, self.d)

    def __rsub__(self, o):
        return Dual(o - self.v, -self.d)

    def __mul__(self, o):
        if isinstance(o, Dual):
            return Dual(self.v * o.v, self.d * o.v + self.v * o.d)
        return Dual(self.v * o, self.d * o)

    __rmul__ = __mul__

    def __truediv__(self, o):
        if isinstance(o, Dual):
            return Dual(self.v / o.v, (self.d * o.v - self.v * o.d) / (o.v * o.v))
        return Dual(self.v / o, self.d / o)

    def __neg__(self):
        return Dual(-self.v, -self.d)


def d_sin(x):
    return Dual(np.sin(x.v), np.cos(x.v) * x.d)


def d_cos(x):
    return Dual(np.cos(x.v), -np.sin(x.v) * x.d)


def d_sqrt(x):
    root = np.sqrt(x.v)
    with np.errstate(divide="ignore", invalid="ignore"):
        d = np.where(root > 0.0, x.d / (2.0 * root), 0.0)
    return Dual(root, d)


def d_abs(x):
    return Dual(np.abs(x.v), np.where(x.v < 0.0, -x.d, x.d))


def d_min(a, b):  # Python's min(a, b): a when equal
    first = a.v <= b.v
    return Dual(np.where(first, a.v, b.v), np.where(first, a.d, b.d))


def d_copysign(x, ref):  # math.copysign(x, ref.v) for x >= 0
    sign = np.copysign(1.0, ref.v)
    return Dual(x.v * sign, x.d * sign)


# ==== Case files: evidence_cases.load_case plus the uncertainty block

class _Text:
    def __init__(self, text):
        self.text = text

    def read_text(self, encoding="utf-8"):
        return self.text


def parse_case(text):
    """The case (evidence_cases.load_case) with sigma and the prior per occupant."""
    case = ev.load_case(_Text(text))
    raw = yaml.safe_load(text)
    units = str(raw.get("units", "us")).strip()
    unc = raw.get("uncertainty") or {}
    prior = str(unc.get("prior", "time")).strip()
    if prior not in ("time", "roll"):
        raise ValueError(f"uncertainty.prior: `{prior}`")
    case_sd = (ev.length(unc["rest_sd"], "uncertainty.rest_sd")
               if unc.get("rest_sd") is not None else None)
    for occ, o in zip(case.occupants, raw["occupants"]):
        if o.get("rest_sd") is not None:
            occ.sigma = ev.length(o["rest_sd"], "rest_sd")
        elif case_sd is not None:
            occ.sigma = case_sd
        else:
            occ.sigma = DEFAULT_SD[units]
        occ.prior = prior
    case.units = units
    case.curvature = case.heading_change / case.roll_distance
    return case


# ==== One occupant at one parameter point

class Point:
    def __init__(self, case, occ, drag, radius, friction):
        self.case, self.occ = case, occ
        self.drag, self.radius, self.friction = drag, radius, friction
        self.veh = ev.Vehicle(case, drag)
        self.T = self.veh.t_roll
        self.phi = occ.portal_angle
        self.sigma = occ.sigma
        self.g = case.gravity
        self.kappa = case.curvature

    # -- the model, eqs. 1 to 21, in s = sqrt(t/T)
    def state(self, s):
        s = np.asarray(s, dtype=float)
        S = Dual(s, np.ones_like(s))
        T, wmax, g, r = self.T, self.veh.peak_rate, self.g, self.radius
        dec, v0, mu = self.veh.deceleration, self.veh.v_init, self.friction
        t = T * (S * S)
        s2 = S * S
        theta = (4.0 * wmax * T) * (s2 * S * (2.0 / 3.0) - s2 * s2 * 0.5)   # eq. 6
        omega = (4.0 * wmax) * (S - s2)                                    # eq. 5
        cg_x = v0 * t - (0.5 * dec) * (t * t)                              # eq. 4
        cg_v = v0 - dec * t                                                # eq. 3
        rel = theta + self.phi
        sin_a, cos_a = d_sin(rel), d_cos(rel)
        x0 = cg_x - r * cos_a                                              # eq. 9
        z0 = r * (1.0 + sin_a)                                             # eq. 10
        vx = cg_v + omega * sin_a * r                                      # eq. 11
        vz = omega * cos_a * r                                             # eq. 12
        h = z0 + vz * vz / (2.0 * g)                                       # eq. 13
        land_vz = d_sqrt(h * (2.0 * g))                                    # eq. 14
        t_air = vz / g + d_sqrt(h * (2.0 / g))                             # eq. 16
        throw = vx * t_air                                                 # eq. 17
        land_x = x0 + throw                                                # eq. 18
        speed = d_abs(vx)
        left = speed - d_min(land_vz * mu, speed)                          # eq. 19
        slide = d_copysign(left * left / (2.0 * mu * g), vx)               # eq. 20
        rest_x = land_x + slide                                            # eq. 21
        occ = self.occ
        if not occ.plan:
            F = rest_x - occ.rest[0]
            px, py, ux, uy = cg_x.v, 0.0 * s, 1.0 + 0.0 * s, 0.0 * s
        elif self.kappa == 0.0:
            F = (rest_x - cg_x) - (occ.rest[0] - cg_x)
            px, py, ux, uy = cg_x.v, 0.0 * s, 1.0 + 0.0 * s, 0.0 * s
        else:
            k = self.kappa
            head = cg_x * k
            sh, ch = d_sin(head), d_cos(head)
            Px, Py = sh / k, (1.0 - ch) / k
            F = (rest_x - cg_x) - ((occ.rest[0] - Px) * ch + (occ.rest[1] - Py) * sh)
            px, py, ux, uy = Px.v, Py.v, ch.v, sh.v
        omega_v = omega.v
        return Record(s=s, t=t.v, theta=theta.v, omega=omega_v, rel=rel.v, cg_x=cg_x.v,
                      x0=x0.v, z0=z0.v, vx=vx.v, vz=vz.v, h=h.v, land_vz=land_vz.v,
                      t_air=t_air.v, throw=throw.v, land_x=land_x.v, slide=slide.v,
                      rest_x=rest_x.v, F=F.v, dF=F.d, kink=speed.v - mu * land_vz.v,
                      px=px, py=py, ux=ux, uy=uy)

    def weight(self, st):
        """pi(t) dt/ds: the prior per unit s."""
        if self.occ.prior == "time":
            density = np.full_like(st.s, 1.0 / self.T)
        else:
            density = st.omega / self.case.total_roll
        return density * (2.0 * self.T * st.s)

    # -- the evidence rules, vectorized (evidence_cases.reasons without RunOver)
    def excluded(self, st):
        case, occ, g = self.case, self.occ, self.g
        out = np.zeros(st.s.shape, dtype=bool)
        roll = st.theta / TAU
        if case.min_roll > 0.0:
            out |= roll < case.min_roll
        kind, opened = case.glazing.get(occ.portal, ("open", None))
        if kind == "roll":
            out |= roll < opened
        elif kind == "time":
            out |= st.t < opened
        for o in case.obstacles:
            zero = st.vx == 0.0
            with np.errstate(divide="ignore", invalid="ignore"):
                a = (o.start - st.x0) / st.vx
                b = (o.end - st.x0) / st.vx
            first = np.where(zero, 0.0, np.maximum(np.minimum(a, b), 0.0))
            last = np.where(zero, st.t_air, np.minimum(np.maximum(a, b), st.t_air))
            present = np.where(zero, (o.start <= st.x0) & (st.x0 <= o.end), first <= last)
            z_first = st.z0 + st.vz * first - 0.5 * g * first * first
            z_last = st.z0 + st.vz * last - 0.5 * g * last * last
            lowest = np.maximum(0.0, np.minimum(z_first, z_last))  # the path is concave
            out |= present & (lowest <= o.height)
            lo, hi = np.minimum(st.land_x, st.rest_x), np.maximum(st.land_x, st.rest_x)
            out |= (st.slide != 0.0) & (lo <= o.end) & (o.start <= hi)
        if case.forward_release_only:
            m = np.mod(st.rel, TAU)
            out |= ~((0.0 < m) & (m < math.pi))
        if occ.launch:
            up = np.mod(st.rel + math.pi / 2.0, TAU) < math.pi
            out |= ~((up & (occ.launch == "up")) | (~up & (occ.launch == "down")))
        for c in occ.constraints:
            value = {"max_height": st.h, "landing_speed": np.hypot(st.vx, st.land_vz),
                     "slide": np.abs(st.slide), "throw": st.throw, "roll": roll,
                     "time_in_air": st.t_air}[c.quantity]
            if c.high is not None:
                out |= value > c.high
            if c.low is not None:
                out |= value < c.low
        if occ.plan:
            flip = st.rest_x < st.cg_x
            ux, uy = np.where(flip, -st.ux, st.ux), np.where(flip, -st.uy, st.uy)
            dx, dy = occ.rest[0] - st.px, occ.rest[1] - st.py
            err = np.abs(np.arctan2(ux * dy - uy * dx, ux * dx + uy * dy))
            err = np.where((dx == 0.0) & (dy == 0.0), 0.0, err)
            out |= err > case.direction_tolerance
        return out

    def keep_at(self, s):
        return ~self.excluded(self.state(s))

    # -- the scalar rules of evidence_cases, for confirmation
    def scalar(self, s):
        t = self.T * s * s
        e = ev.eject(self.veh, self.phi, self.radius, self.friction, t)
        return e, ev.rest_miss(e, self.occ, self.kappa)

    def scalar_kept(self, s):
        e, _ = self.scalar(s)
        direction = ev.direction_error(e, self.occ, self.kappa)
        tokens = ev.reasons(self.case, self.occ, self.radius, e, direction)
        return all(token == "RunOver" for token in tokens)


# ==== Numerics

def bisect(lo, hi, same_as_lo):
    """Vectorized bisection: same_as_lo(x) is True where x is on lo's side.
    Returns the final brackets (lo, hi), adjacent doubles."""
    lo, hi = np.array(lo, dtype=float), np.array(hi, dtype=float)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        active = (mid != lo) & (mid != hi)  # lo may lie above hi
        if not active.any():
            break
        side = same_as_lo(mid)
        lo = np.where(active & side, mid, lo)
        hi = np.where(active & ~side, mid, hi)
    return lo, hi


def gauss_legendre(fun, a, b, panels):
    edges = np.linspace(a, b, panels + 1)
    half = 0.5 * (edges[1:] - edges[:-1])
    nodes = (0.5 * (edges[1:] + edges[:-1]))[:, None] + half[:, None] * GL_X[None, :]
    values = fun(nodes.ravel()).reshape(nodes.shape)
    return float(np.sum(values * GL_W[None, :] * half[:, None]))


def integrate(fun, a, b, tol_abs):
    """Composite 16-point Gauss-Legendre, panels doubled from 16 until two agree."""
    panels = 16
    previous = gauss_legendre(fun, a, b, panels)
    while True:
        panels *= 2
        current = gauss_legendre(fun, a, b, panels)
        if abs(current - previous) <= max(tol_abs, QUAD_REL * abs(current)):
            return current, panels
        if panels >= 1 << 15:
            raise RuntimeError(f"quadrature did not converge on [{a}, {b}]")
        previous = current


def rev_of(point, rel):
    boundary = 225.0 * DEG
    return (math.floor((rel - boundary) / TAU)
            - math.floor((point.phi - boundary) / TAU) + 1)


def solve(point, grid=GRID, diagnose=False):
    """Masses, kept roots and (with diagnose) the margins of one point."""
    s = np.linspace(0.0, 1.0, grid)
    st = point.state(s)
    F, dF = st.F, st.dF
    sigma = point.sigma
    cut = CUT * sigma

    # 1. local extrema: sign changes of dF/ds (exact zeros at grid points count)
    sign = np.sign(dF)
    idx = np.nonzero(sign[:-1] * sign[1:] < 0.0)[0]
    zeros = list(s[np.nonzero((sign[1:-1] == 0.0) & (sign[:-2] * sign[2:] < 0.0))[0] + 1])
    if len(idx):
        lo_sign = sign[idx]
        lo, hi = bisect(s[idx], s[idx + 1],
                        lambda x: np.sign(point.state(x).dF) == lo_sign)
        extrema = list(0.5 * (lo + hi))
    else:
        extrema = []
    extrema = sorted(extrema + zeros)

    # 2. kinks: release angle through 270 deg (mod 360); eq. 19 loss reaching |v_x|
    kinks = []
    k0 = math.ceil((st.rel[0] - 1.5 * math.pi) / TAU)
    k1 = math.floor((st.rel[-1] - 1.5 * math.pi) / TAU)
    targets = np.array([1.5 * math.pi + TAU * k for k in range(k0, k1 + 1)])
    if len(targets):
        j = np.clip(np.searchsorted(st.rel, targets), 1, grid - 1)
        lo, hi = bisect(s[j - 1], s[j], lambda x: point.state(x).rel < targets)
        kinks += list(hi)
    q = np.sign(st.kink)
    idx = np.nonzero(q[:-1] * q[1:] < 0.0)[0]
    if len(idx):
        lo_sign = q[idx]
        lo, hi = bisect(s[idx], s[idx + 1], lambda x: np.sign(point.state(x).kink) == lo_sign)
        kinks += list(hi)

    # 3. keep switches
    keep = ~point.excluded(st)
    idx = np.nonzero(keep[:-1] != keep[1:])[0]
    switches = []
    if len(idx):
        lo_keep = keep[idx]
        lo, hi = bisect(s[idx], s[idx + 1], lambda x: point.keep_at(x) == lo_keep)
        switches = list(hi)
        for a, b, k_lo in zip(lo, hi, lo_keep):  # confirm with evidence_cases itself
            left, right = max(a - 1e-9, 0.0), min(b + 1e-9, 1.0)
            if point.scalar_kept(left) != bool(k_lo) or point.scalar_kept(right) == bool(k_lo):
                raise RuntimeError(f"keep switch at s = {b}: vectorized rules disagree "
                                   "with evidence_cases.reasons")

    # 4. runs, their names and roots
    bounds = [0.0] + extrema + [1.0]
    at_bounds = point.state(np.array(bounds))
    runs, seen = [], {}
    for j in range(len(bounds) - 1):
        rising = at_bounds.F[j + 1] > at_bounds.F[j]
        peak = j + 1 if rising else j
        rev = rev_of(point, at_bounds.rel[peak])
        name = f"R{rev}{'+' if rising else '-'}"
        seen[name] = seen.get(name, 0) + 1
        if seen[name] > 1:
            name = f"{name}#{seen[name]}"
        runs.append(Record(name=name, a=bounds[j], b=bounds[j + 1], rising=rising,
                           peak_s=bounds[peak], peak_rel=at_bounds.rel[peak]))
    roots = []
    crossing = [j for j in range(len(runs)) if at_bounds.F[j] * at_bounds.F[j + 1] < 0.0]
    exact = [j for j in range(len(bounds)) if at_bounds.F[j] == 0.0]
    if exact:
        raise RuntimeError("F is exactly 0 at an extremum or an end")
    if crossing:
        lo_pos = at_bounds.F[crossing] > 0.0
        lo, hi = bisect([runs[j].a for j in crossing], [runs[j].b for j in crossing],
                        lambda x: (point.state(x).F > 0.0) == lo_pos)
        f_lo, f_hi = point.state(lo).F, point.state(hi).F
        for j, a, b, fa, fb in zip(crossing, lo, hi, f_lo, f_hi):
            s_root = a if abs(fa) <= abs(fb) else b
            kept_vec = bool(point.keep_at(np.array([s_root]))[0])
            kept = point.scalar_kept(float(s_root))
            if kept != kept_vec:
                raise RuntimeError(f"root at s = {s_root}: vectorized rules disagree "
                                   "with evidence_cases.reasons")
            roots.append(Record(s=float(s_root), t=point.T * s_root * s_root,
                                scenario=runs[j].name, kept=kept, run=j))

    # 5. pieces, clipped to |F| <= CUT sigma, integrated
    breaks = np.unique(np.clip(np.array(bounds + kinks + switches), 0.0, 1.0))
    a_all, b_all = breaks[:-1], breaks[1:]
    mids = 0.5 * (a_all + b_all)
    keep_mid = point.keep_at(mids)
    run_of = np.searchsorted(np.array(extrema), mids)
    fa, fb = point.state(a_all).F, point.state(b_all).F
    far = ((fa > cut) & (fb > cut)) | ((fa < -cut) & (fb < -cut))
    use = keep_mid & ~far
    a_use, b_use = a_all[use].copy(), b_all[use].copy()
    fa_u, fb_u = fa[use], fb[use]
    for ends, f_end, other in ((a_use, fa_u, b_use), (b_use, fb_u, a_use)):
        clip = np.abs(f_end) > cut
        if clip.any():
            target = np.sign(f_end[clip]) * cut
            lo, hi = bisect(ends[clip], other[clip],
                            lambda x: point.state(x).F * np.sign(target) > np.abs(target))
            ends[clip] = hi  # the side within the cut
    norm = 1.0 / (sigma * math.sqrt(2.0 * math.pi))

    def density(x):
        st_x = point.state(x)
        return point.weight(st_x) * np.exp(-0.5 * (st_x.F / sigma) ** 2) * norm

    masses, pieces, max_panels = {}, [], 0
    for a, b, j in zip(a_use, b_use, run_of[use]):
        if not b > a:
            continue
        value, panels = integrate(density, a, b, QUAD_ABS_SIGMA / sigma)
        max_panels = max(max_panels, panels)
        pieces.append(value)
        masses[runs[j].name] = masses.get(runs[j].name, 0.0) + value
    order = {run.name: i for i, run in enumerate(runs)}
    masses = {k: v for k, v in sorted(masses.items(), key=lambda kv: order[kv[0]]) if v > 0.0}
    total = math.fsum(pieces)
    kept_roots = list(dict.fromkeys(r.scenario for r in roots if r.kept))
    result = Record(total=total, masses=masses, kept_roots=kept_roots, roots=roots,
                    runs=runs, extrema=extrema, switches=switches, kinks=kinks,
                    max_panels=max_panels)
    if diagnose:
        result.margins = margins(point, result, at_bounds, a_all, b_all, fa, fb, keep_mid,
                                 run_of)
    return result


def margins(point, res, at_bounds, a_all, b_all, fa, fb, keep_mid, run_of):
    """Distances of the result from the places where it would change discontinuously."""
    sigma, T = point.sigma, point.T
    m = Record()
    m.min_abs_F_bounds = float(np.min(np.abs(at_bounds.F)))  # extrema and ends, m
    peaks = [run.peak_rel for run in res.runs]
    off = [((p - 225.0 * DEG) % TAU) / DEG for p in peaks]
    m.peak_boundary_deg = min(min(o, 360.0 - o) for o in off) if off else 360.0
    sw_t = T * np.array(res.switches) ** 2
    m.root_switch_s = min((float(np.min(np.abs(sw_t - r.t))) for r in res.roots),
                          default=math.inf) if len(sw_t) else math.inf
    ext = np.array(res.extrema)
    m.extremum_gap = float(np.min(np.diff(np.concatenate([[0.0], ext, [1.0]]))))
    sw = np.array(res.switches)
    m.switch_gap = float(np.min(np.diff(sw))) if len(sw) > 1 else math.inf
    # how close each scenario's kept part comes to the 9 sigma cut, in sigma
    closest = {}
    for a, b, f1, f2, k, j in zip(a_all, b_all, fa, fb, keep_mid, run_of):
        if not k:
            continue
        d = 0.0 if f1 * f2 <= 0.0 else min(abs(f1), abs(f2))
        name = res.runs[j].name
        closest[name] = min(closest.get(name, math.inf), d / sigma)
    m.cut_margin = min((abs(c - CUT) for c in closest.values()), default=math.inf)
    m.closest_sigma = closest
    return m


def point_json(point, res):
    return {"drag_factor": point.drag, "launch_radius_m": point.radius,
            "slide_friction": point.friction,
            "total_mass_per_m": res.total, "masses_per_m": res.masses,
            "kept_roots": res.kept_roots, "roll_time_s": point.T,
            "roots": [{"t_s": r.t, "scenario": r.scenario, "kept": r.kept}
                      for r in res.roots]}


# ==== Randomized cases

def fmt(x, digits):
    text = f"{x:.{digits}f}".rstrip("0").rstrip(".")
    return text if text not in ("-0", "") else "0"


class Draw:
    """One case being drawn: its recipe, random numbers and the YAML written."""

    def __init__(self, rng, recipe):
        self.rng, self.r = rng, recipe
        self.si = recipe["units"] == "si"

    def length(self, metres, digits=None):
        if self.si:
            return f"{fmt(metres, 4 if digits is None else digits)} m"
        return f"{fmt(metres / ev.FOOT, 3 if digits is None else digits)} ft"

    def radius(self, metres):
        if self.si:
            return f"{fmt(metres * 100.0, 1)} cm"
        return f"{fmt(metres / ev.INCH, 1)} in"


RECIPES = [
    # 1: straight, glazing by roll, case and occupant rest_sd
    dict(units="us", path="straight", rolls="4", prior="time", case_sd="1.5 ft",
         gravity="32.2 ft/s^2",
         occupants=[dict(id="1L", side="leading", rest_sd="0.4 m", kind="reach"),
                    dict(id="1R", side="trailing", portal="right front window",
                         kind="near-below")],
         glazing=[("right front window", "roll")]),
    # 2: SI, min_roll 0, forward release only, roll prior, default sigma
    dict(units="si", path="straight", rolls="3 rolls", prior="roll", min_roll="0",
         forward_release_only=True,
         occupants=[dict(id="driver", side="leading", kind="near-below"),
                    dict(id="passenger", side="trailing", kind="reach")]),
    # 3: curving path, plan rest positions, glazing by time, default sigma (1 ft)
    dict(units="us", path="curve", heading=(15.0, 30.0), rolls="3", prior="time",
         occupants=[dict(id="1L", side="leading", kind="reach"),
                    dict(id="2L", side="leading", portal="left rear window",
                         kind="near-below")],
         glazing=[("left rear window", "time")]),
    # 4: SI curving to the right, obstacle, throw constraint, occupant rest_sd
    dict(units="si", path="curve", heading=(-20.0, -10.0), rolls="2", prior="roll",
         obstacle=True,
         occupants=[dict(id="1R", side="trailing", rest_sd="0.4 m", kind="reach",
                         constraint=("throw", "max")),
                    dict(id="2R", side="trailing", kind="near-above")]),
    # 5: obstacle, max_height constraint, launch up
    dict(units="us", path="straight", rolls="2 rolls", prior="time", case_sd="2 ft",
         obstacle=True,
         occupants=[dict(id="1L", side="leading", launch="up", kind="reach"),
                    dict(id="3L", side="leading", kind="near-below",
                         constraint=("max_height", "max"))]),
    # 6: SI, 3.5 rolls, glazing by roll and by time, min_roll 0.5, roll prior
    dict(units="si", path="straight", rolls="3.5", prior="roll", case_sd="50 cm",
         min_roll="0.5 rolls", gravity="9.81 m/s^2",
         occupants=[dict(id="driver", side="leading", portal="left front window",
                         kind="reach"),
                    dict(id="rear right", side="trailing", portal="right rear window",
                         kind="near-below")],
         glazing=[("left front window", "roll"), ("right rear window", "time")]),
    # 7: curving 4 rolls, forward release only and launch up, roll prior
    dict(units="us", path="curve", heading=(25.0, 35.0), rolls="4", prior="roll",
         forward_release_only=True,
         occupants=[dict(id="1L", side="leading", launch="up", kind="reach"),
                    dict(id="1R", side="trailing", rest_sd="0.5 ft", kind="near-below")]),
    # 8: no evidence: one rest position above the highest peak, one just below a peak
    dict(units="us", path="straight", rolls="2.5", prior="time",
         occupants=[dict(id="1L", side="leading", kind="near-below-global"),
                    dict(id="2R", side="trailing", kind="near-above")]),
    # 9: SI, landing speed and time in air constraints, rest_sd in ft
    dict(units="si", path="straight", rolls="3", prior="time", case_sd="0.25 m",
         occupants=[dict(id="A", side="leading", kind="reach",
                         constraint=("landing_speed", "min")),
                    dict(id="B", side="trailing", rest_sd="1 ft", kind="near-below",
                         constraint=("time_in_air", "max"))]),
    # 10: curving to the right, obstacle, min_roll 0
    dict(units="us", path="curve", heading=(-30.0, -20.0), rolls="3", prior="time",
         case_sd="1.2 ft", obstacle=True, min_roll="0",
         occupants=[dict(id="1L", side="leading", kind="reach"),
                    dict(id="3R", side="trailing", kind="near-below")]),
]


def uniform(rng, lo, hi):
    return lo + (hi - lo) * rng.random()


def middle(lh):
    return 0.5 * (lh[0] + lh[1])


def draw_points(rng, case, occ):
    box = (case.drag_factor, occ.launch_radius, occ.slide_friction)
    points = [tuple(middle(b) for b in box)]
    for _ in range(5):
        points.append(tuple(uniform(rng, *b) for b in box))
    return points


def occupant_yaml(d, o, extra):
    lines = [f"  - id: {o['id']}", f"    side: {o['side']}"]
    if o.get("portal"):
        lines.append(f"    portal: {o['portal']}")
    lines += [f"    launch_radius: [{d.radius(extra['radius'][0])}, "
              f"{d.radius(extra['radius'][1])}]",
              f"    slide_friction: [{fmt(extra['friction'][0], 2)}, "
              f"{fmt(extra['friction'][1], 2)}]"]
    rest = extra["rest"]
    if rest is None:
        lines.append(f"    rest_position: {d.length(extra['rest_guess'])}")
    elif isinstance(rest, tuple):
        lines.append(f"    rest_position: {{x: {d.length(rest[0])}, y: {d.length(rest[1])}}}")
    else:
        lines.append(f"    rest_position: {d.length(rest)}")
    if o.get("rest_sd"):
        lines.append(f"    rest_sd: {o['rest_sd']}")
    if o.get("launch"):
        lines.append(f"    launch: {o['launch']}")
    if extra.get("constraint"):
        quantity, bound, text = extra["constraint"]
        lines += ["    constraints:",
                  f"      - {{quantity: {quantity}, {bound}: {text}, "
                  f"because: \"generated {bound} on {quantity}\"}}"]
    return lines


def case_yaml(d, number, v, occ_extra):
    r = d.r
    lines = [f"# Posterior oracle case {number:02d}: generated by tests/oracle/posterior_cases.py",
             f"# (seed {SEED}); {r['path']} path, {r['units']} units.",
             f"title: Posterior oracle case {number:02d}",
             "analyst: tests/oracle/posterior_cases.py",
             "date: 2026-05-17",
             f"units: {r['units']}"]
    if r.get("gravity"):
        lines.append(f"gravity: {r['gravity']}")
    lines += ["", "vehicle:", f"  roll_distance: {d.length(v['distance'], 2)}",
              f"  rolls: {r['rolls']}",
              f"  drag_factor: [{fmt(v['drag'][0], 3)}, {fmt(v['drag'][1], 3)}]"]
    if r["path"] == "curve":
        lines.append(f"  heading_change: {fmt(v['heading'], 1)} deg")
    evid = []
    if r.get("min_roll") is not None:
        evid.append(f"  min_roll: {r['min_roll']}")
    if v.get("glazing"):
        evid.append("  glazing:")
        evid += [f"    - {{portal: {p}, opened_at: {when}}}" for p, when in v["glazing"]]
    if v.get("obstacle"):
        start, end, height = v["obstacle"]
        evid += ["  obstacles:",
                 f"    - {{name: guard rail, from: {d.length(start, 2)}, "
                 f"to: {d.length(end, 2)}, height: {d.length(height, 2)}}}"]
    if r.get("forward_release_only"):
        evid.append("  forward_release_only: true")
    if evid:
        lines += ["", "evidence:"] + evid
    lines += ["", "uncertainty:", "  draws: 200", f"  seed: {number}", f"  prior: {r['prior']}"]
    if r.get("case_sd"):
        lines.append(f"  rest_sd: {r['case_sd']}")
    lines += ["", "occupants:"]
    for o, extra in zip(r["occupants"], occ_extra):
        lines += occupant_yaml(d, o, extra)
    return "\n".join(lines) + "\n"


def local_maxima(F):
    i = np.nonzero((F[1:-1] > F[:-2]) & (F[1:-1] >= F[2:]))[0] + 1
    return list(i)


def place_rest(rng, d, case, occ, o, roll_min):
    """The documented rest position: reachable, or a peak within ~2 sigma of it."""
    fd = middle(case.drag_factor)
    point = Point(case, occ, fd, middle(occ.launch_radius), middle(occ.slide_friction))
    s = np.linspace(0.0, 1.0, 4001)
    st = point.state(s)
    ok = st.theta / TAU >= max(roll_min, 0.3)
    sigma = occ.sigma
    kind = o["kind"]

    def plan_rest(i, along, lateral):
        """R = P + along u + lateral n at sample i."""
        ux, uy = st.ux[i], st.uy[i]
        return (st.px[i] + along * ux - lateral * uy, st.py[i] + along * uy + lateral * ux)

    if kind == "reach":
        i = rng.choice([k for k in range(len(s)) if ok[k]])
        if not occ.plan:
            lo, hi = st.rest_x[ok].min(), st.rest_x[ok].max()
            return uniform(rng, lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo))
        along = st.rest_x[i] - st.cg_x[i]
        return plan_rest(i, along, along * math.tan(uniform(rng, -6.0, 6.0) * DEG))
    # near misses: put a local peak of F at target (negative: below the rest position)
    target = uniform(rng, 0.3, 1.8) * sigma * (1.0 if kind == "near-above" else -1.0)
    if not occ.plan:
        F = st.rest_x
        peaks = [i for i in local_maxima(F) if ok[i]]
        if kind == "near-below-global":
            peaks = [max(peaks, key=lambda i: F[i])]
        i = rng.choice(peaks)
        return F[i] - target
    i0 = rng.choice([k for k in range(len(s)) if ok[k]])
    along = st.rest_x[i0] - st.cg_x[i0]
    rest = plan_rest(i0, along, along * math.tan(uniform(rng, -4.0, 4.0) * DEG))
    occ.rest = rest
    peaks = [i for i in local_maxima(point.state(s).F) if ok[i]]
    i = rng.choice(peaks)
    for _ in range(8):
        occ.rest = rest
        F = point.state(s).F
        near = [k for k in local_maxima(F) if abs(k - i) < 200]
        if not near:
            return None
        i = min(near, key=lambda k: abs(k - i))
        shift = F[i] - target
        rest = (rest[0] + shift * st.ux[i], rest[1] + shift * st.uy[i])
    return rest


def draw_case(rng, number, recipe):
    d = Draw(rng, recipe)
    si = d.si
    v = {}
    v["distance"] = uniform(rng, 27.0, 37.0) if si else uniform(rng, 90.0, 125.0) * ev.FOOT
    lo_d = uniform(rng, 0.28, 0.36)
    v["drag"] = (lo_d, lo_d + uniform(rng, 0.1, 0.2))
    if recipe["path"] == "curve":
        v["heading"] = uniform(rng, *recipe["heading"])
    extras = []
    for o in recipe["occupants"]:
        base = uniform(rng, 1.15, 1.3) if o["side"] == "leading" else uniform(rng, 0.98, 1.1)
        fr = uniform(rng, 0.45, 0.55)
        extras.append({"radius": (base, base + uniform(rng, 0.1, 0.18)),
                       "friction": (fr, fr + uniform(rng, 0.12, 0.22)),
                       "rest": None, "rest_guess": 40.0})
    if recipe.get("glazing"):
        v["glazing"] = [(p, f"{fmt(uniform(rng, 0.35, 1.1), 2)} rolls" if how == "roll"
                         else f"{fmt(uniform(rng, 0.35, 1.2), 2)} s")
                        for p, how in recipe["glazing"]]
    # a first pass with placeholder rest positions and no obstacle or constraint
    text = case_yaml(d, number, v, extras)
    case = parse_case(text)
    roll_min = case.min_roll
    for o, occ, extra in zip(recipe["occupants"], case.occupants, extras):
        occ.plan = recipe["path"] == "curve"
        rest = place_rest(rng, d, case, occ, o, roll_min)
        if rest is None:
            return None
        extra["rest"] = rest
    # obstacles and constraints from the middle point of the first occupant / each occupant
    case = parse_case(case_yaml(d, number, v, extras))
    if recipe.get("obstacle"):
        occ = case.occupants[0]
        point = Point(case, occ, middle(case.drag_factor), middle(occ.launch_radius),
                      middle(occ.slide_friction))
        R = occ.rest[0] if not occ.plan else math.hypot(*occ.rest)
        start = R - uniform(rng, 3.0, 12.0)
        v["obstacle"] = (start, start + uniform(rng, 0.3, 0.8), uniform(rng, 0.8, 1.6))
        del point
    for o, occ, extra in zip(recipe["occupants"], case.occupants, extras):
        if not o.get("constraint"):
            continue
        quantity, bound = o["constraint"]
        point = Point(case, occ, middle(case.drag_factor), middle(occ.launch_radius),
                      middle(occ.slide_friction))
        st = point.state(np.linspace(0.0, 1.0, 2001))
        values = {"max_height": st.h, "throw": st.throw,
                  "landing_speed": np.hypot(st.vx, st.land_vz), "time_in_air": st.t_air}
        value = float(np.quantile(values[quantity], uniform(rng, 0.35, 0.65)))
        if quantity in ("max_height", "throw"):
            text = d.length(value, 2)
        elif quantity == "landing_speed":
            text = f"{fmt(value / ev.KMH, 1)} km/h" if si else f"{fmt(value / ev.MPH, 1)} mph"
        else:
            text = f"{fmt(value, 3)} s"
        extra["constraint"] = (quantity, bound, text)
    return case_yaml(d, number, v, extras)


def acceptable(case, results):
    """Margins that keep every number away from a discontinuity (for the Rust test)."""
    for occ, points in zip(case.occupants, results):
        for point, res in points:
            m = res.margins
            if (m.min_abs_F_bounds < 1e-3 or m.peak_boundary_deg < 2.0
                    or m.root_switch_s < 1e-4 or m.extremum_gap < 2e-3
                    or m.switch_gap < 5e-4 or m.cut_margin < 0.5):
                return f"{occ.id}: margins {vars(m)}"
            if res.total > 0.0 and res.total < 1e-6:
                return f"{occ.id}: total mass {res.total} too small"
        if points[0][1].total == 0.0:
            return f"{occ.id}: no mass at the middle point"
    return None


def near_miss_ok(point, res, recipe_occ):
    """The middle point of a near-miss occupant has a peak within 2 sigma of R,
    kept, with no root on either flank when it is below."""
    kind = recipe_occ["kind"]
    if not kind.startswith("near"):
        return True
    rooted = {r.scenario for r in res.roots}
    for run in res.runs:
        if not run.rising:
            continue
        if run.name not in res.masses:
            continue
        f_peak = float(point.state(np.array([run.peak_s])).F[0])
        if run.peak_s == 1.0 or not 0.2 * point.sigma <= abs(f_peak) <= 2.0 * point.sigma:
            continue
        if kind == "near-above" and f_peak > 0 and run.name in rooted:
            return True
        if kind != "near-above" and f_peak < 0 and run.name not in rooted:
            return True
    return False


def solve_case_text(text, points_of=None, grid=GRID, diagnose=False):
    """[(occupant, [(Point, result)])] for the case text; the points drawn by
    points_of(case, occ) or given."""
    case = parse_case(text)
    out = []
    for k, occ in enumerate(case.occupants):
        params = points_of(case, occ, k)
        out.append((occ, [(p, solve(p, grid, diagnose))
                          for p in (Point(case, occ, *q) for q in params)]))
    return case, out


def generate(verbose=True):
    rng = random.Random(SEED)
    cases = []
    for number, recipe in enumerate(RECIPES, start=1):
        for attempt in range(1, 200):
            text = draw_case(rng, number, recipe)
            if text is None:
                continue
            params = {}

            def points_of(case, occ, k):
                params[k] = draw_points(rng, case, occ)
                return params[k]

            try:
                case, solved = solve_case_text(text, points_of, diagnose=True)
            except RuntimeError as error:
                if verbose:
                    print(f"  case-{number:02d} attempt {attempt}: {error}", file=sys.stderr)
                continue
            why = acceptable(case, [pts for _, pts in solved])
            if why is None:
                for o, (occ, pts) in zip(recipe["occupants"], solved):
                    if not near_miss_ok(pts[0][0], pts[0][1], o):
                        why = f"{occ.id}: no near miss at the middle point"
                        break
            if why is None:
                break
            if verbose:
                print(f"  case-{number:02d} attempt {attempt}: {why[:160]}", file=sys.stderr)
        else:
            raise SystemExit(f"case-{number:02d}: no acceptable draw")
        cases.append((f"case-{number:02d}", text, case, solved))
    return cases


def to_json(cases):
    doc = {"generated_by": "tests/oracle/posterior_cases.py",
           "description": "posterior scenario masses (1/m) of randomized cases; see the "
                          "script's docstring",
           "cut_sigma": CUT, "grid": GRID, "cases": []}
    for name, text, case, solved in cases:
        entry = {"name": name, "yaml": text, "occupants": []}
        for occ, pts in solved:
            entry["occupants"].append({"id": occ.id, "sigma_m": occ.sigma, "prior": occ.prior,
                                       "points": [point_json(p, r) for p, r in pts]})
        doc["cases"].append(entry)
    return doc


def recompute(doc, grid=GRID, diagnose=False):
    """The cases of a JSON document, solved again from their YAML and points."""
    cases = []
    for entry in doc["cases"]:
        stored = {o["id"]: o for o in entry["occupants"]}

        def points_of(case, occ, k):
            return [(p["drag_factor"], p["launch_radius_m"], p["slide_friction"])
                    for p in stored[occ.id]["points"]]

        case, solved = solve_case_text(entry["yaml"], points_of, grid, diagnose)
        cases.append((entry["name"], entry["yaml"], case, solved))
    return cases


def differences(want, got, where="$"):
    if isinstance(want, dict) and isinstance(got, dict):
        if list(want) != list(got):
            yield f"{where}: keys {list(want)} != {list(got)}"
            return
        for k in want:
            yield from differences(want[k], got[k], f"{where}.{k}")
    elif isinstance(want, list) and isinstance(got, list):
        if len(want) != len(got):
            yield f"{where}: length {len(want)} != {len(got)}"
            return
        for i, (w, g) in enumerate(zip(want, got)):
            yield from differences(w, g, f"{where}[{i}]")
    elif (isinstance(want, float) or isinstance(got, float)) and not isinstance(want, bool):
        if not isinstance(want, (int, float)) or not isinstance(got, (int, float)):
            yield f"{where}: {want!r} != {got!r}"
        elif abs(want - got) > CHECK_REL * max(abs(want), abs(got)):
            yield f"{where}: {want!r} != {got!r}"
    elif want != got:
        yield f"{where}: {want!r} != {got!r}"


def summary(cases):
    n_occ = sum(len(s) for _, _, _, s in cases)
    pts = [(p, r) for _, _, _, s in cases for _, ps in s for p, r in ps]
    no_root = sum(1 for _, r in pts if r.total > 0.0 and not r.roots)
    unrooted = sum(1 for _, r in pts if any(k not in {x.scenario for x in r.roots}
                                            for k in r.masses))
    zero = sum(1 for _, r in pts if r.total == 0.0)
    text = (f"{len(cases)} cases, {n_occ} occupants, {len(pts)} points; {no_root} points "
            f"with mass and no root at all, {unrooted} with mass in a scenario without a "
            f"root, {zero} with no mass")
    if all(hasattr(r, "margins") for _, r in pts):
        ms = [r.margins for _, r in pts]
        lowest = min(v / r.total for _, r in pts for v in r.masses.values())
        text += (f"\n  margins: |F| at extrema and ends >= "
                 f"{min(m.min_abs_F_bounds for m in ms) * 1000:.1f} mm; peaks >= "
                 f"{min(m.peak_boundary_deg for m in ms):.1f} deg from a 225 deg boundary; "
                 f"roots >= {min(m.root_switch_s for m in ms) * 1000:.2f} ms from a keep "
                 f"switch; extrema >= {min(m.extremum_gap for m in ms):.4f} apart in s; keep "
                 f"switches >= {min(m.switch_gap for m in ms):.4f} apart in s; closest "
                 f"approaches >= {min(m.cut_margin for m in ms):.2f} sigma from the "
                 f"{CUT:g} sigma cut; smallest listed mass {lowest:.1e} M; M from "
                 f"{min(r.total for _, r in pts if r.total > 0):.2e} to "
                 f"{max(r.total for _, r in pts):.2e} /m")
    return text


# ==== Self-tests

DELTA_CASES = [
    """units: us
vehicle:
  roll_distance: 106 ft
  rolls: 4
  drag_factor: [0.3, 0.5]
evidence:
  min_roll: 0
uncertainty:
  prior: time
  rest_sd: 0.01 ft
occupants:
  - id: 1L
    side: leading
    launch_radius: [48 in, 54 in]
    slide_friction: [0.5, 0.7]
    rest_position: 160 ft
  - id: 1R
    side: trailing
    launch_radius: [41 in, 47 in]
    slide_friction: [0.5, 0.7]
    rest_position: 130 ft
""",
    """units: si
vehicle:
  roll_distance: 32 m
  rolls: 3
  drag_factor: [0.35, 0.5]
  heading_change: 20 deg
evidence:
  min_roll: 0
  direction_tolerance: 180 deg
uncertainty:
  prior: roll
  rest_sd: 0.01 ft
occupants:
  - id: driver
    side: leading
    launch_radius: [1.2 m, 1.35 m]
    slide_friction: [0.5, 0.7]
    rest_position: {x: 50 m, y: 12 m}
  - id: passenger
    side: trailing
    launch_radius: [1.0 m, 1.15 m]
    slide_friction: [0.5, 0.7]
    rest_position: {x: 40 m, y: 6 m}
""",
]


def delta_limit(point, res):
    """Sum over kept roots of pi(t*)/|F'(t*)| = w(s*)/|dF/ds(s*)|."""
    total = 0.0
    for r in res.roots:
        st = point.state(np.array([r.s]))
        if r.kept:
            total += float(point.weight(st)[0] / abs(st.dF[0]))
    return total


def brute(point, with_keep, n=2_000_000, chunk=250_000, sub=2_000):
    """Midpoint sum of g over n cells uniform in s.  With the evidence, every cell
    next to a change of keep between neighbouring midpoints is summed again over
    `sub` sub-cells, so a step of keep costs h/sub of its height, not h."""
    norm = 1.0 / (point.sigma * math.sqrt(2.0 * math.pi))
    values, kept = [], []
    for start in range(0, n, chunk):
        s = (np.arange(start, min(start + chunk, n)) + 0.5) / n
        st = point.state(s)
        values.append(point.weight(st) * np.exp(-0.5 * (st.F / point.sigma) ** 2) * norm)
        kept.append(~point.excluded(st) if with_keep else np.ones(s.shape, dtype=bool))
    g, keep = np.concatenate(values), np.concatenate(kept)
    cells = np.zeros(n, dtype=bool)
    change = np.nonzero(keep[1:] != keep[:-1])[0]
    cells[change] = cells[change + 1] = True
    total = float(np.sum(np.where(keep & ~cells, g, 0.0))) / n
    for i in np.nonzero(cells)[0]:
        s = (i + (np.arange(sub) + 0.5) / sub) / n
        st = point.state(s)
        h = point.weight(st) * np.exp(-0.5 * (st.F / point.sigma) ** 2) * norm
        total += float(np.sum(np.where(point.excluded(st), 0.0, h))) / (n * sub)
    return total, int(len(change))


def selftest():
    ok = True
    t0 = time.perf_counter()
    cases = recompute(json.loads(OUTPUT.read_text())) if OUTPUT.exists() else generate(False)
    points = [(occ, p, r) for _, _, _, s in cases for occ, ps in s for p, r in ps]

    # (a) the NumPy model and rules against evidence_cases
    rng = np.random.default_rng(1)
    worst_f = worst_d = 0.0
    keep_bad = keep_n = 0
    for occ, p, r in points[::6]:
        s = np.concatenate([rng.random(300), [0.0, 1.0]])
        st = p.state(s)
        for k, sk in enumerate(s):
            _, f = p.scalar(float(sk))
            worst_f = max(worst_f, abs(f - st.F[k]))
        h = 1e-6
        inner = np.clip(s, 2e-6, 1 - 2e-6)
        fd = (p.state(inner + h).F - p.state(inner - h).F) / (2 * h)
        d = p.state(inner).dF
        worst_d = max(worst_d, float(np.max(np.abs(fd - d) / (1.0 + np.abs(d)))))
        excl = p.excluded(st)
        for k in range(0, len(s), 6):
            keep_n += 1
            keep_bad += p.scalar_kept(float(s[k])) == bool(excl[k])
    good = worst_f < 1e-9 and worst_d < 1e-5 and keep_bad == 0
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} model: |F - rest_miss| <= {worst_f:.1e} m, "
          f"dF/ds vs central difference <= {worst_d:.1e} (relative), keep vs "
          f"evidence_cases.reasons: {keep_n - keep_bad}/{keep_n} agree")

    # (b) the priors integrate to 1
    worst = 0.0
    for occ, p, r in points[::6]:
        value, _ = integrate(lambda x: p.weight(p.state(x)), 0.0, 1.0, 1e-16)
        worst = max(worst, abs(value - 1.0))
    good = worst < 1e-12
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} priors: |integral of pi dt - 1| <= {worst:.1e}")

    # (c) delta limit
    worst, worst_r, n = 0.0, 0.0, 0
    for text in DELTA_CASES:
        case = parse_case(text)
        for occ in case.occupants:
            for q in [(f, r, m) for f in case.drag_factor for r in occ.launch_radius
                      for m in occ.slide_friction]:
                p = Point(case, occ, *q)
                res = solve(p, diagnose=True)
                if not res.roots or res.margins.min_abs_F_bounds < 100 * p.sigma:
                    continue
                want = delta_limit(p, res)
                worst = max(worst, abs(res.total - want) / want)
                # the error is the O(sigma^2) Laplace term: Richardson removes it
                p.sigma = 0.005 * ev.FOOT
                half = solve(p).total
                worst_r = max(worst_r, abs((4.0 * half - res.total) / 3.0 - want) / want)
                n += 1
    good = worst < 1e-4 and worst_r < 1e-8 and n >= 8
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} delta limit (sigma = 0.01 ft, no evidence): "
          f"{n} points, |M - sum pi/|F'|| / M <= {worst:.1e}; extrapolated from 0.01 ft and "
          f"0.005 ft (O(sigma^2) removed): <= {worst_r:.1e}")

    # (d) the generated points with sigma = 0.01 ft, where their margins allow
    worst, n = 0.0, 0
    for occ, p0, r0 in points:
        p = Point(p0.case, occ, p0.drag, p0.radius, p0.friction)
        p.sigma = 0.01 * ev.FOOT
        res = solve(p, diagnose=True)
        m = res.margins
        if not res.roots or m.min_abs_F_bounds < 100 * p.sigma:
            continue
        widths = [p.sigma / abs(p.state(np.array([x.s])).dF[0]) for x in res.roots]
        sw = np.array(res.switches)
        if len(sw) and min(float(np.min(np.abs(sw - x.s))) for x in res.roots) < 40 * max(widths):
            continue
        want = delta_limit(p, res)
        if want == 0.0:
            good_pt = res.total < 1e-12
        else:
            worst = max(worst, abs(res.total - want) / want)
            good_pt = True
        n += good_pt
    good = worst < 1e-4
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} delta limit on the generated points with their "
          f"evidence (sigma = 0.01 ft): {n} points, relative difference <= {worst:.1e}")

    # (e) grid doubling
    worst, names_bad = 0.0, 0
    for occ, p, r in points:
        r2 = solve(p, 2 * GRID - 1)
        worst = max(worst, abs(r2.total - r.total) / max(r.total, 1e-300)
                    if r.total else abs(r2.total))
        names_bad += list(r2.masses) != list(r.masses) or r2.kept_roots != r.kept_roots
    same = sum(solve(p, (GRID - 1) // 10 + 1).total == r.total for _, p, r in points)
    good = worst < 1e-7 and names_bad == 0
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} grid {GRID} -> {2 * GRID - 1}: {len(points)} points, "
          f"|dM|/M <= {worst:.1e}, {names_bad} with other scenarios or kept roots "
          f"(the grid only finds the break points; even {(GRID - 1) // 10 + 1} points give "
          f"the same M, bit for bit, at {same} of {len(points)})")

    # (f) brute force, one point per occupant: a midpoint sum over 2e6 cells in s
    # (spectrally accurate for the smooth integrand without evidence), with the
    # cells at each step of keep(t) between neighbouring midpoints summed again
    # over 2000 sub-cells.  It shares the model with the oracle, not the break points.
    worst_free = worst_keep = 0.0
    n = steps = 0
    for occ, p, r in [x for i, x in enumerate(points) if i % 6 in (0, 3)]:
        free = Point(p.case, occ, p.drag, p.radius, p.friction)
        free.excluded = lambda st: np.zeros(st.s.shape, dtype=bool)
        free.scalar_kept = lambda s: True
        rf = solve(free)
        if rf.total > 0:
            worst_free = max(worst_free, abs(brute(free, False)[0] - rf.total) / rf.total)
        if r.total > 0:
            value, k = brute(p, True)
            steps += k
            worst_keep = max(worst_keep, abs(value - r.total) / r.total)
        n += 1
    good = worst_free < 1e-9 and worst_keep < 1e-6
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} brute force (2e6 midpoints), {n} points: without "
          f"evidence |dM|/M <= {worst_free:.1e}; with evidence ({steps} steps of keep) "
          f"|dM|/M <= {worst_keep:.1e}")

    # (g) the masses sum to M
    worst = max(abs(math.fsum(r.masses.values()) - r.total) / r.total
                for _, _, r in points if r.total > 0)
    good = worst < 1e-12
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} sum of masses = M: {len(points)} points, "
          f"relative difference <= {worst:.1e}")
    print(f"{'all self-tests pass' if ok else 'SELF-TEST FAILED'} "
          f"({time.perf_counter() - t0:.0f} s)")
    return ok


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true",
                      help="recompute from the file's YAML and compare")
    mode.add_argument("--selftest", action="store_true", help="run the self-checks")
    args = parser.parse_args()
    started = time.perf_counter()
    if args.selftest:
        sys.exit(0 if selftest() else 1)
    if args.check:
        doc = json.loads(OUTPUT.read_text(encoding="utf-8"))
        cases = recompute(doc, diagnose=True)
        fresh = to_json(cases)
        diffs = list(differences(doc, fresh))
        for line in diffs[:50]:
            print(f"  {line}")
        print(f"{'agrees' if not diffs else 'DIFFERS'}: {summary(cases)}; "
              f"{len(diffs)} differences ({time.perf_counter() - started:.0f} s)")
        sys.exit(1 if diffs else 0)
    cases = generate()
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    OUTPUT.write_text(json.dumps(to_json(cases), indent=1) + "\n", encoding="utf-8")
    print(f"wrote {OUTPUT.relative_to(ROOT)}: {summary(cases)} "
          f"({time.perf_counter() - started:.0f} s)")


if __name__ == "__main__":
    main()

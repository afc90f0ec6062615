#!/usr/bin/env python3
"""Independent oracle for the posterior masses of ejection scenarios.

For one occupant of one case and one parameter point p = (drag factor f_d,
launch radius r, slide friction mu) it computes, over the ejection time
t in [0, T], T = t_roll(p) (eq. 2):

* F(t), the rest-position residual of `evidence_cases.rest_miss`: predicted
  minus documented rest position along the vehicle's heading at ejection
  (x_rest(t) - R for a rest position given as a distance along the path,
  straight or curving);
* sigma = sqrt(rest_sd^2 + model_sd^2), where rest_sd is the occupant's
  `rest_sd`, else the case's `uncertainty.rest_sd`, else 1 ft (0.3048 m, in
  both unit systems), and model_sd (a length >= 0; `0` or `0 ft` is none) is
  the occupant's `model_sd`, else `uncertainty.model_sd`.  ejreport has a
  built-in default for model_sd; this oracle does not know it and refuses a
  case without model_sd (every generated case writes `uncertainty.model_sd`);
* the prior pi(t): 1/T for `uncertainty.prior: time` (the default), or
  omega(t)/theta_roll (eq. 5) for `prior: roll`;
* the measurements, the occupant's `measured:` list; each entry is
  `{quantity, value, sd}` or `{quantity, range: [low, high]}` (with an optional
  `because: text`), values with units as everywhere in a case file (roll
  numbers plain, in revolutions).  The quantities q(t) of an ejection at t:
  landing_position x_land = x_rest - slide (eq. 18; only with a rest position
  along the path, the same coordinate as R), throw (eq. 17, signed), max_height
  (eq. 13), launch_speed sqrt(v_x^2 + v_z^2) (eqs. 11, 12), landing_speed
  sqrt(v_x^2 + v_z_land^2) (eqs. 14, 15, before the landing loss), roll
  theta(t)/2 pi, time t.  A `{value, sd}` entry is the factor
  f(t) = exp(-(q(t) - value)^2 / 2 sd^2) / (sd sqrt(2 pi)), everything in SI
  (m, m/s, s; revolutions for roll), so each such factor multiplies the units
  of a mass by 1/(SI unit of q); a `range` entry is 1[low <= q(t) <= high]
  (inclusive) and is part of keep(t);
* keep(t) = 1 unless an evidence rule of `evidence_cases.reasons` excludes
  an ejection at t (the run-over flag does not exclude) or q(t) of a `range`
  lies outside it;
* the run-over flag of `evidence_cases.reasons` (token RunOver), which never
  excludes: with rest the documented rest position along the path (for a plan
  rest position {x, y}: the predicted rest x_rest along the heading at
  ejection), r the parameter point's launch radius and x_cg(t) the CG
  position (eq. 4), it holds at t when x_cg(t) - r <= rest < d_roll + r
  (inclusive below, exclusive above; d_roll the case's roll distance).  Where
  it holds the rest factor's sd is widened to cover the slide:
  sigma_eff(t) = sqrt(sigma^2 + d_slide(t)^2), d_slide = |slide| of eq. 20 in
  m; elsewhere sigma_eff = sigma;
* the density g(t) = pi(t) N(F(t); 0, sigma_eff(t)) prod f_i(t) keep(t),
  N(F; 0, s) = exp(-F^2 / 2 s^2) / (s sqrt(2 pi)), in 1/(m s) times 1/(SI
  unit) per normal factor, not renormalised (discontinuous where the flag
  switches);
* the scenarios: [0, T] cut at the local extrema of F into monotone runs.  A
  rising run (`+`) belongs to the local maximum at its right end (T if it
  ends at T), a falling run (`-`) to the local maximum at its left end (0 if
  it starts at 0).  With a = theta(t_peak) + phi,
  rev = floor((a - 225 deg)/360 deg) - floor((phi - 225 deg)/360 deg) + 1 and
  the name is `R{rev}{sign}`; a name met again later in time gets `#2`, `#3`;
* the mass m(S) = integral of g over the t of scenario S, the total
  M = sum of m(S), and the kept roots: the scenarios holding a sign change
  t* of F with keep(t*) = 1 (judged by `evidence_cases.reasons` itself and the
  ranges on the quantities of `evidence_cases.eject`), so a root outside a
  measured range is not kept.  The flag changes neither the scenarios nor
  which roots are kept.

It writes tests/it/data/posterior_oracle.json: ten randomized case files
(fixed seed; the YAML text is stored in the JSON and is the truth, the
numbers are computed from the text as parsed back) and, for each occupant,
sigma_m (the combined sigma), rest_sd_m, model_sd_m, prior, measured_si (its
measurements in SI: {quantity, value, sd} or {quantity, low, high}) and six
parameter points (the middle of the box and five uniform draws).  Per point:
drag_factor, launch_radius_m, slide_friction, roll_time_s, total_mass_per_m,
run_over_mass_per_m (the part of total_mass_per_m from the t where the
run-over flag holds; 0 where it never holds, or only at excluded t or
beyond the 9 sigma_eff cut),
masses_per_m (scenarios with mass > 0, in time order; the key names keep
"per_m" though a normal factor adds its 1/(SI unit)), kept_roots (time
order) and, beyond that, roots: every sign change of F with its time t_s,
scenario and kept flag.  The top level also holds cut_sigma and grid.

How it computes (nothing is shared with the Rust code; the units, the
paper's eqs. 1 to 21, the curving path and the rules come from
`evidence_cases.py`, which is imported, and the model is rewritten with
NumPy and checked against it):

1. The model is evaluated on GRID points uniform in s = sqrt(t/T) (in s the
   roll angle and speeds are polynomials), with forward-mode dual numbers,
   so dF/ds and dq/ds are exact.
2. Break points, each bisected to full double precision: the local extrema
   of F (sign changes of dF/ds), the kinks of F (release angle through
   270 deg mod 360, where h_max = 0; the eq. 19 loss reaching |v_x|), the
   switches of keep(t) (a vectorized copy of the rules and ranges, whose
   verdicts are compared with `evidence_cases.reasons` and the ranges 1e-9
   on either side of every switch and at every root), the switches of the
   run-over flag (where x_cg - r crosses rest, and for a plan position where
   x_rest crosses either bound; the vectorized flag is compared with
   `evidence_cases.reasons` 1e-9 on either side of every switch), where the
   flag holds the extrema of the slide and the points where
   sigma_eff = 2^(k/2) sigma (k = 1, 2, ...), and, for every normal factor,
   the extrema of its q and the points where q = value + k sd, k = 0, +-1,
   +-2, +-3, +-4, +-6, +-9.
3. On each piece between break points F and every measured q are smooth and
   monotone, each factor's exponent changes by at most the step between two
   levels, keep and the flag are constant, and where the flag holds
   sigma_eff is smooth and monotone and varies by a factor sqrt(2) at most.
   The piece is clipped to |F| <= 9 s, s = sigma, or where the flag holds
   the piece's largest sigma_eff (at one of its ends) (the part left out
   weighs below exp(-40.5)/(sigma sqrt(2 pi)) = 1e-18/sigma times the
   factors' peaks in all; the factors themselves are not clipped)
   and integrated in s (dt = 2 T s ds) with composite 16-point Gauss-Legendre,
   doubling the panels (from 16) until two results agree to 1e-13 relative
   (or 1e-15/sigma times the product of the factors' peaks 1/(sd sqrt(2 pi))
   absolute).  A factor narrower than the grid's spacing is still resolved:
   its levels are found between two neighbouring samples.
4. Roots: one bisection per monotone run whose ends differ in sign.

How we know it is accurate to better than 1e-6 relative on M (`--selftest`,
about 6 min): every piece is smooth, so the Gauss-Legendre error is far
below the 1e-13 doubling criterion; the break points are exact to rounding;
and the self-tests bound the rest, chiefly what the grid could miss:

* the NumPy model equals `evidence_cases.eject` / `rest_miss` (3e-13 m),
  the 7 measured quantities equal those of `evidence_cases.eject` (1e-13
  relative), dF/ds and dq/ds equal central differences, and the vectorized
  keep equals `evidence_cases.reasons` with the ranges, the vectorized
  run-over flag its RunOver token, at 1,020 sampled times (483 flagged); the
  density g(t) equals one computed from `evidence_cases` alone (eject,
  rest_miss, reasons; sigma_eff from its slide where RunOver) to 1e-11
  relative (154 of those times flagged and kept);
* both priors integrate to 1 (1e-16);
* delta limit: with sigma = 0.01 ft and no evidence, M equals the sum over
  roots of pi(t*)/|F'(t*)| to 3e-5 relative (28 points).  That difference is
  the O(sigma^2) Laplace term: extrapolating from 0.01 ft and 0.005 ft leaves
  1e-9.  The generated points with their evidence and factors and
  sigma = 0.01 ft agree with the sum over their kept roots of
  pi prod f_i/|F'| to 3e-5 (70 points with roots far from keep switches,
  run-over switches and extrema).  Where the run-over flag holds sigma_eff
  >= |slide| does not go to 0: there the run-over mass is left out of M and
  the flagged roots out of the sum (13 and 31 of those points have some);
* delta limit in a measurement: each generated normal factor with its sd
  made 1e-4 of the drawn one, and a `time` factor (sd 1e-6 T at 0.49 T)
  added to every other point, gives M equal to the sum over the kept roots
  of q = value of g/|dq/dt| (g without that factor, with sigma_eff where
  flagged) to 2e-5, and 5e-11 once extrapolated from sd and sd/2 (62
  factors, 249 roots): the normalisation,
  the SI units and the quadrature of factors far narrower than the grid;
* every generated normal factor integrates to 1 over value +- 12 sd (1e-15);
* ranges [-1e6, 1e6] (in the case's units) on all 7 quantities, written
  into every case's YAML and parsed again, leave every mass and kept root
  unchanged, bit for bit; a range time [x, 1e6 s] gives the masses of glazing
  opened at x, a range roll [r, 1e6] those of min_roll r, bit for bit;
* parsing: the default rest_sd is 1 ft with `units: si` too, 3 ft and 4 ft
  combine to 5 ft, the occupant's model_sd (also 0) overrides the case's, a
  case without model_sd, a model_sd without a unit or below 0, and malformed
  `measured:` entries are refused; `measured:` values are read in SI;
* doubling the grid (20,001 -> 40,001 samples) changes M by < 1e-7 relative
  (in fact 2e-15) for every generated point, and no scenario name or kept
  root: the grid only locates the break points, which are then bisected to
  full precision; doubling every piece's panels once more after convergence
  changes M by 2e-14 relative at most;
* a brute-force midpoint sum over 2,000,000 cells in s, with the cells at
  each step of keep(t) or of the run-over flag summed again over 2,000
  sub-cells, agrees with M to 3e-11 relative without exclusions or the
  widening and 5e-8 with both, and with the run-over mass to 2e-8 of M (40
  points, 22 with run-over mass; the factors included); at each occupant's
  point with the largest run-over share (11 points) it agrees to 1e-9
  without exclusions (the flag's steps alone) and 2e-8 with them;
* the masses sum to M (2e-16);
* the run-over widening: every point without a flagged time (48) gives the
  masses, roots and kept roots of the density before the widening (sigma
  everywhere, no run-over break points) bit for bit (checked once against
  the JSON of before the widening too: the 50 points without run-over mass
  in the 9 cases drawn as before have its values bit for bit); every point
  with a flagged time (72) keeps its roots and kept roots, its
  run-over mass lies within M, and M changes (by 1e-3 to 2.3 relative where
  the run-over mass is > 0); at least 3 cases have run-over mass (8 do) and
  at least 2 no flagged time (2 do: generation stops otherwise).

--check recomputes every point from the YAML text and parameters stored in
the JSON (15 to 25 s) and compares every number to 1e-9 relative, every
name and flag exactly.  Generation takes 70 s to 2 min: draws whose numbers sit
near a discontinuity are redrawn (|F| >= 1 mm at every extremum and end,
peaks >= 2 deg from a 225 deg revolution boundary, roots >= 0.1 ms from a
keep switch (a range's included), extrema >= 2e-3 and keep switches >= 5e-4
apart in s, every scenario's closest approach >= 0.5 sigma (sigma_eff where
flagged) from the 9 sigma cut, a total mass of 0 or >= 1e-6 times the
factors' peaks).  The margins reached are printed, with (for information,
not a reason to redraw: the masses are continuous there) how close roots
come to a run-over switch, and the run-over share of M per case and
occupant.  The measurements are drawn from the posterior at the middle point,
as it was before the run-over widening (sigma everywhere, so that the cases
drawn stay those of before it): the normal factors' values are the
quantities at one ejection time drawn from it, plus up to 0.7 sd; a range's
ends are the quantity at posterior quantiles (roll [q(u1), q(u2)], time
[0 s, q(u2)], max_height and speeds [0, q(u)]), so that it cuts through the
posterior.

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
DEFAULT_SD = ev.FOOT   # rest_sd when neither the occupant nor the case gives one: 1 ft, both unit systems
# `measured:` quantities and their dimension (None: a roll number, in revolutions)
MEASURED = {"landing_position": "length", "throw": "length", "max_height": "length",
            "launch_speed": "speed", "landing_speed": "speed", "roll": None, "time": "time"}
# Break points for a normal factor: where q = value + k sd (as well as q's extrema)
LEVELS = (-9.0, -6.0, -4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0, 6.0, 9.0)
ROOT_2PI = math.sqrt(2.0 * math.pi)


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


def model_sd_of(value, where):
    """A length >= 0; a bare `0` (the number or the string) means none."""
    if isinstance(value, (int, float)) and not isinstance(value, bool) and value == 0:
        return 0.0
    if isinstance(value, str) and value.strip() == "0":
        return 0.0
    x = ev.length(value, where)
    if not x >= 0.0:
        raise ValueError(f"{where}: model_sd must be 0 or more")
    return x


def measured_of(entries, occ_id, plan):
    """An occupant's `measured:` list, SI: Records (quantity, kind normal: value, sd;
    kind range: low, high)."""
    if entries is None:
        return []
    if not isinstance(entries, list):
        raise ValueError(f"occupant {occ_id}: measured: expected a list")
    out = []
    for k, m in enumerate(entries):
        where = f"occupant {occ_id}: measured[{k}]"
        if not isinstance(m, dict):
            raise ValueError(f"{where}: expected a mapping")
        unknown = set(m) - {"quantity", "value", "sd", "range", "because"}
        if unknown:
            raise ValueError(f"{where}: unknown keys {sorted(unknown)}")
        quantity = str(m.get("quantity", "")).strip()
        if quantity not in MEASURED:
            raise ValueError(f"{where}: quantity `{quantity}`")
        if quantity == "landing_position" and plan:
            raise ValueError(f"{where}: landing_position needs a rest position along the path")
        if m.get("because") is not None and not isinstance(m["because"], str):
            raise ValueError(f"{where}: because: expected text")
        dim = MEASURED[quantity]

        def convert(x, w):
            return ev.rolls(x, w) if dim is None else ev.dimensional(x, dim, w)

        normal = "value" in m or "sd" in m
        if normal == ("range" in m):
            raise ValueError(f"{where}: give either value and sd, or range")
        if normal:
            if m.get("value") is None or m.get("sd") is None:
                raise ValueError(f"{where}: value and sd go together")
            value, sd = convert(m["value"], f"{where}.value"), convert(m["sd"], f"{where}.sd")
            if not sd > 0.0:
                raise ValueError(f"{where}: sd must be above 0")
            out.append(Record(quantity=quantity, kind="normal", value=value, sd=sd))
        else:
            r = m["range"]
            if not isinstance(r, list) or len(r) != 2:
                raise ValueError(f"{where}: range: [low, high]")
            low, high = convert(r[0], f"{where}.range[0]"), convert(r[1], f"{where}.range[1]")
            if low > high:
                raise ValueError(f"{where}: range: low above high")
            out.append(Record(quantity=quantity, kind="range", low=low, high=high))
    return out


def parse_case(text):
    """The case (evidence_cases.load_case) with, per occupant, rest_sd, model_sd,
    the combined sigma, the prior and the measurements."""
    case = ev.load_case(_Text(text))
    raw = yaml.safe_load(text)
    units = str(raw.get("units", "us")).strip()
    unc = raw.get("uncertainty") or {}
    prior = str(unc.get("prior", "time")).strip()
    if prior not in ("time", "roll"):
        raise ValueError(f"uncertainty.prior: `{prior}`")
    case_sd = (ev.length(unc["rest_sd"], "uncertainty.rest_sd")
               if unc.get("rest_sd") is not None else None)
    case_model = (model_sd_of(unc["model_sd"], "uncertainty.model_sd")
                  if unc.get("model_sd") is not None else None)
    for occ, o in zip(case.occupants, raw["occupants"]):
        if o.get("rest_sd") is not None:
            occ.rest_sd = ev.length(o["rest_sd"], "rest_sd")
        elif case_sd is not None:
            occ.rest_sd = case_sd
        else:
            occ.rest_sd = DEFAULT_SD
        if not occ.rest_sd > 0.0:
            raise ValueError(f"occupant {occ.id}: rest_sd must be above 0")
        if o.get("model_sd") is not None:
            occ.model_sd = model_sd_of(o["model_sd"], f"occupant {occ.id}: model_sd")
        elif case_model is not None:
            occ.model_sd = case_model
        else:
            # the built-in default is the Rust code's; the oracle never relies on it
            raise ValueError(f"occupant {occ.id}: no model_sd (occupant or uncertainty)")
        occ.sigma = math.sqrt(occ.rest_sd ** 2 + occ.model_sd ** 2)
        occ.prior = prior
        occ.measured = measured_of(o.get("measured"), occ.id, occ.plan)
    case.units = units
    case.curvature = case.heading_change / case.roll_distance
    return case


def normal_factor(m, q):
    """exp(-(q - value)^2 / 2 sd^2) / (sd sqrt(2 pi)), SI."""
    z = (q - m.value) / m.sd
    return np.exp(-0.5 * z * z) / (m.sd * ROOT_2PI)


def scalar_quantities(e):
    """The measured quantities of an evidence_cases.eject record, SI."""
    return {"landing_position": e.land_x, "throw": e.throw, "max_height": e.max_height,
            "launch_speed": math.hypot(e.vx, e.vz),
            "landing_speed": math.hypot(e.land_vx, e.land_vz), "roll": e.roll, "time": e.t}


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
        self.normals = [m for m in occ.measured if m.kind == "normal"]
        self.ranges = [m for m in occ.measured if m.kind == "range"]
        # False: the density before the run-over widening (sigma everywhere), for the
        # self-test that a point without flagged times is unchanged bit for bit
        self.run_over = True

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
        # the measured quantities (`measured:`), SI
        quantities = {"landing_position": land_x, "throw": throw, "max_height": h,
                      "launch_speed": d_sqrt(vx * vx + vz * vz),
                      "landing_speed": d_sqrt(vx * vx + land_vz * land_vz),  # eq. 15: v_x
                      "roll": theta / TAU, "time": t}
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
                      dslide=slide.d,
                      px=px, py=py, ux=ux, uy=uy,
                      q={k: x.v for k, x in quantities.items()},
                      dq={k: x.d for k, x in quantities.items()})

    def factors(self, st):
        """The product of the normal factors of `measured:` (1 without any)."""
        out = np.ones_like(st.s)
        for m in self.normals:
            out = out * normal_factor(m, st.q[m.quantity])
        return out

    def factor_scale(self):
        """The product of the normal factors' peak heights."""
        return math.prod(1.0 / (m.sd * ROOT_2PI) for m in self.normals)

    def weight(self, st):
        """pi(t) dt/ds: the prior per unit s."""
        if self.occ.prior == "time":
            density = np.full_like(st.s, 1.0 / self.T)
        else:
            density = st.omega / self.case.total_roll
        return density * (2.0 * self.T * st.s)

    # -- the run-over flag (evidence_cases.reasons, token RunOver) and the widened sigma
    def flagged(self, st):
        """cg_x - r <= rest < d_roll + r, rest the documented rest position along the
        path, or for a plan rest position the predicted rest x_rest."""
        rest = st.rest_x if self.occ.plan else self.occ.rest[0]
        out = ((st.cg_x - self.radius <= rest)
               & (rest < self.case.roll_distance + self.radius))
        return np.broadcast_to(out, st.s.shape)

    def flag_at(self, s):
        return self.flagged(self.state(s))

    def sigma_eff(self, st):
        """sqrt(sigma^2 + slide^2) where the run-over flag holds, sigma elsewhere."""
        if not self.run_over:
            return np.full(st.s.shape, self.sigma)
        return np.where(self.flagged(st), np.hypot(self.sigma, st.slide), self.sigma)

    def density(self, st):
        """g(t) dt/ds without keep: pi N(F; 0, sigma_eff) prod f_i, per unit s."""
        if self.run_over:
            sd = self.sigma_eff(st)
        else:  # the computation as it was before the run-over widening
            sd = self.sigma
        norm = 1.0 / (sd * math.sqrt(2.0 * math.pi))
        return self.weight(st) * np.exp(-0.5 * (st.F / sd) ** 2) * norm * self.factors(st)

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
        for m in self.ranges:  # `measured:` ranges, inclusive
            q = st.q[m.quantity]
            out |= (q < m.low) | (q > m.high)
        return out

    def keep_at(self, s):
        return ~self.excluded(self.state(s))

    # -- the scalar rules of evidence_cases, for confirmation
    def scalar(self, s):
        t = self.T * s * s
        e = ev.eject(self.veh, self.phi, self.radius, self.friction, t)
        return e, ev.rest_miss(e, self.occ, self.kappa)

    def scalar_tokens(self, s):
        e, f = self.scalar(s)
        direction = ev.direction_error(e, self.occ, self.kappa)
        return e, f, ev.reasons(self.case, self.occ, self.radius, e, direction)

    def scalar_kept(self, s):
        e, _, tokens = self.scalar_tokens(s)
        q = scalar_quantities(e)
        return (all(token == "RunOver" for token in tokens)
                and all(m.low <= q[m.quantity] <= m.high for m in self.ranges))

    def scalar_flag(self, s):
        return "RunOver" in self.scalar_tokens(s)[2]

    def scalar_all(self, s):
        """(kept, flagged, g(t) per unit t) from evidence_cases alone:
        g = pi(t) N(F; 0, sd) prod f_i keep(t), sd = sqrt(sigma^2 + slide^2) where
        reasons() gives RunOver, else sigma."""
        e, f, tokens = self.scalar_tokens(s)
        q = scalar_quantities(e)
        flag = "RunOver" in tokens
        kept = (all(token == "RunOver" for token in tokens)
                and all(m.low <= q[m.quantity] <= m.high for m in self.ranges))
        if not kept:
            return kept, flag, 0.0
        sd = math.sqrt(self.sigma ** 2 + e.slide ** 2) if flag else self.sigma
        if self.occ.prior == "time":
            prior = 1.0 / self.T
        else:
            rate = ev.eq5_roll_rate(self.veh.peak_rate, e.t, self.T)
            prior = rate / self.case.total_roll
        value = prior * math.exp(-0.5 * (f / sd) ** 2) / (sd * ROOT_2PI)
        for m in self.normals:
            value *= math.exp(-0.5 * ((q[m.quantity] - m.value) / m.sd) ** 2) / (m.sd * ROOT_2PI)
        return kept, flag, value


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


def integrate(fun, a, b, tol_abs, extra=0):
    """Composite 16-point Gauss-Legendre, panels doubled from 16 until two agree
    (then `extra` more doublings, for the self-test)."""
    panels = 16
    previous = gauss_legendre(fun, a, b, panels)
    while True:
        panels *= 2
        current = gauss_legendre(fun, a, b, panels)
        if abs(current - previous) <= max(tol_abs, QUAD_REL * abs(current)):
            for _ in range(extra):
                panels *= 2
                current = gauss_legendre(fun, a, b, panels)
            return current, panels
        if panels >= 1 << 15:
            raise RuntimeError(f"quadrature did not converge on [{a}, {b}]")
        previous = current


def rev_of(point, rel):
    boundary = 225.0 * DEG
    return (math.floor((rel - boundary) / TAU)
            - math.floor((point.phi - boundary) / TAU) + 1)


def factor_breaks(point, s, st):
    """For each normal factor: the extrema of its quantity q (sign changes of dq/ds)
    and where q = value + k sd, k in LEVELS, each bisected.  Between two of them q is
    monotone and the factor's exponent changes by at most the step between levels."""
    out = []
    for m in point.normals:
        name = m.quantity
        q, dq = st.q[name], st.dq[name]
        sign = np.sign(dq)
        out += list(s[sign == 0.0])
        idx = np.nonzero(sign[:-1] * sign[1:] < 0.0)[0]
        if len(idx):
            lo_sign = sign[idx]
            lo, hi = bisect(s[idx], s[idx + 1],
                            lambda x: np.sign(point.state(x).dq[name]) == lo_sign)
            out += list(hi)
        for k in LEVELS:
            level = m.value + k * m.sd
            above = q > level
            idx = np.nonzero(above[:-1] != above[1:])[0]
            if len(idx):
                lo_above = above[idx]
                lo, hi = bisect(s[idx], s[idx + 1],
                                lambda x: (point.state(x).q[name] > level) == lo_above)
                out += list(hi)
    return out


def run_over_breaks(point, s, st):
    """The switches of the run-over flag (bisected, and confirmed with
    evidence_cases.reasons 1e-9 on either side), and, where the flag holds, the
    extrema of the slide and the points where sigma_eff = sigma 2^(k/2), k = 1, 2, ...
    (|slide| = sigma sqrt(2^k - 1)): on each flagged piece sigma_eff is monotone and
    varies by a factor sqrt(2) at most.  Nothing without a flagged grid sample or
    switch, or with point.run_over False."""
    if not point.run_over:
        return [], [], False
    flag = point.flagged(st)
    switches = []
    idx = np.nonzero(flag[:-1] != flag[1:])[0]
    if len(idx):
        lo_flag = flag[idx]
        lo, hi = bisect(s[idx], s[idx + 1], lambda x: point.flag_at(x) == lo_flag)
        switches = list(hi)
        for a, b, f_lo in zip(lo, hi, lo_flag):  # confirm with evidence_cases itself
            left, right = max(a - 1e-9, 0.0), min(b + 1e-9, 1.0)
            if point.scalar_flag(left) != bool(f_lo) or point.scalar_flag(right) == bool(f_lo):
                raise RuntimeError(f"run-over switch at s = {b}: vectorized flag disagrees "
                                   "with evidence_cases.reasons")
    if not flag.any():
        return switches, [], bool(switches)
    candidates = []
    sign = np.sign(st.dslide)
    idx = np.nonzero(sign[:-1] * sign[1:] < 0.0)[0]
    if len(idx):
        lo_sign = sign[idx]
        lo, hi = bisect(s[idx], s[idx + 1],
                        lambda x: np.sign(point.state(x).dslide) == lo_sign)
        candidates += list(hi)
    slide = np.abs(st.slide)
    top = float(np.max(slide[flag])) if flag.any() else 0.0
    k = 1
    while True:
        level = point.sigma * math.sqrt(2.0 ** k - 1.0)
        if level > top * 1.01 + 1e-300 and k > 1:
            break
        above = slide > level
        idx = np.nonzero(above[:-1] != above[1:])[0]
        if len(idx):
            lo_above = above[idx]
            lo, hi = bisect(s[idx], s[idx + 1],
                            lambda x: (np.abs(point.state(x).slide) > level) == lo_above)
            candidates += list(hi)
        k += 1
    if candidates:
        c = np.array(candidates)
        candidates = list(c[point.flag_at(c)])
    return switches, candidates, True


def solve(point, grid=GRID, diagnose=False, extra=0):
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

    # 3b. the run-over flag: its switches, and where it holds the slide's extrema and
    # the levels of sigma_eff
    flag_switches, flag_levels, any_flag = run_over_breaks(point, s, st)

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
            flag = bool(point.flag_at(np.array([s_root]))[0]) and point.run_over
            roots.append(Record(s=float(s_root), t=point.T * s_root * s_root,
                                scenario=runs[j].name, kept=kept, run=j, flagged=flag))

    # 5. pieces, clipped to |F| <= CUT sigma (CUT times the piece's largest sigma_eff
    # where the run-over flag holds), integrated
    levels = factor_breaks(point, s, st)
    breaks = np.unique(np.clip(np.array(bounds + kinks + switches + levels + flag_switches
                                        + flag_levels), 0.0, 1.0))
    a_all, b_all = breaks[:-1], breaks[1:]
    mids = 0.5 * (a_all + b_all)
    keep_mid = point.keep_at(mids)
    run_of = np.searchsorted(np.array(extrema), mids)
    st_a, st_b = point.state(a_all), point.state(b_all)
    fa, fb = st_a.F, st_b.F
    if any_flag:
        flag_mid = point.flag_at(mids)
        # sigma_eff is monotone on a flagged piece: its largest value is at an end
        wide = np.maximum(np.hypot(sigma, st_a.slide), np.hypot(sigma, st_b.slide))
        sd_piece = np.where(flag_mid, wide, sigma)
    else:
        flag_mid = np.zeros(mids.shape, dtype=bool)
        sd_piece = np.full(mids.shape, sigma)
    cut_piece = CUT * sd_piece
    far = ((fa > cut_piece) & (fb > cut_piece)) | ((fa < -cut_piece) & (fb < -cut_piece))
    use = keep_mid & ~far
    a_use, b_use = a_all[use].copy(), b_all[use].copy()
    fa_u, fb_u, cut_u = fa[use], fb[use], cut_piece[use]
    for ends, f_end, other in ((a_use, fa_u, b_use), (b_use, fb_u, a_use)):
        clip = np.abs(f_end) > cut_u
        if clip.any():
            target = np.sign(f_end[clip]) * cut_u[clip]
            lo, hi = bisect(ends[clip], other[clip],
                            lambda x: point.state(x).F * np.sign(target) > np.abs(target))
            ends[clip] = hi  # the side within the cut

    def density(x):
        return point.density(point.state(x))

    masses, pieces, flagged_pieces, max_panels = {}, [], [], 0
    tol_abs = QUAD_ABS_SIGMA / sigma * point.factor_scale()
    for a, b, j, fl in zip(a_use, b_use, run_of[use], flag_mid[use]):
        if not b > a:
            continue
        value, panels = integrate(density, a, b, tol_abs, extra)
        max_panels = max(max_panels, panels)
        pieces.append(value)
        if fl:
            flagged_pieces.append(value)
        masses[runs[j].name] = masses.get(runs[j].name, 0.0) + value
    order = {run.name: i for i, run in enumerate(runs)}
    masses = {k: v for k, v in sorted(masses.items(), key=lambda kv: order[kv[0]]) if v > 0.0}
    total = math.fsum(pieces)
    kept_roots = list(dict.fromkeys(r.scenario for r in roots if r.kept))
    result = Record(total=total, masses=masses, kept_roots=kept_roots, roots=roots,
                    runs=runs, extrema=extrema, switches=switches, kinks=kinks,
                    levels=levels, max_panels=max_panels, flag_switches=flag_switches,
                    flag_levels=flag_levels, any_flag=any_flag,
                    run_over=math.fsum(flagged_pieces))
    if diagnose:
        result.margins = margins(point, result, at_bounds, a_all, b_all, fa, fb, keep_mid,
                                 run_of, sd_piece)
    return result


def margins(point, res, at_bounds, a_all, b_all, fa, fb, keep_mid, run_of, sd_piece):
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
    # (in the piece's sigma_eff where the run-over flag holds: the cut's unit there)
    closest = {}
    for a, b, f1, f2, k, j, sd in zip(a_all, b_all, fa, fb, keep_mid, run_of, sd_piece):
        if not k:
            continue
        d = 0.0 if f1 * f2 <= 0.0 else min(abs(f1), abs(f2))
        name = res.runs[j].name
        closest[name] = min(closest.get(name, math.inf), d / sd)
    m.cut_margin = min((abs(c - CUT) for c in closest.values()), default=math.inf)
    m.closest_sigma = closest
    # for information (not a reason to redraw: the masses are continuous there): how
    # close the roots come to a run-over switch, and the switches to one another
    fl_t = T * np.array(res.flag_switches) ** 2
    m.root_flag_s = min((float(np.min(np.abs(fl_t - r.t))) for r in res.roots),
                        default=math.inf) if len(fl_t) else math.inf
    fl = np.array(res.flag_switches)
    m.flag_gap = float(np.min(np.diff(fl))) if len(fl) > 1 else math.inf
    return m


def point_json(point, res):
    return {"drag_factor": point.drag, "launch_radius_m": point.radius,
            "slide_friction": point.friction,
            "total_mass_per_m": res.total, "run_over_mass_per_m": res.run_over,
            "masses_per_m": res.masses,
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


# Occupant keys: kind (where the rest position goes), rest_sd and model_sd (written as
# given), along (a rest position along a curving path), measured: [(quantity, how)]
# with how "normal" (value and sd) or "range" (see place_measured).
RECIPES = [
    # 1: straight, glazing by roll, case and occupant rest_sd; landing position and
    #    launch speed measured
    dict(units="us", path="straight", rolls="4", prior="time", case_sd="1.5 ft",
         model_sd="0.5 m", gravity="32.2 ft/s^2",
         occupants=[dict(id="1L", side="leading", rest_sd="0.4 m", kind="reach",
                         measured=[("landing_position", "normal"),
                                   ("launch_speed", "normal")]),
                    dict(id="1R", side="trailing", portal="right front window",
                         kind="near-below")],
         glazing=[("right front window", "roll")]),
    # 2: SI, min_roll 0, forward release only, roll prior, default rest_sd, no model
    #    error but the passenger's own; a roll range and a throw
    dict(units="si", path="straight", rolls="3 rolls", prior="roll", min_roll="0",
         model_sd="0", forward_release_only=True,
         occupants=[dict(id="driver", side="leading", kind="near-below",
                         measured=[("roll", "range")]),
                    dict(id="passenger", side="trailing", kind="reach", model_sd="30 cm",
                         measured=[("throw", "normal")])]),
    # 3: curving path, plan rest positions, glazing by time, default rest_sd (1 ft);
    #    a launch-speed range; 2L without model error
    dict(units="us", path="curve", heading=(15.0, 30.0), rolls="3", prior="time",
         model_sd="2 ft",
         occupants=[dict(id="1L", side="leading", kind="reach",
                         measured=[("launch_speed", "range")]),
                    dict(id="2L", side="leading", portal="left rear window",
                         kind="near-below", model_sd="0")],
         glazing=[("left rear window", "time")]),
    # 4: SI curving to the right, obstacle, throw constraint, occupant rest_sd
    dict(units="si", path="curve", heading=(-20.0, -10.0), rolls="2", prior="roll",
         model_sd="1.2 m", obstacle=True,
         occupants=[dict(id="1R", side="trailing", rest_sd="0.4 m", kind="reach",
                         constraint=("throw", "max")),
                    dict(id="2R", side="trailing", kind="near-above", model_sd="0.2 m")]),
    # 5: obstacle, max_height constraint, launch up; landing position and a
    #    max_height range
    dict(units="us", path="straight", rolls="2 rolls", prior="time", case_sd="2 ft",
         model_sd="0 ft", obstacle=True,
         occupants=[dict(id="1L", side="leading", launch="up", kind="reach",
                         measured=[("landing_position", "normal"),
                                   ("max_height", "range")]),
                    dict(id="3L", side="leading", kind="near-below",
                         constraint=("max_height", "max"))]),
    # 6: SI, 3.5 rolls, glazing by roll and by time, min_roll 0.5, roll prior;
    #    landing speed and roll measured
    dict(units="si", path="straight", rolls="3.5", prior="roll", case_sd="50 cm",
         model_sd="0.5 m", min_roll="0.5 rolls", gravity="9.81 m/s^2",
         occupants=[dict(id="driver", side="leading", portal="left front window",
                         kind="reach", measured=[("landing_speed", "normal"),
                                                 ("roll", "normal")]),
                    dict(id="rear right", side="trailing", portal="right rear window",
                         kind="near-below")],
         glazing=[("left front window", "roll"), ("right rear window", "time")]),
    # 7: curving 4 rolls, forward release only and launch up, roll prior
    dict(units="us", path="curve", heading=(25.0, 35.0), rolls="4", prior="roll",
         model_sd="2 ft", forward_release_only=True,
         occupants=[dict(id="1L", side="leading", launch="up", kind="reach"),
                    dict(id="1R", side="trailing", rest_sd="0.5 ft", model_sd="1 ft",
                         kind="near-below")]),
    # 8: no evidence: one rest position above the highest peak, one just below a
    #    peak; launch speed measured
    dict(units="us", path="straight", rolls="2.5", prior="time", model_sd="0",
         occupants=[dict(id="1L", side="leading", kind="near-below-global",
                         measured=[("launch_speed", "normal")]),
                    dict(id="2R", side="trailing", kind="near-above")]),
    # 9: SI, landing speed and time in air constraints, rest_sd in ft; a time range
    #    and a throw
    dict(units="si", path="straight", rolls="3", prior="time", case_sd="0.25 m",
         model_sd="1.2 m",
         occupants=[dict(id="A", side="leading", kind="reach",
                         constraint=("landing_speed", "min"), measured=[("time", "range")]),
                    dict(id="B", side="trailing", rest_sd="1 ft", model_sd="0",
                         kind="near-below", constraint=("time_in_air", "max"),
                         measured=[("throw", "normal")])]),
    # 10: curving to the right, obstacle, min_roll 0; 3R's rest position along the
    #     path, its landing position and throw measured
    dict(units="us", path="curve", heading=(-30.0, -20.0), rolls="3", prior="time",
         case_sd="1.2 ft", model_sd="0.5 m", obstacle=True, min_roll="0",
         occupants=[dict(id="1L", side="leading", kind="reach"),
                    dict(id="3R", side="trailing", kind="reach", along=True,
                         measured=[("landing_position", "normal"),
                                   ("throw", "normal")])]),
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
    if o.get("model_sd"):
        lines.append(f"    model_sd: {o['model_sd']}")
    if o.get("launch"):
        lines.append(f"    launch: {o['launch']}")
    if extra.get("constraint"):
        quantity, bound, text = extra["constraint"]
        lines += ["    constraints:",
                  f"      - {{quantity: {quantity}, {bound}: {text}, "
                  f"because: \"generated {bound} on {quantity}\"}}"]
    if extra.get("measured"):
        lines.append("    measured:")
        for m in extra["measured"]:
            lines.append(f"      - quantity: {m['quantity']}")
            if "range" in m:
                lines.append(f"        range: [{m['range'][0]}, {m['range'][1]}]")
            else:
                lines += [f"        value: {m['value']}", f"        sd: {m['sd']}"]
            if m.get("because"):
                lines.append(f"        because: {m['because']}")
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
    lines.append(f"  model_sd: {r['model_sd']}")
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
        occ.plan = recipe["path"] == "curve" and not o.get("along")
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
    # measurements from the posterior at the middle point, with all the evidence
    case = parse_case(case_yaml(d, number, v, extras))
    for o, occ, extra in zip(recipe["occupants"], case.occupants, extras):
        if o.get("measured"):
            extra["measured"] = place_measured(rng, d, case, occ, o["measured"])
            if extra["measured"] is None:
                return None
    return case_yaml(d, number, v, extras)


# sd ranges of the normal factors drawn, SI
SD_DRAWN = {"landing_position": (2.0 * ev.FOOT, 5.0 * ev.FOOT),
            "throw": (2.0 * ev.FOOT, 5.0 * ev.FOOT), "max_height": (0.1, 0.3),
            "launch_speed": (1.0 * ev.MPH, 3.0 * ev.MPH),
            "landing_speed": (1.0 * ev.MPH, 3.0 * ev.MPH), "roll": (0.05, 0.15),
            "time": (0.03, 0.1)}


def quantity_text(d, quantity, x):
    """A measured value written in the case's units (4 significant places or so)."""
    dim = MEASURED[quantity]
    if dim == "length":
        return d.length(x, 4 if d.si else 2)
    if dim == "speed":
        return f"{fmt(x / ev.KMH, 2)} km/h" if d.si else f"{fmt(x / ev.MPH, 2)} mph"
    if dim == "time":
        return f"{fmt(x, 4)} s"
    return fmt(x, 4)


def place_measured(rng, d, case, occ, wanted):
    """`measured:` entries (text, as written) for one occupant.  Normal factors: one
    ejection time s0 drawn from the posterior at the middle point (with the evidence),
    each value q(s0) + up to 0.7 sd.  Ranges, drawn from the posterior with those
    factors, cut through it: roll [q(u1), q(u2)]; time [0 s, q(u2)]; max_height and
    speeds [0, q(u)], u1, u2, u posterior quantiles."""
    point = Point(case, occ, middle(case.drag_factor), middle(occ.launch_radius),
                  middle(occ.slide_friction))
    s = np.linspace(0.0, 1.0, 20001)

    def quantile_state(u):
        st = point.state(s)
        # without the run-over widening, as before it: the cases drawn stay the same
        g = (point.weight(st) * np.exp(-0.5 * (st.F / point.sigma) ** 2)
             * point.factors(st) * ~point.excluded(st))
        c = np.cumsum(g)
        if not c[-1] > 0.0:
            return None, st
        return int(np.searchsorted(c, u * c[-1])), st

    out = []
    i0, st = quantile_state(uniform(rng, 0.1, 0.9))
    if i0 is None:
        return None
    for quantity, how in wanted:
        if how != "normal":
            continue
        sd = uniform(rng, *SD_DRAWN[quantity])
        value = float(st.q[quantity][i0]) + uniform(rng, -0.7, 0.7) * sd
        out.append({"quantity": quantity, "value": quantity_text(d, quantity, value),
                    "sd": quantity_text(d, quantity, sd)})
    occ.measured = measured_of(out, occ.id, occ.plan)
    point = Point(case, occ, point.drag, point.radius, point.friction)
    for quantity, how in wanted:
        if how != "range":
            continue
        u1, u2 = sorted((uniform(rng, 0.15, 0.45), uniform(rng, 0.55, 0.85)))
        i1, st = quantile_state(u1)
        i2, _ = quantile_state(u2)
        if i1 is None:
            return None
        q = st.q[quantity]
        if quantity == "roll":
            low, high = fmt(float(q[i1]), 4), fmt(float(q[i2]), 4)
        elif quantity == "time":
            low, high = "0 s", quantity_text(d, quantity, float(q[i2]))
        else:
            low = "0 m" if d.si else "0 ft"
            if quantity.endswith("speed"):
                low = "0 km/h" if d.si else "0 mph"
            high = quantity_text(d, quantity, float(q[i1 if rng.random() < 0.5 else i2]))
        out.append({"quantity": quantity, "range": (low, high),
                    "because": f"\"generated range on {quantity}\""})
    return out


def acceptable(case, results):
    """Margins that keep every number away from a discontinuity (for the Rust test)."""
    for occ, points in zip(case.occupants, results):
        for point, res in points:
            m = res.margins
            if (m.min_abs_F_bounds < 1e-3 or m.peak_boundary_deg < 2.0
                    or m.root_switch_s < 1e-4 or m.extremum_gap < 2e-3
                    or m.switch_gap < 5e-4 or m.cut_margin < 0.5):
                return f"{occ.id}: margins {vars(m)}"
            if res.total > 0.0 and res.total < 1e-6 * point.factor_scale():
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
    if not run_over_enough(cases):
        raise SystemExit("fewer than 3 cases with run-over mass or 2 without a flagged time")
    return cases


def measured_json(m):
    if m.kind == "normal":
        return {"quantity": m.quantity, "value": m.value, "sd": m.sd}
    return {"quantity": m.quantity, "low": m.low, "high": m.high}


def to_json(cases):
    doc = {"generated_by": "tests/oracle/posterior_cases.py",
           "description": "posterior scenario masses of randomized cases: 1/m, times "
                          "1/(SI unit of the quantity) per normal factor of `measured:` "
                          "(measured_si: those factors and ranges in SI: m, m/s, s, "
                          "revolutions); run_over_mass_per_m: the part of "
                          "total_mass_per_m from ejection times with the run-over flag, "
                          "where the rest factor's sd is sqrt(sigma^2 + slide^2); see the "
                          "script's docstring",
           "cut_sigma": CUT, "grid": GRID, "cases": []}
    for name, text, case, solved in cases:
        entry = {"name": name, "yaml": text, "occupants": []}
        for occ, pts in solved:
            entry["occupants"].append({"id": occ.id, "sigma_m": occ.sigma,
                                       "rest_sd_m": occ.rest_sd, "model_sd_m": occ.model_sd,
                                       "prior": occ.prior,
                                       "measured_si": [measured_json(m) for m in occ.measured],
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


def run_over_summary(cases):
    """Per case: the points with flagged times and the run-over share of M."""
    lines, with_mass, clear = [], 0, 0
    for name, _, _, solved in cases:
        pts = [(occ, r) for occ, ps in solved for _, r in ps]
        flagged = sum(r.any_flag for _, r in pts)
        massive = [(occ.id, r.run_over / r.total) for occ, r in pts
                   if r.total > 0.0 and r.run_over > 0.0]
        with_mass += bool(massive)
        clear += not flagged
        if not flagged:
            lines.append(f"{name}: no flagged time")
            continue
        per_occ = []
        for occ, _ in solved:
            shares = [x for i, x in massive if i == occ.id]
            if shares:
                lo, hi = (f"{100.0 * x:.6g} %" for x in (min(shares), max(shares)))
                span = lo if lo == hi else f"{lo} to {hi}"
                per_occ.append(f"{occ.id} {len(shares)} points, {span}")
        lines.append(f"{name}: {flagged} points flagged; run-over share of M: "
                     + ("; ".join(per_occ) if per_occ else "none"))
    return (f"  run-over: {with_mass} cases with run-over mass, {clear} without a flagged "
            f"time\n    " + "\n    ".join(lines))


def run_over_enough(cases):
    """At least 3 cases with run-over mass and 2 without a flagged time."""
    with_mass = sum(any(r.total > 0.0 and r.run_over > 0.0 for _, ps in s for _, r in ps)
                    for _, _, _, s in cases)
    clear = sum(not any(r.any_flag for _, ps in s for _, r in ps) for _, _, _, s in cases)
    return with_mass >= 3 and clear >= 2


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
    occs = [occ for _, _, _, s in cases for occ, _ in s]
    normal = sum(m.kind == "normal" for occ in occs for m in occ.measured)
    ranged = sum(m.kind == "range" for occ in occs for m in occ.measured)
    text += (f"; {sum(bool(o.measured) for o in occs)} occupants in "
             f"{sum(any(o.measured for o, _ in s) for _, _, _, s in cases)} cases with "
             f"measurements ({normal} normal factors, {ranged} ranges), model_sd from "
             f"{min(o.model_sd for o in occs):g} to {max(o.model_sd for o in occs):g} m")
    text += "\n" + run_over_summary(cases)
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
                 f"{CUT:g} sigma cut (sigma_eff where flagged); roots >= "
                 f"{min(m.root_flag_s for m in ms) * 1000:.2f} ms from a run-over switch "
                 f"and run-over switches >= {min(m.flag_gap for m in ms):.4f} apart in s "
                 f"(for information); smallest listed mass {lowest:.1e} M; M from "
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
  model_sd: 0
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
  model_sd: 0 m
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
    """Sum over kept roots of pi(t*) prod f_i(t*)/|F'(t*)| = w(s*) prod f_i/|dF/ds(s*)|,
    roots where the run-over flag holds left out (there sigma_eff >= |slide| does not
    go to 0: compare with M minus the run-over mass)."""
    total = 0.0
    for r in res.roots:
        st = point.state(np.array([r.s]))
        if r.kept and not r.flagged:
            total += float(point.weight(st)[0] * point.factors(st)[0] / abs(st.dF[0]))
    return total


def brute(point, with_keep, n=2_000_000, chunk=250_000, sub=2_000):
    """Midpoint sum of g over n cells uniform in s, and the part where the run-over
    flag holds.  Every cell next to a change of keep (with the evidence) or of the flag
    between neighbouring midpoints is summed again over `sub` sub-cells, so a step
    costs h/sub of its height, not h.  Returns (M, run-over part, steps)."""
    def parts(s):
        st = point.state(s)
        g = point.density(st)
        keep = ~point.excluded(st) if with_keep else np.ones(s.shape, dtype=bool)
        flag = (point.flagged(st) if point.run_over
                else np.zeros(s.shape, dtype=bool))
        return g, keep, flag

    values, kept, flags = [], [], []
    for start in range(0, n, chunk):
        g, keep, flag = parts((np.arange(start, min(start + chunk, n)) + 0.5) / n)
        values.append(g)
        kept.append(keep)
        flags.append(flag)
    g, keep, flag = np.concatenate(values), np.concatenate(kept), np.concatenate(flags)
    cells = np.zeros(n, dtype=bool)
    change = np.nonzero((keep[1:] != keep[:-1]) | (flag[1:] != flag[:-1]))[0]
    cells[change] = cells[change + 1] = True
    inner = keep & ~cells
    total = float(np.sum(np.where(inner, g, 0.0))) / n
    run_over = float(np.sum(np.where(inner & flag, g, 0.0))) / n
    for i in np.nonzero(cells)[0]:
        h, k, f = parts((i + (np.arange(sub) + 0.5) / sub) / n)
        total += float(np.sum(np.where(k, h, 0.0))) / (n * sub)
        run_over += float(np.sum(np.where(k & f, h, 0.0))) / (n * sub)
    return total, run_over, int(len(change))


PARSE_CASE = """units: {units}
vehicle:
  roll_distance: 100 ft
  rolls: 3
  drag_factor: 0.4
uncertainty:
  prior: time
{unc}
occupants:
  - id: A
    side: leading
    launch_radius: 50 in
    slide_friction: 0.6
    rest_position: {rest}
{occ}
"""


def unexcluded(p):
    """The point again without any exclusion (evidence or range); the flag stays."""
    free = Point(p.case, p.occ, p.drag, p.radius, p.friction)
    free.excluded = lambda st: np.zeros(st.s.shape, dtype=bool)
    free.scalar_kept = lambda s: True
    return free


def near_flag_switch(point, res, widths):
    """A root within `widths` of its width sigma/|dF/ds| from a run-over switch."""
    sw = np.array(res.flag_switches)
    if not len(sw):
        return False
    for r in res.roots:
        dF = abs(float(point.state(np.array([r.s])).dF[0]))
        if float(np.min(np.abs(sw - r.s))) < widths * point.sigma / dF:
            return True
    return False


def parsed(units="us", unc="", occ="", rest="150 ft"):
    case = parse_case(PARSE_CASE.format(units=units, unc=unc, occ=occ, rest=rest))
    return case.occupants[0]


def raises(**kw):
    try:
        parsed(**kw)
    except (ValueError, KeyError, TypeError):
        return True
    return False


def measurement_limit(point, m):
    """The sd -> 0 limit of M for the normal factor m: the sum over the roots s* of
    q_m(s) = value, kept, of w(s*) N(F(s*); sigma) (other factors)(s*) / |dq_m/ds(s*)|.
    None when a root is within 50 factor widths of a keep switch, an extremum or a
    kink of q_m, or near the 9 sigma cut of F."""
    s = np.linspace(0.0, 1.0, GRID)
    st = point.state(s)
    q = st.q[m.quantity] - m.value
    above = q > 0.0
    idx = np.nonzero(above[:-1] != above[1:])[0]
    if not len(idx):
        return 0.0, 0
    lo_above = above[idx]
    lo, hi = bisect(s[idx], s[idx + 1],
                    lambda x: (point.state(x).q[m.quantity] > m.value) == lo_above)
    res = solve(point)
    sign = np.sign(st.dq[m.quantity])
    turns = s[np.nonzero(sign[:-1] * sign[1:] <= 0.0)[0]]
    avoid = np.concatenate([np.array(res.switches), np.array(res.kinks),
                            np.array(res.flag_switches), turns, [0.0, 1.0]])
    others = [n for n in point.normals if n is not m]
    total = 0.0
    for root in hi:
        at = point.state(np.array([root]))
        width = m.sd / abs(at.dq[m.quantity][0])
        if np.min(np.abs(avoid - root)) < 50.0 * width:
            return None, 0
        sd = float(point.sigma_eff(at)[0])  # sigma widened where the run-over flag holds
        z = abs(at.F[0]) / sd
        if 8.0 < z < 10.0:
            return None, 0
        if z >= 10.0 or point.excluded(at)[0]:
            continue
        other = math.prod(float(normal_factor(n, at.q[n.quantity][0])) for n in others)
        total += (float(point.weight(at)[0]) * math.exp(-0.5 * z * z)
                  / (sd * ROOT_2PI) * other / abs(at.dq[m.quantity][0]))
    return total, len(hi)


def with_normal(point, old, new):
    """The point again with the normal factor `old` replaced by `new` (or added)."""
    p = Point(point.case, point.occ, point.drag, point.radius, point.friction)
    p.normals = [n for n in point.normals if n is not old] + [new]
    return p


def selftest_measured(cases, points):
    """The self-tests of model_sd and `measured:`."""
    ok = True

    # (h) rest_sd, model_sd and the combined sigma, as parsed
    foot = ev.FOOT
    checks = [
        ("si, no rest_sd: 1 ft", parsed("si", "  model_sd: 0").sigma == foot),
        ("us, no rest_sd: 1 ft", parsed("us", "  model_sd: 0 ft").sigma == foot),
        ("3 ft and 4 ft: 5 ft", abs(parsed("us", "  rest_sd: 3 ft\n  model_sd: 4 ft").sigma
                                    - 5 * foot) < 1e-15),
        ("occupant rest_sd 0.3 m, case model_sd 0.4 m: 0.5 m",
         abs(parsed("si", "  rest_sd: 2 m\n  model_sd: 0.4 m", "    rest_sd: 0.3 m").sigma
             - 0.5) < 1e-15),
        ("occupant model_sd 0 over the case's 2 m",
         parsed("si", "  model_sd: 2 m", "    model_sd: 0").sigma == foot),
        ("occupant model_sd 1.2 m over the case's 0",
         parsed("si", "  model_sd: 0", "    model_sd: 1.2 m").model_sd == 1.2),
        ("no model_sd anywhere: refused", raises(unc="  rest_sd: 1 ft")),
        ("model_sd without a unit: refused", raises(unc="  model_sd: 0.5")),
        ("negative model_sd: refused", raises(unc="  model_sd: -1 ft")),
    ]
    m = parsed("us", "  model_sd: 0", "    measured:\n"
               "      - {quantity: landing_position, value: 147 ft, sd: 3 ft}\n"
               "      - {quantity: launch_speed, range: [10 mph, 25 mph], because: seen}\n"
               "      - {quantity: roll, value: 1.9, sd: 0.1}\n"
               "      - {quantity: time, range: [0.5 s, 1200 ms]}").measured
    checks += [
        ("measured in SI", [(x.quantity, x.kind) for x in m] == [
            ("landing_position", "normal"), ("launch_speed", "range"), ("roll", "normal"),
            ("time", "range")] and abs(m[0].value - 147 * foot) < 1e-12
         and abs(m[0].sd - 3 * foot) < 1e-15 and abs(m[1].low - 10 * ev.MPH) < 1e-15
         and abs(m[1].high - 25 * ev.MPH) < 1e-14 and m[2].value == 1.9 and m[2].sd == 0.1
         and m[3].low == 0.5 and m[3].high == 1.2),
        ("range low above high: refused",
         raises(unc="  model_sd: 0", occ="    measured: [{quantity: roll, range: [2, 1]}]")),
        ("value and range both: refused",
         raises(unc="  model_sd: 0",
                occ="    measured: [{quantity: roll, value: 1, sd: 1, range: [0, 1]}]")),
        ("value without sd: refused",
         raises(unc="  model_sd: 0", occ="    measured: [{quantity: roll, value: 1}]")),
        ("sd 0: refused",
         raises(unc="  model_sd: 0", occ="    measured: [{quantity: roll, value: 1, sd: 0}]")),
        ("unknown quantity: refused",
         raises(unc="  model_sd: 0", occ="    measured: [{quantity: slide, value: 1 m, "
                "sd: 1 m}]")),
        ("landing_position with a plan rest position: refused",
         raises(unc="  model_sd: 0", rest="{x: 150 ft, y: 2 ft}",
                occ="    measured: [{quantity: landing_position, value: 1 m, sd: 1 m}]")),
    ]
    generated = [yaml.safe_load(text) for _, text, _, _ in cases]
    checks.append(("every generated case writes uncertainty.model_sd",
                   all("model_sd" in (g.get("uncertainty") or {}) for g in generated)))
    checks.append(("generated sigma = sqrt(rest_sd^2 + model_sd^2)",
                   all(occ.sigma == math.sqrt(occ.rest_sd ** 2 + occ.model_sd ** 2)
                       for _, _, c, _ in cases for occ in c.occupants)))
    bad = [name for name, good in checks if not good]
    ok &= not bad
    print(f"{'ok  ' if not bad else 'FAIL'} parsing: {len(checks) - len(bad)}/{len(checks)} "
          f"(default rest_sd 1 ft in both unit systems, sigma = sqrt(rest_sd^2 + model_sd^2), "
          f"occupant over case, no model_sd refused, measured: in SI){'; ' if bad else ''}"
          f"{'; '.join(bad)}")

    # (i) every normal factor integrates to 1 in its quantity
    worst, n = 0.0, 0
    for _, _, case, _ in cases:
        for occ in case.occupants:
            for m in occ.measured:
                if m.kind != "normal":
                    continue
                value, _ = integrate(lambda q: normal_factor(m, q), m.value - 12.0 * m.sd,
                                     m.value + 12.0 * m.sd, 1e-17)
                worst = max(worst, abs(value - 1.0))
                n += 1
    good = worst < 1e-12 and n >= 8
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} the {n} generated normal factors integrate to 1 "
          f"in their quantity: |integral - 1| <= {worst:.1e}")

    # (j) the delta limit in a measurement: sd -> 0 (1e-4 of the drawn sd, and half
    # that, Richardson), M -> sum over the roots of q = value of g/|dq/dt|; also a
    # `time` factor added to every other point (sd 1e-6 t_roll at t = 0.49 t_roll).
    # The factor is then far narrower than the grid's spacing: its quadrature rests
    # on the level break points alone
    t1 = time.perf_counter()
    worst, worst_r, n, roots = 0.0, 0.0, 0, 0
    for i, (occ, p, r) in enumerate(points):
        trials = [(m, 1e-4 * m.sd) for m in p.normals]
        if i % 2 == 0:
            trials.append((None, 1e-6 * p.T))
        for m, small in trials:
            if m is None:
                narrow = Record(quantity="time", kind="normal", value=0.49 * p.T, sd=small)
            else:
                narrow = Record(quantity=m.quantity, kind="normal", value=m.value, sd=small)
            pn = with_normal(p, m, narrow)
            want, k = measurement_limit(pn, narrow)
            if want is None or want < 1e-300:
                continue
            full = solve(pn).total
            half = solve(with_normal(pn, narrow, Record(quantity=narrow.quantity,
                                                         kind="normal", value=narrow.value,
                                                         sd=0.5 * small))).total
            worst = max(worst, abs(full - want) / want)
            worst_r = max(worst_r, abs((4.0 * half - full) / 3.0 - want) / want)
            n += 1
            roots += k
    good = worst < 1e-4 and worst_r < 1e-8 and n >= 40
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} delta limit in a measurement (sd -> 0): {n} factors "
          f"at {roots} roots of q = value, |M - sum g/|dq/dt|| / M <= {worst:.1e}; "
          f"extrapolated (O(sd^2) removed) <= {worst_r:.1e} ({time.perf_counter() - t1:.0f} s)")

    # (k) ranges wider than anything: the same masses, bit for bit.  Written into the
    # YAML of every case (in its units) and parsed again
    worst, bad, n = 0.0, 0, 0
    wide = {"landing_position": "1e6 ft", "throw": "1e6 ft", "max_height": "1e6 m",
            "launch_speed": "1e6 mph", "landing_speed": "1e6 km/h", "roll": "1e6",
            "time": "1e6 s"}
    for (_, text, case, solved) in cases:
        raw = yaml.safe_load(text)
        for o, occ in zip(raw["occupants"], case.occupants):
            o["measured"] = (o.get("measured") or []) + [
                {"quantity": k, "range": [f"-{v}", v]} for k, v in wide.items()
                if not (k == "landing_position" and occ.plan)]
        again = parse_case(yaml.safe_dump(raw, sort_keys=False))
        for occ2, (occ, pts) in zip(again.occupants, solved):
            for p, r in pts:
                r2 = solve(Point(again, occ2, p.drag, p.radius, p.friction))
                worst = max(worst, abs(r2.total - r.total) / r.total if r.total else r2.total)
                bad += r2.masses != r.masses or r2.kept_roots != r.kept_roots
                n += 1
    good = worst == 0.0 and bad == 0
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} ranges [-1e6, 1e6] on all 7 quantities: {n} points, "
          f"|dM|/M = {worst:.1e}, {bad} with other masses or kept roots")

    # (l) a range acts as the evidence rules do: time [x, 1e6 s] = glazing opened at x,
    # roll [r, 1e6] = min_roll r (r above the case's), bit for bit
    worst, bad, n = 0.0, 0, 0
    for occ, p, r in points[::2]:
        if p.case.glazing.get(occ.portal, ("open", None))[0] != "open":
            continue
        x = 0.3 * p.T
        roll = max(0.4 * p.case.total_roll / TAU, p.case.min_roll + 0.1)
        for rule in ("glazing", "min_roll"):
            ranged = Point(p.case, occ, p.drag, p.radius, p.friction)
            ruled_case = Record(**vars(p.case))
            ruled_occ = Record(**vars(occ))
            if rule == "glazing":
                ranged.ranges = ranged.ranges + [Record(quantity="time", kind="range",
                                                        low=x, high=1e6)]
                ruled_occ.portal = "test window"
                ruled_case.glazing = dict(p.case.glazing, **{"test window": ("time", x)})
            else:
                ranged.ranges = ranged.ranges + [Record(quantity="roll", kind="range",
                                                        low=roll, high=1e6)]
                ruled_case.min_roll = roll
            ruled = Point(ruled_case, ruled_occ, p.drag, p.radius, p.friction)
            a, b = solve(ranged), solve(ruled)
            worst = max(worst, abs(a.total - b.total) / b.total if b.total else a.total)
            bad += (a.masses != b.masses or a.kept_roots != b.kept_roots
                    or [x_.kept for x_ in a.roots] != [x_.kept for x_ in b.roots])
            n += 1
    good = worst == 0.0 and bad == 0 and n >= 40
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} a range is an exclusion: time [0.3 t_roll, 1e6 s] = "
          f"glazing by time, roll [r, 1e6] = min_roll r: {n} comparisons, |dM|/M = "
          f"{worst:.1e}, {bad} with other masses or kept roots")

    # (m) the quadrature has converged with the factors: one more doubling of every
    # piece's panels, and (in (e)) of the grid
    worst, n = 0.0, 0
    for occ, p, r in points:
        if r.total == 0.0:
            continue
        worst = max(worst, abs(solve(p, extra=1).total - r.total) / r.total)
        n += 1
    good = worst < 1e-7
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} panels doubled once more after convergence: {n} "
          f"points, |dM|/M <= {worst:.1e}")
    return ok


def selftest_run_over(cases, points):
    """The self-tests of the run-over widening (besides (a), (c), (d), (f), (f2))."""
    ok = True

    # (n) a point with no flagged time: the masses of the density before the run-over
    # widening (run_over False: sigma everywhere, no flag breaks), bit for bit; a point
    # with flagged times: the run-over mass is within M and the widening changes M
    same = bad = flagged = wrong = 0
    changes = []
    for occ, p, r in points:
        old = Point(p.case, occ, p.drag, p.radius, p.friction)
        old.run_over = False
        r0 = solve(old)
        if not r.any_flag:
            same += 1
            bad += (r0.total != r.total or r0.masses != r.masses or r.run_over != 0.0
                    or r0.kept_roots != r.kept_roots
                    or [(x.t, x.scenario, x.kept) for x in r0.roots]
                    != [(x.t, x.scenario, x.kept) for x in r.roots])
        else:
            flagged += 1
            wrong += (not 0.0 <= r.run_over <= r.total * (1.0 + 1e-15)
                      or r0.kept_roots != r.kept_roots
                      or [(x.t, x.scenario, x.kept) for x in r0.roots]
                      != [(x.t, x.scenario, x.kept) for x in r.roots])
            if r.run_over > 0.0:
                changes.append(abs(r.total - r0.total) / r.total)
    cases_flagged = sum(any(r.run_over > 0.0 for _, ps in s for _, r in ps)
                        for _, _, _, s in cases)
    cases_clear = sum(not any(r.any_flag for _, ps in s for _, r in ps)
                      for _, _, _, s in cases)
    good = (bad == 0 and wrong == 0 and same > 0 and cases_flagged >= 3 and cases_clear >= 2
            and min(changes, default=0.0) > 0.0)
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} run-over widening: {same} points without a flagged "
          f"time equal the density without the widening bit for bit ({bad} differ); "
          f"{flagged} with flagged times: run-over mass within M, the same roots and kept "
          f"roots ({wrong} not), M changed by {min(changes, default=0):.1e} to "
          f"{max(changes, default=0):.1e} relative where the run-over mass > 0; "
          f"{cases_flagged} cases with run-over mass, {cases_clear} without a flagged time")
    return ok


def selftest():
    ok = True
    t0 = time.perf_counter()
    cases = recompute(json.loads(OUTPUT.read_text())) if OUTPUT.exists() else generate(False)
    points = [(occ, p, r) for _, _, _, s in cases for occ, ps in s for p, r in ps]

    # (a) the NumPy model and rules against evidence_cases
    rng = np.random.default_rng(1)
    worst_f = worst_d = worst_q = worst_dq = worst_g = 0.0
    keep_bad = keep_n = flag_bad = flag_n = flag_kept = 0
    for occ, p, r in points[::6]:
        s = np.concatenate([rng.random(300), [0.0, 1.0]])
        st = p.state(s)
        for k, sk in enumerate(s):
            e, f = p.scalar(float(sk))
            worst_f = max(worst_f, abs(f - st.F[k]))
            for name, value in scalar_quantities(e).items():
                worst_q = max(worst_q, abs(value - st.q[name][k]) / (1.0 + abs(value)))
        h = 1e-6
        inner = np.clip(s, 2e-6, 1 - 2e-6)
        up, down, mid = p.state(inner + h), p.state(inner - h), p.state(inner)
        fd = (up.F - down.F) / (2 * h)
        worst_d = max(worst_d, float(np.max(np.abs(fd - mid.dF) / (1.0 + np.abs(mid.dF)))))
        for name in MEASURED:
            fd = (up.q[name] - down.q[name]) / (2 * h)
            d = mid.dq[name]
            worst_dq = max(worst_dq, float(np.max(np.abs(fd - d) / (1.0 + np.abs(d)))))
        excl, flag = p.excluded(st), p.flagged(st)
        g = p.density(st) * ~excl
        for k in range(0, len(s), 6):
            kept, flagged, value = p.scalar_all(float(s[k]))
            keep_n += 1
            keep_bad += kept == bool(excl[k])
            flag_bad += flagged != bool(flag[k])
            flag_n += flagged
            flag_kept += flagged and value > 1e-250
            want = value * 2.0 * p.T * s[k]  # per unit s
            if max(want, g[k]) > 1e-250:
                worst_g = max(worst_g, abs(want - g[k]) / max(want, g[k]))
    good = (worst_f < 1e-9 and worst_d < 1e-5 and worst_q < 1e-12 and worst_dq < 1e-5
            and keep_bad == 0 and flag_bad == 0 and worst_g < 1e-9 and flag_kept >= 50)
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} model: |F - rest_miss| <= {worst_f:.1e} m, "
          f"dF/ds vs central difference <= {worst_d:.1e} (relative); the 7 measured "
          f"quantities vs evidence_cases.eject <= {worst_q:.1e} (relative), their d/ds vs "
          f"central differences <= {worst_dq:.1e}; keep (evidence_cases.reasons and the "
          f"measured ranges) {keep_n - keep_bad}/{keep_n} agree; the run-over flag "
          f"(RunOver) {keep_n - flag_bad}/{keep_n} agree ({flag_n} flagged); g(t) vs a "
          f"scalar g from evidence_cases alone (sigma_eff where RunOver) <= {worst_g:.1e} "
          f"relative ({flag_kept} flagged and kept with g > 0)")

    # (b) the priors integrate to 1
    worst = 0.0
    for occ, p, r in points[::6]:
        value, _ = integrate(lambda x: p.weight(p.state(x)), 0.0, 1.0, 1e-16)
        worst = max(worst, abs(value - 1.0))
    good = worst < 1e-12
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} priors: |integral of pi dt - 1| <= {worst:.1e}")

    # (c) delta limit; where the run-over flag holds sigma_eff >= |slide| does not go
    # to 0, so the run-over mass is left out of M and the flagged roots out of the sum
    worst, worst_r, n, flagged_pts = 0.0, 0.0, 0, 0
    for text in DELTA_CASES:
        case = parse_case(text)
        for occ in case.occupants:
            for q in [(f, r, m) for f in case.drag_factor for r in occ.launch_radius
                      for m in occ.slide_friction]:
                p = Point(case, occ, *q)
                res = solve(p, diagnose=True)
                if (not res.roots or res.margins.min_abs_F_bounds < 100 * p.sigma
                        or near_flag_switch(p, res, 40.0)):
                    continue
                want = delta_limit(p, res)
                if want == 0.0:
                    continue
                # without the run-over part (sigma_eff >= |slide| there)
                worst = max(worst, abs(res.total - res.run_over - want) / want)
                flagged_pts += res.run_over > 0.0
                # the error is the O(sigma^2) Laplace term: Richardson removes it
                p.sigma = 0.005 * ev.FOOT
                r_half = solve(p)
                half, full = r_half.total - r_half.run_over, res.total - res.run_over
                worst_r = max(worst_r, abs((4.0 * half - full) / 3.0 - want) / want)
                n += 1
    good = worst < 1e-4 and worst_r < 1e-8 and n >= 8
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} delta limit (sigma = 0.01 ft, no evidence): "
          f"{n} points ({flagged_pts} with run-over mass, left out of M), "
          f"|M - sum pi/|F'|| / M <= {worst:.1e}; extrapolated from 0.01 ft and "
          f"0.005 ft (O(sigma^2) removed): <= {worst_r:.1e}")

    # (d) the generated points with sigma = 0.01 ft, where their margins allow
    worst, n, flagged_pts = 0.0, 0, 0
    for occ, p0, r0 in points:
        p = Point(p0.case, occ, p0.drag, p0.radius, p0.friction)
        p.sigma = 0.01 * ev.FOOT
        res = solve(p, diagnose=True)
        m = res.margins
        if not res.roots or m.min_abs_F_bounds < 100 * p.sigma:
            continue
        widths = [p.sigma / abs(p.state(np.array([x.s])).dF[0]) for x in res.roots]
        sw = np.array(res.switches + res.flag_switches)
        if len(sw) and min(float(np.min(np.abs(sw - x.s))) for x in res.roots) < 40 * max(widths):
            continue
        want = delta_limit(p, res)
        rest = res.total - res.run_over  # the run-over part left out
        if want == 0.0:
            good_pt = rest < 1e-12
        else:
            worst = max(worst, abs(rest - want) / want)
            good_pt = True
        n += good_pt
        flagged_pts += good_pt and res.run_over > 0.0
    good = worst < 1e-4
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} delta limit on the generated points with their "
          f"evidence (sigma = 0.01 ft; the run-over part and flagged roots left out): {n} "
          f"points ({flagged_pts} with run-over mass), relative difference <= {worst:.1e}")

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
    # Without evidence the run-over widening is left out too (run_over False: the
    # integrand is smooth); with the evidence it is in, and its steps are sub-celled.
    worst_free = worst_keep = worst_ro = 0.0
    n = steps = flagged_pts = 0
    for occ, p, r in [x for i, x in enumerate(points) if i % 6 in (0, 3)]:
        free = unexcluded(p)
        free.run_over = False
        rf = solve(free)
        if rf.total > 0:
            worst_free = max(worst_free, abs(brute(free, False)[0] - rf.total) / rf.total)
        if r.total > 0:
            value, ro, k = brute(p, True)
            steps += k
            worst_keep = max(worst_keep, abs(value - r.total) / r.total)
            worst_ro = max(worst_ro, abs(ro - r.run_over) / r.total)
            flagged_pts += r.run_over > 0.0
        n += 1
    good = worst_free < 1e-9 and worst_keep < 1e-6 and worst_ro < 1e-6
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} brute force (2e6 midpoints), {n} points: without "
          f"evidence or run-over |dM|/M <= {worst_free:.1e}; with both ({steps} steps of "
          f"keep and flag, {flagged_pts} points with run-over mass) |dM|/M <= "
          f"{worst_keep:.1e}, run-over mass |dM_ro|/M <= {worst_ro:.1e}")

    # (f2) brute force where the run-over flag holds: for every occupant with run-over
    # mass, its point with the largest share, without exclusions (only the flag's steps,
    # no keep steps to blur the comparison) and with them
    worst_free = worst_keep = worst_ro = 0.0
    n = steps = 0
    best = {}
    for occ, p, r in points:
        if r.total > 0.0 and r.run_over > 0.0:
            key = (id(p.case), occ.id)
            if key not in best or r.run_over / r.total > best[key][2].run_over / best[key][2].total:
                best[key] = (occ, p, r)
    for occ, p, r in best.values():
        free = unexcluded(p)
        rf = solve(free)
        value, ro, k = brute(free, False)
        steps += k
        worst_free = max(worst_free, abs(value - rf.total) / rf.total,
                         abs(ro - rf.run_over) / rf.total)
        value, ro, k = brute(p, True)
        worst_keep = max(worst_keep, abs(value - r.total) / r.total)
        worst_ro = max(worst_ro, abs(ro - r.run_over) / r.total)
        n += 1
    good = worst_free < 1e-8 and worst_keep < 1e-6 and worst_ro < 1e-6 and n >= 3
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} brute force where the run-over flag holds, {n} "
          f"points (each occupant's largest run-over share): without evidence ({steps} "
          f"steps of the flag) |dM|/M and |dM_ro|/M <= {worst_free:.1e}; with it |dM|/M <= "
          f"{worst_keep:.1e}, |dM_ro|/M <= {worst_ro:.1e}")

    # (g) the masses sum to M
    worst = max(abs(math.fsum(r.masses.values()) - r.total) / r.total
                for _, _, r in points if r.total > 0)
    good = worst < 1e-12
    ok &= good
    print(f"{'ok  ' if good else 'FAIL'} sum of masses = M: {len(points)} points, "
          f"relative difference <= {worst:.1e}")

    ok &= selftest_measured(cases, points)
    ok &= selftest_run_over(cases, points)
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

"""Generate B-spline and NURBS surface reference data for the casteljau tests.

The values come from ``geomdl`` (the PyPI package ``geomdl``, NURBS-Python,
version pinned in requirements.txt), so that the Rust surfaces are checked
against an independent implementation rather than against themselves.

Run from the repository root:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_surface_reference.py

This writes ``tests/data/surface_reference.json``. The output is
deterministic (a seeded ``random.Random``, a fixed layout).

Conventions:

* A surface of degrees (p, q) has knot vectors ``knots_u`` (length
  nu + p + 1) and ``knots_v`` (length nv + q + 1) and the domain
  [t_p, t_nu] x [s_q, s_nv]. ``points`` holds the nu * nv control points
  row by row: row i (the u index) holds the nv points of that row, which
  is geomdl's order of ``ctrlpts`` with ``ctrlpts_size_u = nu``.
* NURBS cases have ``weights`` (positive, row by row); their points are
  Cartesian (not multiplied by the weights). geomdl is given the weighted
  rows through ``ctrlptsw``.
* Knot vectors: clamped with random interior knots, clamped with a double
  interior knot, and unclamped (every knot distinct), on random domains.
  geomdl is created with ``normalize_kv=False``, so the knots are used as
  given.
* ``params`` are (u, v) pairs: the four corners, pairs with interior knot
  values, and random pairs. At an interior knot geomdl takes the span
  t[s] <= u < t[s+1], the right limit; so does casteljau.
* ``partials`` holds, for each pair, the six partials of total order at
  most 2 in the order S, S_u, S_v, S_uu, S_uv, S_vv, from geomdl's
  ``derivatives(u, v, order=2)`` (entry [k][l] is d^(k+l) S / du^k dv^l).
* ``normals`` holds geomdl's ``operations.normal`` unit normal
  S_u x S_v / |S_u x S_v| for each pair.
* Self-check: the first partials are compared with central differences
  of ``evaluate_single`` (step 1e-6, relative tolerance 1e-5) away from
  interior knots.
"""

import json
import math
import platform
import random
from pathlib import Path

import geomdl
from geomdl import BSpline, NURBS, operations

SEED = 20261216
OUTPUT = Path(__file__).resolve().parent / "surface_reference.json"
FD_STEP = 1e-6
FD_TOLERANCE = 1e-5


def num(x):
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"non-finite value: {value!r}")
    return value


def knot_vector(rng, n_ctrl, degree, kind):
    """A knot vector of the given kind for n_ctrl points of the degree."""
    a = round(rng.uniform(-2.0, 1.0), 3)
    b = round(a + rng.uniform(1.0, 4.0), 3)
    inner = n_ctrl - degree - 1
    if kind == "unclamped":
        total = n_ctrl + degree + 1
        cuts = sorted(rng.uniform(a, b) for _ in range(total - 2))
        return [a] + [round(c, 6) for c in cuts] + [b]
    values = sorted(round(rng.uniform(a, b), 6) for _ in range(inner))
    if kind == "double" and inner >= 2 and degree >= 2:
        values[1] = values[0]
    return [a] * (degree + 1) + values + [b] * (degree + 1)


def params(rng, ku, p, kv, q):
    u0, u1 = ku[p], ku[len(ku) - p - 1]
    v0, v1 = kv[q], kv[len(kv) - q - 1]
    pairs = [(u0, v0), (u1, v0), (u0, v1), (u1, v1)]
    inner_u = sorted({t for t in ku if u0 < t < u1})
    inner_v = sorted({t for t in kv if v0 < t < v1})
    for t in inner_u[:2]:
        pairs.append((t, rng.uniform(v0, v1)))
    for t in inner_v[:2]:
        pairs.append((rng.uniform(u0, u1), t))
    for _ in range(6):
        pairs.append((rng.uniform(u0, u1), rng.uniform(v0, v1)))
    return [(num(u), num(v)) for u, v in pairs], inner_u, inner_v


def make_case(rng, ident, rational):
    p, q = rng.randint(1, 4), rng.randint(1, 4)
    nu, nv = p + 1 + rng.randint(0, 4), q + 1 + rng.randint(0, 4)
    kind = rng.choice(["random", "double", "unclamped"])
    ku = knot_vector(rng, nu, p, kind)
    kv = knot_vector(rng, nv, q, rng.choice(["random", "double", "unclamped"]))
    pts = [[round(rng.uniform(-5.0, 5.0), 6) for _ in range(3)] for _ in range(nu * nv)]
    weights = [round(rng.uniform(0.2, 5.0), 6) for _ in range(nu * nv)] if rational else None
    s = (NURBS if rational else BSpline).Surface(normalize_kv=False)
    s.degree_u, s.degree_v = p, q
    s.ctrlpts_size_u, s.ctrlpts_size_v = nu, nv
    if rational:
        s.ctrlptsw = [[w * c for c in pt] + [w] for pt, w in zip(pts, weights)]
    else:
        s.ctrlpts = pts
    s.knotvector_u, s.knotvector_v = ku, kv
    pairs, inner_u, inner_v = params(rng, ku, p, kv, q)
    partials, normals = [], []
    for u, v in pairs:
        skl = s.derivatives(u, v, order=2)
        six = [skl[0][0], skl[1][0], skl[0][1], skl[2][0], skl[1][1], skl[0][2]]
        partials.append([[num(c) for c in d] for d in six])
        normals.append([num(c) for c in operations.normal(s, (u, v))[1]])
        # self-check of the first partials away from knots
        near = any(abs(u - t) < 1e-4 for t in inner_u) or any(abs(v - t) < 1e-4 for t in inner_v)
        u0, u1 = ku[p], ku[len(ku) - p - 1]
        v0, v1 = kv[q], kv[len(kv) - q - 1]
        if not near and u0 + FD_STEP < u < u1 - FD_STEP and v0 + FD_STEP < v < v1 - FD_STEP:
            for axis, k in ((0, 1), (1, 2)):
                a = [u + FD_STEP, v] if axis == 0 else [u, v + FD_STEP]
                b = [u - FD_STEP, v] if axis == 0 else [u, v - FD_STEP]
                fa, fb = s.evaluate_single(a), s.evaluate_single(b)
                fd = [(x - y) / (2 * FD_STEP) for x, y in zip(fa, fb)]
                scale = max(1.0, max(abs(c) for c in six[k]))
                err = max(abs(x - y) for x, y in zip(fd, six[k])) / scale
                if err > FD_TOLERANCE:
                    raise AssertionError(f"{ident}: finite differences differ by {err}")
    case = {
        "id": ident,
        "degree_u": p,
        "degree_v": q,
        "knots_u": [num(t) for t in ku],
        "knots_v": [num(t) for t in kv],
        "points": [[num(c) for c in pt] for pt in pts],
        "params": [[u, v] for u, v in pairs],
        "partials": partials,
        "normals": normals,
    }
    if rational:
        case["weights"] = [num(w) for w in weights]
    return case


def main():
    rng = random.Random(SEED)
    data = {
        "generator": {"geomdl": geomdl.__version__, "python": platform.python_version()},
        "bspline": [make_case(rng, f"bspline-{k}", False) for k in range(16)],
        "nurbs": [make_case(rng, f"nurbs-{k}", True) for k in range(16)],
    }
    OUTPUT.write_text(json.dumps(data, indent=1) + "\n")
    print(f"wrote {OUTPUT}: {len(data['bspline'])} B-spline and {len(data['nurbs'])} NURBS surfaces")


if __name__ == "__main__":
    main()

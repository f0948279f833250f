"""Reference hits of rays with patches, from OpenCASCADE (PyPI
`cadquery-ocp-novtk`): `GeomAPI_IntCS` of a `Geom_Line` with
`Geom_BezierSurface` (polynomial and rational) and `Geom_BSplineSurface`
(polynomial and rational) patches, on 10,000 rays from a fixed seed:

- "through": through a random point of the surface, in a random direction;
- "random": a random line near the surface (it may miss);
- "grazing": tangent to the surface at a random point (a double root).

OpenCASCADE intersects the whole line; the hits with line parameter
w >= 0 (the ray's, its direction a unit vector) are kept, as [u, v, w].

Run with the environment of requirements.txt:
    python tests/data/gen_occ_ray_reference.py
"""

import json
import math
import platform
import random
from importlib.metadata import version
from pathlib import Path

from OCP.collections import Array2_double, Array2_gp_Pnt
from OCP.Geom import Geom_BezierSurface, Geom_BSplineSurface, Geom_Line
from OCP.GeomAPI import GeomAPI_IntCS
from OCP.gp import gp_Dir, gp_Lin, gp_Pnt, gp_Vec

from gen_occ_surface_reference import distinct

HERE = Path(__file__).resolve().parent
OUTPUT = HERE / "occ_ray_reference.json"
RAYS_PER_SURFACE = 2000


def poles(points, nu, nv):
    a = Array2_gp_Pnt(1, nu, 1, nv)
    for i in range(nu):
        for j in range(nv):
            a.SetValue(i + 1, j + 1, gp_Pnt(*points[i * nv + j]))
    return a


def weights(w, nu, nv):
    a = Array2_double(1, nu, 1, nv)
    for i in range(nu):
        for j in range(nv):
            a.SetValue(i + 1, j + 1, w[i * nv + j])
    return a


def occ_surface(case):
    nu, nv = case["rows"], case["cols"]
    p = poles(case["points"], nu, nv)
    w = case.get("weights")
    if case["kind"] == "bezier":
        return Geom_BezierSurface(p, weights(w, nu, nv)) if w else Geom_BezierSurface(p)
    (ku, mu), (kv, mv) = distinct(case["knots_u"]), distinct(case["knots_v"])
    du, dv = case["degree_u"], case["degree_v"]
    if w:
        return Geom_BSplineSurface(p, weights(w, nu, nv), ku, kv, mu, mv, du, dv, False, False)
    return Geom_BSplineSurface(p, ku, kv, mu, mv, du, dv, False, False)


def cases(rng):
    out = []
    # a bicubic height field
    out.append({"id": "bezier_heights", "kind": "bezier", "rows": 4, "cols": 4,
                "points": [[i / 3, j / 3, rng.uniform(-0.6, 0.6)] for i in range(4) for j in range(4)]})
    # a folded bicubic: its u curves cross z = 0 three times
    z = [1.0, -3.0, 3.0, -1.0]
    out.append({"id": "bezier_fold", "kind": "bezier", "rows": 4, "cols": 4,
                "points": [[i / 3, j / 3 + 0.1 * i * (j - 1.5), 0.4 * z[i] + 0.1 * j] for i in range(4) for j in range(4)]})
    # a rational biquadratic: a piece of a torus-like bump
    out.append({"id": "rational_bump", "kind": "bezier", "rows": 3, "cols": 3,
                "points": [[i / 2, j / 2, [0.0, 0.8, 0.0][i] * [0.2, 1.0, 0.2][j]] for i in range(3) for j in range(3)],
                "weights": [[1.0, math.sqrt(0.5), 1.0][i] * [1.0, 0.7, 1.0][j] for i in range(3) for j in range(3)]})
    # a bicubic B-spline of 6 x 6 points, clamped, knots at thirds
    ku = [0.0] * 4 + [1 / 3, 2 / 3] + [1.0] * 4
    out.append({"id": "bspline_6x6", "kind": "bspline", "rows": 6, "cols": 6, "degree_u": 3, "degree_v": 3,
                "knots_u": ku, "knots_v": ku,
                "points": [[i / 5, j / 5, 0.5 * math.sin(2.5 * i) * math.cos(1.7 * j)] for i in range(6) for j in range(6)]})
    # a biquadratic NURBS of 5 x 4 points with a double knot in u
    out.append({"id": "nurbs_5x4", "kind": "bspline", "rows": 5, "cols": 4, "degree_u": 2, "degree_v": 2,
                "knots_u": [0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0], "knots_v": [0.0, 0.0, 0.0, 0.4, 1.0, 1.0, 1.0],
                "points": [[i / 4, j / 3, 0.3 * ((i - 2) ** 2 - (j - 1.5) ** 2) / 4] for i in range(5) for j in range(4)],
                "weights": [rng.uniform(0.5, 2.0) for _ in range(20)]})
    return out


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def random_dir(rng):
    while True:
        v = [rng.uniform(-1, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        if 0.1 < n <= 1:
            return [c / n for c in v]


def rays(case, s, rng):
    (u0, u1, v0, v1) = s.Bounds()
    out = []
    for k in range(RAYS_PER_SURFACE):
        kind = "through" if k % 10 < 5 else ("random" if k % 10 < 8 else "grazing")
        u, v = rng.uniform(u0, u1), rng.uniform(v0, v1)
        p, du, dv = gp_Pnt(), gp_Vec(), gp_Vec()
        s.D1(u, v, p, du, dv)
        q = [p.X(), p.Y(), p.Z()]
        if kind == "through":
            d = random_dir(rng)
            o = [q[i] - 2.0 * d[i] for i in range(3)]
        elif kind == "random":
            d = random_dir(rng)
            o = [rng.uniform(-1.0, 2.0) for _ in range(3)]
        else:
            a, b = rng.uniform(-1, 1), rng.uniform(-1, 1)
            d = unit([a * du.X() + b * dv.X(), a * du.Y() + b * dv.Y(), a * du.Z() + b * dv.Z()])
            o = [q[i] - 1.5 * d[i] for i in range(3)]
        line = Geom_Line(gp_Lin(gp_Pnt(*o), gp_Dir(*d)))
        inter = GeomAPI_IntCS(line, s)
        hits = []
        if inter.IsDone():
            for h in range(inter.NbPoints()):
                uu, vv, w = inter.Parameters(h + 1)
                if w >= 0.0:
                    hits.append([uu, vv, w])
        out.append({"kind": kind, "origin": o, "direction": d, "hits": hits})
    return out


def main():
    rng = random.Random(20261216)
    result = {"generator": {"ocp": f"cadquery-ocp-novtk {version('cadquery-ocp-novtk')}",
                            "python": platform.python_version()},
              "surfaces": []}
    total = 0
    for case in cases(rng):
        s = occ_surface(case)
        case["rays"] = rays(case, s, rng)
        total += len(case["rays"])
        result["surfaces"].append(case)
    OUTPUT.write_text(json.dumps(result) + "\n")
    print(f"wrote {OUTPUT}: {total} rays")


if __name__ == "__main__":
    main()

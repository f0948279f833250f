"""Evaluate the surfaces of surface_reference.json with OpenCASCADE.

OpenCASCADE (through the PyPI package ``cadquery-ocp-novtk``, version in
requirements.txt) is a second independent implementation of B-spline and
NURBS surfaces beside geomdl: ``Geom_BSplineSurface`` built from the same
knots, nets and weights is evaluated with ``D2`` at the same parameters.

Run from the repository root after gen_surface_reference.py:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_occ_surface_reference.py

This writes ``tests/data/occ_surface_reference.json``:

    {"generator": {"ocp": str, "python": str},
     "bspline": [{"id", "partials"}, ...], "nurbs": [...]}

with the cases in the order of surface_reference.json and ``partials`` in
its layout: per parameter pair, S, S_u, S_v, S_uu, S_uv, S_vv. OpenCASCADE
takes knot vectors as distinct values with multiplicities; they are
derived from the full vectors here. The script prints the number of
parameter pairs where OpenCASCADE and geomdl differ by more than 1e-9 of
the case's size (0 for the committed data: both take right limits at
interior knots); the test compares every pair.
"""

import json
import math
import platform
from importlib.metadata import version
from pathlib import Path

from OCP.collections import Array1_double, Array1_int, Array2_double, Array2_gp_Pnt
from OCP.Geom import Geom_BSplineSurface
from OCP.gp import gp_Pnt, gp_Vec

HERE = Path(__file__).resolve().parent
INPUT = HERE / "surface_reference.json"
OUTPUT = HERE / "occ_surface_reference.json"


def distinct(knots):
    values, mults = [], []
    for t in knots:
        if values and t == values[-1]:
            mults[-1] += 1
        else:
            values.append(t)
            mults.append(1)
    a, m = Array1_double(1, len(values)), Array1_int(1, len(values))
    for k, (t, c) in enumerate(zip(values, mults), start=1):
        a.SetValue(k, t)
        m.SetValue(k, c)
    return a, m


def surface(case):
    p, q = case["degree_u"], case["degree_v"]
    nu = len(case["knots_u"]) - p - 1
    nv = len(case["knots_v"]) - q - 1
    poles = Array2_gp_Pnt(1, nu, 1, nv)
    for i in range(nu):
        for j in range(nv):
            x, y, z = case["points"][i * nv + j]
            poles.SetValue(i + 1, j + 1, gp_Pnt(x, y, z))
    (ku, mu), (kv, mv) = distinct(case["knots_u"]), distinct(case["knots_v"])
    if "weights" in case:
        w = Array2_double(1, nu, 1, nv)
        for i in range(nu):
            for j in range(nv):
                w.SetValue(i + 1, j + 1, case["weights"][i * nv + j])
        return Geom_BSplineSurface(poles, w, ku, kv, mu, mv, p, q, False, False)
    return Geom_BSplineSurface(poles, ku, kv, mu, mv, p, q, False, False)


def evaluate(case):
    s = surface(case)
    out = []
    for u, v in case["params"]:
        pt, du, dv, duu, dvv, duv = gp_Pnt(), gp_Vec(), gp_Vec(), gp_Vec(), gp_Vec(), gp_Vec()
        s.D2(u, v, pt, du, dv, duu, dvv, duv)
        six = [pt, du, dv, duu, duv, dvv]
        out.append([[float(x.X()), float(x.Y()), float(x.Z())] for x in six])
        for row in out[-1]:
            if not all(math.isfinite(c) for c in row):
                raise ValueError(f"{case['id']}: non-finite OpenCASCADE value")
    return out


def main():
    data = json.loads(INPUT.read_text())
    result = {
        "generator": {"ocp": f"cadquery-ocp-novtk {version('cadquery-ocp-novtk')}", "python": platform.python_version()}
    }
    differ = 0
    for kind in ("bspline", "nurbs"):
        result[kind] = []
        for case in data[kind]:
            partials = evaluate(case)
            for got, want in zip(partials, case["partials"]):
                scale = max(1.0, max(abs(c) for row in want for c in row))
                if max(abs(a - b) for ga, wa in zip(got, want) for a, b in zip(ga, wa)) > 1e-9 * scale:
                    differ += 1
            result[kind].append({"id": case["id"], "partials": partials})
    OUTPUT.write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {OUTPUT}; parameter pairs where OpenCASCADE and geomdl differ: {differ}")


if __name__ == "__main__":
    main()

"""Benchmark peer: time NURBS surface evaluation in OpenCASCADE.

The casteljau benchmark harness runs this script for a comparison with
OpenCASCADE (``Geom_BSplineSurface`` through the PyPI package
``cadquery-ocp-novtk``):

    PYTHON crates/bench/peers/occ_peer.py REQUEST.json

REQUEST.json holds one object:

    {
      "task":        "nurbs_surface_d0",
      "degrees":     [p, q],
      "knots_u", "knots_v": [...],            # full knot vectors
      "net":         [[x, y, z], ...],        # nu * nv points, row by row
      "weights":     [w, ...],                # nu * nv positive weights
      "params_file": "/abs/path/params.f64",  # K values of u, then L of v
      "nu", "nv":    K, L,
      "count":       K * L,
      "repeats":     R
    }

The surface is built once. Each run calls ``D0(u, v, point)`` once per
point of the K x L grid from Python (OpenCASCADE has no batch call), so the
time includes the interpreter's per-call cost, as a Python user meets it.
The fastest of the R runs is reported as one JSON line:

    {"peer": "OpenCASCADE", "version": str, "task": str, "count": N,
     "best_seconds": float, "checksum": float}

``checksum`` is ``math.fsum`` of every coordinate of the last run's points.
On any error it prints ``{"error": "..."}`` and exits with status 2.
"""

import json
import math
import sys
import time
from importlib.metadata import version

import numpy as np
from OCP.collections import Array1_double, Array1_int, Array2_double, Array2_gp_Pnt
from OCP.Geom import Geom_BSplineSurface
from OCP.gp import gp_Pnt


def fail(message):
    print(json.dumps({"error": message}))
    sys.exit(2)


def distinct(knots):
    values, mults = [], []
    for t in knots:
        if values and t == values[-1]:
            mults[-1] += 1
        else:
            values.append(float(t))
            mults.append(1)
    a, m = Array1_double(1, len(values)), Array1_int(1, len(values))
    for k, (t, c) in enumerate(zip(values, mults), start=1):
        a.SetValue(k, t)
        m.SetValue(k, c)
    return a, m


def main(argv):
    if len(argv) != 2:
        fail("usage: occ_peer.py REQUEST.json")
    try:
        with open(argv[1], encoding="utf-8") as f:
            req = json.load(f)
        if req.get("task") != "nurbs_surface_d0":
            fail(f"unknown task {req.get('task')!r}; expected 'nurbs_surface_d0'")
        p, q = (int(d) for d in req["degrees"])
        nu_ctrl = len(req["knots_u"]) - p - 1
        nv_ctrl = len(req["knots_v"]) - q - 1
        net, weights = req["net"], req["weights"]
        if len(net) != nu_ctrl * nv_ctrl or len(weights) != len(net):
            fail("'net' and 'weights' must hold one entry per control point")
        poles = Array2_gp_Pnt(1, nu_ctrl, 1, nv_ctrl)
        w = Array2_double(1, nu_ctrl, 1, nv_ctrl)
        for i in range(nu_ctrl):
            for j in range(nv_ctrl):
                x, y, z = net[i * nv_ctrl + j]
                poles.SetValue(i + 1, j + 1, gp_Pnt(x, y, z))
                w.SetValue(i + 1, j + 1, float(weights[i * nv_ctrl + j]))
        (ku, mu), (kv, mv) = distinct(req["knots_u"]), distinct(req["knots_v"])
        surface = Geom_BSplineSurface(poles, w, ku, kv, mu, mv, p, q, False, False)
        nu, nv = int(req["nu"]), int(req["nv"])
        values = np.fromfile(req["params_file"], dtype="<f8", count=nu + nv)
        us, vs = values[:nu].tolist(), values[nu:].tolist()
        best, total = math.inf, 0.0
        for _ in range(int(req["repeats"])):
            pt = gp_Pnt()
            coords = []
            start = time.perf_counter()
            for u in us:
                for v in vs:
                    surface.D0(u, v, pt)
                    coords.extend((pt.X(), pt.Y(), pt.Z()))
            best = min(best, time.perf_counter() - start)
            total = math.fsum(coords)
    except (KeyError, TypeError, ValueError, OSError) as e:
        fail(f"{type(e).__name__}: {e}")
    print(json.dumps({"peer": "OpenCASCADE", "version": f"cadquery-ocp-novtk {version('cadquery-ocp-novtk')}", "task": req["task"],
                      "count": nu * nv, "best_seconds": best, "checksum": total}))


if __name__ == "__main__":
    main(sys.argv)

"""Benchmark peer: time mesh parametrization in libigl.

The casteljau benchmark harness runs this script for comparison timings
from an independent implementation (``igl``, PyPI ``libigl``):

    PYTHON crates/bench/peers/igl_peer.py REQUEST.json

REQUEST.json holds one object:

    {
      "task":        "harmonic" | "loop",
      "params_file": "/abs/path/mesh.f64",  # raw little-endian float64 values
      "vertices":    V,                     # the file holds V * 3 coordinates,
      "faces":       F,                     # then F * 3 vertex indices (as floats)
      "count":       V,
      "repeats":     R
    }

Task ``loop``: each run is one call ``igl.loop(V, F, 1)`` (one step of Loop
subdivision); the checksum is ``math.fsum`` of the new vertices.

Task ``harmonic``: the border loop ``igl.boundary_loop`` and its map to the
unit circle ``igl.map_vertices_to_circle`` are made once, outside the timed
region; each run is one call ``igl.harmonic(V, F, bnd, bnd_uv, 1)`` (the
cotangent Laplacian built and the system with the border fixed solved).
The fastest of R runs is reported. The script prints one JSON object on a
single line:

    {"peer": "libigl", "version": str, "task": str, "count": V,
     "best_seconds": float, "checksum": float,
     "border": [int, ...], "border_uv": [[u, v], ...]}

``checksum`` is ``math.fsum`` of every parameter of the last run; the
border and its circle map let the Rust side solve the same problem.
On any error it prints ``{"error": "..."}`` and exits with status 2.
"""

import json
import math
import sys
import time

import igl
import numpy as np


def fail(message):
    print(json.dumps({"error": message}))
    sys.exit(2)


def main(argv):
    if len(argv) != 2:
        fail("usage: igl_peer.py REQUEST.json")
    try:
        with open(argv[1], encoding="utf-8") as f:
            req = json.load(f)
        if req.get("task") not in ("harmonic", "loop"):
            fail(f"unknown task {req.get('task')!r}")
        nv, nf, repeats = int(req["vertices"]), int(req["faces"]), int(req["repeats"])
        data = np.fromfile(req["params_file"], dtype="<f8")
        if data.size != 3 * nv + 3 * nf or repeats < 1:
            fail("the mesh file does not hold the vertices and faces announced")
        v = np.ascontiguousarray(data[: 3 * nv].reshape(nv, 3))
        f = np.ascontiguousarray(data[3 * nv :].reshape(nf, 3).astype(np.int64))
        if req["task"] == "loop":
            best = math.inf
            for _ in range(repeats):
                start = time.perf_counter()
                nv_, nf_ = igl.loop(v, f, 1)
                best = min(best, time.perf_counter() - start)
            print(json.dumps({"peer": "libigl", "version": getattr(igl, "__version__", "2.6"),
                              "task": "loop", "count": nf, "best_seconds": best,
                              "checksum": math.fsum(nv_.ravel().tolist())}))
            return
        bnd = igl.boundary_loop(f)
        bnd_uv = igl.map_vertices_to_circle(v, bnd.astype(np.int32))
        best = math.inf
        w = None
        for _ in range(repeats):
            start = time.perf_counter()
            w = igl.harmonic(v, f, bnd, bnd_uv, 1)
            best = min(best, time.perf_counter() - start)
        print(
            json.dumps(
                {
                    "peer": "libigl",
                    "version": getattr(igl, "__version__", "2.6"),
                    "task": "harmonic",
                    "count": nv,
                    "best_seconds": best,
                    "checksum": math.fsum(w.ravel().tolist()),
                    "border": [int(x) for x in bnd],
                    "border_uv": np.asarray(bnd_uv).tolist(),
                }
            )
        )
    except Exception as e:  # anything unexpected still yields a JSON error
        fail(f"{type(e).__name__}: {e}")


if __name__ == "__main__":
    main(sys.argv)

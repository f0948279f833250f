"""Benchmark peer: time the butterfly subdivision of MeshLab (PyPI
``pymeshlab``, ``meshing_surface_subdivision_butterfly``, the VCG
library's eight-point butterfly):

    PYTHON crates/bench/peers/meshlab_peer.py REQUEST.json

REQUEST.json holds one object:

    {
      "task":        "butterfly",
      "params_file": "/abs/path/mesh.f64",  # raw little-endian float64 values
      "vertices":    V,                     # the file holds V * 3 coordinates,
      "faces":       F,                     # then F * 3 vertex indices (as floats)
      "levels":      L,
      "repeats":     R
    }

Each run loads the mesh into a fresh ``MeshSet`` (outside the timed
region) and times one call of the filter with ``iterations = L`` and a
threshold of 0 (every edge split). The fastest of R runs is reported on a
single line:

    {"peer": "pymeshlab", "version": str, "task": "butterfly", "count": F,
     "best_seconds": float, "checksum": float, "faces_out": int}

``checksum`` is ``math.fsum`` of the coordinates of the last run's
vertices. On any error it prints ``{"error": "..."}`` and exits with
status 2.
"""

import importlib.metadata
import json
import math
import sys
import time

import numpy as np
import pymeshlab


def fail(message):
    print(json.dumps({"error": message}))
    sys.exit(2)


def main(argv):
    if len(argv) != 2:
        fail("usage: meshlab_peer.py REQUEST.json")
    try:
        with open(argv[1], encoding="utf-8") as f:
            req = json.load(f)
        if req.get("task") != "butterfly":
            fail(f"unknown task {req.get('task')!r}")
        nv, nf = int(req["vertices"]), int(req["faces"])
        levels, repeats = int(req["levels"]), int(req["repeats"])
        data = np.fromfile(req["params_file"], dtype="<f8")
        if data.size != 3 * nv + 3 * nf or repeats < 1 or levels < 1:
            fail("the mesh file does not hold the vertices and faces announced")
        v = np.ascontiguousarray(data[: 3 * nv].reshape(nv, 3))
        f = np.ascontiguousarray(data[3 * nv :].reshape(nf, 3).astype(np.int32))
        best, out = math.inf, None
        for _ in range(repeats):
            ms = pymeshlab.MeshSet()
            ms.add_mesh(pymeshlab.Mesh(v, f))
            start = time.perf_counter()
            ms.meshing_surface_subdivision_butterfly(
                iterations=levels, threshold=pymeshlab.PercentageValue(0))
            best = min(best, time.perf_counter() - start)
            out = ms.current_mesh()
        print(json.dumps({"peer": "pymeshlab", "version": importlib.metadata.version("pymeshlab"),
                          "task": "butterfly", "count": nf, "best_seconds": best,
                          "checksum": math.fsum(out.vertex_matrix().ravel().tolist()),
                          "faces_out": int(out.face_number())}))
    except Exception as e:  # anything unexpected still yields a JSON error
        fail(f"{type(e).__name__}: {e}")


if __name__ == "__main__":
    main(sys.argv)

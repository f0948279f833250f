"""Benchmark peer: trace rays against a triangle mesh with Embree (PyPI
``embreex``), for the comparison with Bézier clipping on the exact
patches:

    PYTHON crates/bench/peers/embree_peer.py REQUEST.json

REQUEST.json holds one object:

    {
      "task":       "trace",
      "mesh_file":  "/abs/path/mesh.f64",  # V * 3 coordinates, then F * 3 indices
      "vertices":   V,
      "faces":      F,
      "rays_file":  "/abs/path/rays.f64",  # N * 6 values: origin, direction
      "rays":       N,
      "out_file":   "/abs/path/t.f64",     # written: N ray parameters (inf: a miss)
      "repeats":    R
    }

The scene is built once (``EmbreeScene`` and ``TriangleMesh``, single
precision as Embree stores it); the first ``run`` commits it (builds the
BVH) and is timed apart. The fastest of R further runs is reported on a
single line:

    {"peer": "embreex", "version": str, "task": "trace", "count": N,
     "build_seconds": float, "best_seconds": float, "hits": int}

On any error it prints ``{"error": "..."}`` and exits with status 2.
"""

import importlib.metadata
import json
import math
import sys
import time

import numpy as np
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh


def fail(message):
    print(json.dumps({"error": message}))
    sys.exit(2)


def main(argv):
    if len(argv) != 2:
        fail("usage: embree_peer.py REQUEST.json")
    try:
        with open(argv[1], encoding="utf-8") as f:
            req = json.load(f)
        if req.get("task") != "trace":
            fail(f"unknown task {req.get('task')!r}")
        nv, nf, n = int(req["vertices"]), int(req["faces"]), int(req["rays"])
        repeats = int(req["repeats"])
        mesh = np.fromfile(req["mesh_file"], dtype="<f8")
        rays = np.fromfile(req["rays_file"], dtype="<f8")
        if mesh.size != 3 * nv + 3 * nf or rays.size != 6 * n or repeats < 1:
            fail("the files do not hold what the request announces")
        v = np.ascontiguousarray(mesh[: 3 * nv].reshape(nv, 3), dtype=np.float32)
        f = np.ascontiguousarray(mesh[3 * nv :].reshape(nf, 3), dtype=np.int32)
        o = np.ascontiguousarray(rays.reshape(n, 6)[:, :3], dtype=np.float32)
        d = np.ascontiguousarray(rays.reshape(n, 6)[:, 3:], dtype=np.float32)
        start = time.perf_counter()
        scene = rtcore_scene.EmbreeScene()
        TriangleMesh(scene, v, f)
        first = scene.run(o[:1], d[:1], output=1)
        build = time.perf_counter() - start
        best, out = math.inf, first
        for _ in range(repeats):
            start = time.perf_counter()
            out = scene.run(o, d, output=1)
            best = min(best, time.perf_counter() - start)
        hit = out["geomID"] >= 0
        t = np.where(hit, out["tfar"].astype(np.float64), np.inf)
        t.astype("<f8").tofile(req["out_file"])
        print(json.dumps({"peer": "embreex", "version": importlib.metadata.version("embreex"),
                          "task": "trace", "count": n, "build_seconds": build,
                          "best_seconds": best, "hits": int(hit.sum())}))
    except Exception as e:  # anything unexpected still yields a JSON error
        fail(f"{type(e).__name__}: {e}")


if __name__ == "__main__":
    main(sys.argv)

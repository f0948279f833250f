"""Reference data for the triangle meshes and their parametrization, from
libigl (PyPI `libigl`, with numpy and scipy): boundary loops, Euler
characteristics and neighbour lists of a few meshes, and the harmonic
(cotangent) parametrization `igl.harmonic` and the Tutte (uniform)
parametrization of a bumpy disc with its border on the unit circle by
`igl.map_vertices_to_circle`, and two levels of Loop subdivision
(`igl.loop`) of the disc and of a torus. The Tutte system is libigl's uniform
Laplacian (`igl.adjacency_matrix`) solved with the border fixed by
scipy's sparse solver.

Run with the environment of requirements.txt:
    python tests/data/gen_mesh_reference.py > tests/data/mesh_reference.json
"""

import json
import math

import igl
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla


def ring_disc(rings, sectors):
    """A disc in the plane: `rings` rings of `sectors` vertices round a
    centre of radius 1, alternate rings turned by half a sector; its points
    (x, y) and its triangles."""
    v = [(0.0, 0.0)]
    for r in range(1, rings + 1):
        rad = r / rings
        for s in range(sectors):
            a = 2 * math.pi * (s + 0.5 * (r % 2)) / sectors
            v.append((rad * math.cos(a), rad * math.sin(a)))

    def vid(r, s):
        return 1 + (r - 1) * sectors + s % sectors

    f = [[0, vid(1, s), vid(1, s + 1)] for s in range(sectors)]
    for r in range(1, rings):
        for s in range(sectors):
            a, b = vid(r, s), vid(r, s + 1)
            if r % 2 == 1:
                c, d = vid(r + 1, s), vid(r + 1, s + 1)
            else:
                c, d = vid(r + 1, s + sectors - 1), vid(r + 1, s)
            f.append([a, c, d])
            f.append([a, d, b])
    return v, f


def bumpy_disc(rings, sectors):
    """The disc of `ring_disc` lifted by a bump."""
    v, f = ring_disc(rings, sectors)
    pts = [(x, y, 0.5 * math.exp(-3 * ((x - 0.2) ** 2 + y * y)) + 0.1 * x * y) for x, y in v]
    return np.array(pts, dtype=np.float64), np.array(f, dtype=np.int64)


def cylinder(m, n):
    v = [(math.cos(2 * math.pi * i / m), math.sin(2 * math.pi * i / m), j / n)
         for j in range(n + 1) for i in range(m)]

    def vid(i, j):
        return j * m + i % m

    f = []
    for j in range(n):
        for i in range(m):
            f.append([vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)])
            f.append([vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)])
    return np.array(v, dtype=np.float64), np.array(f, dtype=np.int64)


def torus(m, n, big, small):
    v = []
    for i in range(m):
        a = 2 * math.pi * i / m
        for j in range(n):
            b = 2 * math.pi * j / n
            r = big + small * math.cos(b)
            v.append((r * math.cos(a), r * math.sin(a), small * math.sin(b)))

    def vid(i, j):
        return (i % m) * n + j % n

    f = []
    for i in range(m):
        for j in range(n):
            f.append([vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)])
            f.append([vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)])
    return np.array(v, dtype=np.float64), np.array(f, dtype=np.int64)


def topology(name, v, f):
    loops = igl.boundary_loop_all(f) if hasattr(igl, "boundary_loop_all") else [igl.boundary_loop(f)]
    return {
        "name": name,
        "vertices": v.tolist(),
        "faces": f.tolist(),
        "euler": int(igl.euler_characteristic(f)),
        "boundary_loops": [[int(x) for x in lp] for lp in loops if len(lp) > 0],
        "neighbours": [sorted(int(x) for x in n) for n in igl.adjacency_list(f, True)],
    }


def tutte(v, f, bnd, bnd_uv):
    a = igl.adjacency_matrix(f).astype(np.float64)
    lap = sp.diags(np.asarray(a.sum(axis=1)).ravel()) - a
    n = v.shape[0]
    inner = np.setdiff1d(np.arange(n), bnd)
    lap = lap.tocsr()
    lii = lap[inner][:, inner].tocsc()
    lib = lap[inner][:, bnd]
    uv = np.zeros((n, 2))
    uv[bnd] = bnd_uv
    for c in range(2):
        uv[inner, c] = spla.spsolve(lii, -lib @ bnd_uv[:, c])
    return uv


def main():
    v, f = bumpy_disc(7, 18)
    bnd = igl.boundary_loop(f)
    bnd_uv = igl.map_vertices_to_circle(v, bnd.astype(np.int32))
    harmonic = igl.harmonic(v, f, bnd, bnd_uv, 1)
    out = {
        "generator": "tests/data/gen_mesh_reference.py",
        "libigl": getattr(igl, "__version__", "2.6"),
        "meshes": [
            topology("bumpy disc", v, f),
            topology("cylinder", *cylinder(12, 3)),
            topology("torus", *torus(10, 6, 2.0, 0.6)),
        ],
        "parametrization": {
            "border": [int(x) for x in bnd],
            "border_uv": bnd_uv.tolist(),
            "harmonic": harmonic.tolist(),
            "tutte": tutte(v, f, bnd, bnd_uv).tolist(),
        },
    }
    # Loop subdivision (Warren's beta, boundary 3/4, 1/8), two levels, on an
    # open and a closed mesh: libigl keeps the old vertices first
    tv, tf = torus(8, 6, 2.0, 0.6)
    out["loop"] = []
    for name, (lv, lf) in (("bumpy disc", (v, f)), ("torus", (tv, tf))):
        nv, nf = igl.loop(lv, lf, 2)
        out["loop"].append({
            "name": name,
            "vertices": lv.tolist(),
            "faces": lf.tolist(),
            "levels": 2,
            "result_vertices": nv.tolist(),
            "result_faces": nf.tolist(),
        })
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

"""Reference data for the modified butterfly, from pymeshlab (PyPI
`pymeshlab`, MeshLab's `meshing_surface_subdivision_butterfly`, the VCG
library's `MidPointButterfly`): the eight-point butterfly of Dyn, Levin and
Gregory on every inner edge and the four-point rule on border edges, with
no rule of its own for irregular vertices. So it agrees with Zorin's
modified butterfly wherever both ends of an edge have valence 6, and the
test checks exactly that, and that the two differ where an end is
irregular.

Cases: a regular torus (every vertex of valence 6; one and two levels),
an icosahedron refined once and projected to the sphere (valences 5 and
6), and a disc of rings (a border). The threshold is 0 so that every edge
is split.

Run with the environment of requirements.txt:
    python tests/data/gen_subdiv_reference.py > tests/data/subdiv_reference.json
"""

import importlib.metadata
import json
import math
import sys

import numpy as np
import pymeshlab

from gen_mesh_reference import ring_disc


def torus(m, n):
    v = []
    for j in range(n):
        for i in range(m):
            a, b = 2 * math.pi * i / m, 2 * math.pi * j / n
            r = 3 + math.cos(b) + 0.2 * math.sin(3 * a)
            v.append((r * math.cos(a), r * math.sin(a), math.sin(b)))

    def vid(i, j):
        return (j % n) * m + i % m

    f = []
    for j in range(n):
        for i in range(m):
            f.append([vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)])
            f.append([vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)])
    return v, f


def icosphere1():
    t = (1 + math.sqrt(5)) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
         [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    mids = {}
    out = []
    for a, b, c in f:
        def mid(p, q):
            key = (min(p, q), max(p, q))
            if key not in mids:
                m = [(x + y) / 2 for x, y in zip(v[p], v[q])]
                s = math.sqrt(sum(x * x for x in m))
                v.append(tuple(x / s for x in m))
                mids[key] = len(v) - 1
            return mids[key]
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
    return v, out


def lifted_disc(rings, sectors):
    """The disc of the mesh reference lifted by a smooth bump."""
    v, f = ring_disc(rings, sectors)
    return [(x, y, 0.3 * math.exp(-2 * (x * x + y * y)) + 0.1 * x * y) for x, y in v], f


def butterfly(v, f, levels):
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(np.array(v, dtype=np.float64), np.array(f, dtype=np.int32)))
    ms.meshing_surface_subdivision_butterfly(
        iterations=levels, threshold=pymeshlab.PercentageValue(0))
    m = ms.current_mesh()
    return m.vertex_matrix().tolist(), m.face_matrix().astype(int).tolist()


def main():
    cases = []
    for name, (v, f), levels in [
        ("torus", torus(12, 8), 1),
        ("torus", torus(12, 8), 2),
        ("icosphere", icosphere1(), 1),
        ("disc", lifted_disc(4, 12), 1),
    ]:
        rv, rf = butterfly(v, f, levels)
        cases.append({"name": name, "vertices": [list(p) for p in v], "faces": f,
                      "levels": levels, "result_vertices": rv, "result_faces": rf})
    version = importlib.metadata.version("pymeshlab")
    json.dump({"generator": "pymeshlab " + version, "butterfly": cases}, sys.stdout)


main()

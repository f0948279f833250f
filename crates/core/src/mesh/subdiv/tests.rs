use super::limit::{limit_normals, limit_positions, limit_stencil, tangent_stencils};
use super::*;
use crate::mesh::{FaceId, shapes};
use glam::DVec3;

const WARREN: Scheme = Scheme::Loop(LoopBeta::Warren);

fn he(m: &IndexedMesh) -> HalfEdgeMesh {
    HalfEdgeMesh::new(m).unwrap()
}

fn sum(s: &[(VertexId, f64)]) -> f64 {
    s.iter().map(|x| x.1).sum()
}

#[test]
fn the_regular_masks_are_the_lectures() {
    // lecture §11.3.2: 10/16 for the vertex, 1/16 for each neighbour
    assert!((LoopBeta::Loop.beta(6) - 1.0 / 16.0).abs() < 1e-15);
    assert_eq!(LoopBeta::Warren.beta(6), 1.0 / 16.0);
    assert_eq!(LoopBeta::Warren.beta(3), 3.0 / 16.0);
    let h = he(&shapes::torus(8, 8, 2.0, 0.7).unwrap());
    let mut s = Vec::new();
    let none = Sharpness::none();
    Scheme::Loop(LoopBeta::Loop)
        .even_stencil(&h, &none, VertexId(9), &mut s)
        .unwrap();
    assert_eq!(s.len(), 7);
    assert!((s[0].1 - 10.0 / 16.0).abs() < 1e-15);
    assert!((sum(&s) - 1.0).abs() < 1e-15);
    WARREN
        .odd_stencil(&h, &none, HalfedgeId(0), &mut s)
        .unwrap();
    assert_eq!(
        s.iter().map(|x| x.1).collect::<Vec<_>>(),
        [0.375, 0.375, 0.125, 0.125]
    );
    // the butterfly keeps even vertices
    Scheme::BUTTERFLY
        .even_stencil(&h, &none, VertexId(3), &mut s)
        .unwrap();
    assert_eq!(s, [(VertexId(3), 1.0)]);
    assert!(matches!(
        WARREN.even_stencil(&h, &none, VertexId(64), &mut s),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        WARREN.odd_stencil(&h, &none, HalfedgeId(1 << 20), &mut s),
        Err(Error::IndexOutOfRange { .. })
    ));
}

#[test]
fn a_step_keeps_the_topology_and_a_plane_stays_flat() {
    for m in [
        shapes::icosphere(1),
        shapes::torus(6, 5, 2.0, 0.6).unwrap(),
        shapes::disc(3, 7).unwrap(),
    ] {
        let h = he(&m);
        let t0 = h.topology();
        let f = loop_subdivide(&h, 2, LoopBeta::Loop).unwrap();
        let t = f.topology();
        assert_eq!(
            (t.euler, t.genus, t.borders),
            (t0.euler, t0.genus, t0.borders)
        );
        assert_eq!(t.faces, 16 * t0.faces);
        assert_eq!(
            t.vertices,
            t0.vertices + t0.edges + (t0.edges * 2 + 3 * t0.faces)
        );
    }
    // a flat disc stays in its plane; its border on the polygon's hull
    let f = loop_subdivide(&he(&shapes::disc(3, 7).unwrap()), 1, LoopBeta::Warren).unwrap();
    assert!(
        f.positions()
            .iter()
            .all(|p| p.z == 0.0 && p.length() <= 1.0 + 1e-12)
    );
    // split4 alone puts the odd vertices at the midpoints
    let tet = he(&shapes::tetrahedron());
    let s = split4(&tet).unwrap();
    assert_eq!((s.vertex_count(), s.face_count()), (10, 16));
    assert_eq!(&s.positions()[..4], tet.positions());
}

#[test]
fn the_butterfly_weights_are_zorins_and_sum_to_a_quarter() {
    // lecture §11.2 [derived]: k = 5 and k = 6
    let w5 = butterfly_weights(5).unwrap();
    let want5 = [0.35, 0.0309017, -0.0809017, -0.0809017, 0.0309017];
    assert!(w5.iter().zip(want5).all(|(a, b)| (a - b).abs() < 1e-7));
    let w6 = butterfly_weights(6).unwrap();
    let want6 = [
        7.0 / 24.0,
        1.0 / 12.0,
        -1.0 / 12.0,
        -1.0 / 24.0,
        -1.0 / 12.0,
        1.0 / 12.0,
    ];
    assert!(w6.iter().zip(want6).all(|(a, b)| (a - b).abs() < 1e-15));
    for k in 3..=40 {
        let w = butterfly_weights(k).unwrap();
        assert!((w.iter().sum::<f64>() - 0.25).abs() < 1e-15, "{k}");
    }
    for k in 0..3 {
        assert!(matches!(
            butterfly_weights(k),
            Err(Error::TooShort { needed: 3, .. })
        ));
    }
}

/// A disc lifted onto the plane `z = 0.3 x − 0.7 y + 2`.
fn tilted_disc() -> HalfEdgeMesh {
    let d = shapes::disc(3, 9).unwrap();
    let lifted: Vec<DVec3> = d
        .positions()
        .iter()
        .map(|p| DVec3::new(p.x, p.y, 0.3 * p.x - 0.7 * p.y + 2.0))
        .collect();
    he(&IndexedMesh::new(lifted, d.triangles().to_vec()).unwrap())
}

#[test]
fn the_butterfly_interpolates_and_keeps_a_plane() {
    // an icosahedron: every vertex of valence 5
    let ico = he(&shapes::icosphere(0));
    let f = butterfly_subdivide(&ico, 2).unwrap();
    assert_eq!(&f.positions()[..12], ico.positions());
    assert_eq!(f.topology().euler, 2);
    // every stencil's weights sum to 1, on a closed and an open mesh, for
    // both tensions
    let mut s = Vec::new();
    for m in [
        shapes::torus(7, 5, 2.0, 0.6).unwrap(),
        shapes::disc(3, 7).unwrap(),
    ] {
        let h = he(&m);
        for w in [0.0, 0.03] {
            for e in 0..h.halfedge_count() as u32 {
                Scheme::Butterfly { tension: w }
                    .odd_stencil(&h, &Sharpness::none(), HalfedgeId(e), &mut s)
                    .unwrap();
                assert!((sum(&s) - 1.0).abs() < 1e-14);
            }
        }
    }
    // a tilted plane stays a plane (linear precision), ghosts included,
    // for both tensions and with a crease across it
    let h = tilted_disc();
    let ring: Vec<u32> = h.neighbours(VertexId(0)).map(|v| v.0).collect();
    for (w, creases) in [
        (0.0, Creases::new()),
        (
            0.05,
            Creases {
                edges: vec![[0, ring[0]], [0, ring[2]]],
                corners: vec![ring[4]],
            },
        ),
    ] {
        let o = Options {
            scheme: Scheme::Butterfly { tension: w },
            levels: 2,
            creases,
            ..Options::default()
        };
        let f = subdivide(&h, None, &o).unwrap().mesh;
        for p in f.positions() {
            assert!((p.z - (0.3 * p.x - 0.7 * p.y + 2.0)).abs() < 1e-13);
        }
    }
}

#[test]
fn too_many_levels_are_refused_before_allocating() {
    let h = he(&shapes::icosphere(2));
    let e = loop_subdivide(&h, 40, LoopBeta::Loop).unwrap_err();
    assert!(matches!(e, Error::TooLarge { requested, .. } if requested > MAX_FACES));
    assert!(matches!(
        butterfly_subdivide(&h, 40),
        Err(Error::TooLarge { .. })
    ));
    assert_eq!(loop_subdivide(&h, 0, LoopBeta::Loop).unwrap(), h);
}

#[test]
fn creases_and_corners_follow_hoppes_rules() {
    // every edge of a tetrahedron sharp: its corners stay, its edges stay
    // straight, its faces stay flat
    let tet = he(&shapes::tetrahedron());
    let all: Vec<[u32; 2]> = (0..tet.halfedge_count() as u32)
        .map(HalfedgeId)
        .filter(|e| *e < tet.twin(*e))
        .map(|e| [tet.from(e).0, tet.to(e).0])
        .collect();
    let o = Options {
        scheme: Scheme::Loop(LoopBeta::Loop),
        levels: 3,
        creases: Creases {
            edges: all,
            corners: vec![],
        },
        ..Options::default()
    };
    let r = subdivide(&tet, None, &o).unwrap();
    assert_eq!(&r.mesh.positions()[..4], tet.positions());
    let corners = tet.positions();
    let on_a_face = |p: DVec3| {
        (0..4).any(|f| {
            let [a, b, c] = tet.face_points(FaceId(f));
            ((p - a).dot((b - a).cross(c - a))).abs() < 1e-12
        })
    };
    assert!(r.mesh.positions().iter().all(|p| on_a_face(*p)));
    // the crease vertices are on the original edges
    let creased = r.sharpness.to_creases(&r.mesh);
    assert_eq!(creased.edges.len(), 6 * 8);
    for [a, b] in creased.edges {
        for v in [a, b] {
            let p = r.mesh.positions()[v as usize];
            let on_edge = (0..4).any(|i| {
                (0..4).any(|j| {
                    i != j && {
                        let (x, y) = (corners[i], corners[j]);
                        (p - x).cross(y - x).length() < 1e-12
                            && (p - x).dot(y - x) >= -1e-12
                            && (p - y).dot(x - y) >= -1e-12
                    }
                })
            });
            assert!(on_edge, "{p}");
        }
    }
    // a tagged corner stays, a crease vertex follows ⅛ ¾ ⅛
    let h = he(&shapes::icosphere(1));
    let ring: Vec<u32> = h.neighbours(VertexId(0)).map(|v| v.0).collect();
    let c = Creases {
        edges: vec![[ring[0], 0], [0, ring[3]]],
        corners: vec![5],
    };
    let o = Options {
        scheme: WARREN,
        levels: 1,
        creases: c,
        ..Options::default()
    };
    let r = subdivide(&h, None, &o).unwrap();
    let p = h.positions();
    assert_eq!(r.mesh.positions()[5], p[5]);
    let want = p[0] * 0.75 + (p[ring[0] as usize] + p[ring[3] as usize]) * 0.125;
    assert!((r.mesh.positions()[0] - want).length() < 1e-15);
    assert_eq!(r.sharpness.rule(&r.mesh, VertexId(0)), VertexRule::Crease);
    assert_eq!(r.sharpness.rule(&r.mesh, VertexId(5)), VertexRule::Corner);
    // bad tags are refused with their error
    let o = Options {
        creases: Creases {
            edges: vec![[0, 1 << 30]],
            corners: vec![],
        },
        ..Options::default()
    };
    assert!(matches!(
        subdivide(&h, None, &o),
        Err(Error::IndexOutOfRange { .. })
    ));
}

#[test]
fn texture_coordinates_travel_linearly_or_smoothly() {
    let h = tilted_disc();
    let uv: Vec<DVec2> = h.positions().iter().map(|p| p.truncate()).collect();
    for rule in [UvRule::Linear, UvRule::Smooth] {
        for scheme in [WARREN, Scheme::BUTTERFLY] {
            let o = Options {
                scheme,
                levels: 2,
                uvs: rule,
                ..Options::default()
            };
            let r = subdivide(&h, Some(&uv), &o).unwrap();
            let t = r.uvs.unwrap();
            assert_eq!(t.len(), r.mesh.vertex_count());
            match rule {
                // the same stencils as the positions: uv follows (x, y)
                UvRule::Smooth => {
                    for (a, p) in t.iter().zip(r.mesh.positions()) {
                        assert!((*a - p.truncate()).length() < 1e-13);
                    }
                }
                // midpoints: the coarse vertices keep theirs, and every
                // value is a convex combination (inside the unit disc)
                UvRule::Linear => {
                    assert_eq!(&t[..uv.len()], &uv[..]);
                    assert!(t.iter().all(|a| a.length() <= 1.0 + 1e-15));
                    if !scheme.interpolates() {
                        assert!(
                            t.iter()
                                .zip(r.mesh.positions())
                                .any(|(a, p)| (*a - p.truncate()).length() > 1e-3)
                        );
                    }
                }
            }
        }
    }
    let o = Options::default();
    assert!(matches!(
        subdivide(&h, Some(&uv[1..]), &o),
        Err(Error::LengthMismatch { .. })
    ));
    let mut bad = uv.clone();
    bad[3].x = f64::NAN;
    assert!(matches!(
        subdivide(&h, Some(&bad), &o),
        Err(Error::NonFinite { .. })
    ));
    let o = Options {
        scheme: Scheme::Butterfly {
            tension: f64::INFINITY,
        },
        ..Options::default()
    };
    assert!(matches!(
        subdivide(&h, None, &o),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn an_indexed_mesh_keeps_its_attributes() {
    let d = shapes::disc(2, 6).unwrap();
    let uv: Vec<DVec2> = d.positions().iter().map(|p| p.truncate()).collect();
    let n = vec![DVec3::Z; uv.len()];
    let m = d.clone().with_uvs(uv).unwrap().with_normals(n).unwrap();
    let o = Options {
        levels: 2,
        ..Options::default()
    };
    let f = subdivide_mesh(&m, &o).unwrap();
    assert_eq!(f.triangles().len(), 16 * d.triangles().len());
    assert_eq!(f.uvs().unwrap().len(), f.positions().len());
    assert!(
        f.normals()
            .unwrap()
            .iter()
            .all(|n| (*n - DVec3::Z).length() < 1e-12)
    );
    assert!(subdivide_mesh(&shapes::bowtie(), &o).is_err());
}

/// Where vertex `v` goes after `levels` steps (its index stays).
fn deep(h: &HalfEdgeMesh, creases: &Creases, levels: usize) -> HalfEdgeMesh {
    let o = Options {
        scheme: WARREN,
        levels,
        creases: creases.clone(),
        ..Options::default()
    };
    subdivide(h, None, &o).unwrap().mesh
}

#[test]
fn limit_points_are_where_the_steps_go() {
    // smooth (valence 5 and 6), border, crease, dart and corner vertices
    let ico = he(&shapes::icosphere(1));
    let ring: Vec<u32> = ico.neighbours(VertexId(0)).map(|v| v.0).collect();
    let creases = Creases {
        edges: vec![[ring[0], 0], [0, ring[3]], [ring[1], ring[2]]],
        corners: vec![7],
    };
    for (h, c) in [
        (ico.clone(), Creases::new()),
        (ico, creases),
        (he(&shapes::disc(3, 7).unwrap()), Creases::new()),
    ] {
        let s = c.resolve(&h).unwrap();
        let lim = limit_positions(&h, &s, LoopBeta::Warren).unwrap();
        let mut last = f64::INFINITY;
        let mut rates = Vec::new();
        for levels in [4, 6, 8] {
            let d = deep(&h, &c, levels);
            let err = lim
                .iter()
                .zip(d.positions())
                .map(|(a, b)| (*a - *b).length())
                .fold(0.0, f64::max);
            rates.push(last / err);
            last = err;
        }
        // the error falls by about λ2^2 every two levels (λ2 ≤ 5/8)
        assert!(last < 1e-3, "{last}");
        assert!(rates[1..].iter().all(|r| *r > 2.0), "{rates:?}");
        for v in 0..h.vertex_count() as u32 {
            let m = limit_stencil(&h, &s, VertexId(v), LoopBeta::Warren).unwrap();
            assert!((sum(&m) - 1.0).abs() < 1e-12);
        }
        let far = VertexId(h.vertex_count() as u32);
        assert!(matches!(
            limit_stencil(&h, &s, far, LoopBeta::Warren),
            Err(Error::IndexOutOfRange { .. })
        ));
        assert!(matches!(
            tangent_stencils(&h, &s, far, LoopBeta::Warren),
            Err(Error::IndexOutOfRange { .. })
        ));
    }
}

#[test]
fn limit_normals_are_those_of_the_deep_mesh() {
    let ico = he(&shapes::icosphere(1));
    let ring: Vec<u32> = ico.neighbours(VertexId(0)).map(|v| v.0).collect();
    let disc = tilted_disc();
    let bent: Vec<DVec3> = disc
        .positions()
        .iter()
        .map(|p| DVec3::new(p.x, p.y, p.x * p.x - 0.5 * p.y * p.y))
        .collect();
    let bent = disc.clone().with_positions(bent);
    for (h, c) in [
        (ico.clone(), Creases::new()),
        (
            ico,
            Creases {
                edges: vec![[ring[0], 0], [0, ring[3]], [ring[1], ring[2]]],
                corners: vec![],
            },
        ),
        (bent, Creases::new()),
    ] {
        let s = c.resolve(&h).unwrap();
        let n = limit_normals(&h, &s, LoopBeta::Warren).unwrap();
        let d = deep(&h, &c, 7);
        for v in 0..h.vertex_count() as u32 {
            let v = VertexId(v);
            if s.rule(&h, v) == VertexRule::Crease && !h.is_border_vertex(v) {
                continue; // two sides: the mean of both is not the mesh's
            }
            let m = d.vertex_normal(v);
            assert!(n[v.0 as usize].dot(m) > 0.999, "{v:?} {:?}", s.rule(&h, v));
            assert!((n[v.0 as usize].length() - 1.0).abs() < 1e-12);
        }
        for v in 0..h.vertex_count() as u32 {
            let t = tangent_stencils(&h, &s, VertexId(v), LoopBeta::Warren).unwrap();
            for [a, b] in t {
                // tangent masks sum to zero (they are differences)
                assert!(sum(&a).abs() < 1e-12 && sum(&b).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn the_across_mask_is_the_border_matrixs_eigenvector() {
    use super::analysis::{Spectrum, local_matrix};
    for k in 1..=7 {
        let s = local_matrix(WARREN, k, true, 1).unwrap();
        // the model's ring, in its own numbering: v, then u_0 … u_k
        let ids: Vec<VertexId> = (0..=k as u32 + 1).map(VertexId).collect();
        let [_, across] = limit::crease_side(ids[0], &ids[1..]);
        let l: Vec<f64> = {
            let mut x = vec![0.0; k + 2];
            for (v, w) in &across {
                x[v.0 as usize] += w;
            }
            x
        };
        // lᵀ S = λ lᵀ
        let m = &s.matrix;
        let lam = if k == 1 {
            0.25
        } else {
            0.375 + 0.25 * (core::f64::consts::PI / k as f64).cos()
        };
        // the model orders the ring u_0 … u_k as its coordinates say
        let order: Vec<usize> = {
            let mut o: Vec<usize> = (1..m.rows()).collect();
            o.sort_by_key(|i| s.coordinates[*i][0]);
            let mut all = vec![0];
            all.extend(o);
            all
        };
        for c in 0..m.cols() {
            let lhs: f64 = (0..m.rows())
                .map(|r| l[position(&order, r)] * m.get(r, c))
                .sum();
            assert!(
                (lhs - lam * l[position(&order, c)]).abs() < 1e-12,
                "{k} {c}"
            );
        }
        let sp = Spectrum::of(m).unwrap();
        assert!(sp.eigenvalues.iter().any(|e| (e.re - lam).abs() < 1e-12));
    }
}

fn position(order: &[usize], i: usize) -> usize {
    order.iter().position(|x| *x == i).unwrap()
}

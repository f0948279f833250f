//! Triangular Bézier patches, their joins and tessellation, and the
//! Clough-Tocher and Powell-Sabin surfaces over a Delaunay triangulation
//! (lecture ch. 9).

use arbitrary::Arbitrary;
use casteljau::glam::{DVec2, DVec3};
use casteljau::triangle::join::diamonds;
use casteljau::triangle::scattered::{
    CloughTocher, CrossDirection, Delaunay, Gradients, PowellSabin,
};
use casteljau::triangle::{DomainTriangle, TriangularPatch, tessellate};

use crate::{Count, Num, P2, P3, finite, ok, points2, points3};

#[derive(Debug, Arbitrary)]
pub enum Input {
    Patch(Count, Vec<P3>, Vec<Op>, Option<Vec<P3>>),
    Scattered(Vec<(P2, Num)>, Grad, bool, Vec<P2>),
    Domain(P2, P2, P2, Vec<P2>),
}

#[derive(Debug, Arbitrary)]
pub enum Grad {
    Exact(Vec<P2>),
    Local,
    Global(Num, Count),
}

#[derive(Debug, Arbitrary)]
pub enum Op {
    Eval([Num; 3]),
    EvalBernstein([Num; 3]),
    Scaffold([Num; 3]),
    Blossom(Vec<[Num; 3]>),
    Derivative([Num; 3], Vec<[Num; 3]>),
    Normal([Num; 3]),
    Relabel([Count; 3]),
    Elevate,
    Restrict([[Num; 3]; 3]),
    SplitAt([Num; 3]),
    Split4,
    Corner(Count),
    Tessellate(Num),
    Uniform(Count),
    Join,
}

fn b(v: &[Num; 3]) -> [f64; 3] {
    [v[0].0, v[1].0, v[2].0]
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    match input {
        Input::Patch(n, net, ops, other) => {
            let Some(mut p) = ok(TriangularPatch::new(n.0, points3(&net))) else {
                return;
            };
            let other = other.and_then(|o| ok(TriangularPatch::new(n.0, points3(&o))));
            for op in ops.iter().take(12) {
                finite("triangular net", p.net());
                if let Some(next) = patch_op(&p, other.as_ref(), op) {
                    p = next;
                }
            }
        }
        Input::Scattered(data, grad, powell, probes) => {
            let pts: Vec<DVec2> = data.iter().map(|(p, _)| p.get()).collect();
            let values: Vec<f64> = data.iter().map(|(_, v)| v.0).collect();
            if let Some(d) = ok(Delaunay::new(&pts)) {
                for q in probes.iter().take(8) {
                    if let Some((t, w)) = ok(d.locate(q.get())) {
                        assert!(t < d.triangles().len() && w.iter().all(|x| x.is_finite()));
                    }
                }
            }
            let g = match grad {
                Grad::Exact(v) => Gradients::Exact(points2(&v)),
                Grad::Local => Gradients::LocalQuadratic,
                Grad::Global(tol, sweeps) => Gradients::Global {
                    tol: tol.0,
                    max_sweeps: sweeps.0,
                },
            };
            if powell {
                let Some(s) = ok(PowellSabin::new(&pts, &values, g)) else {
                    return;
                };
                for q in probes.iter().take(8) {
                    if let Some(z) = ok(s.eval(q.get())) {
                        assert!(z.is_finite(), "Powell-Sabin value {z}");
                    }
                }
            } else {
                let Some(s) = ok(CloughTocher::new(
                    &pts,
                    &values,
                    g,
                    CrossDirection::Centroids,
                )) else {
                    return;
                };
                let qs = points2(&probes);
                let mut out = vec![0.0; qs.len()];
                if ok(s.eval_many(&qs, &mut out)).is_some() {
                    assert!(
                        out.iter().all(|z| z.is_finite()),
                        "Clough-Tocher values {out:?}"
                    );
                }
            }
        }
        Input::Domain(r, s, t, probes) => {
            let Some(d) = ok(DomainTriangle::new(r.get(), s.get(), t.get())) else {
                return;
            };
            for q in probes.iter().take(8) {
                if let Some(w) = ok(d.barycentric(q.get())) {
                    assert!(w.iter().all(|x| x.is_finite()));
                    let sum = w[0] + w[1] + w[2];
                    assert!(
                        (sum - 1.0).abs()
                            < 1e-6 * (1.0 + w.iter().fold(0.0f64, |m, x| m.max(x.abs()))),
                        "{w:?}"
                    );
                }
                ok(d.contains(q.get(), 1e-9));
            }
        }
    }
}

fn patch_op(
    p: &TriangularPatch<DVec3>,
    other: Option<&TriangularPatch<DVec3>>,
    op: &Op,
) -> Option<TriangularPatch<DVec3>> {
    match op {
        Op::Eval(w) => {
            if let Some(x) = ok(p.eval(b(w))) {
                let inside = b(w).iter().all(|c| (0.0..=1.0).contains(c));
                if inside && crate::sane(crate::scale(p.net())) {
                    finite("triangular eval", &[x]);
                }
            }
        }
        Op::EvalBernstein(w) => {
            ok(p.eval_bernstein(b(w)));
        }
        Op::Scaffold(w) => {
            if let Some(s) = ok(p.scaffold(b(w))) {
                let _ = s.point();
            }
        }
        Op::Blossom(args) => {
            let a: Vec<[f64; 3]> = args.iter().map(b).collect();
            ok(p.blossom(&a));
        }
        Op::Derivative(w, dirs) => {
            let d: Vec<[f64; 3]> = dirs.iter().map(b).collect();
            ok(p.derivative(b(w), &d));
        }
        Op::Normal(w) => {
            if let Some(n) = ok(p.normal(b(w))) {
                assert!(
                    n.is_finite() && (n.length() - 1.0).abs() < 1e-9,
                    "normal {n:?}"
                );
            }
        }
        Op::Relabel(o) => return ok(p.relabelled([o[0].0, o[1].0, o[2].0])),
        Op::Elevate => {
            if p.degree() < 64 {
                return Some(p.elevate());
            }
        }
        Op::Restrict(c) => return ok(p.restrict([b(&c[0]), b(&c[1]), b(&c[2])])),
        Op::SplitAt(w) => {
            let s = ok(p.split_at(b(w)))?;
            return s.patches.into_iter().next();
        }
        Op::Split4 => {
            if p.degree() < 32 {
                let s = p.split4();
                return s.patches.into_iter().next();
            }
        }
        Op::Corner(c) => {
            ok(p.corner_tangents(c.0));
        }
        Op::Tessellate(tol) => {
            if let Some(m) = ok(tessellate::tessellate(p, tol.0)) {
                finite("triangular tessellation", &m.positions);
                let n = m.positions.len() as u32;
                assert!(m.triangles.iter().flatten().all(|&i| i < n));
            }
        }
        Op::Uniform(m) => {
            if let Some(mesh) = ok(tessellate::tessellate_uniform(p, m.0)) {
                finite("uniform triangular tessellation", &mesh.positions);
            }
        }
        Op::Join => {
            if let Some(q) = other {
                if let Some(ds) = ok(diamonds(p, q)) {
                    assert!(ds.iter().all(|d| d.defect.is_finite() || d.defect.is_nan()));
                }
            }
        }
    }
    None
}

//! Tests of patch models: the teapot's data, the text format's refusals,
//! and crack-free tessellation.

use super::*;

/// The edges used by one triangle only (the open borders of a mesh).
fn border_edges(m: &SurfaceMesh) -> usize {
    let mut count: BTreeMap<(u32, u32), usize> = BTreeMap::new();
    for t in &m.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    count.values().filter(|&&c| c == 1).count()
}

#[test]
fn the_teapot_has_32_bicubic_patches_that_meet_along_their_boundaries() {
    let t = PatchModel::utah_teapot().unwrap();
    assert_eq!(t.patches().len(), 32);
    assert!(t.patches().iter().all(|p| p.degree() == (3, 3)));
    // the rim: patch 1 starts at the first point (1.4, 0, 2.4)
    assert_eq!(t.patches()[0].eval(0.0, 0.0), DVec3::new(1.4, 0.0, 2.4));
    // the body's first patches share a boundary: S1(u, 1) = S2(u, 0)
    let (a, b) = (&t.patches()[0], &t.patches()[1]);
    for u in [0.0, 0.3, 1.0] {
        assert_eq!(a.eval(u, 1.0), b.eval(u, 0.0));
    }
}

#[test]
fn the_tessellation_has_no_cracks_between_patches() {
    let t = PatchModel::utah_teapot().unwrap();
    let m = t.tessellate(1e-3).unwrap();
    assert!(m.triangles.len() > 1000);
    // merged: fewer vertices than the patches' grids together
    let n = (m.positions.len() as f64 / 32.0).sqrt();
    assert!(n > 4.0);
    // two patches sharing an edge: no border along it
    let two = PatchModel::new(vec![t.patches()[0].clone(), t.patches()[1].clone()]);
    let m2 = two.tessellate(1e-2).unwrap();
    let alone = PatchModel::new(vec![t.patches()[0].clone()])
        .tessellate(1e-2)
        .unwrap();
    let cells = (alone.triangles.len() as f64 / 2.0).sqrt() as usize;
    // each patch alone has 4n border edges; joined they lose the shared 2n
    assert_eq!(border_edges(&alone), 4 * cells);
    assert_eq!(border_edges(&m2), 6 * cells);
    // every vertex of a small mesh of the teapot lies on a patch at its (u, v)
    let coarse = t.tessellate(5e-2).unwrap();
    for (p, uv) in coarse.positions.iter().zip(&coarse.uvs) {
        assert!(
            t.patches()
                .iter()
                .any(|s| s.eval(uv.x, uv.y).distance(*p) < 1e-12),
            "{p}"
        );
    }
    assert!(matches!(
        t.tessellate(0.0),
        Err(Error::InvalidTolerance { .. })
    ));
}

#[test]
fn malformed_patch_texts_are_refused_with_their_line() {
    let bad = |text: &str| match PatchModel::parse(text) {
        Err(Error::Malformed { line, .. }) => line,
        other => panic!("{other:?}"),
    };
    let one = |points: usize| {
        let mut s = alloc::string::String::from("1\n1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16\n");
        s += &alloc::format!("{points}\n");
        for k in 0..points {
            s += &alloc::format!("{k},0,0\n");
        }
        s
    };
    assert!(PatchModel::parse(&one(16)).is_ok());
    assert_eq!(bad(""), 1);
    // a huge patch count is not allocated up front
    assert!(PatchModel::parse("4000000000\n1,2\n").is_err());
    assert_eq!(bad("x\n"), 1);
    assert_eq!(bad("1\n1,2,3\n16\n"), 2);
    assert_eq!(bad("1\n1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,x\n"), 2);
    // an index beyond the points
    assert_eq!(bad(&one(15)), 2);
    // a missing point, a bad coordinate, an extra line
    let mut short = one(16);
    short.truncate(short.trim_end().rfind('\n').unwrap() + 1);
    assert!(PatchModel::parse(&short).is_err());
    assert_eq!(bad(&one(16).replace("3,0,0", "3,nan,0")), 7);
    assert_eq!(bad(&(one(16) + "9\n")), 20);
    // comments and blank lines are skipped
    assert!(PatchModel::parse(&("# a comment\n\n".to_owned() + &one(16))).is_ok());
}

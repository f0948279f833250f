//! A fill-reducing order of the unknowns for the direct solver: nested
//! dissection by coordinates (George 1973; the geometric form of Miller,
//! Teng, Thurston & Vavasis 1998). The unknowns are cut in two at the
//! median of the axis along which they spread most; the unknowns of the
//! first half with a neighbour in the second are the separator, numbered
//! last, after both halves, which are ordered the same way in turn. On a
//! planar mesh of `n` vertices the separators have `O(√n)` vertices and
//! the Cholesky factor `O(n log n)` entries, against the `O(n^1.5)` of a
//! band order; the order costs `O(n log n)` and no graph search.

use alloc::vec;
use alloc::vec::Vec;
use glam::DVec3;

use super::solve::Csr;

/// Parts this small keep their order.
const LEAF: usize = 64;

/// The order `fwd` (`fwd[k]` is the unknown eliminated `k`-th) of the
/// unknowns of `a` at positions `at`.
pub(crate) fn nested_dissection(a: &Csr, at: &[DVec3]) -> Vec<usize> {
    let mut ids: Vec<u32> = (0..a.n as u32).collect();
    let mut out = Vec::with_capacity(a.n);
    // the part each unknown was last put in: a fresh stamp per cut
    let mut mark = vec![0u32; a.n];
    let mut stamp = 0u32;
    // an explicit stack of parts: (range, separator after it)
    let mut work: Vec<Task> = vec![Task::Part(0, a.n)];
    while let Some(t) = work.pop() {
        let (lo, hi) = match t {
            Task::Emit(lo, hi) => {
                out.extend(ids[lo..hi].iter().map(|&v| v as usize));
                continue;
            }
            Task::Part(lo, hi) => (lo, hi),
        };
        let part = &mut ids[lo..hi];
        if part.len() <= LEAF {
            out.extend(part.iter().map(|&v| v as usize));
            continue;
        }
        let axis = widest_axis(part, at);
        let mid = part.len() / 2;
        part.select_nth_unstable_by(mid, |x, y| {
            at[*x as usize][axis].total_cmp(&at[*y as usize][axis])
        });
        stamp += 1;
        for &v in &part[mid..] {
            mark[v as usize] = stamp;
        }
        // the separator: first-half unknowns next to the second half,
        // moved to the end of the first half
        let touches = |v: u32| {
            let r = v as usize;
            a.col[a.start[r]..a.start[r + 1]]
                .iter()
                .any(|&c| mark[c as usize] == stamp)
        };
        let mut end = mid;
        let mut k = 0;
        while k < end {
            if touches(part[k]) {
                end -= 1;
                part.swap(k, end);
            } else {
                k += 1;
            }
        }
        // popped in reverse: the first half, the second, then the separator
        work.push(Task::Emit(lo + end, lo + mid));
        work.push(Task::Part(lo + mid, hi));
        work.push(Task::Part(lo, lo + end));
    }
    out
}

/// A range of `ids` to order, or to number as it stands.
enum Task {
    Part(usize, usize),
    Emit(usize, usize),
}

/// The axis along which the positions of `part` spread most.
fn widest_axis(part: &[u32], at: &[DVec3]) -> usize {
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for &v in part {
        lo = lo.min(at[v as usize]);
        hi = hi.max(at[v as usize]);
    }
    let d = hi - lo;
    if d.x >= d.y && d.x >= d.z {
        0
    } else if d.y >= d.z {
        1
    } else {
        2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 5-point Laplacian of an `m × m` grid, with its positions.
    fn grid(m: usize) -> (Csr, Vec<DVec3>) {
        let mut a = Csr {
            n: m * m,
            start: vec![0],
            ..Csr::default()
        };
        let mut at = Vec::new();
        for i in 0..m {
            for j in 0..m {
                at.push(DVec3::new(i as f64, j as f64, 0.0));
                a.col.push((i * m + j) as u32);
                a.val.push(4.0);
                a.diag.push(4.0);
                for (di, dj) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                    let (x, y) = (i as i64 + di, j as i64 + dj);
                    if (0..m as i64).contains(&x) && (0..m as i64).contains(&y) {
                        a.col.push((x as usize * m + y as usize) as u32);
                        a.val.push(-1.0);
                    }
                }
                a.start.push(a.col.len());
            }
        }
        (a, at)
    }

    #[test]
    fn the_order_is_a_permutation_with_separators_last() {
        let (a, at) = grid(40);
        let fwd = nested_dissection(&a, &at);
        let mut seen = vec![false; a.n];
        for &v in &fwd {
            assert!(!seen[v]);
            seen[v] = true;
        }
        assert!(seen.iter().all(|s| *s));
        // the last unknowns are the first cut's separator: one grid line
        // (the median of the 40 columns), 40 unknowns next to the other half
        let last: Vec<DVec3> = fwd[a.n - 40..].iter().map(|&v| at[v]).collect();
        assert!(last.iter().all(|p| p.x == last[0].x), "{last:?}");
        // with it removed, no unknown of one half touches the other
        let half = |p: DVec3| p.x < last[0].x;
        for r in fwd[..a.n - 40].iter() {
            for &c in &a.col[a.start[*r]..a.start[*r + 1]] {
                let c = c as usize;
                if !last.contains(&at[c]) {
                    assert_eq!(half(at[*r]), half(at[c]));
                }
            }
        }
    }
}

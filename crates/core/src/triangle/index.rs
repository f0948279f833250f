//! The index set of a triangular net of degree `n`: the triples
//! `(i, j, k)` with `i + j + k = n`, `(n + 1)(n + 2)/2` of them (lecture
//! Thm. 9.2), and their storage orders.
//!
//! The patches store their nets in the chapter's order (§6.23, L1544): the
//! top point `P_0n0` first, then the rows of 2, 3, … points below it, each
//! row `j` running from `i = 0` to `i = n − j`, ending with the base row
//! `P_00n, P_1,0,n−1, …, P_n00`. The position of `P_ijk` is
//! `(n − j)(n − j + 1)/2 + i` (the chapter's 1-based code adds 1; its prose
//! counts the rows from the top).

use crate::error::{Error, Result};

/// The highest degree a triangular net may have: its
/// `(n + 1)(n + 2)/2` points then count in the hundreds of thousands, far
/// from any overflow.
pub const MAX_DEGREE: usize = 1000;

/// The number of control points of a triangular net of degree `n ≤`
/// [`MAX_DEGREE`] (for a larger `n` use [`check_degree`] first: the
/// product may overflow).
pub const fn count(n: usize) -> usize {
    (n + 1) * (n + 2) / 2
}

/// Refuses a degree above [`MAX_DEGREE`].
///
/// # Errors
/// [`Error::TooLarge`] beyond [`MAX_DEGREE`].
pub fn check_degree(n: usize) -> Result<()> {
    if n > MAX_DEGREE {
        return Err(Error::TooLarge {
            what: "degree of a triangular net",
            requested: n,
        });
    }
    Ok(())
}

/// The degree `i + j + k` of a triple, if it does not overflow.
pub fn degree_of([i, j, k]: [usize; 3]) -> Option<usize> {
    i.checked_add(j)?.checked_add(k)
}

/// The position of `P_ijk` in the chapter's storage order (degree
/// `i + j + k`).
///
/// ```
/// use casteljau::triangle::index::position;
/// // n = 3: P_030 on top, then P_021 P_120, ..., the base row last
/// assert_eq!(position([0, 3, 0]), 0);
/// assert_eq!(position([1, 2, 0]), 2);
/// assert_eq!(position([0, 0, 3]), 6);
/// assert_eq!(position([3, 0, 0]), 9);
/// ```
pub const fn position([i, j, k]: [usize; 3]) -> usize {
    let n = i + j + k;
    (n - j) * (n - j + 1) / 2 + i
}

/// The triples of degree `n` in the chapter's storage order.
pub fn indices(n: usize) -> impl Iterator<Item = [usize; 3]> + Clone {
    (0..=n)
        .rev()
        .flat_map(move |j| (0..=n - j).map(move |i| [i, j, n - i - j]))
}

/// An order in which other software lists a triangular net.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    /// The chapter's: the top point `P_0n0` first, rows of increasing
    /// length down to the base row `P_00n … P_n00` (this module's order).
    TopFirst,
    /// Rows parallel to the edge `w = 0`, from that edge up: `k` from 0 to
    /// `n`, and in each row `j` from 0 to `n − k` with `i = n − j − k`
    /// (`P_n00, P_(n−1)10, …, P_0n0, P_(n−1)01, …, P_00n`); the order of
    /// the `bezier` Python package's triangle nodes.
    EdgeRowsFirst,
}

impl Order {
    /// The triples of degree `n` in this order.
    ///
    /// # Errors
    /// [`Error::TooLarge`] beyond [`MAX_DEGREE`].
    pub fn indices(self, n: usize) -> Result<alloc::vec::Vec<[usize; 3]>> {
        check_degree(n)?;
        Ok(match self {
            Order::TopFirst => indices(n).collect(),
            Order::EdgeRowsFirst => (0..=n)
                .flat_map(|k| (0..=n - k).map(move |j| [n - j - k, j, k]))
                .collect(),
        })
    }
}

/// The net `points` of degree `n`, listed in `order`, in the chapter's
/// storage order.
///
/// # Errors
/// [`Error::TooLarge`] beyond [`MAX_DEGREE`]; [`Error::LengthMismatch`]
/// unless there are `(n + 1)(n + 2)/2` points.
pub fn reorder<V: Copy>(n: usize, points: &[V], order: Order) -> Result<alloc::vec::Vec<V>> {
    check_degree(n)?;
    if points.len() != count(n) {
        return Err(Error::LengthMismatch {
            what: "triangular net for its degree",
            expected: count(n),
            got: points.len(),
        });
    }
    let mut out = points.to_vec();
    for (p, ijk) in points.iter().zip(order.indices(n)?) {
        out[position(ijk)] = *p;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_run_through_the_net_once_in_the_chapters_rows() {
        for n in 0..9 {
            let all: alloc::vec::Vec<usize> = indices(n).map(position).collect();
            assert_eq!(all, (0..count(n)).collect::<alloc::vec::Vec<_>>());
            for [i, j, k] in indices(n) {
                assert_eq!(i + j + k, n);
            }
        }
        // lecture Thm. 9.2: ten cubic basis functions, as many monomials
        assert_eq!(count(3), 10);
        // the chapter's rows for n = 2: P020 / P011 P110 / P002 P101 P200
        let rows: alloc::vec::Vec<[usize; 3]> = indices(2).collect();
        assert_eq!(
            rows,
            [
                [0, 2, 0],
                [0, 1, 1],
                [1, 1, 0],
                [0, 0, 2],
                [1, 0, 1],
                [2, 0, 0]
            ]
        );
    }

    #[test]
    fn another_order_is_reordered_and_a_wrong_length_refused() {
        let edge = Order::EdgeRowsFirst.indices(2).unwrap();
        assert_eq!(edge[0], [2, 0, 0]);
        assert_eq!(edge[2], [0, 2, 0]);
        assert_eq!(edge[5], [0, 0, 2]);
        let labels: alloc::vec::Vec<usize> = (0..6).collect();
        let ours = reorder(2, &labels, Order::EdgeRowsFirst).unwrap();
        // label 0 (P200) goes to the end of the base row, label 2 (P020) on top
        assert_eq!(ours[position([2, 0, 0])], 0);
        assert_eq!(ours[0], 2);
        assert_eq!(reorder(2, &labels, Order::TopFirst).unwrap(), labels);
        assert!(matches!(
            reorder(3, &labels, Order::TopFirst),
            Err(Error::LengthMismatch {
                expected: 10,
                got: 6,
                ..
            })
        ));
        // huge degrees are refused before any arithmetic
        assert!(reorder(usize::MAX - 1, &labels, Order::TopFirst).is_err());
        assert!(Order::EdgeRowsFirst.indices(usize::MAX).is_err());
        assert_eq!(degree_of([usize::MAX, 1, 0]), None);
    }
}

//! Lanes: a row or a column of a control net, or a whole control polygon,
//! as the kernel's algorithms see it.

use crate::error::{Error, Result};
use crate::vector::Vector;

/// Read access to `len` control points of a net, in order.
pub trait Lane<V: Vector> {
    /// The number of points.
    fn len(&self) -> usize;
    /// Point `i` (`i < len`).
    fn at(&self, i: usize) -> V;
    /// Whether there is no point.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Write access to a lane.
pub trait LaneMut<V: Vector>: Lane<V> {
    /// Replaces point `i` (`i < len`).
    fn set(&mut self, i: usize, v: V);
}

impl<V: Vector> Lane<V> for [V] {
    #[inline]
    fn len(&self) -> usize {
        <[V]>::len(self)
    }
    #[inline]
    fn at(&self, i: usize) -> V {
        self[i]
    }
}

impl<V: Vector> LaneMut<V> for [V] {
    #[inline]
    fn set(&mut self, i: usize, v: V) {
        self[i] = v;
    }
}

/// Checks that `len` points from `offset` with step `stride` fit in `total`.
fn check_view(total: usize, offset: usize, stride: usize, len: usize) -> Result<()> {
    let last = len
        .checked_sub(1)
        .map(|l| l.checked_mul(stride).and_then(|s| s.checked_add(offset)));
    match last {
        None => Ok(()),
        Some(Some(end)) if end < total => Ok(()),
        _ => Err(Error::IndexOutOfRange {
            what: "strided lane",
            index: offset.saturating_add(len.saturating_sub(1).saturating_mul(stride)),
            len: total,
        }),
    }
}

/// `len` points of a flat net, `stride` apart from `offset`: in a net of
/// `rows × cols` points stored row by row, row `r` is `(r·cols, 1, cols)`
/// and column `c` is `(c, cols, rows)`.
///
/// ```
/// use casteljau::kernel::{Lane, Strided};
/// let net = [0.0, 1.0, 2.0, 10.0, 11.0, 12.0]; // 2 rows of 3
/// let col = Strided::column(&net, 3, 1)?;
/// assert_eq!((col.len(), col.at(0), col.at(1)), (2, 1.0, 11.0));
/// let row = Strided::row(&net, 3, 1)?;
/// assert_eq!(row.at(2), 12.0);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Strided<'a, V> {
    data: &'a [V],
    offset: usize,
    stride: usize,
    len: usize,
}

impl<'a, V: Vector> Strided<'a, V> {
    /// The view, if it fits in `data`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] if its last point lies past the end of `data`.
    pub fn new(data: &'a [V], offset: usize, stride: usize, len: usize) -> Result<Self> {
        check_view(data.len(), offset, stride, len)?;
        Ok(Strided {
            data,
            offset,
            stride,
            len,
        })
    }

    /// Row `r` of a row-major net with `cols` points per row.
    ///
    /// # Errors
    /// As [`Strided::new`].
    pub fn row(data: &'a [V], cols: usize, r: usize) -> Result<Self> {
        Self::new(data, r.saturating_mul(cols), 1, cols)
    }

    /// Column `c` of a row-major net with `cols` points per row.
    ///
    /// # Errors
    /// As [`Strided::new`]; [`Error::IndexOutOfRange`] for `c ≥ cols`.
    pub fn column(data: &'a [V], cols: usize, c: usize) -> Result<Self> {
        if c >= cols {
            return Err(Error::IndexOutOfRange {
                what: "column",
                index: c,
                len: cols,
            });
        }
        Self::new(data, c, cols, data.len() / cols)
    }
}

impl<V: Vector> Lane<V> for Strided<'_, V> {
    #[inline]
    fn len(&self) -> usize {
        self.len
    }
    #[inline]
    fn at(&self, i: usize) -> V {
        self.data[self.offset + i * self.stride]
    }
}

/// A writable [`Strided`] lane.
#[derive(Debug)]
pub struct StridedMut<'a, V> {
    data: &'a mut [V],
    offset: usize,
    stride: usize,
    len: usize,
}

impl<'a, V: Vector> StridedMut<'a, V> {
    /// The view, if it fits in `data`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] if its last point lies past the end of `data`.
    pub fn new(data: &'a mut [V], offset: usize, stride: usize, len: usize) -> Result<Self> {
        check_view(data.len(), offset, stride, len)?;
        Ok(StridedMut {
            data,
            offset,
            stride,
            len,
        })
    }
}

impl<V: Vector> Lane<V> for StridedMut<'_, V> {
    #[inline]
    fn len(&self) -> usize {
        self.len
    }
    #[inline]
    fn at(&self, i: usize) -> V {
        self.data[self.offset + i * self.stride]
    }
}

impl<V: Vector> LaneMut<V> for StridedMut<'_, V> {
    #[inline]
    fn set(&mut self, i: usize, v: V) {
        self.data[self.offset + i * self.stride] = v;
    }
}

//! Scratch buffers on the stack when short, on the heap when long, so that
//! evaluation at low degrees does not allocate.

/// Runs `f` on `len` copies of `zero`: on the stack when `len <= N`, else
/// in a vector. The callers bound `len` before they ask.
#[inline]
pub(crate) fn with_zeroed<T: Copy, const N: usize, R>(
    len: usize,
    zero: T,
    f: impl FnOnce(&mut [T]) -> R,
) -> R {
    if len <= N {
        let mut buf = [zero; N];
        f(&mut buf[..len])
    } else {
        let mut buf = alloc::vec![zero; len];
        f(&mut buf)
    }
}

/// Runs `f` on the `len` values `at(0..len)`, gathered as
/// [`with_zeroed`] places them.
#[inline]
pub(crate) fn with_gathered<T: Copy, const N: usize, R>(
    len: usize,
    zero: T,
    at: impl Fn(usize) -> T,
    f: impl FnOnce(&mut [T]) -> R,
) -> R {
    if len <= N {
        let mut buf = [zero; N];
        for (k, b) in buf[..len].iter_mut().enumerate() {
            *b = at(k);
        }
        f(&mut buf[..len])
    } else {
        // collected, not zeroed and then overwritten
        let mut buf: alloc::vec::Vec<T> = (0..len).map(at).collect();
        f(&mut buf)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_and_long_buffers_hold_the_same_values() {
        for len in [0, 1, 4, 5, 40] {
            let sum = with_gathered::<f64, 4, _>(
                len,
                0.0,
                |k| k as f64,
                |b| {
                    assert_eq!(b.len(), len);
                    b.iter().sum::<f64>()
                },
            );
            assert_eq!(sum, (len * len.saturating_sub(1) / 2) as f64);
            with_zeroed::<u8, 4, _>(len, 7, |b| {
                assert!(b.len() == len && b.iter().all(|x| *x == 7))
            });
        }
    }
}

//! Work split over rayon's thread pool with the `parallel` feature, and
//! done in order without it: the same closures either way.

/// Items per task.
#[cfg(feature = "parallel")]
const CHUNK: usize = 4096;

/// `out[i] = f(i)` for every `i`.
pub(crate) fn fill<T: Send>(out: &mut [T], f: impl Fn(usize) -> T + Sync) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(c, o)| {
            for (i, x) in o.iter_mut().enumerate() {
                *x = f(c * CHUNK + i);
            }
        });
    }
    #[cfg(not(feature = "parallel"))]
    for (i, x) in out.iter_mut().enumerate() {
        *x = f(i);
    }
}

/// `f(i, a_i, b_i)` for the `i`-th blocks of `len` items of two slices of
/// equal length.
pub(crate) fn for_each_block2<T: Send>(
    len: usize,
    a: &mut [T],
    b: &mut [T],
    f: impl Fn(usize, &mut [T], &mut [T]) + Sync,
) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        let per = len * (CHUNK / 8);
        a.par_chunks_mut(per)
            .zip(b.par_chunks_mut(per))
            .enumerate()
            .for_each(|(k, (a, b))| {
                for (i, (x, y)) in a
                    .chunks_exact_mut(len)
                    .zip(b.chunks_exact_mut(len))
                    .enumerate()
                {
                    f(k * (CHUNK / 8) + i, x, y);
                }
            });
    }
    #[cfg(not(feature = "parallel"))]
    for (i, (x, y)) in a
        .chunks_exact_mut(len)
        .zip(b.chunks_exact_mut(len))
        .enumerate()
    {
        f(i, x, y);
    }
}

//! Image error against a reference: RMSE, PSNR, share of pixels off by more than 1/255, and
//! pixels whose hit/miss differs (from the stats channel).

use marchlab_gpu::Readback;

/// How far an image is from a reference.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ImageError {
    /// Root mean square error over RGB, in 0..1 units.
    pub rmse: f64,
    /// Peak signal to noise ratio in dB (infinite when identical).
    pub psnr_db: f64,
    /// Fraction of pixels with any channel off by more than 1/255.
    pub frac_off: f64,
    /// Pixels that hit a surface in one image and missed in the other.
    pub hit_miss: usize,
}

/// Compare RGB of two RGBA8 buffers of equal size.
pub fn compare_rgba(a: &[u8], b: &[u8]) -> ImageError {
    let n = (a.len() / 4).max(1);
    let mut sq = 0.0f64;
    let mut off = 0usize;
    for (pa, pb) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let mut any = false;
        for c in 0..3 {
            let d = f64::from(pa[c]) - f64::from(pb[c]);
            sq += d * d;
            any |= d.abs() > 1.0;
        }
        off += usize::from(any);
    }
    let mse = sq / (n as f64 * 3.0) / (255.0 * 255.0);
    ImageError {
        rmse: mse.sqrt(),
        psnr_db: if mse == 0.0 {
            f64::INFINITY
        } else {
            -10.0 * mse.log10()
        },
        frac_off: off as f64 / n as f64,
        hit_miss: 0,
    }
}

/// Compare two readbacks, including hit/miss from the stats' distance channel.
pub fn compare(a: &Readback, reference: &Readback) -> ImageError {
    let mut e = compare_rgba(&a.color, &reference.color);
    e.hit_miss = a
        .stats
        .chunks_exact(4)
        .zip(reference.stats.chunks_exact(4))
        .filter(|(p, q)| (p[2] >= 0.0) != (q[2] >= 0.0))
        .count();
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_is_infinite_psnr_and_error_grows_with_noise() {
        let a = vec![100u8, 150, 200, 255, 10, 20, 30, 255];
        let e = compare_rgba(&a, &a);
        assert!(e.psnr_db.is_infinite() && e.rmse == 0.0 && e.frac_off == 0.0);
        let mut b = a.clone();
        b[0] += 1;
        let small = compare_rgba(&b, &a);
        b[0] += 20;
        let big = compare_rgba(&b, &a);
        assert!(small.psnr_db > big.psnr_db && big.rmse > small.rmse);
        assert_eq!(small.frac_off, 0.0, "1/255 is not 'off'");
        assert_eq!(big.frac_off, 0.5);
        // One channel of six off by 21: mse = 21^2 / 6 / 255^2.
        let want = -10.0 * (21.0f64 * 21.0 / 6.0 / 65025.0).log10();
        assert!((big.psnr_db - want).abs() < 1e-9);
    }
}

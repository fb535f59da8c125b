//! Eigenvalues only, by the Francis double-shift QR iteration with exceptional shifts: the
//! crate's first choice for eigenvalues (no Schur vectors are accumulated, and the iteration
//! is bounded), used for polynomial roots on the companion matrix, which is already upper
//! Hessenberg.

use nalgebra::{DMatrix, Hessenberg};
use num_complex::Complex64;

use crate::{Error, Result};

/// Eigenvalues of a real matrix by the Francis double-shift QR iteration on its Hessenberg form
/// with exceptional shifts (Golub & Van Loan §7.5; the shift strategy of LAPACK's `dlahqr`).
///
/// nalgebra's Schur iteration has no exceptional shifts and stalls for good on some matrices
/// with a repeated semi-simple eigenvalue (what pole placement builds when a pole is
/// repeated, or the companion matrix of an odd polynomial). Eigenvalues only: the
/// transformations are confined to the active window. At most `30·max(n, 10)` sweeps per
/// eigenvalue, then `NotConverged`.
pub(crate) fn hessenberg_eigenvalues(m: &DMatrix<f64>) -> Result<Vec<Complex64>> {
    crate::linalg::check_finite_matrix("matrix", m)?;
    let n = m.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    let h = if n > 2 {
        Hessenberg::new(m.clone()).unpack_h()
    } else {
        m.clone()
    };
    eigenvalues_of_hessenberg(h)
}

/// As [`hessenberg_eigenvalues`] for a matrix that is already upper Hessenberg (entries below
/// the first subdiagonal are ignored), consumed as the workspace.
pub(crate) fn eigenvalues_of_hessenberg(mut h: DMatrix<f64>) -> Result<Vec<Complex64>> {
    let n = h.nrows();
    for j in 0..n {
        for i in j + 2..n {
            h[(i, j)] = 0.0;
        }
    }
    let per_eigenvalue = 30 * n.max(10);
    let budget = per_eigenvalue * n;
    let mut eig = Vec::with_capacity(n);
    let mut total = 0;
    let mut its = 0;
    // `hi` is one past the last row of the active window.
    let mut hi = n;
    while hi > 0 {
        let last = hi - 1;
        // deflate: the lowest negligible subdiagonal entry in the window
        let mut lo = last;
        while lo > 0 {
            let sub = h[(lo, lo - 1)].abs();
            let mut diag = h[(lo - 1, lo - 1)].abs() + h[(lo, lo)].abs();
            if diag == 0.0 {
                // zero diagonal (a companion matrix before its first sweeps): the
                // neighbouring subdiagonal entries set the scale, as in `dlahqr`
                if lo >= 2 {
                    diag += h[(lo - 1, lo - 2)].abs();
                }
                if lo + 1 < hi {
                    diag += h[(lo + 1, lo)].abs();
                }
            }
            if sub <= f64::EPSILON * diag || sub < f64::MIN_POSITIVE {
                h[(lo, lo - 1)] = 0.0;
                break;
            }
            lo -= 1;
        }
        if lo == last {
            eig.push(Complex64::from(h[(last, last)]));
            hi -= 1;
            its = 0;
            continue;
        }
        if lo + 1 == last {
            let (l1, l2) =
                eigenvalues_2x2(h[(lo, lo)], h[(lo, last)], h[(last, lo)], h[(last, last)]);
            eig.push(l1);
            eig.push(l2);
            hi -= 2;
            its = 0;
            continue;
        }
        total += 1;
        its += 1;
        if total > budget || its > per_eigenvalue {
            return Err(Error::NotConverged {
                what: "Hessenberg QR iteration (eigenvalues)",
                iterations: total,
            });
        }
        // the shifts: eigenvalues of the trailing 2 × 2 block, or an exceptional pair every
        // 10th sweep; two real shifts become the one closer to h[last, last], twice (dlahqr)
        let (s1, s2) = if its % 10 == 0 {
            let (s, base) = if its % 20 == 0 {
                (
                    h[(last, last - 1)].abs() + h[(last - 1, last - 2)].abs(),
                    h[(last, last)],
                )
            } else {
                (
                    h[(lo + 1, lo)].abs() + h[(lo + 2, lo + 1)].abs(),
                    h[(lo, lo)],
                )
            };
            let h11 = 0.75 * s + base;
            eigenvalues_2x2(h11, -0.4375 * s, s, h11)
        } else {
            eigenvalues_2x2(
                h[(last - 1, last - 1)],
                h[(last - 1, last)],
                h[(last, last - 1)],
                h[(last, last)],
            )
        };
        let (s1, s2) = if s1.im == 0.0 {
            let d = h[(last, last)];
            let s = if (s1.re - d).abs() <= (s2.re - d).abs() {
                s1
            } else {
                s2
            };
            (s, s)
        } else {
            (s1, s2)
        };
        francis_step(&mut h, lo, last, s1, s2);
    }
    Ok(eig)
}

/// The eigenvalues of `[[a, b], [c, d]]`, without cancellation for real ones.
fn eigenvalues_2x2(a: f64, b: f64, c: f64, d: f64) -> (Complex64, Complex64) {
    let p = 0.5 * (a - d);
    let disc = p * p + b * c;
    if disc >= 0.0 {
        let z = p + disc.sqrt().copysign(p);
        if z == 0.0 {
            (Complex64::from(d), Complex64::from(d))
        } else {
            (Complex64::from(d + z), Complex64::from(d - b * c / z))
        }
    } else {
        let (re, im) = (d + p, (-disc).sqrt());
        (Complex64::new(re, im), Complex64::new(re, -im))
    }
}

/// One implicit double-shift QR sweep on rows/columns `lo..=hi` of the Hessenberg matrix `h`
/// with shifts `s1`, `s2` (a conjugate pair or two real ones). The first column of
/// `(H − s1·I)(H − s2·I)` is formed from the differences `h₁₁ − sᵢ`, scaled, as `dlahqr` does:
/// the expanded form `h₁₁² − (s1 + s2)·h₁₁ + s1·s2` cancels catastrophically when the window
/// holds a cluster of nearly equal eigenvalues.
fn francis_step(h: &mut DMatrix<f64>, lo: usize, hi: usize, s1: Complex64, s2: Complex64) {
    let n = h.nrows();
    // Column-major storage: entry (i, j) at i + j·n. The loops below touch only the active
    // window, within bounds by construction (lo + 2 ≤ hi < n).
    let hs = h.as_mut_slice();
    let at = |i: usize, j: usize| i + j * n;
    let (h11, h12, h21, h22, h32) = (
        hs[at(lo, lo)],
        hs[at(lo, lo + 1)],
        hs[at(lo + 1, lo)],
        hs[at(lo + 1, lo + 1)],
        hs[at(lo + 2, lo + 1)],
    );
    let scale = (h11 - s2.re).abs() + s2.im.abs() + h21.abs();
    let (mut x, mut y, mut z) = if scale > 0.0 {
        let h21s = h21 / scale;
        (
            h21s * h12 + (h11 - s1.re) * ((h11 - s2.re) / scale) - s1.im * (s2.im / scale),
            h21s * (h11 + h22 - s1.re - s2.re),
            h21s * h32,
        )
    } else {
        (0.0, 0.0, 0.0)
    };
    // 3-row reflectors chase the bulge; the last one (k = hi − 1) has 2 rows.
    for k in lo..hi {
        let three = k + 2 <= hi;
        let v = [x, y, if three { z } else { 0.0 }];
        if let Some((v, beta)) = householder3(v) {
            let first = if k > lo { k - 1 } else { lo };
            if three {
                // rows k..k+3 of columns first..=hi (3 contiguous entries per column)
                for col in hs[first * n..(hi + 1) * n].chunks_exact_mut(n) {
                    let e = &mut col[k..k + 3];
                    let t = (v[0] * e[0] + v[1] * e[1] + v[2] * e[2]) * beta;
                    e[0] -= t * v[0];
                    e[1] -= t * v[1];
                    e[2] -= t * v[2];
                }
                // columns k..k+3 of rows lo..=min(k + 3, hi)
                let last_row = (k + 3).min(hi);
                let (c0, rest) = hs[k * n..(k + 3) * n].split_at_mut(n);
                let (c1, c2) = rest.split_at_mut(n);
                let rows = lo..last_row + 1;
                for ((a, b), c) in c0[rows.clone()]
                    .iter_mut()
                    .zip(&mut c1[rows.clone()])
                    .zip(&mut c2[rows])
                {
                    let t = (v[0] * *a + v[1] * *b + v[2] * *c) * beta;
                    *a -= t * v[0];
                    *b -= t * v[1];
                    *c -= t * v[2];
                }
            } else {
                for col in hs[first * n..(hi + 1) * n].chunks_exact_mut(n) {
                    let e = &mut col[k..k + 2];
                    let t = (v[0] * e[0] + v[1] * e[1]) * beta;
                    e[0] -= t * v[0];
                    e[1] -= t * v[1];
                }
                let (c0, c1) = hs[k * n..(k + 2) * n].split_at_mut(n);
                for (a, b) in c0[lo..hi + 1].iter_mut().zip(&mut c1[lo..hi + 1]) {
                    let t = (v[0] * *a + v[1] * *b) * beta;
                    *a -= t * v[0];
                    *b -= t * v[1];
                }
            }
            // the reflector zeroed the bulge below the subdiagonal of column k − 1
            if k > lo {
                hs[at(k + 1, k - 1)] = 0.0;
                if three {
                    hs[at(k + 2, k - 1)] = 0.0;
                }
            }
        }
        x = hs[at(k + 1, k)];
        y = if k + 2 <= hi { hs[at(k + 2, k)] } else { 0.0 };
        z = if k + 3 <= hi { hs[at(k + 3, k)] } else { 0.0 };
    }
}

/// A Householder vector `v` and `β = 2/(vᵀv)` with `(I − β·v·vᵀ)·x = ∓‖x‖·e₁`; `None` if `x = 0`.
fn householder3(x: [f64; 3]) -> Option<([f64; 3], f64)> {
    // ‖x‖ directly when no square can overflow or underflow (the bulge entries of a scaled,
    // balanced matrix), else scaled by the largest entry as LAPACK's `dlapy3` does
    let big = x[0].abs().max(x[1].abs()).max(x[2].abs());
    let norm = if big > 1e-150 && big < 1e150 {
        (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
    } else if big == 0.0 || !big.is_finite() {
        big
    } else {
        let y = [x[0] / big, x[1] / big, x[2] / big];
        big * (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt()
    };
    if norm == 0.0 {
        return None;
    }
    let alpha = -norm.copysign(x[0]);
    let v = [x[0] - alpha, x[1], x[2]];
    let vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if vv == 0.0 {
        return None;
    }
    Some((v, 2.0 / vv))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn random(rows: usize, cols: usize, seed: &mut u64) -> DMatrix<f64> {
        DMatrix::from_fn(rows, cols, |_, _| {
            *seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
    }

    #[test]
    fn hessenberg_qr_handles_repeated_eigenvalues() {
        let mut seed = 5;
        let n = 8;
        let x = random(n, n, &mut seed);
        let xi = x.clone().try_inverse().unwrap();
        // a triple semi-simple eigenvalue, a double one and a complex pair
        let mut l = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
            -2.5, -2.5, -2.5, -1.0, -1.0, -3.0, 0.0, 0.0,
        ]));
        l[(6, 6)] = -0.5;
        l[(7, 7)] = -0.5;
        l[(6, 7)] = 2.0;
        l[(7, 6)] = -2.0;
        let m = &x * l * xi;
        let mut e = hessenberg_eigenvalues(&m).unwrap();
        e.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        let want = [
            Complex64::from(-3.0),
            Complex64::from(-2.5),
            Complex64::from(-2.5),
            Complex64::from(-2.5),
            Complex64::from(-1.0),
            Complex64::from(-1.0),
            Complex64::new(-0.5, -2.0),
            Complex64::new(-0.5, 2.0),
        ];
        for (a, b) in e.iter().zip(&want) {
            assert!((a - b).norm() < 1e-10, "{a} vs {b}");
        }
        // the companion matrix of s⁴ + 1 (symmetric structure) and tiny sizes
        let mut c = DMatrix::zeros(4, 4);
        c[(0, 3)] = -1.0;
        for i in 1..4 {
            c[(i, i - 1)] = 1.0;
        }
        for z in hessenberg_eigenvalues(&c).unwrap() {
            assert!((z.powi(4) + 1.0).norm() < 1e-13);
        }
        assert_eq!(
            hessenberg_eigenvalues(&DMatrix::from_element(1, 1, 2.0)).unwrap(),
            vec![Complex64::from(2.0)]
        );
        // a closed loop of `place` with a triple pole at −2.616 on which nalgebra's Schur
        // iteration stalls and an expanded-shift Francis step stagnates
        let m = DMatrix::from_column_slice(
            8,
            8,
            &[
                -2.869209788651811,
                0.9787878475643528,
                -2.362221599720419,
                -4.834959793350021,
                2.0830230718742344,
                0.2060840779015929,
                -0.8140918345512747,
                -2.8503003720925593,
                -3.4696551023493827,
                2.0627438489511185,
                -1.6713417620570576,
                -2.97860794748631,
                2.6760785564365532,
                4.386750537271362,
                -1.8248467004299518,
                -6.546314995616767,
                5.834899870667133,
                -2.983304793066116,
                -3.343025317493516,
                -0.17581381292797404,
                -1.498527789684302,
                -7.63948788045461,
                3.2986426296425018,
                6.901571901431034,
                -13.139510645298795,
                9.535200570435146,
                4.1451683839945614,
                8.187988085683388,
                0.6608154905966027,
                12.277640971278723,
                -4.305638795804105,
                -15.050499238800395,
                -29.820528356370577,
                22.516358633287975,
                14.07267817584496,
                38.009447826538086,
                -5.3422735671097,
                24.852653803557843,
                -6.892092272322446,
                -31.370942651722793,
                7.03588822082539,
                -6.836528410657239,
                -1.0720069368649483,
                -4.213519201205709,
                -1.2798207174504526,
                -8.87523609656501,
                2.120970242390366,
                9.31803183302397,
                34.06744603029437,
                -24.5620218882447,
                -8.005230032984382,
                -24.89392053804927,
                -2.8465935657794548,
                -24.599988142283753,
                7.9169490182726525,
                42.05193918064147,
                -15.971632039681628,
                12.366077688629948,
                4.7989287179633475,
                11.246435435561708,
                0.356058821979312,
                13.412218692014532,
                -4.546850957993659,
                -17.851795419605878,
            ],
        );
        let e = hessenberg_eigenvalues(&m).unwrap();
        let near = e
            .iter()
            .filter(|z| (*z - Complex64::from(-2.616_099_015_724_945)).norm() < 1e-6)
            .count();
        assert_eq!(near, 3);
        assert!(nalgebra::Schur::try_new(m, f64::EPSILON, 10_000).is_none());
    }

    #[test]
    fn hessenberg_qr_matches_the_trace_on_random_matrices() {
        let mut seed = 1;
        for n in 1..30 {
            for _ in 0..10 {
                let m = random(n, n, &mut seed);
                let e = hessenberg_eigenvalues(&m).unwrap();
                assert_eq!(e.len(), n);
                let tr: f64 = e.iter().map(|z| z.re).sum();
                assert!((tr - m.trace()).abs() < 1e-10 * (1.0 + m.norm()));
                let im: f64 = e.iter().map(|z| z.im).sum();
                assert!(im.abs() < 1e-12);
            }
        }
    }
}

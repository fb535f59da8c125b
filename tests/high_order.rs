//! Conversions at high order (NUMERICS.md: coefficient forms lose accuracy fast with order, and
//! python-control's ss→tf adds spurious zeros around order 16). The models are built in modal
//! state space, G(s) = Σ cᵢ/(s − pᵢ), so poles and the frequency response are known without
//! any polynomial; the transfer function kendali computes is checked against them.

use kendali::{StateSpace, TransferFunction};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

struct Modal {
    p: Vec<f64>,
    c: Vec<f64>,
}

impl Modal {
    fn new(p: Vec<f64>) -> Self {
        let c = (1..=p.len()).map(|k| 1.0 + 0.1 * k as f64).collect();
        Modal { p, c }
    }
    fn linear(n: usize) -> Self {
        Self::new((1..=n).map(|k| -(k as f64)).collect())
    }
    fn logarithmic(n: usize) -> Self {
        Self::new(
            (0..n)
                .map(|k| -(10f64.powf(-1.0 + 3.0 * k as f64 / (n - 1) as f64)))
                .collect(),
        )
    }
    fn state_space(&self) -> StateSpace {
        let n = self.p.len();
        StateSpace::new(
            DMatrix::from_diagonal(&DVector::from_column_slice(&self.p)),
            DMatrix::from_element(n, 1, 1.0),
            DMatrix::from_row_slice(1, n, &self.c),
            DMatrix::zeros(1, 1),
        )
        .unwrap()
    }
    /// G(s) and Σ|cᵢ/(s − pᵢ)| (the scale against which cancellation is measured).
    fn eval(&self, s: Complex64) -> (Complex64, f64) {
        self.p
            .iter()
            .zip(&self.c)
            .fold((Complex64::new(0.0, 0.0), 0.0), |(g, m), (&p, &c)| {
                let t = c / (s - p);
                (g + t, m + t.norm())
            })
    }
}

fn worst_pole_error(g: &TransferFunction, exact: &[f64]) -> f64 {
    let mut poles = g.poles().unwrap();
    poles.sort_by(|a, b| a.re.total_cmp(&b.re));
    let mut exact = exact.to_vec();
    exact.sort_by(f64::total_cmp);
    poles
        .iter()
        .zip(&exact)
        .map(|(z, e)| (z - e).norm() / e.abs())
        .fold(0.0, f64::max)
}

/// The frequency response survives the conversion to coefficient form at every order tried,
/// to about 1e-13, even where the coefficient form's roots are ill-conditioned.
#[test]
fn frequency_response_is_exact_to_order_20() {
    for n in [8, 12, 16, 20] {
        for m in [Modal::linear(n), Modal::logarithmic(n)] {
            let g = m.state_space().to_transfer_function(0, 0).unwrap();
            assert_eq!(g.den().degree(), n);
            for k in 0..=50 {
                let w = 10f64.powf(-2.0 + 5.0 * k as f64 / 50.0);
                let (exact, _) = m.eval(Complex64::new(0.0, w));
                let err = (g.freq_response(w) - exact).norm() / exact.norm();
                assert!(err < 1e-11, "n = {n}, ω = {w}: {err:e}");
            }
        }
    }
}

/// Poles: exact from the state-space model (eigenvalues of A) at every order; from the
/// coefficient form they are as good as the polynomial's conditioning allows — excellent for
/// spread poles, and for the Wilkinson-like p = −1 … −n degrading to ~1e-6 at n = 16 and
/// ~1e-2 at n = 20. At n = 20 this is the conditioning, not the method: the exact roots of
/// the rounded coefficients lie within 5e-5 of −1 … −20 (mpmath), numpy.roots (LAPACK) is off
/// by 6.1e-3 with backward error 7.2e-16, kendali by 1.7e-2 with backward error 2.9e-16, and
/// the figure moves by a factor of 3 with any change of rounding inside the QR iteration.
/// Keep high-order models in state space when the poles matter.
#[test]
fn poles_at_high_order() {
    for n in [16, 20] {
        let m = Modal::linear(n);
        let ss = m.state_space();
        let mut from_a: Vec<f64> = ss.poles().unwrap().iter().map(|z| z.re).collect();
        from_a.sort_by(f64::total_cmp);
        let mut exact = m.p.clone();
        exact.sort_by(f64::total_cmp);
        for (a, e) in from_a.iter().zip(&exact) {
            assert!((a - e).abs() <= 1e-12 * e.abs(), "n = {n}: {a} vs {e}");
        }
        let g = ss.to_transfer_function(0, 0).unwrap();
        let err = worst_pole_error(&g, &m.p);
        assert!(err < if n == 16 { 5e-6 } else { 3e-2 }, "n = {n}: {err:e}");
        let spread = Modal::logarithmic(n);
        let g = spread.state_space().to_transfer_function(0, 0).unwrap();
        let err = worst_pole_error(&g, &spread.p);
        assert!(err < 1e-10, "log-spaced n = {n}: {err:e}");
    }
}

/// No spurious zeros: there are exactly n − 1, and each lies next to a true zero of G. The
/// distance to the true zero is estimated by one Newton step on the modal form,
/// |G(z)/G'(z)|/|z|: like the poles, 3e-7 for the Wilkinson-like p = −1 … −16 (7e-4 at
/// n = 20) and ≤ 1e-11 for spread poles. A spurious zero would be O(1) away from any zero of G.
#[test]
fn no_spurious_zeros_at_order_16_and_20() {
    for n in [16, 20] {
        for (m, tol) in [
            (Modal::linear(n), if n == 16 { 2e-6 } else { 5e-3 }),
            (Modal::logarithmic(n), 1e-10),
        ] {
            let g = m.state_space().to_transfer_function(0, 0).unwrap();
            let zeros = g.zeros().unwrap();
            assert_eq!(zeros.len(), n - 1, "n = {n}");
            for z in zeros {
                let (value, _) = m.eval(z);
                let slope: Complex64 =
                    m.p.iter()
                        .zip(&m.c)
                        .map(|(&p, &c)| -c / ((z - p) * (z - p)))
                        .sum();
                let distance = (value / slope).norm() / z.norm();
                assert!(
                    distance <= tol,
                    "n = {n}: zero {z} is {distance:e} from G's"
                );
            }
        }
    }
}

/// tf → ss (controllable canonical form) → tf returns the coefficients at order 20.
#[test]
fn round_trip_at_order_20() {
    let m = Modal::logarithmic(20);
    let g = m.state_space().to_transfer_function(0, 0).unwrap();
    let back = StateSpace::from_transfer_function(&g)
        .unwrap()
        .to_transfer_function(0, 0)
        .unwrap();
    for (a, b) in [(g.den(), back.den()), (g.num(), back.num())] {
        let scale = a.coeffs().iter().map(|c| c.abs()).fold(0.0, f64::max);
        assert_eq!(a.degree(), b.degree());
        kendali::approx::assert_abs_diff_eq!(a, b, epsilon = 1e-10 * scale);
    }
}

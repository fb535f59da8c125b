//! Issue 12, numeric half: an adversarial corpus over the polynomial, transfer-function,
//! state-space, stability, frequency and grid modules. Each case is a name, a closure that
//! returns the outcome (the finite values it promises, or a typed error) and the class it
//! must get. Every case runs under `catch_unwind` (a panic is a mismatch carrying its
//! message) with a watchdog thread that aborts the process naming the case after 20 s (a hang
//! is a named failure, not a CI timeout). All mismatches are collected and listed together.

mod corpus;

use kendali::frequency::{bandwidth, bode, margins, max_sensitivity, nyquist_stability};
use kendali::stability::{root_locus, RootLocusOptions, RouthTable};
use kendali::{Discretization, Error, Polynomial, StateSpace, TransferFunction};
use nalgebra::{dmatrix, DMatrix};
use num_complex::Complex64 as C;

use corpus::classes::{check, Case, Class};

fn poly(c: &[f64]) -> Result<Polynomial, Error> {
    Polynomial::new(c)
}
fn tf(n: &[f64], d: &[f64]) -> Result<TransferFunction, Error> {
    TransferFunction::new(n, d)
}
fn cvals(z: &[C]) -> Vec<f64> {
    z.iter().flat_map(|z| [z.re, z.im]).collect()
}
fn mvals(m: &DMatrix<f64>) -> Vec<f64> {
    m.iter().copied().collect()
}
fn tf_vals(g: &TransferFunction) -> Vec<f64> {
    g.num()
        .coeffs()
        .iter()
        .chain(g.den().coeffs())
        .copied()
        .collect()
}
fn ss1(a: f64, b: f64) -> Result<StateSpace, Error> {
    StateSpace::new(dmatrix![a], dmatrix![b], dmatrix![1.0], dmatrix![0.0])
}
fn ss2(a: [f64; 4]) -> Result<StateSpace, Error> {
    StateSpace::new(
        DMatrix::from_row_slice(2, 2, &a),
        dmatrix![0.0; 1.0],
        dmatrix![1.0, 0.0],
        dmatrix![0.0],
    )
}

const SPECIALS: [(&str, f64); 8] = [
    ("nan", f64::NAN),
    ("inf", f64::INFINITY),
    ("-inf", f64::NEG_INFINITY),
    ("1e300", 1e300),
    ("1e-300", 1e-300),
    ("subnormal", 5e-324),
    ("-0", -0.0),
    ("max", f64::MAX),
];

fn cases() -> Vec<Case> {
    let mut v: Vec<Case> = Vec::new();
    macro_rules! case {
        ($name:expr, $class:expr, $body:expr) => {
            v.push(($name.to_string(), Box::new($body), $class))
        };
    }
    use Class::*;

    // ---- polynomial: construction ----
    case!("poly new empty", Err("EmptyInput"), || poly(&[])
        .map(|p| p.coeffs().to_vec()));
    case!("poly new zero leading", Finite, || poly(&[
        0.0, 0.0, 1.0, 2.0
    ])
    .map(|p| p.coeffs().to_vec()));
    for (n, x) in SPECIALS {
        let class = if x.is_finite() {
            Finite
        } else {
            Err("NonFinite")
        };
        case!(format!("poly new [{n}, 1]"), class, move || poly(&[x, 1.0])
            .map(|p| p.coeffs().to_vec()));
        let class = if x.is_finite() {
            Safe
        } else {
            Err("NonFinite")
        };
        case!(format!("poly from_real_roots [{n}]"), class, move || {
            Polynomial::from_real_roots(&[x, 1.0]).map(|p| p.coeffs().to_vec())
        });
        case!(format!("poly from_roots [{n}]"), class, move || {
            Polynomial::from_roots(&[C::new(x, 0.0)]).map(|p| p.coeffs().to_vec())
        });
        case!(format!("poly roots [1, {n}, 1]"), class, move || poly(&[
            1.0, x, 1.0
        ])?
        .roots()
        .map(|r| cvals(&r)));
        case!(format!("poly roots [{n}, 1, 1, 1]"), class, move || poly(
            &[x, 1.0, 1.0, 1.0]
        )?
        .roots()
        .map(|r| cvals(&r)));
        case!(format!("poly monic [{n}, 1]"), class, move || poly(&[
            x, 1.0
        ])?
        .monic()
        .map(|p| p.coeffs().to_vec()));
        case!(format!("poly try_scale {n}"), class, move || poly(&[
            1e10, 1.0
        ])?
        .try_scale(x)
        .map(|p| p.coeffs().to_vec()));
        case!(format!("poly try_scale_variable {n}"), class, move || poly(
            &[1.0, 1.0, 1.0]
        )?
        .try_scale_variable(x)
        .map(|p| p.coeffs().to_vec()));
        case!(format!("poly div_rem by [{n}, 1]"), class, move || {
            let (q, r) = poly(&[1.0, 2.0, 3.0])?.div_rem(&poly(&[x, 1.0])?)?;
            Ok([q.coeffs(), r.coeffs()].concat())
        });
    }
    case!(
        "poly from_roots not conjugate",
        Err("InvalidParameter"),
        || Polynomial::from_roots(&[C::new(0.0, 1.0)]).map(|p| p.coeffs().to_vec())
    );
    case!(
        "poly from_roots 200 at -100 overflows",
        Err("Overflow"),
        || Polynomial::from_roots(&vec![C::new(-100.0, 0.0); 200]).map(|p| p.coeffs().to_vec())
    );
    case!(
        "poly from_real_roots 200 at -100 overflows",
        Err("Overflow"),
        || Polynomial::from_real_roots(&[-100.0; 200]).map(|p| p.coeffs().to_vec())
    );
    case!("poly roots of zero", Err("ZeroPolynomial"), || {
        Polynomial::zero().roots().map(|r| cvals(&r))
    });
    case!("poly monic of zero", Err("ZeroPolynomial"), || {
        Polynomial::zero().monic().map(|p| p.coeffs().to_vec())
    });
    case!("poly div_rem by zero", Err("ZeroPolynomial"), || poly(&[
        1.0, 1.0
    ])?
    .div_rem(&Polynomial::zero())
    .map(|(q, _)| q.coeffs().to_vec()));
    case!(
        "poly div_rem by 1e-300 s + 1 overflows",
        Err("Overflow"),
        || poly(&[1e10, 1.0, 1.0])?
            .div_rem(&poly(&[1e-300, 1.0])?)
            .map(|(q, _)| q.coeffs().to_vec())
    );
    case!("poly monic subnormal lead", Err("NonFinite"), || poly(&[
        5e-324, 1.0
    ])?
    .monic()
    .map(|p| p.coeffs().to_vec()));
    case!("poly try_mul 1e200 overflows", Err("Overflow"), || {
        let p = poly(&[1e200, 1.0])?;
        p.try_mul(&p).map(|p| p.coeffs().to_vec())
    });
    case!("poly try_add 1.7e308 overflows", Err("Overflow"), || {
        let p = poly(&[1.7e308])?;
        p.try_add(&p).map(|p| p.coeffs().to_vec())
    });
    case!("poly try_sub -1.7e308 overflows", Err("Overflow"), || {
        let p = poly(&[1.7e308])?;
        p.try_sub(&-&p).map(|p| p.coeffs().to_vec())
    });
    case!("poly try_pow u32::MAX", Err("TooLarge"), || poly(&[
        1.0, 1.0
    ])?
    .try_pow(u32::MAX)
    .map(|p| p.coeffs().to_vec()));
    case!("poly try_pow (s+1)^1100 overflows", Err("Overflow"), || {
        poly(&[1.0, 1.0])?
            .try_pow(1100)
            .map(|p| p.coeffs().to_vec())
    });
    case!("poly try_pow constant^u32::MAX", Err("Overflow"), || poly(
        &[2.0]
    )?
    .try_pow(u32::MAX)
    .map(|p| p.coeffs().to_vec()));
    case!("poly try_pow 0.5^u32::MAX", Finite, || poly(&[0.5])?
        .try_pow(u32::MAX)
        .map(|p| p.coeffs().to_vec()));
    case!("poly try_pow (s+1)^0", Finite, || poly(&[1.0, 1.0])?
        .try_pow(0)
        .map(|p| p.coeffs().to_vec()));
    case!(
        "poly roots [1e-300, 1, 1e10]: monic overflows",
        Err("Overflow"),
        || poly(&[1e-300, 1.0, 1e10])?.roots().map(|r| cvals(&r))
    );
    case!(
        "poly roots [1e-300, 1, 1, 1e10]: monic overflows",
        Err("Overflow"),
        || poly(&[1e-300, 1.0, 1.0, 1e10])?.roots().map(|r| cvals(&r))
    );
    case!("poly roots [1, 1e300, 1]", Finite, || poly(&[
        1.0, 1e300, 1.0
    ])?
    .roots()
    .map(|r| cvals(&r)));
    case!("poly roots [1e-300; 4]", Finite, || poly(&[1e-300; 4])?
        .roots()
        .map(|r| cvals(&r)));
    case!("poly roots [1e300; 4]", Finite, || poly(&[1e300; 4])?
        .roots()
        .map(|r| cvals(&r)));
    case!("poly roots s^5 (all zero roots)", Finite, || poly(&[
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0
    ])?
    .roots()
    .map(|r| cvals(&r)));
    case!("poly roots s^4 + 1", Finite, || poly(&[
        1.0, 0.0, 0.0, 0.0, 1.0
    ])?
    .roots()
    .map(|r| cvals(&r)));
    case!("poly roots -0 coefficients", Finite, || poly(&[
        1.0, -0.0, -0.0, 1.0
    ])?
    .roots()
    .map(|r| cvals(&r)));
    for n in [100usize, 200, 300] {
        case!(
            format!("poly roots wilkinson-like degree {n}: not roots"),
            Err("LostAccuracy"),
            move || {
                let w: Vec<f64> = (1..=n).map(|k| -(k as f64) / n as f64).collect();
                Polynomial::from_real_roots(&w)?.roots().map(|r| cvals(&r))
            }
        );
    }
    for n in [50u32, 200] {
        case!(format!("poly roots (s+1)^{n}"), Safe, move || poly(&[
            1.0, 1.0
        ])?
        .try_pow(n)?
        .roots()
        .map(|r| cvals(&r)));
    }

    // ---- transfer function ----
    case!("tf new empty num", Err("EmptyInput"), || tf(&[], &[1.0])
        .map(|g| tf_vals(&g)));
    case!("tf new empty den", Err("EmptyInput"), || tf(&[1.0], &[])
        .map(|g| tf_vals(&g)));
    case!("tf new zero den", Err("ZeroPolynomial"), || tf(
        &[1.0],
        &[0.0, 0.0]
    )
    .map(|g| tf_vals(&g)));
    case!("tf new -0 den", Err("ZeroPolynomial"), || tf(
        &[1.0],
        &[-0.0]
    )
    .map(|g| tf_vals(&g)));
    case!(
        "tf new subnormal lead den overflows",
        Err("NonFinite"),
        || tf(&[1.0], &[5e-324, 1.0]).map(|g| tf_vals(&g))
    );
    for (n, x) in SPECIALS {
        let class = if x.is_finite() {
            Safe
        } else {
            Err("NonFinite")
        };
        case!(format!("tf new num [{n}]"), class, move || tf(
            &[x],
            &[1.0, 1.0]
        )
        .map(|g| tf_vals(&g)));
        case!(format!("tf new den [1, {n}]"), class, move || tf(
            &[1.0],
            &[1.0, x]
        )
        .map(|g| tf_vals(&g)));
        let class = if x.is_finite() && x > 0.0 {
            Safe
        } else {
            Err("InvalidParameter")
        };
        case!(format!("tf new_discrete ts {n}"), class, move || {
            TransferFunction::new_discrete(&[1.0], &[1.0, -0.5], x).map(|g| tf_vals(&g))
        });
        case!(format!("tf z ts {n}"), class, move || TransferFunction::z(
            x
        )
        .map(|g| tf_vals(&g)));
        let class = if x.is_finite() && x >= 0.0 {
            Safe
        } else {
            Err("InvalidParameter")
        };
        case!(format!("tf minreal tol {n}"), class, move || tf(
            &[1.0, 1.0],
            &[1.0, 3.0, 2.0]
        )?
        .minreal(x)
        .map(|g| tf_vals(&g)));
        let class = if x.is_finite() && x > 0.0 {
            Safe
        } else {
            Err("InvalidParameter")
        };
        case!(format!("tf c2d ts {n}"), class, move || tf(
            &[1.0],
            &[1.0, 1.0]
        )?
        .c2d(x, Discretization::Zoh)
        .map(|g| tf_vals(&g)));
    }
    case!("tf minreal -1", Err("InvalidParameter"), || tf(
        &[1.0],
        &[1.0, 1.0]
    )?
    .minreal(-1.0)
    .map(|g| tf_vals(&g)));
    case!("tf try_mul 1e200 overflows", Err("Overflow"), || {
        let g = tf(&[1e200], &[1.0, 1.0])?;
        g.try_mul(&g).map(|g| tf_vals(&g))
    });
    case!("tf try_add 1.5e308 overflows", Err("Overflow"), || tf(
        &[1.5e308],
        &[1.0, 1.0]
    )?
    .try_add(&tf(&[1.5e308], &[1.0, 2.0])?)
    .map(|g| tf_vals(&g)));
    case!("tf try_div 1e200 overflows", Err("Overflow"), || {
        let g = tf(&[1e200], &[1.0, 1.0])?;
        g.try_div(&tf(&[1.0], &[1e-200, 1.0])?).map(|g| tf_vals(&g))
    });
    case!("tf try_div by zero", Err("ZeroPolynomial"), || tf(
        &[1.0],
        &[1.0, 1.0]
    )?
    .try_div(&TransferFunction::gain(0.0))
    .map(|g| tf_vals(&g)));
    case!(
        "tf try_mul sample time mismatch",
        Err("SampleTimeMismatch"),
        || tf(&[1.0], &[1.0, 1.0])?
            .try_mul(&TransferFunction::new_discrete(&[1.0], &[1.0, 0.5], 0.1)?)
            .map(|g| tf_vals(&g))
    );
    case!("tf feedback 1e200 overflows", Err("Overflow"), || {
        let g = tf(&[1e200], &[1.0, 1.0])?;
        g.feedback(&g, kendali::FeedbackSign::Negative)
            .map(|g| tf_vals(&g))
    });
    case!("tf feedback algebraic loop", Err("ZeroPolynomial"), || {
        TransferFunction::gain(1.0)
            .feedback(
                &TransferFunction::gain(1.0),
                kendali::FeedbackSign::Positive,
            )
            .map(|g| tf_vals(&g))
    });
    case!("tf feedback_unity 1e300", Safe, || tf(
        &[1e300],
        &[1.0, 1.0]
    )?
    .feedback_unity()
    .map(|g| tf_vals(&g)));
    case!("tf poles 1e-300 den", Safe, || tf(
        &[1.0],
        &[1.0, 1e-300, 1e-300]
    )?
    .poles()
    .map(|r| cvals(&r)));
    case!("tf zeros zero numerator", Finite, || tf(
        &[0.0],
        &[1.0, 1.0]
    )?
    .zeros()
    .map(|r| cvals(&r)));
    case!("tf to_state_space improper", Err("Improper"), || tf(
        &[1.0, 0.0, 0.0],
        &[1.0, 1.0]
    )?
    .to_state_space()
    .map(|s| mvals(s.a())));
    case!("tf to_state_space 1e300", Safe, || tf(
        &[1e300],
        &[1.0, 1e300, 1.0]
    )?
    .to_state_space()
    .map(|s| mvals(s.a())));
    case!("tf to_state_space 1e-300", Safe, || tf(
        &[1e-300],
        &[1.0, 1e-300, 1e-300]
    )?
    .to_state_space()
    .map(|s| mvals(s.a())));
    case!("tf c2d tustin 1e300", Safe, || tf(&[1.0], &[1.0, 1e300])?
        .c2d(0.1, Discretization::Tustin)
        .map(|g| tf_vals(&g)));
    case!("tf c2d of discrete", Err("WrongTimeDomain"), || {
        TransferFunction::new_discrete(&[1.0], &[1.0, 0.5], 0.1)?
            .c2d(0.1, Discretization::Zoh)
            .map(|g| tf_vals(&g))
    });
    case!("tf with_sample_time nan", Err("InvalidParameter"), || tf(
        &[1.0],
        &[1.0, 1.0]
    )?
    .with_sample_time(Some(f64::NAN))
    .map(|g| tf_vals(&g)));
    case!("tf to_string 1e300", Finite, || Ok(vec![
        tf(&[1e300], &[1.0, 1e-300])?.to_string().len() as f64
    ]));

    // ---- state space ----
    case!(
        "ss new dimension mismatch",
        Err("DimensionMismatch"),
        || StateSpace::new(
            DMatrix::zeros(2, 2),
            DMatrix::zeros(3, 1),
            DMatrix::zeros(1, 2),
            DMatrix::zeros(1, 1)
        )
        .map(|s| mvals(s.a()))
    );
    case!("ss new non-square A", Err("DimensionMismatch"), || {
        StateSpace::new(
            DMatrix::zeros(2, 3),
            DMatrix::zeros(2, 1),
            DMatrix::zeros(1, 3),
            DMatrix::zeros(1, 1),
        )
        .map(|s| mvals(s.a()))
    });
    case!("ss new_discrete ts 0", Err("InvalidParameter"), || {
        StateSpace::new_discrete(
            dmatrix![0.5],
            dmatrix![1.0],
            dmatrix![1.0],
            dmatrix![0.0],
            0.0,
        )
        .map(|s| mvals(s.a()))
    });
    for (n, x) in SPECIALS {
        let class = if x.is_finite() {
            Safe
        } else {
            Err("NonFinite")
        };
        case!(format!("ss new A {n}"), class, move || ss1(x, 1.0)
            .map(|s| mvals(s.a())));
        case!(format!("ss new B {n}"), class, move || ss1(-1.0, x)
            .map(|s| mvals(s.b())));
        if x.is_finite() {
            case!(format!("ss poles A {n}"), Safe, move || ss2([x, x, -x, x])?
                .poles()
                .map(|r| cvals(&r)));
            case!(
                format!("ss controllability_rank A {n}"),
                Finite,
                move || Ok(vec![ss2([x, 1.0, -1.0, x])?.controllability_rank() as f64])
            );
            case!(format!("ss observability_rank A {n}"), Finite, move || Ok(
                vec![ss2([x, x, -x, x])?.observability_rank() as f64]
            ));
            case!(format!("ss c2d zoh A {n}"), Safe, move || ss2([
                x,
                1.0,
                -1.0,
                -x.abs()
            ])?
            .c2d(0.1, Discretization::Zoh)
            .map(|s| mvals(s.a())));
            case!(format!("ss to_transfer_function A {n}"), Safe, move || ss2(
                [x, 1.0, -1.0, -x.abs()]
            )?
            .to_transfer_function(0, 0)
            .map(|g| tf_vals(&g)));
            case!(format!("ss zeros A {n}"), Safe, move || ss2([
                x,
                1.0,
                -1.0,
                -x.abs()
            ])?
            .zeros()
            .map(|r| cvals(&r)));
            case!(format!("ss hinf_norm A {n}"), Safe, move || ss2([
                -x.abs(),
                1.0,
                -1.0,
                -x.abs()
            ])?
            .hinf_norm()
            .map(|h| vec![h.norm]));
            case!(format!("ss h2_norm A {n}"), Safe, move || ss2([
                -x.abs(),
                1.0,
                -1.0,
                -x.abs()
            ])?
            .h2_norm()
            .map(|h| vec![h]));
            case!(format!("ss damp A {n}"), Safe, move || ss2([
                x, 1.0, -1.0, x
            ])?
            .damp()
            .map(|d| vec![d.to_string().len() as f64]));
            case!(format!("ss step_response A {n}"), Safe, move || ss2([
                -x.abs(),
                1.0,
                -1.0,
                -x.abs()
            ])?
            .step_response(0, &[0.0, 0.5, 1.0])
            .map(|r| r.y().iter().copied().collect()));
        }
        let class = if x.is_finite() && x > 0.0 {
            Safe
        } else {
            Err("InvalidParameter")
        };
        case!(format!("ss c2d ts {n}"), class, move || ss1(-1.0, 1.0)?
            .c2d(x, Discretization::Zoh)
            .map(|s| mvals(s.a())));
    }
    case!(
        "ss to_transfer_function index out of range",
        Err("IndexOutOfRange"),
        || ss1(-1.0, 1.0)?
            .to_transfer_function(3, 0)
            .map(|g| tf_vals(&g))
    );
    case!("ss c2d of discrete", Err("WrongTimeDomain"), || {
        StateSpace::new_discrete(
            dmatrix![0.5],
            dmatrix![1.0],
            dmatrix![1.0],
            dmatrix![0.0],
            0.1,
        )?
        .c2d(0.1, Discretization::Zoh)
        .map(|s| mvals(s.a()))
    });
    case!("ss c2d A 1e300 huge norm", Safe, || ss1(-1e300, 1.0)?
        .c2d(1.0, Discretization::Zoh)
        .map(|s| mvals(s.a())));
    case!("ss c2d A 1e300 unstable", Safe, || ss1(1e300, 1.0)?
        .c2d(1.0, Discretization::Zoh)
        .map(|s| mvals(s.a())));
    case!("ss hinf_norm unstable", Safe, || ss1(1.0, 1.0)?
        .hinf_norm()
        .map(|h| vec![h.norm]));
    // documented: D ≠ 0 gives an infinite H2 norm
    case!(
        "ss h2_norm with feedthrough is documented ∞",
        Finite,
        || StateSpace::new(dmatrix![-1.0], dmatrix![1.0], dmatrix![1.0], dmatrix![1.0])?
            .h2_norm()
            .map(|h| vec![if h == f64::INFINITY { 0.0 } else { f64::NAN }])
    );
    case!("ss minimal_realization tol nan", Safe, || ss1(-1.0, 1.0)?
        .minimal_realization(f64::NAN)
        .map(|s| mvals(s.a())));
    case!("ss minimal_realization tol -1", Safe, || ss1(-1.0, 1.0)?
        .minimal_realization(-1.0)
        .map(|s| mvals(s.a())));
    case!(
        "ss controllability_rank 1e300 Krylov overflow",
        Finite,
        || {
            let s = StateSpace::new(
                DMatrix::from_element(3, 3, 1e300),
                dmatrix![1.0; 1.0; 1.0],
                dmatrix![1.0, 0.0, 0.0],
                dmatrix![0.0],
            )?;
            Ok(vec![
                s.controllability_rank() as f64,
                s.observability_rank() as f64,
            ])
        }
    );
    case!("ss controllability_rank 1e300: rank 1", Finite, || {
        let s = StateSpace::new(
            DMatrix::from_element(3, 3, 1e300),
            dmatrix![1.0; 1.0; 1.0],
            dmatrix![1.0, 0.0, 0.0],
            dmatrix![0.0],
        )?;
        if s.controllability_rank() == 1 {
            Ok(vec![1.0])
        } else {
            Ok(vec![f64::NAN])
        }
    });

    // ---- stability ----
    case!("routh zero", Err("ZeroPolynomial"), || {
        RouthTable::from_coeffs(&[0.0]).map(|t| vec![t.root_distribution().rhp as f64])
    });
    case!("routh empty", Err("EmptyInput"), || {
        RouthTable::from_coeffs(&[]).map(|t| vec![t.root_distribution().rhp as f64])
    });
    case!("routh nan", Err("NonFinite"), || RouthTable::from_coeffs(
        &[1.0, f64::NAN]
    )
    .map(|t| vec![t.root_distribution().rhp as f64]));
    for s in [1e300, 1e-300, 5e-324] {
        case!(
            format!("routh [{s:e}; 4] has no rhp root"),
            Finite,
            move || {
                let d = RouthTable::from_coeffs(&[s; 4])?.root_distribution();
                Ok(vec![if d.rhp == 0 { 0.0 } else { f64::NAN }])
            }
        );
    }
    for n in [25u32, 50, 100, 200] {
        case!(
            format!("routh (s+1)^{n} lost accuracy"),
            Err("LostAccuracy"),
            move || RouthTable::new(&poly(&[1.0, 1.0])?.try_pow(n)?)
                .map(|t| vec![t.root_distribution().rhp as f64])
        );
    }
    for n in [50u32, 100] {
        case!(
            format!("try_is_hurwitz (s+1)^{n} lost accuracy"),
            Err("LostAccuracy"),
            move || kendali::stability::try_is_hurwitz(poly(&[1.0, 1.0])?.try_pow(n)?.coeffs())
                .map(|b| vec![f64::from(u8::from(b))])
        );
        case!(
            format!("is_hurwitz (s+1)^{n} is not a wrong true"),
            Finite,
            move || {
                let p = poly(&[1.0, 1.0])?.try_pow(n)?;
                // the answer is `false` ("not shown Hurwitz"), never a sign-noise verdict
                Ok(vec![f64::from(u8::from(kendali::stability::is_hurwitz(
                    p.coeffs(),
                )))])
            }
        );
    }
    case!("try_is_hurwitz (s+1)^10", Finite, || {
        let b = kendali::stability::try_is_hurwitz(poly(&[1.0, 1.0])?.try_pow(10)?.coeffs())?;
        Ok(vec![if b { 0.0 } else { f64::NAN }])
    });
    case!("try_is_hurwitz 1e300 coefficients", Safe, || {
        kendali::stability::try_is_hurwitz(&[1.0, 1e300, 1e300, 1.0])
            .map(|b| vec![f64::from(u8::from(b))])
    });
    case!("try_derivative 1e308 s^2", Err("Overflow"), || poly(&[
        1e308, 0.0, 0.0
    ])?
    .try_derivative()
    .map(|p| p.coeffs().to_vec()));
    case!("try_derivative 1e300 s^2", Finite, || poly(&[
        1e300, 0.0, 0.0
    ])?
    .try_derivative()
    .map(|p| p.coeffs().to_vec()));
    case!("routh (s+1)^10 stable", Finite, || {
        let d = RouthTable::new(&poly(&[1.0, 1.0])?.try_pow(10)?)?.root_distribution();
        Ok(vec![if d.rhp == 0 && d.lhp == 10 {
            0.0
        } else {
            f64::NAN
        }])
    });
    case!("root_locus 1e-306/(s+1)", Safe, || root_locus(
        &tf(&[1e-306], &[1.0, 1.0])?,
        &RootLocusOptions::default()
    )
    .map(|r| r.gains().to_vec()));
    case!("root_locus 1e300/(s+1)", Safe, || root_locus(
        &tf(&[1e300], &[1.0, 1.0])?,
        &RootLocusOptions::default()
    )
    .map(|r| r.gains().to_vec()));
    case!("root_locus zero numerator", Safe, || root_locus(
        &tf(&[0.0], &[1.0, 1.0])?,
        &RootLocusOptions::default()
    )
    .map(|r| r.gains().to_vec()));
    case!("root_locus k_max nan", Safe, || root_locus(
        &tf(&[1.0], &[1.0, 1.0])?,
        &RootLocusOptions {
            k_max: Some(f64::NAN),
            ..Default::default()
        }
    )
    .map(|r| r.gains().to_vec()));
    case!("root_locus max_points usize::MAX", Safe, || root_locus(
        &tf(&[1.0], &[1.0, 1.0])?,
        &RootLocusOptions {
            max_points: usize::MAX,
            ..Default::default()
        }
    )
    .map(|r| r.gains().len().min(1) as f64)
    .map(|x| vec![x]));

    // ---- frequency ----
    for (n, x) in [
        ("1e300", 1e300),
        ("1e-300", 1e-300),
        ("1e200", 1e200),
        ("1e-200", 1e-200),
    ] {
        case!(format!("margins gain {n}/(s+1)^3"), Safe, move || margins(
            &tf(&[x], &[1.0, 3.0, 3.0, 1.0])?
        )
        .map(|m| [m.gain_margin, m.phase_margin_deg]
            .into_iter()
            .filter(|v| !v.is_infinite())
            .chain(m.gain_crossover_frequency)
            .chain(m.phase_crossover_frequency)
            .collect()));
        case!(format!("bandwidth {n}/(s+1)"), Safe, move || bandwidth(
            &tf(&[x], &[1.0, 1.0])?
        )
        .map(|b| b.into_iter().collect()));
        case!(format!("max_sensitivity {n}/(s+1)^2"), Safe, move || {
            max_sensitivity(&tf(&[x], &[1.0, 2.0, 1.0])?).map(|m| vec![m.ms])
        });
        case!(format!("nyquist {n}/(s+1)^2"), Safe, move || {
            nyquist_stability(&tf(&[x], &[1.0, 2.0, 1.0])?)
                .map(|n| vec![n.closed_loop_unstable_poles as f64])
        });
        case!(format!("bode {n}/(s+1)"), Safe, move || bode(
            &tf(&[x], &[1.0, 1.0])?,
            &[0.1, 1.0]
        )
        .map(|b| b.magnitude_db.clone()));
    }
    case!("bode empty grid", Safe, || bode(
        &tf(&[1.0], &[1.0, 1.0])?,
        &[]
    )
    .map(|b| b.magnitude_db.clone()));
    case!("bode nan frequency", Safe, || bode(
        &tf(&[1.0], &[1.0, 1.0])?,
        &[f64::NAN]
    )
    .map(|b| b.magnitude_db.clone()));
    case!("margins improper", Safe, || margins(&tf(
        &[1.0, 0.0, 0.0],
        &[1.0, 1.0]
    )?)
    .map(|m| vec![m.phase_margin_deg]));
    case!("nyquist integrator", Safe, || nyquist_stability(&tf(
        &[1.0],
        &[1.0, 1.0, 0.0]
    )?)
    .map(|n| vec![n.closed_loop_unstable_poles as f64]));
    case!("nyquist pole on axis", Safe, || nyquist_stability(&tf(
        &[1.0],
        &[1.0, 0.0, 1.0]
    )?)
    .map(|n| vec![n.closed_loop_unstable_poles as f64]));
    case!("logspace usize::MAX", Err("TooLarge"), || {
        kendali::frequency::logspace(0.0, 1.0, usize::MAX)
    });
    case!("logspace 10^400 overflows", Err("Overflow"), || {
        kendali::frequency::logspace(0.0, 400.0, 3)
    });
    case!("logspace 10^-400 underflows", Err("Overflow"), || {
        kendali::frequency::logspace(-400.0, 0.0, 3)
    });
    case!("logspace nan", Err("NonFinite"), || {
        kendali::frequency::logspace(f64::NAN, 0.0, 3)
    });

    // ---- plot (feature "plot") ----
    #[cfg(feature = "plot")]
    {
        use kendali::plot::{
            bode_svg, nyquist_svg, pole_zero_svg, pole_zero_svg_with, PlotOptions,
        };
        case!("plot nyquist 1e300/(s+1)", Safe, || nyquist_svg(
            &tf(&[1e300], &[1.0, 1.0])?,
            &[0.1, 1.0, 10.0]
        )
        .map(|s| vec![s.len() as f64]));
        case!("plot nyquist 1.7e308 gain", Safe, || nyquist_svg(
            &tf(&[1.7e308], &[1.0, 1.0])?,
            &[0.0, 1e-3, 1.0]
        )
        .map(|s| vec![s.len() as f64]));
        case!("plot pole_zero poles ±1e300", Safe, || pole_zero_svg(&tf(
            &[1.0],
            &[1.0, 0.0, -1e300]
        )?)
        .map(|s| vec![s.len() as f64]));
        case!("plot pole_zero poles 1.3e154", Safe, || pole_zero_svg(&tf(
            &[1.0],
            &[1.0, 0.0, -1.7e308]
        )?)
        .map(|s| vec![s.len() as f64]));
        case!(
            "plot x_range spanning ±1.7e308",
            Err("InvalidParameter"),
            || pole_zero_svg_with(
                &tf(&[1.0], &[1.0, 1.0])?,
                &PlotOptions::new().x_range(-1.7e308, 1.7e308)
            )
            .map(|s| vec![s.len() as f64])
        );
        case!("plot bode 1e300 gain", Safe, || bode_svg(
            &tf(&[1e300], &[1.0, 1.0])?,
            &[0.1, 1.0]
        )
        .map(|s| vec![s.len() as f64]));
        case!("plot bode empty grid", Safe, || bode_svg(
            &tf(&[1.0], &[1.0, 1.0])?,
            &[]
        )
        .map(|s| vec![s.len() as f64]));
    }

    // ---- grid ----
    case!("linspace usize::MAX", Err("TooLarge"), || {
        kendali::response::linspace(0.0, 1.0, usize::MAX)
    });
    case!("linspace nan", Safe, || kendali::response::linspace(
        0.0,
        f64::NAN,
        3
    ));
    case!("linspace 0..1e308 x 3", Safe, || {
        kendali::response::linspace(-1.7e308, 1.7e308, 3)
    });
    case!("linspace n = 0", Safe, || kendali::response::linspace(
        0.0, 1.0, 0
    ));
    case!("default_time_grid unstable", Safe, || {
        kendali::response::default_time_grid(&ss1(1.0, 1.0)?)
    });
    case!("default_time_grid A 1e-300", Safe, || {
        kendali::response::default_time_grid(&ss1(-1e-300, 1.0)?)
    });
    case!("default_time_grid A -1e300", Safe, || {
        kendali::response::default_time_grid(&ss1(-1e300, 1.0)?)
    });
    v
}

#[test]
fn adversarial_numeric_corpus() {
    let cases = cases();
    assert!(cases.len() >= 160, "only {} cases", cases.len());
    corpus::run(
        "numeric half",
        &cases,
        |(name, _, _)| name.clone(),
        |(_, f, class)| check(*class, &f()),
    );
}

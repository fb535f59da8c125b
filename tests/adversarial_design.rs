//! Issue 12, design half: an adversarial corpus over `design` (lqr, lqe, lqg, place, fixed),
//! `matrix_equations` (Lyapunov, Sylvester, Riccati) and the MIMO analysis (norms, zeros,
//! gramians, balanced reduction, transfer-function matrices). Each case is a name, a closure
//! that returns the outcome (the finite values it promises, or a typed error) and the class it
//! must get. Every case runs under `catch_unwind` (a panic is a mismatch carrying its message)
//! with a watchdog thread that aborts the process naming the case after 20 s. All mismatches
//! are collected and listed together.

mod corpus;

use kendali::design::{
    acker, dlqe, dlqr, fixed_matrix, lqe, lqg, lqg_regulator, lqi, lqr, place, place_with,
    PlaceOptions,
};
use kendali::matrix_equations::{care, dare, dlyap, lyap, sylvester, MAX_ORDER};
use kendali::state_space::Truncation;
use kendali::{Error, StateSpace, TransferFunction, TransferFunctionMatrix};
use nalgebra::{dmatrix, DMatrix};
use num_complex::Complex64 as C;

use corpus::classes::{check, Case, Class};

fn mvals(m: &DMatrix<f64>) -> Vec<f64> {
    m.iter().copied().collect()
}
fn cvals(z: &[C]) -> Vec<f64> {
    z.iter().flat_map(|z| [z.re, z.im]).collect()
}
fn m1(x: f64) -> DMatrix<f64> {
    dmatrix![x]
}
fn m2(a: [f64; 4]) -> DMatrix<f64> {
    DMatrix::from_row_slice(2, 2, &a)
}
fn ss2(a: [f64; 4]) -> Result<StateSpace, Error> {
    StateSpace::new(m2(a), dmatrix![0.0; 1.0], dmatrix![1.0, 0.0], dmatrix![0.0])
}
fn plant() -> Result<StateSpace, Error> {
    ss2([0.0, 1.0, -2.0, -3.0])
}
fn dplant() -> Result<StateSpace, Error> {
    plant()?.c2d(0.1, kendali::Discretization::Zoh)
}
fn eye(n: usize) -> DMatrix<f64> {
    DMatrix::identity(n, n)
}

const SPECIALS: [(&str, f64); 6] = [
    ("nan", f64::NAN),
    ("inf", f64::INFINITY),
    ("-inf", f64::NEG_INFINITY),
    ("1e300", 1e300),
    ("-1e300", -1e300),
    ("1e-300", 1e-300),
];

fn cases() -> Vec<Case> {
    let mut v: Vec<Case> = Vec::new();
    macro_rules! case {
        ($name:expr, $class:expr, $body:expr) => {
            v.push(($name.to_string(), Box::new($body), $class))
        };
    }
    use Class::*;

    for (n, x) in SPECIALS {
        let bad = if x.is_finite() {
            Safe
        } else {
            Err("NonFinite")
        };
        // ---- matrix equations ----
        case!(format!("lyap A[0,0]={n}"), bad, move || lyap(
            &m2([x, 1.0, 0.0, -2.0]),
            &eye(2)
        )
        .map(|m| mvals(&m)));
        case!(format!("lyap Q={n}"), bad, move || lyap(
            &m2([-1.0, 1.0, 0.0, -2.0]),
            &m2([x, 0.0, 0.0, 1.0])
        )
        .map(|m| mvals(&m)));
        case!(format!("dlyap A[0,0]={n}"), bad, move || dlyap(
            &m2([x, 0.1, 0.0, 0.5]),
            &eye(2)
        )
        .map(|m| mvals(&m)));
        case!(format!("sylvester C={n}"), bad, move || sylvester(
            &m1(-1.0),
            &m1(-2.0),
            &m1(x)
        )
        .map(|m| mvals(&m)));
        case!(format!("care A={n}"), bad, move || care(
            &m1(x),
            &m1(1.0),
            &m1(1.0),
            &m1(1.0)
        )
        .map(|s| mvals(&s.x).into_iter().chain(mvals(&s.k)).collect()));
        case!(format!("care B={n}"), bad, move || care(
            &m1(1.0),
            &m1(x),
            &m1(1.0),
            &m1(1.0)
        )
        .map(|s| mvals(&s.x).into_iter().chain(mvals(&s.k)).collect()));
        case!(format!("care Q={n}"), bad, move || care(
            &m1(1.0),
            &m1(1.0),
            &m1(x),
            &m1(1.0)
        )
        .map(|s| mvals(&s.x).into_iter().chain(mvals(&s.k)).collect()));
        case!(format!("care R={n}"), bad, move || care(
            &m1(1.0),
            &m1(1.0),
            &m1(1.0),
            &m1(x)
        )
        .map(|s| mvals(&s.x).into_iter().chain(mvals(&s.k)).collect()));
        case!(format!("dare A={n}"), bad, move || dare(
            &m1(x),
            &m1(1.0),
            &m1(1.0),
            &m1(1.0)
        )
        .map(|s| mvals(&s.x).into_iter().chain(mvals(&s.k)).collect()));
        case!(format!("dare R={n}"), bad, move || dare(
            &m1(0.5),
            &m1(1.0),
            &m1(1.0),
            &m1(x)
        )
        .map(|s| mvals(&s.x).into_iter().chain(mvals(&s.k)).collect()));
        // ---- design ----
        case!(format!("lqr Q={n}"), bad, move || lqr(
            &plant()?,
            &m2([x, 0.0, 0.0, 1.0]),
            &m1(1.0)
        )
        .map(|s| mvals(&s.k)));
        case!(format!("lqr R={n}"), bad, move || lqr(
            &plant()?,
            &eye(2),
            &m1(x)
        )
        .map(|s| mvals(&s.k)));
        case!(format!("dlqr R={n}"), bad, move || dlqr(
            &dplant()?,
            &eye(2),
            &m1(x)
        )
        .map(|s| mvals(&s.k)));
        case!(format!("lqi Q={n}"), bad, move || lqi(
            &plant()?,
            &DMatrix::from_diagonal_element(3, 3, x),
            &m1(1.0)
        )
        .map(|s| mvals(&s.k)));
        case!(format!("lqe Qn={n}"), bad, move || lqe(
            &plant()?,
            &m2([x, 0.0, 0.0, 1.0]),
            &m1(1.0)
        )
        .map(|s| mvals(&s.l)));
        case!(format!("lqe Rn={n}"), bad, move || lqe(
            &plant()?,
            &eye(2),
            &m1(x)
        )
        .map(|s| mvals(&s.l)));
        case!(format!("dlqe Rn={n}"), bad, move || dlqe(
            &dplant()?,
            &eye(2),
            &m1(x)
        )
        .map(|s| mvals(&s.l)));
        case!(format!("lqg q={n}"), bad, move || lqg(
            &plant()?,
            &m2([x, 0.0, 0.0, 1.0]),
            &m1(1.0),
            &m1(1.0),
            &m1(1.0)
        )
        .map(|g| mvals(g.regulator.a())));
        case!(format!("lqg_regulator K={n}"), bad, move || lqg_regulator(
            &plant()?,
            &dmatrix![x, 1.0],
            &dmatrix![1.0; 1.0]
        )
        .map(|g| mvals(g.a())));
        case!(format!("place A={n}"), bad, move || place(
            &m2([0.0, 1.0, x, 0.0]),
            &dmatrix![0.0; 1.0],
            &[C::new(-1.0, 0.0), C::new(-2.0, 0.0)]
        )
        .map(|p| mvals(&p.gain)));
        case!(format!("place pole={n}"), bad, move || place(
            &m2([0.0, 1.0, 0.0, 0.0]),
            &dmatrix![0.0; 1.0],
            &[C::new(x, 0.0), C::new(-2.0, 0.0)]
        )
        .map(|p| mvals(&p.gain)));
        case!(format!("acker pole={n}"), bad, move || acker(
            &m2([0.0, 1.0, 0.0, 0.0]),
            &dmatrix![0.0; 1.0],
            &[C::new(x, 0.0), C::new(-2.0, 0.0)]
        )
        .map(|k| mvals(&k)));
        case!(format!("acker B={n}"), bad, move || acker(
            &m2([0.0, 1.0, 0.0, 0.0]),
            &dmatrix![0.0; x],
            &[C::new(-1.0, 0.0), C::new(-2.0, 0.0)]
        )
        .map(|k| mvals(&k)));
        case!(format!("fixed_matrix {n}"), bad, move || {
            fixed_matrix::<1, 2>(&dmatrix![x, 1.0]).map(|a| a[0].to_vec())
        });
        // ---- MIMO analysis (the model is built with a large but finite entry) ----
        if x.is_finite() {
            let a = [0.0, 1.0, -x.abs(), -3.0];
            case!(format!("h2_norm A={n}"), Safe, move || ss2(a)?
                .h2_norm()
                .map(|h| vec![h]));
            case!(format!("hinf_norm A={n}"), Safe, move || ss2(a)?
                .hinf_norm()
                .map(|h| vec![h.norm]));
            case!(format!("zeros A={n}"), Safe, move || ss2(a)?
                .zeros()
                .map(|z| cvals(&z)));
            case!(format!("hsv A={n}"), Safe, move || ss2(a)?
                .hankel_singular_values());
            case!(format!("balanced_realization A={n}"), Safe, move || ss2(a)?
                .balanced_realization()
                .map(|(s, h)| mvals(s.a()).into_iter().chain(h).collect()));
            case!(format!("balanced_truncation A={n}"), Safe, move || ss2(a)?
                .balanced_truncation(1, Truncation::Truncate)
                .map(|t| mvals(t.model.a())));
            case!(format!("minimal_realization A={n}"), Safe, move || ss2(a)?
                .minimal_realization(1e-9)
                .map(|s| mvals(s.a())));
            case!(format!("ctrb gramian A={n}"), Safe, move || ss2(a)?
                .controllability_gramian()
                .map(|m| mvals(&m)));
            case!(format!("obsv gramian A={n}"), Safe, move || ss2(a)?
                .observability_gramian()
                .map(|m| mvals(&m)));
            case!(format!("sigma A={n}"), Safe, move || ss2(a)?
                .sigma(&[0.0, 1.0, 1e3])
                .map(|s| s.concat()));
            case!(format!("tfm from_state_space A={n}"), Safe, move || {
                let g = TransferFunctionMatrix::from_state_space(&ss2(a)?)?;
                g.sigma(&[0.1, 1.0]).map(|s| s.concat())
            });
            case!(format!("tfm gain {n}"), Safe, move || {
                TransferFunctionMatrix::gain(&m2([x, 0.0, 0.0, 1.0]), None)?
                    .to_state_space()
                    .map(|s| mvals(s.d()))
            });
        } else {
            case!(format!("ss freq_response omega={n}"), Safe, move || plant(
            )?
            .freq_response(x)
            .map(|m| m.iter().flat_map(|z| [z.re, z.im]).collect()));
            case!(format!("ss sigma omega={n}"), Safe, move || plant()?
                .sigma(&[x])
                .map(|s| s.concat()));
            case!(format!("ss evaluate s={n}"), Safe, move || plant()?
                .evaluate(C::new(x, 0.0))
                .map(|m| m.iter().flat_map(|z| [z.re, z.im]).collect()));
            case!(format!("tfm gain {n}"), bad, move || {
                TransferFunctionMatrix::gain(&m2([x, 0.0, 0.0, 1.0]), None)
                    .map(|g| vec![g.outputs() as f64])
            });
            case!(format!("tfm freq_response omega={n}"), Safe, move || {
                TransferFunctionMatrix::from_state_space(&plant()?)?
                    .freq_response(x)
                    .map(|m| m.iter().flat_map(|z| [z.re, z.im]).collect())
            });
            case!(format!("tfm sigma omega={n}"), Safe, move || {
                TransferFunctionMatrix::from_state_space(&plant()?)?
                    .sigma(&[x])
                    .map(|s| s.concat())
            });
        }
    }

    // ---- empty and 0x0 ----
    fn e() -> DMatrix<f64> {
        DMatrix::zeros(0, 0)
    }
    case!("lyap 0x0", Safe, move || lyap(&e(), &e())
        .map(|m| mvals(&m)));
    case!("dlyap 0x0", Safe, move || dlyap(&e(), &e())
        .map(|m| mvals(&m)));
    case!("sylvester 0x0", Safe, move || sylvester(&e(), &e(), &e())
        .map(|m| mvals(&m)));
    case!("care 0x0", Safe, move || care(&e(), &e(), &e(), &e())
        .map(|s| mvals(&s.x)));
    case!("dare 0x0", Safe, move || dare(&e(), &e(), &e(), &e())
        .map(|s| mvals(&s.x)));
    case!("place 0x0", Safe, move || place(&e(), &e(), &[])
        .map(|p| mvals(&p.gain)));
    case!("acker 0x0", Safe, move || acker(&e(), &e(), &[])
        .map(|k| mvals(&k)));
    case!("fixed_matrix 0x0", Safe, move || fixed_matrix::<0, 0>(&e())
        .map(|_| vec![]));
    case!("tfm new empty", Safe, || TransferFunctionMatrix::new(
        vec![]
    )
    .map(|g| vec![g.outputs() as f64]));
    case!("tfm new ragged", Err("DimensionMismatch"), || {
        let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?;
        TransferFunctionMatrix::new(vec![vec![g.clone(), g.clone()], vec![g]])
            .map(|g| vec![g.outputs() as f64])
    });
    case!("tfm identity 0", Safe, || TransferFunctionMatrix::identity(
        0, None
    )
    .map(|g| vec![g.outputs() as f64]));
    case!("tfm poles of 0x0", Safe, || TransferFunctionMatrix::zeros(
        0, 0, None
    )?
    .poles()
    .map(|p| cvals(&p)));
    case!("static gain h2 (no states) is exactly inf", Finite, || {
        StateSpace::new(e(), DMatrix::zeros(0, 1), DMatrix::zeros(1, 0), m1(2.0))?
            .h2_norm()
            .map(|h| vec![if h == f64::INFINITY { 0.0 } else { f64::NAN }])
    });
    case!("discrete static gain D=1e200 h2", Finite, || {
        StateSpace::new_discrete(
            e(),
            DMatrix::zeros(0, 2),
            DMatrix::zeros(1, 0),
            dmatrix![1e200, 1e200],
            0.1,
        )?
        .h2_norm()
        .map(|h| vec![h])
    });
    case!("discrete D=1e200 h2", Safe, || StateSpace::new_discrete(
        m1(0.5),
        m1(1.0),
        m1(1.0),
        dmatrix![1e200],
        0.1
    )?
    .h2_norm()
    .map(|h| vec![h]));
    case!("C=1e200 h2", Finite, || StateSpace::new(
        m1(-1.0),
        m1(1.0),
        m1(1e200),
        m1(0.0)
    )?
    .h2_norm()
    .map(
        |h| vec![if (h / (1e200 / 2f64.sqrt()) - 1.0).abs() < 1e-12 {
            0.0
        } else {
            f64::NAN
        }]
    ));
    case!("C=1e300 B=1e10 h2 overflows", Err("Overflow"), || {
        StateSpace::new(m1(-1.0), m1(1e10), m1(1e300), m1(0.0))?
            .h2_norm()
            .map(|h| vec![h])
    });
    case!("C=1e200 hinf", Safe, || StateSpace::new(
        m1(-1.0),
        m1(1.0),
        m1(1e200),
        m1(0.0)
    )?
    .hinf_norm()
    .map(|h| vec![h.norm]));
    case!("B=1e300 ctrb gramian", Safe, || StateSpace::new(
        m1(-1.0),
        m1(1e300),
        m1(1.0),
        m1(0.0)
    )?
    .controllability_gramian()
    .map(|m| mvals(&m)));
    case!("D=1e300 sigma", Safe, || StateSpace::new(
        m1(-1.0),
        m1(1.0),
        m1(1.0),
        m1(1e300)
    )?
    .sigma(&[1.0])
    .map(|s| s.concat()));
    case!("lqr Q=1e300 R=1e-300", Safe, || lqr(
        &plant()?,
        &(eye(2) * 1e300),
        &m1(1e-300)
    )
    .map(|s| mvals(&s.k).into_iter().chain(mvals(&s.x)).collect()));
    case!("care R=1e-300", Safe, || care(
        &m1(1.0),
        &m1(1.0),
        &m1(1.0),
        &m1(1e-300)
    )
    .map(|s| mvals(&s.k).into_iter().chain(mvals(&s.x)).collect()));
    case!("dare B=1e200", Safe, || dare(
        &m1(0.5),
        &m1(1e200),
        &m1(1.0),
        &m1(1.0)
    )
    .map(|s| mvals(&s.k).into_iter().chain(mvals(&s.x)).collect()));
    case!("lyap Q=1e308", Safe, || lyap(&m1(-1e-10), &m1(1e308))
        .map(|m| mvals(&m)));
    case!("dlyap A near 1", Safe, || dlyap(&m1(1.0 - 1e-16), &m1(1.0))
        .map(|m| mvals(&m)));
    case!("static gain hinf (no states)", Finite, || StateSpace::new(
        e(),
        DMatrix::zeros(0, 1),
        DMatrix::zeros(1, 0),
        m1(2.0)
    )?
    .hinf_norm()
    .map(|h| vec![h.norm]));
    case!("static gain zeros (no states)", Safe, || StateSpace::new(
        e(),
        DMatrix::zeros(0, 1),
        DMatrix::zeros(1, 0),
        m1(2.0)
    )?
    .zeros()
    .map(|z| cvals(&z)));
    case!("hsv (no states)", Safe, || StateSpace::new(
        e(),
        DMatrix::zeros(0, 1),
        DMatrix::zeros(1, 0),
        m1(2.0)
    )?
    .hankel_singular_values());

    // ---- dimension mismatches ----
    case!("lyap A 2x2 Q 3x3", Err("DimensionMismatch"), || lyap(
        &eye(2),
        &eye(3)
    )
    .map(|m| mvals(&m)));
    case!("lyap A 2x3", Err("DimensionMismatch"), || lyap(
        &DMatrix::zeros(2, 3),
        &eye(2)
    )
    .map(|m| mvals(&m)));
    case!("dlyap A 2x2 Q 1x1", Err("DimensionMismatch"), || dlyap(
        &(eye(2) * 0.5),
        &eye(1)
    )
    .map(|m| mvals(&m)));
    case!("sylvester C wrong", Err("DimensionMismatch"), || sylvester(
        &m1(-1.0),
        &(eye(2) * -2.0),
        &eye(2)
    )
    .map(|m| mvals(&m)));
    case!("care B rows", Err("DimensionMismatch"), || care(
        &eye(2),
        &m1(1.0),
        &eye(2),
        &m1(1.0)
    )
    .map(|s| mvals(&s.x)));
    case!("care R size", Err("DimensionMismatch"), || care(
        &m1(1.0),
        &m1(1.0),
        &m1(1.0),
        &eye(2)
    )
    .map(|s| mvals(&s.x)));
    case!("dare Q size", Err("DimensionMismatch"), || dare(
        &m1(0.5),
        &m1(1.0),
        &eye(2),
        &m1(1.0)
    )
    .map(|s| mvals(&s.x)));
    case!("lqr Q size", Err("DimensionMismatch"), || lqr(
        &plant()?,
        &eye(3),
        &m1(1.0)
    )
    .map(|s| mvals(&s.k)));
    case!("lqr R size", Err("DimensionMismatch"), || lqr(
        &plant()?,
        &eye(2),
        &eye(2)
    )
    .map(|s| mvals(&s.k)));
    case!("lqr on discrete", Err("WrongTimeDomain"), || lqr(
        &dplant()?,
        &eye(2),
        &m1(1.0)
    )
    .map(|s| mvals(&s.k)));
    case!("dlqr on continuous", Err("WrongTimeDomain"), || dlqr(
        &plant()?,
        &eye(2),
        &m1(1.0)
    )
    .map(|s| mvals(&s.k)));
    case!("lqe Qn size", Err("DimensionMismatch"), || lqe(
        &plant()?,
        &eye(3),
        &m1(1.0)
    )
    .map(|s| mvals(&s.l)));
    case!("lqg_regulator K size", Err("DimensionMismatch"), || {
        lqg_regulator(&plant()?, &dmatrix![1.0, 1.0, 1.0], &dmatrix![1.0; 1.0])
            .map(|g| mvals(g.a()))
    });
    case!("place wrong pole count", Safe, || place(
        &eye(2),
        &dmatrix![0.0; 1.0],
        &[C::new(-1.0, 0.0)]
    )
    .map(|p| mvals(&p.gain)));
    case!("place B rows", Err("DimensionMismatch"), || place(
        &eye(2),
        &dmatrix![1.0],
        &[C::new(-1.0, 0.0), C::new(-2.0, 0.0)]
    )
    .map(|p| mvals(&p.gain)));
    case!("place non-conjugate", Safe, || place(
        &m2([0.0, 1.0, 0.0, 0.0]),
        &dmatrix![0.0; 1.0],
        &[C::new(-1.0, 1.0), C::new(-2.0, 0.0)]
    )
    .map(|p| mvals(&p.gain)));
    case!("acker uncontrollable", Safe, || acker(
        &eye(2),
        &dmatrix![1.0; 1.0],
        &[C::new(-1.0, 0.0), C::new(-2.0, 0.0)]
    )
    .map(|k| mvals(&k)));
    case!("fixed_matrix wrong shape", Err("DimensionMismatch"), || {
        fixed_matrix::<2, 2>(&eye(3)).map(|a| a.concat())
    });
    case!("tfm mul mismatch", Err("DimensionMismatch"), || {
        let g = TransferFunctionMatrix::identity(2, None)?;
        let h = TransferFunctionMatrix::identity(3, None)?;
        g.try_mul(&h).map(|g| vec![g.outputs() as f64])
    });
    case!("balanced_truncation order > n", Safe, || plant()?
        .balanced_truncation(5, Truncation::Truncate)
        .map(|t| mvals(t.model.a())));
    case!("balanced_truncation unstable", Safe, || ss2([
        0.0, 1.0, 2.0, 3.0
    ])?
    .balanced_truncation(1, Truncation::Truncate)
    .map(|t| mvals(t.model.a())));
    case!("h2_norm unstable", Safe, || ss2([0.0, 1.0, 2.0, 3.0])?
        .h2_norm()
        .map(|h| vec![h]));
    case!("hinf_norm pole on axis", Safe, || ss2([
        0.0, 1.0, -1.0, 0.0
    ])?
    .hinf_norm()
    .map(|h| vec![h.norm]));
    case!("minimal_realization tol nan", Safe, || plant()?
        .minimal_realization(f64::NAN)
        .map(|s| mvals(s.a())));
    case!("minimal_realization tol -1", Safe, || plant()?
        .minimal_realization(-1.0)
        .map(|s| mvals(s.a())));
    case!("tfm minreal tol nan", Safe, || {
        TransferFunctionMatrix::from_state_space(&plant()?)?
            .minreal(f64::NAN)
            .map(|g| vec![g.outputs() as f64])
    });
    case!("place_with tolerance nan", Safe, || place_with(
        &m2([0.0, 1.0, 0.0, 0.0]),
        &dmatrix![0.0; 1.0],
        &[C::new(-1.0, 0.0), C::new(-2.0, 0.0)],
        &PlaceOptions {
            tolerance: f64::NAN,
            ..Default::default()
        }
    )
    .map(|p| mvals(&p.gain)));
    case!("place_with max_iterations usize::MAX", Safe, || place_with(
        &DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0]),
        &DMatrix::from_row_slice(3, 2, &[0.0, 1.0, 1.0, 0.0, 0.0, 1.0]),
        &[C::new(-1.0, 0.0), C::new(-2.0, 0.0), C::new(-3.0, 0.0)],
        &PlaceOptions {
            max_iterations: usize::MAX,
            ..Default::default()
        }
    )
    .map(|p| mvals(&p.gain)));

    // ---- options ----
    use kendali::design::{lqe_with, LqeOptions};
    use kendali::matrix_equations::{care_with, dare_with, RiccatiOptions};
    case!("care refinement_steps usize::MAX", Finite, || care_with(
        &m2([0.0, 1.0, -2.0, -3.0]),
        &dmatrix![0.0; 1.0],
        &eye(2),
        &m1(1.0),
        &RiccatiOptions {
            refinement_steps: usize::MAX,
            ..Default::default()
        }
    )
    .map(|s| mvals(&s.x)));
    case!("dare refinement_steps usize::MAX", Finite, || dare_with(
        &m2([0.5, 1.0, 0.0, 0.9]),
        &dmatrix![0.0; 1.0],
        &eye(2),
        &m1(1.0),
        &RiccatiOptions {
            refinement_steps: usize::MAX,
            ..Default::default()
        }
    )
    .map(|s| mvals(&s.x)));
    for (n, x) in [("nan", f64::NAN), ("inf", f64::INFINITY)] {
        case!(
            format!("care cross term {n}"),
            Err("NonFinite"),
            move || care_with(
                &m1(1.0),
                &m1(1.0),
                &m1(1.0),
                &m1(1.0),
                &RiccatiOptions {
                    cross_term: Some(m1(x)),
                    ..Default::default()
                }
            )
            .map(|s| mvals(&s.x))
        );
        case!(
            format!("lqe noise_input {n}"),
            Err("NonFinite"),
            move || lqe_with(
                &plant()?,
                &m1(1.0),
                &m1(1.0),
                &LqeOptions {
                    noise_input: Some(dmatrix![0.0; x]),
                    ..Default::default()
                }
            )
            .map(|s| mvals(&s.l))
        );
        case!(
            format!("lqe cross_covariance {n}"),
            Err("NonFinite"),
            move || lqe_with(
                &plant()?,
                &eye(2),
                &m1(1.0),
                &LqeOptions {
                    cross_covariance: Some(dmatrix![x; 0.0]),
                    ..Default::default()
                }
            )
            .map(|s| mvals(&s.l))
        );
    }
    case!(
        "care cross term wrong size",
        Err("DimensionMismatch"),
        || care_with(
            &m1(1.0),
            &m1(1.0),
            &m1(1.0),
            &m1(1.0),
            &RiccatiOptions {
                cross_term: Some(eye(2)),
                ..Default::default()
            }
        )
        .map(|s| mvals(&s.x))
    );
    case!(
        "lqe noise_input wrong rows",
        Err("DimensionMismatch"),
        || lqe_with(
            &plant()?,
            &m1(1.0),
            &m1(1.0),
            &LqeOptions {
                noise_input: Some(dmatrix![1.0; 1.0; 1.0]),
                ..Default::default()
            }
        )
        .map(|s| mvals(&s.l))
    );
    case!("lqi R wrong", Err("DimensionMismatch"), || lqi(
        &plant()?,
        &eye(3),
        &eye(2)
    )
    .map(|s| mvals(&s.k)));
    case!("lqg_regulator L nan", Err("NonFinite"), || lqg_regulator(
        &plant()?,
        &dmatrix![1.0, 1.0],
        &dmatrix![f64::NAN; 1.0]
    )
    .map(|g| mvals(g.a())));
    case!("place repeated poles beyond inputs", Safe, || place(
        &m2([0.0, 1.0, 0.0, 0.0]),
        &dmatrix![0.0; 1.0],
        &[C::new(-1.0, 0.0), C::new(-1.0, 0.0)]
    )
    .map(|p| mvals(&p.gain)));
    case!("place poles 1e300 apart", Safe, || place(
        &m2([0.0, 1.0, 0.0, 0.0]),
        &dmatrix![0.0; 1.0],
        &[C::new(-1e300, 0.0), C::new(-1e-300, 0.0)]
    )
    .map(|p| mvals(&p.gain)));
    case!("acker poles -1e200 (gain overflows)", Safe, || acker(
        &m2([0.0, 1.0, 0.0, 0.0]),
        &dmatrix![0.0; 1.0],
        &[C::new(-1e200, 0.0), C::new(-1e200, 0.0)]
    )
    .map(|k| mvals(&k)));
    case!("tfm to_state_space 1e300 gains", Safe, || {
        let g = TransferFunction::new(&[1e300], &[1.0, 1e-300])?;
        TransferFunctionMatrix::new(vec![vec![g.clone(), g]])?
            .to_state_space()
            .map(|s| mvals(s.a()).into_iter().chain(mvals(s.c())).collect())
    });
    case!("tfm dc_gain of integrator", Safe, || {
        let g = TransferFunction::new(&[1.0], &[1.0, 0.0])?;
        let d = TransferFunctionMatrix::from_siso(g).dc_gain();
        Ok(mvals(&d).into_iter().filter(|v| !v.is_infinite()).collect())
    });

    // ---- huge sizes: rejected before allocating ----
    let big = MAX_ORDER + 1;
    case!("lyap above MAX_ORDER", Err("TooLarge"), move || lyap(
        &DMatrix::from_diagonal_element(big, big, -1.0),
        &DMatrix::from_diagonal_element(big, big, 1.0)
    )
    .map(|m| vec![m[(0, 0)]]));
    case!("care above MAX_ORDER", Err("TooLarge"), move || care(
        &DMatrix::from_diagonal_element(big, big, -1.0),
        &DMatrix::zeros(big, 1),
        &DMatrix::from_diagonal_element(big, big, 1.0),
        &m1(1.0)
    )
    .map(|s| vec![s.x[(0, 0)]]));
    let bigp = kendali::design::place::MAX_STATES + 1;
    case!("place above MAX_STATES", Err("TooLarge"), move || {
        let poles: Vec<C> = (0..bigp).map(|k| C::new(-1.0 - k as f64, 0.0)).collect();
        place(
            &DMatrix::zeros(bigp, bigp),
            &DMatrix::from_element(bigp, 1, 1.0),
            &poles,
        )
        .map(|p| vec![p.gain[(0, 0)]])
    });
    case!("acker above MAX_STATES", Err("TooLarge"), move || {
        let poles: Vec<C> = (0..bigp).map(|k| C::new(-1.0 - k as f64, 0.0)).collect();
        acker(
            &DMatrix::zeros(bigp, bigp),
            &DMatrix::from_element(bigp, 1, 1.0),
            &poles,
        )
        .map(|k| vec![k[(0, 0)]])
    });
    fn huge_ss() -> Result<StateSpace, Error> {
        let n = MAX_ORDER + 1;
        StateSpace::new(
            DMatrix::from_diagonal_element(n, n, -1.0),
            DMatrix::from_element(n, 1, 1.0),
            DMatrix::from_element(1, n, 1.0),
            DMatrix::zeros(1, 1),
        )
    }
    case!("h2_norm above MAX_ORDER", Err("TooLarge"), || huge_ss()?
        .h2_norm()
        .map(|h| vec![h]));
    case!("hinf_norm above MAX_ORDER", Err("TooLarge"), || huge_ss()?
        .hinf_norm()
        .map(|h| vec![h.norm]));
    case!("zeros above MAX_ORDER", Err("TooLarge"), || huge_ss()?
        .zeros()
        .map(|z| cvals(&z)));
    case!("hsv above MAX_ORDER", Err("TooLarge"), || huge_ss()?
        .hankel_singular_values());
    case!(
        "balanced_truncation above MAX_ORDER",
        Err("TooLarge"),
        || huge_ss()?
            .balanced_truncation(1, Truncation::Truncate)
            .map(|t| mvals(t.model.a()))
    );
    case!(
        "minimal_realization above MAX_ORDER",
        Err("TooLarge"),
        || huge_ss()?
            .minimal_realization(1e-9)
            .map(|s| vec![s.states() as f64])
    );
    case!("ctrb gramian above MAX_ORDER", Err("TooLarge"), || huge_ss(
    )?
    .controllability_gramian()
    .map(|m| vec![m[(0, 0)]]));
    case!("lqr above MAX_ORDER", Err("TooLarge"), || lqr(
        &huge_ss()?,
        &eye(MAX_ORDER + 1),
        &m1(1.0)
    )
    .map(|s| vec![s.k[(0, 0)]]));
    case!("lqe above MAX_ORDER", Err("TooLarge"), || lqe(
        &huge_ss()?,
        &eye(MAX_ORDER + 1),
        &m1(1.0)
    )
    .map(|s| vec![s.l[(0, 0)]]));
    case!("tfm from_state_space above MAX_ORDER", Safe, || {
        TransferFunctionMatrix::from_state_space(&huge_ss()?).map(|g| vec![g.outputs() as f64])
    });
    case!("tfm zeros huge", Err("TooLarge"), || {
        TransferFunctionMatrix::zeros(1 << 16, 1 << 16, None).map(|g| vec![g.outputs() as f64])
    });
    case!("tfm identity usize::MAX", Err("TooLarge"), || {
        TransferFunctionMatrix::identity(usize::MAX, None).map(|g| vec![g.outputs() as f64])
    });
    v
}

#[test]
fn adversarial_design_corpus() {
    let cases = cases();
    assert!(cases.len() >= 80, "only {} cases", cases.len());
    corpus::run(
        "design half",
        &cases,
        |(name, _, _)| name.clone(),
        |(_, f, class)| check(*class, &f()),
    );
}

//! kendali used as a user would, for the ecosystem features: `approx` comparisons of models
//! and gains, and (feature `serde`, run by `.ci/run` with `--features serde`) a tuned PID saved
//! to JSON and loaded back.

use kendali::approx::{assert_relative_eq, relative_ne};
use kendali::control::{ParallelGains, StandardGains};
use kendali::{Polynomial, StateSpace, TransferFunction};

#[test]
fn a_transfer_function_and_the_transfer_function_of_its_realisation_are_close() {
    let g = TransferFunction::new(&[2.0, 1.0], &[1.0, 3.0, 5.0, 1.0]).unwrap();
    let ss: StateSpace = g.to_state_space().unwrap();
    let back = ss.to_transfer_function(0, 0).unwrap();
    // not bit-identical after the round trip through A, B, C, D ...
    assert_relative_eq!(g, back, epsilon = 1e-12, max_relative = 1e-12);
    // ... and the comparison can fail: a 1 % change of one coefficient is not close
    let h = TransferFunction::new(&[2.02, 1.0], &[1.0, 3.0, 5.0, 1.0]).unwrap();
    assert!(relative_ne!(g, h, max_relative = 1e-6));
}

#[test]
fn polynomials_compare_with_leading_zero_padding() {
    let p = Polynomial::new(&[1.0, 2.0]).unwrap();
    let q = Polynomial::new(&[1e-18, 1.0, 2.0 + 1e-15]).unwrap();
    assert_relative_eq!(p, q, epsilon = 1e-12);
    assert!(relative_ne!(p, q, epsilon = 1e-20, max_relative = 1e-20));
}

#[test]
fn state_space_compares_element_wise_not_up_to_similarity() {
    let g = TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0]).unwrap();
    let a = g.to_state_space().unwrap();
    assert_relative_eq!(a, a.clone());
    // the same transfer function in other coordinates (states swapped) is far apart
    let p = nalgebra::dmatrix![0.0, 1.0; 1.0, 0.0];
    let b = StateSpace::new(&p * a.a() * &p, &p * a.b(), a.c() * &p, a.d().clone()).unwrap();
    assert!(relative_ne!(a, b, max_relative = 1e-3));
    assert_relative_eq!(
        a.to_transfer_function(0, 0).unwrap(),
        b.to_transfer_function(0, 0).unwrap(),
        epsilon = 1e-12
    );
}

#[test]
fn gains_convert_back_to_close_gains() {
    let p = ParallelGains {
        kp: 2.0,
        ki: 0.7,
        kd: 0.3,
    };
    let back = p.try_to_standard().unwrap().to_parallel();
    assert_relative_eq!(p, back, max_relative = 1e-15);
    // equal infinities (no integral action) compare equal
    let pd = StandardGains {
        kp: 1.0,
        ti: f64::INFINITY,
        td: 0.1,
    };
    assert_relative_eq!(pd, pd);
    assert!(relative_ne!(pd, StandardGains { td: 0.2, ..pd }));
}

#[cfg(feature = "serde")]
mod serde_round_trip {
    use kendali::control::{Pid, PidOptions};
    use kendali::tuning::{amigo, ControllerType, FopdtParameters};
    use kendali::Tuning;

    #[test]
    fn a_tuned_pid_saved_and_loaded_gives_the_same_outputs() {
        // tune from a first-order-plus-dead-time model with the AMIGO rule
        let model = FopdtParameters {
            gain: 2.0,
            dead_time: 0.4,
            time_constant: 3.0,
        };
        let tuning = amigo(ControllerType::Pid, &model).unwrap();
        let options = PidOptions {
            output_min: -10.0,
            output_max: 10.0,
            ..PidOptions::default()
        };
        let mut pid = Pid::new(tuning.to_standard(), options).unwrap();

        // save: the tuning record and the controller, as a configuration file would hold them
        let saved_tuning = serde_json::to_string(&tuning).unwrap();
        let saved_pid = serde_json::to_string_pretty(&pid).unwrap();
        assert!(saved_pid.contains("\"output_max\": 10.0"), "{saved_pid}");

        // load on the "target"
        let loaded_tuning: Tuning = serde_json::from_str(&saved_tuning).unwrap();
        assert_eq!(loaded_tuning, tuning);
        assert_eq!(loaded_tuning.source(), tuning.source());
        let mut loaded: Pid<f64> = serde_json::from_str(&saved_pid).unwrap();
        assert_eq!(loaded, pid);

        // the same control outputs, sample by sample, through saturation and back
        let mut y = 0.0;
        for k in 0..2_000 {
            let r = if k < 1_000 { 1.0 } else { -3.0 };
            let a = pid.update(r, y, 0.01);
            let b = loaded.update(r, y, 0.01);
            assert_eq!(a, b, "sample {k}");
            y += 0.01 * (a.output - y); // a crude first-order plant
        }
    }

    #[test]
    fn a_pid_with_unbounded_output_and_no_integral_round_trips_through_json() {
        let pd = kendali::control::StandardGains {
            kp: 1.5,
            ti: f64::INFINITY,
            td: 0.2,
        };
        let pid = Pid::new(pd, PidOptions::default()).unwrap();
        let text = serde_json::to_string(&pid).unwrap();
        assert!(
            text.contains("\"-inf\"") && text.contains("\"inf\""),
            "{text}"
        );
        let back: Pid<f64> = serde_json::from_str(&text).unwrap();
        assert_eq!(back, pid);
        let gains_text = serde_json::to_string(&pd).unwrap();
        assert_eq!(gains_text, r#"{"kp":1.5,"ti":"inf","td":0.2}"#);
    }
}

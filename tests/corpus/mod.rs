//! The runner shared by the adversarial corpora (`tests/adversarial_*.rs`): every case runs
//! under `catch_unwind` (a panic is a mismatch carrying its message), a watchdog thread aborts
//! the process naming a case that runs over 20 s (a hang is a named failure, not a CI
//! timeout), and every mismatch is collected and listed together.

/// Outcome classes of the numeric and design corpora (the time corpus has its own).
#[allow(dead_code)]
pub mod classes;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How long one case may run before the watchdog aborts the process.
pub const WATCHDOG: Duration = Duration::from_secs(20);

static CURRENT: Mutex<Option<(String, Instant)>> = Mutex::new(None);

/// Runs every case: `name` names it, `run` runs it and returns `Some(mismatch)` when the
/// outcome is not of the class it must get. Panics listing every mismatch (and panic).
pub fn run<T>(
    what: &str,
    cases: &[T],
    name: impl Fn(&T) -> String,
    run: impl Fn(&T) -> Option<String>,
) {
    eprintln!("adversarial corpus ({what}): {} cases", cases.len());
    std::thread::spawn(|| loop {
        std::thread::sleep(Duration::from_millis(200));
        if let Some((name, start)) = CURRENT.lock().unwrap_or_else(|e| e.into_inner()).as_ref() {
            if start.elapsed() > WATCHDOG {
                eprintln!("HANG: case `{name}` ran over {WATCHDOG:?}");
                std::process::abort();
            }
        }
    });
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut mismatches = Vec::new();
    for case in cases {
        let n = name(case);
        *CURRENT.lock().unwrap_or_else(|e| e.into_inner()) = Some((n.clone(), Instant::now()));
        let problem = match catch_unwind(AssertUnwindSafe(|| run(case))) {
            Ok(p) => p,
            Err(p) => Some(format!(
                "panicked: {}",
                p.downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default()
            )),
        };
        if let Some(p) = problem {
            mismatches.push(format!("{n}: {p}"));
        }
    }
    *CURRENT.lock().unwrap_or_else(|e| e.into_inner()) = None;
    std::panic::set_hook(hook);
    assert!(
        mismatches.is_empty(),
        "{} of {} cases mismatched:\n{}",
        mismatches.len(),
        cases.len(),
        mismatches.join("\n")
    );
}

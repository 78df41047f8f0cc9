//! Generated hostile input through the scenario and sweep readers, on the stable toolchain in
//! the normal test suite: the repository's example files, mutated byte by byte, line by line
//! and value by value by a seeded generator, must each be accepted or refused with a one-line
//! error, never a panic. (A fixed seed keeps a failure reproducible; the count keeps the test
//! to a few seconds.)

use gannet_core::scenario::{ScenarioSpec, SweepSpec};

/// xorshift64*: a small, seeded, reproducible generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Values a user or a fuzzer tries: extremes of f64, wrong types, empty arrays, huge counts.
const HOSTILE: [&str; 16] = [
    "5e-324",
    "1.797e308",
    "-1.797e308",
    "nan",
    "inf",
    "-inf",
    "0",
    "-0.0",
    "1e300",
    "\"fast\"",
    "[]",
    "[1e308, 1e308]",
    "{}",
    "true",
    "1000001",
    "9223372036854775807",
];

fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    for _ in 0..1 + rng.below(3) {
        let i = rng.below(lines.len());
        match rng.below(4) {
            // A value replaced by a hostile one.
            0 => {
                if let Some((k, _)) = lines[i].split_once('=') {
                    lines[i] = format!("{k}= {}", HOSTILE[rng.below(HOSTILE.len())]);
                }
            }
            // A line dropped or doubled.
            1 => {
                lines.remove(i);
                if lines.is_empty() {
                    lines.push(String::new());
                }
            }
            2 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            // A byte changed.
            _ => {
                let mut b = lines[i].clone().into_bytes();
                if !b.is_empty() {
                    let j = rng.below(b.len());
                    b[j] = b"[]{}=\".,#0-e \n"[rng.below(14)];
                }
                lines[i] = String::from_utf8_lossy(&b).into_owned();
            }
        }
    }
    lines.join("\n")
}

fn example(name: &str) -> String {
    std::fs::read_to_string(format!("{}/../examples/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn mutated_scenario_and_sweep_files_never_panic() {
    let scenarios = [
        example("neck.toml"),
        example("neck_design.toml"),
        example("optimize_80deg.toml"),
    ];
    let sweep = example("sweep.toml");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut accepted, mut refused) = (0, 0);
    for case in 0..3000 {
        let (text, is_sweep) = if case % 4 == 3 {
            (mutate(&mut rng, &sweep), true)
        } else {
            (mutate(&mut rng, &scenarios[case % 3]), false)
        };
        let result = std::panic::catch_unwind(|| {
            if is_sweep {
                SweepSpec::from_toml(&text)
                    .map(|s| s.run_count())
                    .map(|_| ())
            } else {
                ScenarioSpec::from_toml(&text)
                    .and_then(|s| s.build())
                    .map(|_| ())
            }
        });
        match result {
            Ok(Ok(())) => accepted += 1,
            Ok(Err(e)) => {
                let e = e.to_string();
                assert!(
                    !e.contains('\n'),
                    "case {case}: a many-line error for\n{text}\n{e}"
                );
                assert!(
                    !e.contains("inf m") && !e.contains("NaN m"),
                    "case {case}: {e}"
                );
                refused += 1;
            }
            Err(_) => panic!("case {case} panicked on\n{text}"),
        }
    }
    // Both kinds of answer occur: the mutations are neither all harmless nor all fatal.
    assert!(
        accepted > 100 && refused > 100,
        "{accepted} accepted, {refused} refused"
    );
}

/// A fit table file that never ends (`/dev/zero`, which reports no size) is read only to the
/// scenario files' limit and refused in one line naming it, not read until memory runs out
/// (found with the `scenario` fuzz target: fuzz/regressions/scenario/fit-table-dev-zero).
#[test]
fn a_fit_table_without_end_is_refused_at_the_file_limit() {
    let text = "nose.beta_deg = 45\nentry.speed = 3\nnose.fit_table = \"/dev/zero\"\n";
    let e = ScenarioSpec::from_toml(text).unwrap_err().to_string();
    assert!(!e.contains('\n'), "{e}");
    assert!(
        e.contains("fit table /dev/zero") && e.contains("8 MiB"),
        "{e}"
    );
}

/// A quoted key holding a newline is named escaped, so that the error stays one line (found
/// by the `scenario` fuzz target: fuzz/regressions/scenario/field-name-with-a-newline).
#[test]
fn a_key_with_a_newline_is_named_on_one_line() {
    let e = ScenarioSpec::from_toml("\"entry.a\\nb\" = 5.4\n")
        .unwrap_err()
        .to_string();
    assert!(!e.contains('\n'), "{e}");
    assert!(e.contains("entry.a\\nb"), "{e}");
}

/// A sweep key holding a newline is named escaped in the runs' errors (found with the `sweep`
/// fuzz target after the scenario's: fuzz/regressions/sweep/*-with-a-newline).
#[test]
fn a_sweep_key_with_a_newline_is_named_on_one_line() {
    for text in [
        "[grid]\n\"nose.a\\nb\" = [1]\n",
        "[grid]\n\"projectile.masses\\n.0\" = [1]\n",
        "[grid]\n\"nose\\n.x\" = []\n",
    ] {
        let e = SweepSpec::from_toml(text)
            .and_then(|s| s.expand())
            .map(|_| ())
            .unwrap_err()
            .to_string();
        assert!(!e.contains('\n'), "{text}: {e}");
    }
}

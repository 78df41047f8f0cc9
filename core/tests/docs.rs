//! docs/quantities.md is what the declarations say: regenerate it with
//! `GANNET_UPDATE_DOCS=1 cargo test -p gannet-core --test docs` and commit.

use gannet_core::observe::{self, law};
use gannet_core::quantity::{Quantity, markdown_table};
use gannet_core::{metrics, parameters};

fn document() -> String {
    let mut d = String::from(
        "# Quantities\n\n\
         Every quantity Gannet reads or reports, generated from the declarations in `core/src` \
         (`parameters.rs`, `observe.rs`, `metrics.rs`): the scenario files, the CLI, the FMUs and \
         the CSV files use these names and units. Ranges are open `(` or closed `[`; an FMU \
         declares an open end as the nearest allowed number.\n\n",
    );
    d += "## Inputs\n\nSet in a scenario file by `key`; FMU parameters and inputs are named by `name`.\n\n";
    d += &markdown_table(parameters::ALL);
    d += "\nOptions that take a word:\n\n| key | name | allowed | default | meaning |\n|---|---|---|---|---|\n";
    for c in parameters::CHOICES {
        d += &format!(
            "| `{}` | `{}` | {} | {} | {} |\n",
            c.key,
            c.name,
            c.values.join(", "),
            c.default,
            c.description
        );
    }
    d += "\n## Fit tables\n\n\
          The law's fit values as polynomials of the cone angle, in the form of the paper's Table 4 \
          (eqs. A 1-A 4), in place of the paper's: a scenario gives one inline as \
          `[nose.fit_polynomials]`, or names a file whose whole content is that table with \
          `nose.fit_table = \"FILE\"` (relative to the scenario file; `gannet fit --family` \
          writes one). Coefficients come highest power first. Values in `[nose.fit]` still win \
          over the table's, and each value the table gives at the scenario's `nose.beta_deg` must \
          lie in the range of its `nose.fit.*` input above.\n\n";
    d += &markdown_table(parameters::FIT_TABLE);
    d += "\n## Switches\n\nOn/off options of the FMUs (Boolean parameters).\n\n| name | default | meaning |\n|---|---|---|\n";
    for s in parameters::SWITCHES {
        d += &format!("| `{}` | {} | {} |\n", s.name, s.default, s.description);
    }
    d += "\n## The law at one depth and velocity\n\n";
    let law: Vec<&Quantity> = law::ALL.iter().map(|o| &o.quantity).collect();
    d += &markdown_table(
        law.into_iter()
            .chain([&law::F_ADDED_INERTIA, &law::F_TOTAL]),
    );
    d += "\n## A projectile at one instant (time-series columns)\n\n\
          Per-segment quantities are columns `x[1]` .. `x[N]` (1 = rear body, N = nose), per-link \
          ones `L[1]` .. `L[N-1]`; a CSV header adds the unit, `F_drag [N]`.\n\n";
    let cols = observe::columns(2);
    let mut seen: Vec<&Quantity> = vec![];
    for c in &cols {
        let q = c.quantity();
        if !seen.iter().any(|s| s.name == q.name) {
            seen.push(q);
        }
    }
    d += &markdown_table(seen);
    d += "\n## Metrics of a run (`simulate --json`, sweep CSV)\n\n";
    d += &markdown_table(metrics::ALL.iter().map(|m| &m.quantity));
    d += "\n`peak_kind_body` and `peak_kind_nose` say how `c_max_body` and `c_max_nose` were found:\n\n";
    for k in metrics::PeakKind::ALL {
        d += &format!("- `{}`: {}\n", k.name(), k.meaning());
    }
    d
}

#[test]
fn quantities_md_is_generated_from_the_declarations() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/quantities.md");
    let want = document();
    if std::env::var_os("GANNET_UPDATE_DOCS").is_some() {
        std::fs::write(path, &want).unwrap();
    }
    let have = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        have == want,
        "{path} differs from the declarations: run `GANNET_UPDATE_DOCS=1 cargo test -p gannet-core --test docs` and commit"
    );
}

//! docs/quantities.md is what the declarations say: regenerate it with
//! `GANNET_UPDATE_DOCS=1 cargo test -p gannet-core --test docs` and commit.

use gannet_core::observe::{self, law};
use gannet_core::quantity::{Quantity, markdown_table};
use gannet_core::scenario::{SPRING_KEY, ScenarioSpec, keys};
use gannet_core::{metrics, parameters};

fn document() -> String {
    let mut d = String::from(
        "# Quantities\n\n\
         Every quantity Gannet reads or reports, generated from the declarations in `core/src` \
         (`parameters.rs`, `observe.rs`, `metrics.rs`): the scenario files, the CLI, the FMUs and \
         the CSV files use these names and units. Ranges are open `(` or closed `[`; an FMU \
         declares an open end as the nearest allowed number.\n\n",
    );
    d += "## Inputs\n\nSet in a scenario file by `key` (the column lists the keys the scenario reader takes, \
          and says which a scenario must give: its default is then the CLI's, which a scenario \
          file does not have); FMU parameters and inputs are named by `name`.\n\n";
    d += &inputs_table();
    d += "\nOptions that take a word:\n\n| key | name | allowed | default | meaning |\n|---|---|---|---|---|\n";
    d += &format!(
        "| `{SPRING_KEY}` | `k` (FMU) | rigid, firm, soft, or a stiffness in N/m | rigid (the CLI's: firm) | the paper's spring between body and nose, with its prototype's masses; instead of `projectile.masses` |\n"
    );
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

/// What a quantity the scenario reader does not take is, where a user meets it instead.
const NOT_SCENARIO_KEYS: [(&str, &str); 5] = [
    (
        "projectile.segments",
        "not a key: N is the length of `projectile.masses` (an FMU's N is its package's)",
    ),
    (
        "projectile.neck.profile",
        "`projectile.neck.mass_profile`, `.stiffness_profile`, `.damping_profile`",
    ),
    (
        "depth",
        "not a key: an input of the WaterEntryForce FMU and of `gannet law --depth`",
    ),
    (
        "velocity",
        "not a key: an input of the WaterEntryForce FMU and of `gannet law --velocity`",
    ),
    (
        "acceleration",
        "not a key: an input of the WaterEntryForce FMU",
    ),
];

/// The inputs' table, its key column from what the scenario reader takes
/// (`scenario::keys`): a key it takes, marked when a scenario must give it; else where the
/// quantity is set instead.
fn inputs_table() -> String {
    let table = markdown_table(parameters::ALL);
    let mut lines = table.lines();
    let mut t: String = lines.by_ref().take(2).map(|l| format!("{l}\n")).collect();
    for (q, line) in parameters::ALL.iter().zip(lines) {
        let rest = line
            .strip_prefix(&format!("| `{}` |", q.key))
            .expect("markdown_table starts each row with its key");
        let key = if keys::accepts(q.key) {
            let must = keys::required(q.key);
            format!("`{}`{}", q.key, if must { " (required)" } else { "" })
        } else {
            let (_, instead) = NOT_SCENARIO_KEYS
                .iter()
                .find(|(k, _)| *k == q.key)
                .unwrap_or_else(|| panic!("{}: the scenario reader does not take it; say where it is set in NOT_SCENARIO_KEYS", q.key));
            instead.to_string()
        };
        let mut row = format!("| {key} |{rest}");
        if keys::required(q.key) {
            let d = q
                .default
                .map_or(String::new(), gannet_core::quantity::number);
            row = row.replacen(
                &format!(" | {d} | "),
                &format!(" | none; the CLI's {d} | "),
                1,
            );
        }
        t += &row;
        t += "\n";
    }
    t
}

#[test]
fn every_documented_scenario_key_is_accepted_by_a_scenario_file() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/quantities.md");
    let text = std::fs::read_to_string(path).unwrap();
    let inputs = &text[text.find("## Inputs").unwrap()..text.find("## Fit tables").unwrap()];
    let mut checked = 0;
    for line in inputs.lines().filter(|l| l.starts_with("| `")) {
        let key = line[3..].split('`').next().unwrap();
        // Every documented key, set alone in a file, is a field the reader knows.
        let file = match key.rsplit_once('.') {
            Some((section, field)) => format!("[{section}]\n{field} = 1.0\n"),
            None => continue,
        };
        let e = ScenarioSpec::from_toml(&file).err().map(|e| e.to_string());
        assert!(
            !e.as_deref().unwrap_or("").contains("unknown field"),
            "{key} is documented but refused: {e:?}"
        );
        checked += 1;
    }
    // beta, d, h_body, the four fits, rho, g, masses, stiffness, damping, the neck's six and
    // spring, solver, speed, height and the six of [run].
    assert!(checked >= 25, "{checked} keys");
    // What a scenario must give is marked, and no longer given a default of its own.
    assert!(inputs.contains("| `nose.beta_deg` (required) |"));
    assert!(
        inputs.contains("| `entry.speed` (required) |") && inputs.contains("none; the CLI's 3.1")
    );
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

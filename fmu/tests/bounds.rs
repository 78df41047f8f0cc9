//! What a modelDescription declares is what the binary enforces: for every parameter with a
//! declared `min` or `max` (inclusive in FMI 2.0), the bound itself is accepted and the nearest
//! value outside it is refused, for both FMUs.

mod common;

use common::{Fmu, ME};
use gannet_fmu::fmi2::fmi2Status::{fmi2Error, fmi2OK};
use gannet_fmu::models::packages;

/// `(name, min, max)` of every Real parameter, read from the XML as a host reads it.
fn declared_bounds(xml: &str) -> Vec<(String, Option<f64>, Option<f64>)> {
    let attr = |s: &str, key: &str| {
        let k = format!(" {key}=\"");
        s.find(&k).map(|i| {
            let rest = &s[i + k.len()..];
            rest[..rest.find('"').unwrap()].to_string()
        })
    };
    let mut out = vec![];
    let lines: Vec<&str> = xml.lines().collect();
    for w in lines.windows(2) {
        if w[0].contains("<ScalarVariable") && w[0].contains("causality=\"parameter\"") {
            if !w[1].contains("<Real") {
                continue;
            }
            let name = attr(w[0], "name").unwrap();
            let num = |k| attr(w[1], k).map(|v| v.parse::<f64>().unwrap());
            out.push((name, num("min"), num("max")));
        }
    }
    out
}

#[test]
fn every_declared_bound_is_the_binarys() {
    let mut checked = 0;
    for n in [1, 2, 5] {
        for p in packages(n).unwrap() {
            let xml = p.model_description();
            for (name, min, max) in declared_bounds(&xml) {
                for (bound, outside) in
                    [(min, min.map(f64::next_down)), (max, max.map(f64::next_up))]
                {
                    let (Some(bound), Some(outside)) = (bound, outside) else {
                        continue;
                    };
                    let f = Fmu::new(&p, ME);
                    assert_eq!(
                        f.set(&name, bound),
                        fmi2OK,
                        "{} {name} = {bound:e} (declared bound): {}",
                        p.identifier(),
                        f.last_log()
                    );
                    assert_eq!(
                        f.set(&name, outside),
                        fmi2Error,
                        "{} {name} = {outside:e} (outside the declared bound)",
                        p.identifier()
                    );
                    assert!(f.last_log().contains(&name), "{}", f.last_log());
                    checked += 1;
                }
            }
        }
    }
    // Both ends of beta, d, rho and g, the lower end of h_body and of the four fits: the law;
    // a projectile of N segments adds both ends of U0, of its N masses and of its N - 1
    // stiffnesses and dampers.
    let law = 2 * 4 + 1 + 4;
    let projectile = |n: usize| law + 2 + 2 * n + 4 * (n - 1);
    assert_eq!(
        checked,
        3 * law + projectile(1) + projectile(2) + projectile(5)
    );
}

#[test]
fn a_closed_bound_initializes() {
    // A closed end is a real value of the physics (no body behind the cone, no gravity, no
    // spring, no damper, no drag): the model must run there, not only accept it.
    for p in packages(2).unwrap() {
        for (name, min, _) in declared_bounds(&p.model_description()) {
            let Some(min) = min.filter(|&m| m == 0.0) else {
                continue;
            };
            let f = Fmu::new(&p, ME);
            // A fit value is used with the paper's fit switched off.
            if f.names.iter().any(|n| n == "use_paper_fit") {
                assert_eq!(f.set_bool("use_paper_fit", false), fmi2OK);
            }
            assert_eq!(f.set(&name, min), fmi2OK);
            assert_eq!(
                f.init(0.0, None),
                fmi2OK,
                "{} {name} = {min}: {}",
                p.identifier(),
                f.last_log()
            );
        }
    }
}

/// Every declared `min` and `max` of every Real parameter of both FMUs, set alone on the
/// defaults through `fmi2SetReal`, initializes and gives a finite value for every Real
/// variable. A value the switches make unused is tried with its switch set to use it: a fit
/// value with `use_paper_fit = false`, a mass or the cone angle with `use_prototype_masses =
/// false` (the prototypes exist for 10 to 80 deg only, as that switch's description says).
#[test]
fn every_declared_bound_initializes_to_finite_values() {
    use gannet_fmu::model::variables::{Causality, Kind};
    let mut failures = vec![];
    let mut checked = 0;
    for n in [1, 2, 5] {
        for p in packages(n).unwrap() {
            let vars = &p.model.info().variables;
            for (name, min, max) in declared_bounds(&p.model_description()) {
                for bound in [min, max].into_iter().flatten() {
                    let f = Fmu::new(&p, ME);
                    let has = |s: &str| f.names.iter().any(|n| n == s);
                    let fit = ["C_ds", "Lp_over_h", "k_added_mass", "tau"].contains(&name.as_str());
                    if fit && has("use_paper_fit") {
                        assert_eq!(f.set_bool("use_paper_fit", false), fmi2OK);
                    }
                    if (name == "beta_deg" || name.starts_with("m[")) && has("use_prototype_masses")
                    {
                        assert_eq!(f.set_bool("use_prototype_masses", false), fmi2OK);
                    }
                    assert_eq!(f.set(&name, bound), fmi2OK, "{name} = {bound:e}");
                    let s = f.init(0.0, None);
                    checked += 1;
                    if s != fmi2OK {
                        failures.push(format!(
                            "{} {name} = {bound:e}: {s:?} {}",
                            p.identifier(),
                            f.last_log()
                        ));
                        continue;
                    }
                    let reals = vars
                        .iter()
                        .filter(|v| v.kind == Kind::Real && v.causality != Causality::Parameter);
                    for v in reals {
                        let mut x = f64::NAN;
                        let vr = f.vr(&v.name);
                        let s = unsafe { gannet_fmu::fmi2::fmi2GetReal(f.c, &vr, 1, &mut x) };
                        if s != fmi2OK || !x.is_finite() {
                            failures.push(format!(
                                "{} {name} = {bound:e}: {} = {x} ({s:?})",
                                p.identifier(),
                                v.name
                            ));
                        }
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // Not vacuous: both ends of beta, d, rho, g, U0, every mass, stiffness and damper.
    assert!(checked > 60, "{checked} bounds checked");
}

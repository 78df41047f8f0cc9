//! Directional and adjoint derivatives, written once for every model and both FMI versions:
//! the checks of the value references and seeds, then the model's exact [`Model::tangent`].
//!
//! Knowns are the continuous states and the inputs. Derivatives with respect to parameters are
//! not provided: a parameter among the knowns is an error whose log says so (a host wanting
//! parameter sensitivities perturbs the parameter itself).
//!
//! [`Model::tangent`]: crate::model::Model::tangent

use super::instance::Instance;
use super::state::ModelState;
use crate::model::variables::{Causality, Kind};

impl Instance {
    /// The name of value reference `vr`, checked to exist.
    fn checked_name(&self, vr: u32, role: &str) -> Result<&str, String> {
        let info = self.model.info();
        info.variables
            .get(vr as usize)
            .map(|v| v.name.as_str())
            .ok_or_else(|| {
                format!(
                    "unknown value reference {vr} among the {role} (this model has 0..{})",
                    info.variables.len()
                )
            })
    }

    /// Refuses a known that is not a Real state or input.
    fn check_known(&self, vr: u32) -> Result<(), String> {
        let name = self.checked_name(vr, "knowns")?;
        let info = self.model.info();
        let v = &info.variables[vr as usize];
        if v.kind != Kind::Real {
            return Err(format!(
                "{name} is not a Real variable: it has no derivative"
            ));
        }
        if info.states.contains(&(vr as usize)) || v.causality == Causality::Input {
            return Ok(());
        }
        Err(match v.causality {
            Causality::Parameter => format!(
                "{name} is a parameter: derivatives with respect to parameters are not provided (knowns are the continuous states and the inputs)"
            ),
            _ => format!("{name} is neither a continuous state nor an input: it cannot be a known"),
        })
    }

    /// Refuses an unknown that is not an output or a state derivative.
    fn check_unknown(&self, vr: u32) -> Result<(), String> {
        let name = self.checked_name(vr, "unknowns")?;
        let info = self.model.info();
        let v = &info.variables[vr as usize];
        if v.causality == Causality::Output || info.derivatives.contains(&(vr as usize)) {
            return Ok(());
        }
        Err(format!(
            "{name} is neither an output nor a state derivative: it cannot be an unknown"
        ))
    }

    /// Checks common to both directions; the tangent of `seed` (indexed by value reference).
    fn tangent_of(&mut self, seed: &[f64]) -> Result<Vec<f64>, String> {
        if matches!(
            self.state,
            ModelState::Instantiated | ModelState::InitializationMode
        ) {
            return Err(
                "directional derivatives are available once initialization mode is exited".into(),
            );
        }
        let mut out = vec![0.0; self.values.len()];
        let t = self.time;
        self.model.tangent(&self.values, t, seed, &mut out)?;
        Ok(out)
    }

    /// Refuses knowns, unknowns or seeds that are not what a derivative is asked of.
    fn check_request(&self, unknowns: &[u32], knowns: &[u32], seeds: &[f64]) -> Result<(), String> {
        for &k in knowns {
            self.check_known(k)?;
        }
        for &u in unknowns {
            self.check_unknown(u)?;
        }
        match seeds.iter().position(|s| !s.is_finite()) {
            Some(i) => Err(format!("seed {i} = {} is not finite", seeds[i])),
            None => Ok(()),
        }
    }

    /// `sensitivity[i] = sum_j d unknown_i / d known_j seed[j]` (FMI 2.0 `dvUnknown`, FMI 3.0
    /// `sensitivity`). `seed` has the knowns' length, `sensitivity` the unknowns'.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), String> {
        self.check_request(unknowns, knowns, seed)?;
        let mut full = vec![0.0; self.values.len()];
        for (&k, &s) in knowns.iter().zip(seed) {
            full[k as usize] += s;
        }
        let out = self.tangent_of(&full)?;
        let result: Vec<f64> = unknowns.iter().map(|&u| out[u as usize]).collect();
        self.finite(&result, unknowns, "the derivative of")?;
        sensitivity
            .iter_mut()
            .zip(&result)
            .for_each(|(o, r)| *o = *r);
        Ok(())
    }

    /// `sensitivity[j] = sum_i seed[i] d unknown_i / d known_j` (FMI 3.0 adjoint derivatives):
    /// one tangent per known. `seed` has the unknowns' length, `sensitivity` the knowns'.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), String> {
        self.check_request(unknowns, knowns, seed)?;
        let mut unit = vec![0.0; self.values.len()];
        let mut result = vec![0.0; knowns.len()];
        for (o, &k) in result.iter_mut().zip(knowns) {
            unit[k as usize] = 1.0;
            let column = self.tangent_of(&unit)?;
            unit[k as usize] = 0.0;
            *o = unknowns
                .iter()
                .zip(seed)
                .map(|(&u, &s)| s * column[u as usize])
                .sum();
        }
        self.finite(&result, knowns, "the adjoint derivative with respect to")?;
        sensitivity
            .iter_mut()
            .zip(&result)
            .for_each(|(o, r)| *o = *r);
        Ok(())
    }

    /// Refuses a derivative that overflowed or is undefined at this state, as the value getters
    /// refuse a value that is not finite: the host gets an error, never a NaN with OK, and its
    /// array is left as it was.
    fn finite(&self, sensitivity: &[f64], refs: &[u32], what: &str) -> Result<(), String> {
        match sensitivity.iter().position(|v| !v.is_finite()) {
            None => Ok(()),
            Some(i) => {
                let name = self.checked_name(refs[i], "variables")?;
                Err(format!(
                    "{what} {name} is {} at t = {} s: not finite at this state or for these seeds (allowed: a state and seeds whose derivatives are finite)",
                    sensitivity[i], self.time
                ))
            }
        }
    }
}

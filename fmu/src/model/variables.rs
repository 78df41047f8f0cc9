//! A model's variables, declared once from the core's quantities: the FMI layer checks
//! `fmi2Set*` against them and the modelDescription.xml is generated from them.

use gannet_core::quantity::{Quantity, Range, Switch};

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    /// A value computed from the parameters alone, fixed after initialisation.
    CalculatedParameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Continuous,
}

/// FMI 2.0 initial: every variable that declares one is calculated by the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Calculated,
}

/// The variable's type: the FMI layer stores every value as f64, a Boolean as 0 or 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Boolean,
}

/// One scalar variable. Its value reference is its index in the model's list, handed out by
/// [`Declaration::add`].
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    /// The core's declaration this variable stands for: its unit, range, default and
    /// description come from it, and an error the core raises about it names this variable.
    pub quantity: Option<&'static Quantity>,
    /// The element (from 0) of a quantity given per segment or link.
    pub index: Option<usize>,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<f64>,
    pub unit: Option<&'static str>,
    /// What `fmi2Set*` accepts; declared as `min`/`max` (inclusive, FMI 2.0 section 2.2.7).
    pub range: Range,
    pub description: String,
    /// For a derivative: the value reference of its state.
    pub derivative_of: Option<usize>,
    /// For an output or a derivative: the value references of the states and inputs it depends
    /// on (`ModelStructure`'s `dependencies`), when the model declares them; `None`: all.
    pub dependencies: Option<Vec<usize>>,
}

impl Variable {
    fn new(
        name: impl Into<String>,
        kind: Kind,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        Variable {
            name: name.into(),
            quantity: None,
            index: None,
            kind,
            causality,
            variability,
            initial: None,
            start: None,
            unit: None,
            range: Range::FINITE,
            description: String::new(),
            derivative_of: None,
            dependencies: None,
        }
    }

    fn of(q: &'static Quantity, causality: Causality, variability: Variability) -> Self {
        Variable {
            quantity: Some(q),
            unit: Some(q.unit),
            range: q.range,
            description: q.description.to_string(),
            ..Self::new(q.name, Kind::Real, causality, variability)
        }
    }

    /// A fixed parameter: the core's quantity, starting at its default.
    pub fn parameter(q: &'static Quantity) -> Self {
        Variable {
            start: q.default,
            ..Self::of(q, Causality::Parameter, Variability::Fixed)
        }
    }

    /// A fixed Boolean parameter: the core's switch, starting at its default.
    pub fn switch(s: &'static Switch) -> Self {
        Variable {
            start: Some(if s.default { 1.0 } else { 0.0 }),
            description: s.description.to_string(),
            ..Self::new(
                s.name,
                Kind::Boolean,
                Causality::Parameter,
                Variability::Fixed,
            )
        }
    }

    /// A calculated parameter: the core's quantity, computed from the parameters and fixed
    /// once initialised (FMI 2.0: causality calculatedParameter, variability fixed, initial
    /// calculated).
    pub fn calculated_parameter(q: &'static Quantity) -> Self {
        Variable {
            initial: Some(Initial::Calculated),
            ..Self::of(q, Causality::CalculatedParameter, Variability::Fixed)
        }
    }

    /// A continuous input: the core's quantity.
    pub fn input(q: &'static Quantity, start: f64) -> Self {
        Variable {
            start: Some(start),
            ..Self::of(q, Causality::Input, Variability::Continuous)
        }
    }

    /// A continuous output, calculated: the core's quantity.
    pub fn output(q: &'static Quantity) -> Self {
        Variable {
            initial: Some(Initial::Calculated),
            ..Self::of(q, Causality::Output, Variability::Continuous)
        }
    }

    /// A continuous state, calculated at initialisation.
    pub fn state(q: &'static Quantity) -> Self {
        Variable {
            initial: Some(Initial::Calculated),
            ..Self::of(q, Causality::Local, Variability::Continuous)
        }
    }

    /// The derivative of the state `state` with value reference `of`.
    pub fn derivative(state: &Variable, of: usize, unit: &'static str) -> Self {
        Variable {
            initial: Some(Initial::Calculated),
            derivative_of: Some(of),
            unit: Some(unit),
            ..Self::new(
                format!("der({})", state.name),
                Kind::Real,
                Causality::Local,
                Variability::Continuous,
            )
        }
    }

    /// Element `i` (from 0) of a quantity given per segment or link: named `name[i + 1]`, and
    /// described as that segment's or link's.
    pub fn element(mut self, i: usize) -> Self {
        if let Some(q) = self.quantity {
            self.name = q.indexed_name(i);
        }
        self.index = Some(i);
        self.description = self
            .description
            .replace("of a segment", &format!("of segment {}", i + 1))
            .replace("of a link", &format!("of link {}", i + 1));
        self
    }

    pub fn start(mut self, v: f64) -> Self {
        self.start = Some(v);
        self
    }

    pub fn describe(mut self, d: impl Into<String>) -> Self {
        self.description = d.into();
        self
    }

    /// Whether the core's error `e` is about this variable.
    pub fn is(&self, q: &Quantity, index: Option<usize>) -> bool {
        self.quantity.is_some_and(|own| own.key == q.key) && self.index == index
    }

    /// The inclusive `min` and `max` an FMU declares: the nearest allowed value at an open end.
    pub fn min_max(&self) -> (Option<f64>, Option<f64>) {
        (
            self.range.lower.map(|b| b.inclusive(true)),
            self.range.upper.map(|b| b.inclusive(false)),
        )
    }

    /// Why `v` is not allowed, if it is not.
    pub fn check(&self, v: f64) -> Result<(), String> {
        if self.kind == Kind::Boolean || self.range.contains(v) {
            return Ok(());
        }
        let unit = self.unit.map_or(String::new(), |u| format!(" {u}"));
        Err(format!(
            "{} = {v} is out of range: allowed {}{unit}, finite",
            self.name,
            self.range.interval()
        ))
    }
}

/// A model's variables being declared: each [`Declaration::add`] hands out the value reference
/// of the variable it adds, so a model keeps value references by name, never by counting.
#[derive(Debug, Default)]
pub struct Declaration {
    pub variables: Vec<Variable>,
}

impl Declaration {
    /// Add a variable; its value reference.
    pub fn add(&mut self, v: Variable) -> usize {
        self.variables.push(v);
        self.variables.len() - 1
    }

    /// Add `n` variables made by `f(i)`; their value references.
    pub fn add_each(&mut self, n: usize, f: impl Fn(usize) -> Variable) -> std::ops::Range<usize> {
        let start = self.variables.len();
        for i in 0..n {
            self.add(f(i));
        }
        start..self.variables.len()
    }
}

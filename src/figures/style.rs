//! The look of the runs of a sweep's figures. They follow the paper's convention: one colour per spring (rigid blue, firm orange,
//! soft green), one line style per cone angle (the bluntest solid), and a marker for whatever
//! else a sweep varies; the legend names each once (springs, cones, the rest) instead of every
//! combination. When a sweep varies more than these can tell apart, every design gets a look
//! of its own and the legend lists the designs.

use gannet_core::presets::Spring;

use super::plot::{COLOURS, Colour, Dash, LegendEntry, Look, Marker, Shape};
use crate::study::sweep::RunResult;

/// The paper's colour of a spring: rigid blue, firm orange, soft green; any other (a custom
/// stiffness or chain) the next palette colours, in the order of `others`.
pub fn spring_colour(spring: Option<&Spring>, others: &[String]) -> Colour {
    match spring {
        Some(Spring::Rigid) => Colour::Palette(0),
        Some(Spring::Firm) => Colour::Palette(1),
        Some(Spring::Soft) => Colour::Palette(2),
        _ => {
            let name = spring.map(|s| s.describe());
            let i = name
                .and_then(|n| others.iter().position(|o| *o == n))
                .unwrap_or(0);
            Colour::Palette(3 + i % (COLOURS - 3))
        }
    }
}

/// The springs' colours: the paper's springs first, in their order, in their colours; then the
/// others as they come, in the next palette colours.
fn spring_colours(mut springs: Vec<(String, Option<Spring>)>) -> Vec<(String, Colour)> {
    let rank = |s: &Option<Spring>| match s {
        Some(Spring::Rigid) => 0,
        Some(Spring::Firm) => 1,
        Some(Spring::Soft) => 2,
        _ => 3,
    };
    springs.sort_by_key(|(_, s)| rank(s));
    let others: Vec<String> = springs
        .iter()
        .filter(|(_, s)| rank(s) == 3)
        .map(|(n, _)| n.clone())
        .collect();
    springs
        .iter()
        .map(|(n, s)| {
            let c = match s {
                Some(_) => spring_colour(s.as_ref(), &others),
                None => {
                    let i = others.iter().position(|o| o == n).unwrap_or(0);
                    Colour::Palette(3 + i % (COLOURS - 3))
                }
            };
            (n.clone(), c)
        })
        .collect()
}

/// The look of every design of a figure, and the legend that explains them.
pub struct Styler {
    springs: Vec<(String, Colour)>,
    /// Descending: the bluntest cone is solid, as in the paper.
    cones: Vec<f64>,
    rest: Vec<String>,
    /// Every design by its own look, when the convention cannot tell them apart.
    designs: Option<Vec<(String, Look)>>,
}

/// The shapes a line's points carry, by what else a design varies (the first also marks the
/// points of a curve of a few runs).
const POINT: Marker = Marker {
    shape: Shape::Circle,
    filled: true,
};

impl Styler {
    /// The looks of `runs`: the paper's convention when it tells them apart, else a look per
    /// design.
    pub fn new(runs: &[&RunResult]) -> Self {
        let mut springs: Vec<(String, Option<Spring>)> = vec![];
        let mut cones: Vec<f64> = vec![];
        let mut rest: Vec<String> = vec![];
        for r in runs {
            if !springs.iter().any(|(n, _)| *n == r.spring()) {
                springs.push((r.spring(), r.scenario.spring));
            }
            if !cones.contains(&r.metrics.beta_deg) {
                cones.push(r.metrics.beta_deg);
            }
            if !rest.contains(&r.rest()) {
                rest.push(r.rest());
            }
        }
        cones.sort_by(|a, b| b.total_cmp(a));
        let mut st = Styler {
            springs: spring_colours(springs),
            cones,
            rest,
            designs: None,
        };
        let fits = st.springs.len() <= COLOURS
            && st.cones.len() <= Dash::ALL.len()
            && st.rest.len() <= Marker::COUNT;
        if !fits {
            st.designs = Some(st.design_looks(runs));
        }
        st
    }

    /// One look per design: within a spring's colour, line styles then markers.
    fn design_looks(&self, runs: &[&RunResult]) -> Vec<(String, Look)> {
        let mut designs: Vec<(String, Look)> = vec![];
        let mut per_colour: Vec<(Colour, usize)> = vec![];
        for r in runs {
            let d = format!("{} {}", r.spring(), r.design());
            if designs.iter().any(|(n, _)| *n == d) {
                continue;
            }
            let c = self.colour(&r.spring());
            let k = match per_colour.iter_mut().find(|(pc, _)| *pc == c) {
                Some((_, k)) => {
                    *k += 1;
                    *k
                }
                None => {
                    per_colour.push((c, 0));
                    0
                }
            };
            let n = Dash::ALL.len();
            let look = Look {
                colour: c,
                line: Some(Dash::ALL[k % n]),
                marker: Some(Marker::nth(k / n)),
            };
            designs.push((d, look));
        }
        designs
    }

    fn colour(&self, spring: &str) -> Colour {
        self.springs
            .iter()
            .find(|(n, _)| n == spring)
            .map_or(Colour::Black, |(_, c)| *c)
    }

    /// The line style of the cone `beta`.
    pub fn dash(&self, beta: f64) -> Dash {
        let i = self.cones.iter().position(|&c| c == beta).unwrap_or(0);
        Dash::ALL[i % Dash::ALL.len()]
    }

    fn rest_marker(&self, rest: &str) -> Option<Marker> {
        if self.rest.len() < 2 {
            return None;
        }
        let i = self.rest.iter().position(|r| r == rest).unwrap_or(0);
        // The circle marks a curve's points already: the others start after it.
        Some(Marker::nth(i))
    }

    /// The look of `r`'s design; `points` marks the data points (a curve of a few runs).
    pub fn look(&self, r: &RunResult, points: bool) -> Look {
        if let Some(d) = &self.designs {
            let name = format!("{} {}", r.spring(), r.design());
            let look = d
                .iter()
                .find(|(n, _)| *n == name)
                .map_or(Look::line(Colour::Black), |(_, l)| *l);
            return if points || self.designs.as_ref().is_some_and(|d| d.len() > 5) {
                look
            } else {
                look.with_marker(None)
            };
        }
        let marker = self
            .rest_marker(&r.rest())
            .or(if points { Some(POINT) } else { None });
        Look {
            colour: self.colour(&r.spring()),
            line: Some(self.dash(r.metrics.beta_deg)),
            marker,
        }
    }

    /// The legend: each spring, each cone and each other setting once (or every design).
    pub fn legend(&self) -> Vec<LegendEntry> {
        if let Some(d) = &self.designs {
            return d
                .iter()
                .map(|(n, l)| LegendEntry::new(n.clone(), *l))
                .collect();
        }
        let mut e: Vec<LegendEntry> = self
            .springs
            .iter()
            .map(|(n, c)| LegendEntry::new(n.clone(), Look::line(*c)))
            .collect();
        e.extend(self.cones.iter().map(|&b| {
            LegendEntry::new(
                format!("beta = {b} deg"),
                Look::dashed(Colour::Black, self.dash(b)),
            )
        }));
        if self.rest.len() > 1 {
            e.extend(self.rest.iter().map(|r| {
                LegendEntry::new(
                    r.clone(),
                    Look::points(Colour::Black, self.rest_marker(r).unwrap_or(POINT)),
                )
            }));
        }
        e
    }
}

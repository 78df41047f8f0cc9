//! What a neck study keeps of a run (N > 2 segments; N = 2 works too): the force and the
//! compression of every link and the energy ledger, instant by instant, bounded in memory
//! whatever N and the run's length: at most [`MAX_LINK_ROWS`] rows of links and [`MAX_TIMES`]
//! instants. The data come from the core: a run's samples through the declared outputs
//! ([`observe::projectile::LINK_FORCE`], [`observe::projectile::COMPRESSION`], the energy terms
//! of [`Energy`]). The figures of [`crate::figures::neck`] draw it.

use anyhow::Result;
use gannet_core::observe::{self, Instant};
use gannet_core::projectile::{Energy, Projectile};
use gannet_core::simulate::{Entry, RunOptions, Sample, simulate_sampled};

/// The most heat-map rows kept: a longer neck's links are grouped, a row per group.
pub const MAX_LINK_ROWS: usize = 400;
/// The most instants kept: a longer run keeps every second, fourth, ... sample.
pub const MAX_TIMES: usize = 4000;

/// One kept instant of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct NeckSample {
    /// Time since impact (s).
    pub t: f64,
    /// `t* = t U0 / h`.
    pub t_star: f64,
    /// Per heat-map row, the force `L_j = k_j e_j + c_j de_j/dt` (N, tension positive) of the
    /// row's most loaded link (largest `|L_j|`): with a row per link, each link's force.
    pub link_force: Vec<f64>,
    /// The compression `-e_j` (m, positive when shortened) of the same link.
    pub compression: Vec<f64>,
    /// The link each row's values are of (0 = link 1, the body side).
    pub link: Vec<usize>,
    /// The energy ledger at this instant (docs/model.md section 5).
    pub energy: Energy,
}

/// What the neck plots keep of a run: the samples after impact (`t >= 0`), thinned to at most
/// [`MAX_TIMES`], with the link forces in at most [`MAX_LINK_ROWS`] rows.
#[derive(Debug, Clone)]
pub struct NeckHistory {
    /// `h` (m) and `U0` (m/s), for `t*`.
    pub cone_height: f64,
    pub u0: f64,
    /// `E0 = 0.5 (sum m_i) U0^2` (J), the ledger's scale.
    pub e0: f64,
    /// N - 1.
    pub links: usize,
    /// Heat-map rows: link `j` (from 0) is in row `j * rows / links`.
    pub rows: usize,
    pub samples: Vec<NeckSample>,
    /// Every how many samples after impact one is kept.
    every: usize,
    seen: usize,
}

impl NeckHistory {
    /// An empty history for a run of `p` at impact speed `u0`.
    pub fn new(p: &Projectile, u0: f64) -> Self {
        let links = p.segments().saturating_sub(1);
        NeckHistory {
            cone_height: p.law().cone_height(),
            u0,
            e0: p.initial_energy(u0),
            links,
            rows: links.min(MAX_LINK_ROWS),
            samples: vec![],
            every: 1,
            seen: 0,
        }
    }

    /// Run `p` from `entry` with `opts`, sampled every `every` seconds (as `simulate --csv`
    /// samples it), and keep what the plots need.
    pub fn run(p: &Projectile, entry: Entry, opts: &RunOptions, every: f64) -> Result<Self> {
        let u0 = entry.impact_speed(p.law().water().g);
        let mut h = NeckHistory::new(p, u0);
        simulate_sampled(p, entry, opts, every, &mut |s: &Sample| h.record(p, s))?;
        Ok(h)
    }

    /// Keep sample `s` of a run of `p` (a sink for `simulate_sampled`); samples before impact
    /// are left out.
    pub fn record(&mut self, p: &Projectile, s: &Sample) {
        if s.t < 0.0 || self.links == 0 {
            return;
        }
        let k = self.seen;
        self.seen += 1;
        if k % self.every != 0 {
            return;
        }
        let at = Instant::new(p, self.u0, s.t, s.y, s.dy);
        self.samples.push(self.sample(&at));
        if self.samples.len() >= 2 * MAX_TIMES {
            // Keep every other one: the kept samples stay evenly spaced.
            let kept = std::mem::take(&mut self.samples);
            self.samples = kept.into_iter().step_by(2).collect();
            self.every *= 2;
        }
    }

    /// The heat-map row of link `j`.
    pub fn row_of(&self, j: usize) -> usize {
        j * self.rows / self.links
    }

    fn sample(&self, at: &Instant) -> NeckSample {
        use observe::projectile::{COMPRESSION, LINK_FORCE};
        let mut force = vec![0.0_f64; self.rows];
        let mut link = vec![usize::MAX; self.rows];
        for j in 0..self.links {
            let r = self.row_of(j);
            let l = (LINK_FORCE.value)(at, j);
            if link[r] == usize::MAX || l.abs() > force[r].abs() {
                force[r] = l;
                link[r] = j;
            }
        }
        let compression = link.iter().map(|&j| (COMPRESSION.value)(at, j)).collect();
        NeckSample {
            t: at.t,
            t_star: (observe::projectile::T_STAR.value)(at),
            link_force: force,
            compression,
            link,
            energy: at.energy,
        }
    }

    /// The largest `|L_j|` kept (N).
    pub fn peak_link_force(&self) -> f64 {
        self.samples
            .iter()
            .flat_map(|s| s.link_force.iter())
            .fold(0.0, |a: f64, l| a.max(l.abs()))
    }

    /// The `t*` of the largest `|L_j|` kept (its first instant), 0 if no link is loaded.
    pub fn peak_link_force_t_star(&self) -> f64 {
        let mut best = (0.0, 0.0);
        for s in &self.samples {
            let l = s.link_force.iter().fold(0.0_f64, |a, l| a.max(l.abs()));
            if l > best.0 {
                best = (l, s.t_star);
            }
        }
        best.1
    }

    /// The largest `|ledger residual| / E0` over the kept samples.
    pub fn ledger_residual(&self) -> f64 {
        self.samples
            .iter()
            .map(|s| s.energy.ledger_residual(self.e0).abs() / self.e0)
            .fold(0.0, f64::max)
    }
}

//! One realization of an ensemble: streaming statistics of every channel while it runs, and the
//! record it leaves on disk (`DIR/realizations/r000017.json`), from which every ensemble output
//! is made. Nothing here keeps a time series.

pub use crate::case::Input;
use crate::output::{f64_or_nan, RunningStats};
use crate::stats::fatigue::TnCurve;
use crate::stats::rainflow::{Cycle, Rainflow};
use serde::{Deserialize, Serialize};

/// Statistics of one channel over the record after `stats_from`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ChannelRecord {
    pub name: String,
    #[serde(deserialize_with = "f64_or_nan")]
    pub min: f64,
    #[serde(deserialize_with = "f64_or_nan")]
    pub max: f64,
    #[serde(deserialize_with = "f64_or_nan")]
    pub mean: f64,
    #[serde(deserialize_with = "f64_or_nan")]
    pub std: f64,
    /// The maximum of each whole extreme-value window, in time order.
    pub window_maxima: Vec<f64>,
}

/// Fatigue of one fairlead tension.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct FatigueRecord {
    pub channel: String,
    /// Miner damage over the record after `stats_from` [-].
    pub damage: f64,
    /// The same per hour of record [1/h].
    pub damage_per_hour: f64,
    /// Counted cycles (half cycles count 0.5).
    pub cycles: f64,
    /// Cycles per range bin: bin i holds ranges in [i, i + 1) x `range_bin`.
    pub histogram: Vec<f64>,
}

/// What one realization leaves on disk.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Record {
    pub realization: usize,
    pub seed: u64,
    pub inputs: Vec<Input>,
    /// "completed" or "failed".
    pub status: String,
    /// Why it failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Simulated time [s] (up to the failure for a failed one).
    pub simulated_seconds: f64,
    /// Length of the record the statistics cover [s].
    pub record_seconds: f64,
    /// Significant wave height 4 sqrt(m0) of `WaveElev` over the record [m].
    pub hs: Option<f64>,
    pub channels: Vec<ChannelRecord>,
    pub fatigue: Vec<FatigueRecord>,
    /// "cpu f64", "gpu f32" or "gpu f64".
    #[serde(default)]
    pub backend: String,
}

impl Record {
    pub fn completed(&self) -> bool {
        self.status == "completed"
    }
}

struct FatigueAcc {
    channel: usize,
    curve: TnCurve,
    rainflow: Rainflow,
    damage: f64,
    cycles: f64,
    histogram: Vec<f64>,
}

/// Bins of a rainflow histogram at most; the last holds every larger range (1 GN at the default
/// 10 kN bin: only a diverging record has such ranges, and it is recorded failed).
pub const MAX_BINS: usize = 100_000;

/// A channel beyond this magnitude (tension [N], offset [m] or [deg]) has diverged: no real
/// floating system reaches it, and the realization is recorded failed.
pub const DIVERGED: f64 = 1e10;

fn add_cycle(acc_damage: &mut f64, acc_cycles: &mut f64, hist: &mut Vec<f64>, curve: &TnCurve, bin: f64, c: Cycle) {
    *acc_damage += curve.cycle_damage(&c);
    *acc_cycles += c.count;
    let i = ((c.range / bin) as usize).min(MAX_BINS - 1);
    if hist.len() <= i {
        hist.resize(i + 1, 0.0);
    }
    hist[i] += c.count;
}

/// Streaming statistics of one realization's output rows.
pub struct Accumulator {
    names: Vec<String>,
    stats_from: f64,
    /// Window length [s].
    window: f64,
    stats: Vec<RunningStats>,
    /// Index of the window being filled, and its running maxima.
    current: Option<usize>,
    win_max: Vec<f64>,
    maxima: Vec<Vec<f64>>,
    fatigue: Vec<FatigueAcc>,
    range_bin: f64,
    elevation: Option<usize>,
    t_last: f64,
    /// The first value beyond [`DIVERGED`] or not finite, as a reason.
    diverged: Option<String>,
}

impl Accumulator {
    /// For rows of `names` (after `time`), statistics from `stats_from` [s], extreme windows of
    /// `window` [s], fatigue of every `FairTen#` on its line's curve (`curves[i - 1]` for
    /// `FairTen<i>`) with histograms in bins of `range_bin` [N].
    pub fn new(names: &[String], stats_from: f64, window: f64, curves: &[TnCurve], range_bin: f64) -> Accumulator {
        let n = names.len();
        Accumulator {
            names: names.to_vec(),
            stats_from,
            window,
            stats: vec![RunningStats::default(); n],
            current: None,
            win_max: vec![f64::NEG_INFINITY; n],
            maxima: vec![vec![]; n],
            fatigue: names
                .iter()
                .enumerate()
                .filter_map(|(i, c)| {
                    let line: usize = c.strip_prefix("FairTen")?.parse().ok()?;
                    Some((i, *curves.get(line.checked_sub(1)?)?))
                })
                .map(|(i, curve)| FatigueAcc {
                    channel: i,
                    curve,
                    rainflow: Rainflow::default(),
                    damage: 0.0,
                    cycles: 0.0,
                    histogram: vec![],
                })
                .collect(),
            range_bin,
            elevation: names.iter().position(|c| c == "WaveElev"),
            t_last: f64::NAN,
            diverged: None,
        }
    }

    /// Notes the first value of `row` at `t` that has diverged.
    fn check(&mut self, t: f64, row: &[f64]) {
        if self.diverged.is_some() {
            return;
        }
        if let Some((n, v)) = self
            .names
            .iter()
            .zip(row)
            .find(|(_, v)| v.is_nan() || v.abs() > DIVERGED)
        {
            self.diverged = Some(format!(
                "the record diverged: {n} = {v:e} at t = {t:.2} s (beyond {DIVERGED:e}, or not finite)"
            ));
        }
    }

    /// Window of a sample at `t`: (start + w W, start + (w + 1) W], the first one closed.
    fn window_of(&self, t: f64) -> usize {
        let x = (t - self.stats_from) / self.window;
        ((x - 1e-9).ceil() as i64 - 1).max(0) as usize
    }

    fn close_window(&mut self) {
        for (m, w) in self.maxima.iter_mut().zip(&mut self.win_max) {
            m.push(*w);
            *w = f64::NEG_INFINITY;
        }
    }

    /// The row of a coupling step at time `t`: fatigue is counted on every step, so that the
    /// damage does not depend on `output_dt`.
    pub fn push_step(&mut self, t: f64, row: &[f64]) {
        self.check(t, row);
        if t < self.stats_from - 1e-9 || self.diverged.is_some() {
            return;
        }
        let bin = self.range_bin;
        for f in &mut self.fatigue {
            let (d, c, h, curve) = (&mut f.damage, &mut f.cycles, &mut f.histogram, f.curve);
            f.rainflow
                .push(row[f.channel], &mut |cy| add_cycle(d, c, h, &curve, bin, cy));
        }
    }

    /// One output row at time `t`: statistics and window maxima.
    pub fn push(&mut self, t: f64, row: &[f64]) {
        self.check(t, row);
        if t < self.stats_from - 1e-9 || self.diverged.is_some() {
            return;
        }
        let w = self.window_of(t);
        if let Some(c) = self.current {
            if w != c {
                self.close_window();
            }
        }
        self.current = Some(w);
        for ((s, m), &v) in self.stats.iter_mut().zip(&mut self.win_max).zip(row) {
            s.push(v);
            *m = m.max(v);
        }
        self.t_last = t;
    }

    /// The record of a realization that ran `simulated` seconds; `reason` (or a divergence of
    /// its record) marks it failed.
    pub fn finish(
        mut self,
        realization: usize,
        seed: u64,
        inputs: Vec<Input>,
        simulated: f64,
        reason: Option<String>,
    ) -> Record {
        let reason = reason.or(self.diverged.take());
        let failed = reason.is_some();
        if failed {
            // A failed realization keeps its reason, not statistics of a record cut short.
            self.names.clear();
            self.fatigue.clear();
        }
        let record_seconds = if self.t_last.is_finite() {
            (self.t_last - self.stats_from).max(0.0)
        } else {
            0.0
        };
        // The last window counts only when whole.
        if let Some(c) = self.current {
            if record_seconds >= (c + 1) as f64 * self.window - 1e-6 {
                self.close_window();
            }
        }
        let bin = self.range_bin;
        let hours = record_seconds / 3600.0;
        let fatigue = std::mem::take(&mut self.fatigue)
            .into_iter()
            .map(|mut f| {
                let (d, c, h, curve) = (&mut f.damage, &mut f.cycles, &mut f.histogram, f.curve);
                f.rainflow.finish(&mut |cy| add_cycle(d, c, h, &curve, bin, cy));
                FatigueRecord {
                    channel: self.names[f.channel].clone(),
                    damage: f.damage,
                    damage_per_hour: if hours > 0.0 { f.damage / hours } else { 0.0 },
                    cycles: f.cycles,
                    histogram: f.histogram,
                }
            })
            .collect();
        let channels = self
            .names
            .iter()
            .zip(&self.stats)
            .zip(self.maxima.iter_mut())
            .filter_map(|((n, s), m)| {
                s.finish().map(|c| ChannelRecord {
                    name: n.clone(),
                    min: c.min,
                    max: c.max,
                    mean: c.mean,
                    std: c.std,
                    window_maxima: std::mem::take(m),
                })
            })
            .collect::<Vec<_>>();
        let hs = self
            .elevation
            .and_then(|i| self.stats[i].finish())
            .map(|s| 4.0 * s.std)
            .filter(|h| *h > 0.0 && !failed);
        Record {
            realization,
            seed,
            inputs,
            status: if reason.is_some() { "failed" } else { "completed" }.into(),
            reason,
            simulated_seconds: simulated,
            record_seconds,
            hs,
            channels,
            fatigue,
            backend: String::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_split_the_record_and_keep_only_whole_ones() {
        // Samples every 0.5 s from 0 to 100 s, stats from 10 s, windows of 40 s: (10, 50] and
        // (50, 90] are whole (10 s itself in the first), (90, 100] is not. The channel is t
        // itself, so each window's maximum is its end.
        let names = vec!["x".to_string()];
        let mut acc = Accumulator::new(&names, 10.0, 40.0, &[TnCurve::studless_chain(0.0625)], 1e4);
        for i in 0..=200 {
            let t = i as f64 * 0.5;
            acc.push(t, &[t]);
        }
        let r = acc.finish(0, 1, vec![], 100.0, None);
        assert_eq!(r.channels[0].window_maxima, vec![50.0, 90.0]);
        assert_eq!(r.channels[0].min, 10.0);
        assert_eq!(r.record_seconds, 90.0);
    }

    #[test]
    fn fatigue_of_a_sine_tension_matches_miner_in_closed_form() {
        // FairTen1 = 900 kN + 300 kN sin(2 pi t / 10) sampled at 0.1 s for 3600 s, from the mean
        // up and back to it: 359.5 cycles of 600 kN and two half cycles of 300 kN (the quarter
        // periods at the ends). Miner: D = sum n s^m / a_D with s = range / (2 pi d^2 / 4)
        // (DNV-OS-E301 studless chain).
        let names = vec!["FairTen1".to_string()];
        let curve = TnCurve::studless_chain(0.0625);
        let mut acc = Accumulator::new(&names, 0.0, 3600.0, &[curve], 1e4);
        for i in 0..=36_000 {
            let t = i as f64 * 0.1;
            let row = [9.0e5 + 3.0e5 * (2.0 * std::f64::consts::PI * t / 10.0).sin()];
            acc.push_step(t, &row);
            acc.push(t, &row);
        }
        let r = acc.finish(0, 1, vec![], 3600.0, None);
        let s = |range: f64| range / (2.0 * std::f64::consts::PI * 0.0625f64.powi(2) / 4.0) / 1e6;
        let closed = (359.5 * s(0.6e6).powi(3) + 2.0 * 0.5 * s(0.3e6).powi(3)) / 6.0e10;
        let f = &r.fatigue[0];
        println!(
            "damage {:.9e} vs Miner closed form {closed:.9e} ({:.1e} relative)",
            f.damage,
            (f.damage - closed).abs() / closed
        );
        // Round-off: measured 2.5e-15; tolerance 1e-12.
        assert!((f.damage - closed).abs() < 1e-12 * closed, "{} vs {closed}", f.damage);
        assert!((f.damage_per_hour - closed).abs() < 1e-12 * closed);
        assert_eq!(f.cycles, 360.5);
        // The 600 kN ranges in bin 59 (590..600 kN) or 60, the 300 kN ones in 29 or 30.
        assert!((f.histogram[59..].iter().sum::<f64>() - 359.5).abs() < 1e-12);
        assert!((f.histogram[29..=30].iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }
}

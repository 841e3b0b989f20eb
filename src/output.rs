//! Streaming outputs: the time-series CSV (one whole row per write, flushed, so an interrupted run
//! leaves a valid file up to its last row), running channel statistics, and files written
//! atomically (temporary file, then rename).

use crate::Error;
use serde::{Deserialize, Serialize};
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Running min / max / mean / std (Welford) of one channel.
#[derive(Clone, Copy, Debug)]
pub struct RunningStats {
    n: u64,
    mean: f64,
    m2: f64,
    min: f64,
    max: f64,
}

impl Default for RunningStats {
    fn default() -> Self {
        RunningStats {
            n: 0,
            mean: 0.0,
            m2: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }
}

/// Statistics per channel name, in column order.
pub type ChannelMap = indexmap::IndexMap<String, ChannelStats>;

/// Final statistics of a channel (population standard deviation).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct ChannelStats {
    pub min: f64,
    pub max: f64,
    pub mean: f64,
    pub std: f64,
}

impl RunningStats {
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
        self.min = self.min.min(x);
        self.max = self.max.max(x);
    }

    pub fn count(&self) -> u64 {
        self.n
    }

    pub fn finish(&self) -> Option<ChannelStats> {
        (self.n > 0).then(|| ChannelStats {
            min: self.min,
            max: self.max,
            mean: self.mean,
            std: (self.m2 / self.n as f64).sqrt(),
        })
    }
}

/// The time-series CSV and the statistics of every channel over the record and from `stats_from`.
pub struct SeriesWriter {
    path: PathBuf,
    file: File,
    row: String,
    pub names: Vec<String>,
    pub full: Vec<RunningStats>,
    pub steady: Vec<RunningStats>,
    pub stats_from: f64,
}

impl SeriesWriter {
    pub fn create(path: &Path, names: Vec<String>, stats_from: f64) -> Result<SeriesWriter, Error> {
        let mut file = File::create(path).map_err(|e| Error::io(path, e))?;
        let header = format!("time,{}\n", names.join(","));
        file.write_all(header.as_bytes()).map_err(|e| Error::io(path, e))?;
        let n = names.len();
        Ok(SeriesWriter {
            path: path.to_path_buf(),
            file,
            row: String::with_capacity(32 * (n + 1)),
            names,
            full: vec![RunningStats::default(); n],
            steady: vec![RunningStats::default(); n],
            stats_from,
        })
    }

    /// Writes one row (whole, then flushed) and updates the statistics.
    pub fn write(&mut self, t: f64, values: &[f64]) -> Result<(), Error> {
        use std::fmt::Write as _;
        debug_assert_eq!(values.len(), self.names.len());
        self.row.clear();
        let _ = write!(self.row, "{t:.6}");
        for v in values {
            let _ = write!(self.row, ",{v}");
        }
        self.row.push('\n');
        self.file
            .write_all(self.row.as_bytes())
            .map_err(|e| Error::io(&self.path, e))?;
        self.file.flush().map_err(|e| Error::io(&self.path, e))?;
        let steady = t >= self.stats_from - 1e-9;
        for (i, &v) in values.iter().enumerate() {
            self.full[i].push(v);
            if steady {
                self.steady[i].push(v);
            }
        }
        Ok(())
    }

    /// Statistics of every channel over the full record and over the steady window.
    pub fn stats(&self) -> (ChannelMap, ChannelMap) {
        let map = |s: &[RunningStats]| {
            self.names
                .iter()
                .zip(s)
                .filter_map(|(n, st)| st.finish().map(|c| (n.clone(), c)))
                .collect()
        };
        (map(&self.full), map(&self.steady))
    }
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so readers
/// never see a half-written file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, bytes).map_err(|e| Error::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
}

/// Reads an `f64` that may have been written as `null` (JSON has no NaN or infinity, and
/// serde_json writes them as `null`): `null` reads back as NaN. For `deserialize_with`.
pub fn f64_or_nan<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// As [`f64_or_nan`] for a pair.
pub fn pair_or_nan<'de, D: serde::Deserializer<'de>>(d: D) -> Result<[f64; 2], D::Error> {
    let [a, b] = <[Option<f64>; 2]>::deserialize(d)?;
    Ok([a.unwrap_or(f64::NAN), b.unwrap_or(f64::NAN)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn running_stats_match_two_pass() {
        let xs: Vec<f64> = (0..1000).map(|i| 9.0e5 + 3.0e5 * (i as f64 * 0.1).sin()).collect();
        let mut r = RunningStats::default();
        xs.iter().for_each(|&x| r.push(x));
        let s = r.finish().unwrap();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        println!(
            "streaming mean {:.1e}, std {:.1e} relative from two passes",
            (s.mean - mean).abs() / mean,
            (s.std - var.sqrt()).abs() / var.sqrt()
        );
        // Round-off: measured 0 and 1.5e-15; tolerance 1e-12.
        assert!((s.mean - mean).abs() < 1e-12 * mean);
        assert!((s.std - var.sqrt()).abs() < 1e-12 * var.sqrt());
        assert_eq!(s.max, xs.iter().cloned().fold(f64::MIN, f64::max));
    }
}

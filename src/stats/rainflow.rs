//! Rainflow counting by ASTM E1049-85 (reapproved 2017), section 5.4.4: the three-point method on
//! the sequence of turning points, with the residue counted as half cycles.

/// A counted cycle: range, mean, and count (1.0 or 0.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    pub range: f64,
    pub mean: f64,
    pub count: f64,
}

/// Peaks and valleys of a series (plateaus merged; first and last points kept).
pub fn turning_points(x: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(x.len());
    for &v in x {
        if !v.is_finite() {
            continue;
        }
        match out.len() {
            0 => out.push(v),
            1 => {
                if v != out[0] {
                    out.push(v)
                }
            }
            n => {
                let (a, b) = (out[n - 2], out[n - 1]);
                if v == b {
                    continue;
                }
                // b is not a turning point when the series keeps going the same way.
                if (b - a) * (v - b) > 0.0 {
                    out[n - 1] = v;
                } else {
                    out.push(v);
                }
            }
        }
    }
    out
}

/// Rainflow cycles of a series (ASTM E1049 5.4.4): the streaming count of [`Rainflow`] over the
/// whole record.
pub fn count(x: &[f64]) -> Vec<Cycle> {
    let mut cycles = Vec::new();
    let mut rf = Rainflow::default();
    for &v in x {
        rf.push(v, &mut |c| cycles.push(c));
    }
    rf.finish(&mut |c| cycles.push(c));
    cycles
}

/// Rainflow counting one sample at a time, for records too long to keep: the same cycles as
/// [`count`] on the whole series, in the same order. Closed cycles go to the sink as they close;
/// [`Rainflow::finish`] counts the residue as half cycles.
#[derive(Clone, Debug, Default)]
pub struct Rainflow {
    /// The last final turning point (out\[n-2\] of [`turning_points`]) and the tentative last one.
    a: Option<f64>,
    b: Option<f64>,
    stack: Vec<f64>,
}

impl Rainflow {
    /// Adds one sample (non-finite ones are skipped, as in [`turning_points`]).
    pub fn push(&mut self, v: f64, sink: &mut impl FnMut(Cycle)) {
        if !v.is_finite() {
            return;
        }
        match (self.a, self.b) {
            (_, None) => self.b = Some(v),
            (None, Some(b)) => {
                if v != b {
                    self.turning_point(b, sink);
                    self.a = Some(b);
                    self.b = Some(v);
                }
            }
            (Some(a), Some(b)) => {
                if v == b {
                    return;
                }
                if (b - a) * (v - b) > 0.0 {
                    self.b = Some(v);
                } else {
                    self.turning_point(b, sink);
                    self.a = Some(b);
                    self.b = Some(v);
                }
            }
        }
    }

    fn turning_point(&mut self, p: f64, sink: &mut impl FnMut(Cycle)) {
        let stack = &mut self.stack;
        stack.push(p);
        while stack.len() >= 3 {
            let n = stack.len();
            let x_range = (stack[n - 1] - stack[n - 2]).abs();
            let y_range = (stack[n - 2] - stack[n - 3]).abs();
            if x_range < y_range {
                break;
            }
            if n == 3 {
                sink(Cycle {
                    range: y_range,
                    mean: 0.5 * (stack[0] + stack[1]),
                    count: 0.5,
                });
                stack.remove(0);
            } else {
                sink(Cycle {
                    range: y_range,
                    mean: 0.5 * (stack[n - 3] + stack[n - 2]),
                    count: 1.0,
                });
                let last = stack[n - 1];
                stack.truncate(n - 3);
                stack.push(last);
            }
        }
    }

    /// Ends the record: the last turning point, then the residue as half cycles.
    pub fn finish(mut self, sink: &mut impl FnMut(Cycle)) {
        if let Some(b) = self.b.take() {
            self.turning_point(b, sink);
        }
        for w in self.stack.windows(2) {
            sink(Cycle {
                range: (w[1] - w[0]).abs(),
                mean: 0.5 * (w[0] + w[1]),
                count: 0.5,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Total count per range, sorted by range.
    fn by_range(c: &[Cycle]) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = vec![];
        let mut sorted = c.to_vec();
        sorted.sort_by(|a, b| a.range.total_cmp(&b.range));
        for cy in sorted {
            match out.last_mut() {
                Some(l) if (l.0 - cy.range).abs() < 1e-12 => l.1 += cy.count,
                _ => out.push((cy.range, cy.count)),
            }
        }
        out
    }

    #[test]
    fn astm_e1049_worked_example() {
        // The rainflow-counting example of ASTM E1049-85 section 5.4.4: the history -2, 1, -3, 5,
        // -1, 3, -4, 4, -2 counts range 3: 0.5, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5 cycles, exactly.
        let c = count(&[-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]);
        assert_eq!(
            by_range(&c),
            vec![(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)]
        );
    }

    #[test]
    fn sine_gives_one_full_range_cycle_per_period() {
        // 10 periods from the mean: 9.5 cycles of the full range 10 (plus two half cycles of 5 at
        // the ends, the residue), exactly; the old check allowed +-0.5.
        let x: Vec<f64> = (0..10_001)
            .map(|i| 5.0 * (2.0 * std::f64::consts::PI * i as f64 / 1000.0).sin())
            .collect();
        let c = count(&x);
        let total: f64 = c
            .iter()
            .filter(|cy| (cy.range - 10.0).abs() < 1e-3)
            .map(|cy| cy.count)
            .sum();
        println!("full-range cycles of 10 sine periods: {total}");
        assert!((total - 9.5).abs() < 1e-12, "{total}");
    }

    #[test]
    fn streaming_turning_points_are_those_of_the_whole_record() {
        // A rough record with plateaus, repeated values and a NaN: counting it sample by sample
        // must give the very cycles of counting its turning points (`turning_points`, found on
        // the whole record), in order. The ASTM example above checks the counting itself.
        let mut s = 12345u64;
        let mut x: Vec<f64> = (0..5000)
            .map(|i| {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                let r = ((s >> 40) % 7) as f64;
                (i as f64 * 0.05).sin() * 10.0 + r
            })
            .collect();
        x[100] = x[99];
        x[2000] = f64::NAN;
        let tp = turning_points(&x);
        assert!(tp.len() > 100 && tp.len() < x.len());
        assert_eq!(count(&x), count(&tp));
    }

    #[test]
    fn turning_points_merge_plateaus_and_monotone_runs() {
        assert_eq!(
            turning_points(&[0.0, 1.0, 2.0, 2.0, 1.0, 1.0, 3.0]),
            vec![0.0, 2.0, 1.0, 3.0]
        );
    }
}

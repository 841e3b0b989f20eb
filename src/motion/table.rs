//! Linear interpolation in a motion table, shared by tables and slow-drift tables.

/// Linear interpolation in a table of `time` (increasing) and `values`, held outside it.
pub(crate) fn table_at(time: &[f64], values: &[[f64; 6]], t: f64) -> [f64; 6] {
    let i = time.partition_point(|&ti| ti <= t);
    if i == 0 {
        return values[0];
    }
    if i >= time.len() {
        return values[time.len() - 1];
    }
    let s = (t - time[i - 1]) / (time[i] - time[i - 1]);
    std::array::from_fn(|k| values[i - 1][k] + s * (values[i][k] - values[i - 1][k]))
}

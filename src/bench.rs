//! Throughput of the time loop: node-steps per second and the real-time factor, for batches of
//! realizations on a chosen number of threads (`vfmoor bench`, `benches/line_step.rs`).

use crate::backend::LineBackend;
use crate::case::Case;
use crate::motion::Pose;
use crate::run::{cpu_backend, fairleads, initial_statics};
use crate::statics::Statics;
use crate::vec3::V3;
use crate::Error;
use serde::Serialize;
use std::time::Instant;

/// One measured configuration.
#[derive(Clone, Debug, Serialize)]
pub struct BenchRow {
    pub backend: String,
    pub realizations: usize,
    pub threads: usize,
    pub simulated_seconds: f64,
    pub wall_seconds: f64,
    /// Node updates per wall second over the whole batch.
    pub node_steps_per_second: f64,
    /// Simulated seconds of one realization per wall second.
    pub real_time_factor: f64,
    /// Simulated seconds summed over the batch per wall second.
    pub realization_seconds_per_wall_second: f64,
}

/// Steps `realizations` copies of the case through `duration` simulated seconds of its motion on
/// the current rayon pool and times the stepping loop alone.
pub fn measure(case: &Case, st: &Statics, realizations: usize, duration: f64) -> Result<BenchRow, Error> {
    let mut backend = cpu_backend(case, st, realizations);
    let n_lines = case.system.lines.len();
    let n_steps = (duration / case.dt).round().max(1.0) as usize;
    let (mut from, mut to) = (
        vec![V3::ZERO; n_lines * realizations],
        vec![V3::ZERO; n_lines * realizations],
    );
    let mut one = vec![V3::ZERO; n_lines];
    fairleads(case, &case.motion.pose_at(0.0), &mut one);
    for c in from.chunks_mut(n_lines) {
        c.copy_from_slice(&one);
    }
    let start = Instant::now();
    for n in 0..n_steps {
        let t0 = n as f64 * case.dt;
        fairleads(case, &Pose::from_dofs_deg(case.motion.dofs_at(t0 + case.dt)), &mut one);
        for c in to.chunks_mut(n_lines) {
            c.copy_from_slice(&one);
        }
        backend.step(t0, &from, &to)?;
        std::mem::swap(&mut from, &mut to);
    }
    let wall = start.elapsed().as_secs_f64();
    let (_, k) = backend.mooring_step();
    let simulated = n_steps as f64 * case.dt;
    let node_steps = (n_steps * k * case.system.nodes_per_realization() * realizations) as f64;
    Ok(BenchRow {
        backend: backend.description(),
        realizations,
        threads: rayon::current_num_threads(),
        simulated_seconds: simulated,
        wall_seconds: wall,
        node_steps_per_second: node_steps / wall,
        real_time_factor: simulated / wall,
        realization_seconds_per_wall_second: simulated * realizations as f64 / wall,
    })
}

/// Measures every (threads, realizations) pair, each on its own rayon pool, `repeat` times, and
/// keeps the fastest of the repeats (the machine's noise only ever slows a run down).
pub fn sweep(
    case: &Case,
    realizations: &[usize],
    threads: &[usize],
    duration: f64,
    repeat: usize,
) -> Result<Vec<BenchRow>, Error> {
    let st = initial_statics(case)?;
    let mut rows = Vec::new();
    for &t in threads {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map_err(|e| Error::input("--threads", "threads", e.to_string(), "give a positive thread count"))?;
        for &r in realizations {
            let mut best: Option<BenchRow> = None;
            for _ in 0..repeat.max(1) {
                let row = pool.install(|| measure(case, &st, r, duration))?;
                if best.as_ref().is_none_or(|b| row.wall_seconds < b.wall_seconds) {
                    best = Some(row);
                }
            }
            rows.extend(best);
        }
    }
    Ok(rows)
}

//! The coupled floating system (method.md section 3): per coupling step, (1) the platform advances
//! X^n -> X^{n+1} with the mooring loads of step n, (2) the fairlead positions at t_n and t_{n+1}
//! follow from X^n and X^{n+1}, (3) the line backend runs its k substeps with each fairlead on the
//! straight line between them, (4) the fairlead forces at t_{n+1} go back to the platform.

use crate::backend::cpu::CpuBackend;
use crate::backend::LineBackend;
use crate::case::spec::KinematicsRefresh;
use crate::case::{Case, Coupled};
use crate::line::kernel::EndForces;
use crate::line::state::BatchState;
use crate::motion::Pose;
use crate::output::SeriesWriter;
use crate::platform::model::PlatformState;
use crate::run::{fairleads, select_backend, RunOptions, RunReport};
use crate::statics;
use crate::vec3::V3;
use crate::Error;
use nalgebra::Vector6;
use serde_json::json;
use std::time::Instant;

/// Channel names of a coupled run, in CSV order after `time`.
pub fn channel_names(n_lines: usize) -> Vec<String> {
    let mut c: Vec<String> = [
        "PtfmSurge",
        "PtfmSway",
        "PtfmHeave",
        "PtfmRoll",
        "PtfmPitch",
        "PtfmYaw",
        "WaveElev",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    c.extend((1..=n_lines).map(|i| format!("FairTen{i}")));
    c.extend((1..=n_lines).map(|i| format!("AnchTen{i}")));
    for i in 1..=n_lines {
        c.extend(["FairFx", "FairFy", "FairFz"].iter().map(|n| format!("{n}{i}")));
    }
    c.extend(["RotThrust", "RotSpeed"].iter().map(|s| s.to_string()));
    c
}

/// Mooring load on the platform [N, N m], global frame, about the reference point at `origin`.
pub fn mooring_load(forces: &[EndForces], fair: &[V3], origin: V3) -> Vector6<f64> {
    let mut l = Vector6::zeros();
    for (f, p) in forces.iter().zip(fair) {
        let m = (*p - origin).cross(f.fairlead);
        l += Vector6::new(f.fairlead.x, f.fairlead.y, f.fairlead.z, m.x, m.y, m.z);
    }
    l
}

fn pose(x: &Vector6<f64>) -> Pose {
    Pose {
        translation: V3::new(x[0], x[1], x[2]),
        angles: [x[3], x[4], x[5]],
    }
}

/// The initial state X^0 of a coupled case (offsets in m and deg).
pub fn initial_state(cp: &Coupled) -> Vector6<f64> {
    let i = cp.initial;
    Vector6::new(
        i[0],
        i[1],
        i[2],
        i[3].to_radians(),
        i[4].to_radians(),
        i[5].to_radians(),
    )
}

/// Wall time of the parts of a coupled step [s].
#[derive(Clone, Copy, Debug, Default)]
pub struct CoupledTimings {
    pub platform: f64,
    pub platform_morison: f64,
    pub mooring: f64,
}

/// `realizations` coupled floating systems advancing together: each its own platform and sea
/// (`seas[r]`), all their lines in one line backend (realization-major, as the backend indexes
/// them). Per coupling step the platforms step (in parallel when there are several), every
/// fairlead's motion goes to the backend at once, and every fairlead force comes back at once.
pub struct CoupledBatch<'a> {
    case: &'a Case,
    seas: Vec<&'a Coupled>,
    pub backend: Box<dyn LineBackend + 'a>,
    states: Vec<PlatformState>,
    from: Vec<V3>,
    to: Vec<V3>,
    next: Vec<Vector6<f64>>,
    moor: Vec<Vector6<f64>>,
    thrust: Vec<f64>,
    morison_seconds: Vec<f64>,
    pub steps_done: usize,
    pub timings: CoupledTimings,
}

impl<'a> CoupledBatch<'a> {
    /// The batch at t = 0: every platform at its initial offsets, the lines in `backend` at their
    /// static shape for those offsets.
    pub fn new(case: &'a Case, seas: Vec<&'a Coupled>, backend: Box<dyn LineBackend + 'a>) -> CoupledBatch<'a> {
        let n_lines = case.system.lines.len();
        let r = seas.len();
        assert_eq!(backend.realizations(), r, "one sea per realization of the backend");
        let states: Vec<PlatformState> = seas
            .iter()
            .map(|cp| {
                let x0 = initial_state(cp);
                PlatformState { x: x0, x_prev: x0 }
            })
            .collect();
        let mut from = vec![V3::ZERO; r * n_lines];
        for (st, f) in states.iter().zip(from.chunks_mut(n_lines)) {
            fairleads(case, &pose(&st.x), f);
        }
        let mut b = CoupledBatch {
            case,
            seas,
            backend,
            next: states.iter().map(|s| s.x).collect(),
            states,
            to: from.clone(),
            from,
            moor: vec![Vector6::zeros(); r],
            thrust: vec![0.0; r],
            morison_seconds: vec![0.0; r],
            steps_done: 0,
            timings: CoupledTimings::default(),
        };
        b.mooring_loads();
        b
    }

    fn mooring_loads(&mut self) {
        let n_lines = self.case.system.lines.len();
        let forces = self.backend.end_forces();
        for (r, st) in self.states.iter().enumerate() {
            let span = r * n_lines..(r + 1) * n_lines;
            self.moor[r] = mooring_load(&forces[span.clone()], &self.from[span], pose(&st.x).translation);
        }
    }

    /// Number of realizations.
    pub fn realizations(&self) -> usize {
        self.seas.len()
    }

    /// Time at the end of the steps done [s].
    pub fn time(&self) -> f64 {
        self.steps_done as f64 * self.case.dt
    }

    /// One coupling step of every realization. On a non-finite platform or line, the error names
    /// the realization.
    pub fn step(&mut self) -> Result<(), Error> {
        let case = self.case;
        let n_lines = case.system.lines.len();
        let t0 = self.steps_done as f64 * case.dt;
        let t1 = t0 + case.dt;
        let tp = Instant::now();
        let (seas, states, moor) = (&self.seas, &self.states, &self.moor);
        // Each realization's platform writes its own slots: nothing is allocated per step.
        let step_one = |(r, ((next, thrust), ms)): (usize, ((&mut Vector6<f64>, &mut f64), &mut f64))| {
            let cp = seas[r];
            let (x, loads) = cp.model.step(&states[r], case.dt, t0, &cp.waves, &moor[r]);
            *next = x;
            *thrust = loads.thrust;
            *ms += loads.morison_seconds;
        };
        if seas.len() > 1 {
            use rayon::prelude::*;
            self.next
                .par_iter_mut()
                .zip(self.thrust.par_iter_mut())
                .zip(self.morison_seconds.par_iter_mut())
                .enumerate()
                .for_each(step_one);
        } else {
            self.next
                .iter_mut()
                .zip(self.thrust.iter_mut())
                .zip(self.morison_seconds.iter_mut())
                .enumerate()
                .for_each(step_one);
        }
        self.timings.platform += tp.elapsed().as_secs_f64();
        self.timings.platform_morison = self.morison_seconds.iter().sum();
        for (r, next) in self.next.iter().enumerate() {
            if !next.iter().all(|v| v.is_finite()) {
                return Err(Error::PlatformNonFinite {
                    realization: r,
                    time: t1,
                });
            }
        }
        for (next, to) in self.next.iter().zip(self.to.chunks_mut(n_lines)) {
            fairleads(case, &pose(next), to);
        }
        let tm = Instant::now();
        self.backend.step(t0, &self.from, &self.to)?;
        self.timings.mooring += tm.elapsed().as_secs_f64();
        for (st, next) in self.states.iter_mut().zip(&self.next) {
            st.x_prev = st.x;
            st.x = *next;
        }
        std::mem::swap(&mut self.from, &mut self.to);
        self.mooring_loads();
        self.steps_done += 1;
        Ok(())
    }

    /// Realization `r`'s output row (channel_names order) at the current time.
    pub fn fill_row(&self, r: usize, row: &mut [f64]) {
        let n_lines = self.case.system.lines.len();
        let cp = self.seas[r];
        let x = &self.states[r].x;
        let t = self.time();
        for k in 0..3 {
            row[k] = x[k];
            row[3 + k] = x[3 + k].to_degrees();
        }
        row[6] = cp.waves.elevation(0.0, 0.0, t);
        let forces = &self.backend.end_forces()[r * n_lines..(r + 1) * n_lines];
        for (l, f) in forces.iter().enumerate() {
            row[7 + l] = f.fairlead.norm();
            row[7 + n_lines + l] = f.anchor_tension;
            row[7 + 2 * n_lines + 3 * l] = f.fairlead.x;
            row[7 + 2 * n_lines + 3 * l + 1] = f.fairlead.y;
            row[7 + 2 * n_lines + 3 * l + 2] = f.fairlead.z;
        }
        let n = row.len();
        row[n - 2] = if self.steps_done == 0 { 0.0 } else { self.thrust[r] };
        row[n - 1] = cp
            .model
            .rotor
            .as_ref()
            .map(|rt| rt.speed * 30.0 / std::f64::consts::PI)
            .unwrap_or(0.0);
    }
}

/// The CPU line backend of one realization of a coupled case: with its sea's kinematics at the
/// nodes when there are waves, else `fallback` (the selected backend for still water).
pub fn cpu_backend_for(case: &Case, cp: &Coupled, st: &crate::statics::Statics) -> Box<dyn LineBackend> {
    let state = BatchState::at_rest(&case.system, &st.positions, 1);
    if cp.waves.components.is_empty() {
        return Box::new(crate::run::cpu_backend(case, st, 1));
    }
    let mut b = CpuBackend::new(
        case.system.clone(),
        state,
        cp.waves.clone(),
        case.mooring.h,
        case.mooring.substeps,
    );
    b.parabolic_fairleads = case.parabolic_fairleads();
    match case.spec.simulation.kinematics {
        KinematicsRefresh::Coupling => b.hold_kinematics = true,
        KinematicsRefresh::Substep => b.hold_kinematics = false,
        KinematicsRefresh::Undisplaced => b.hold_at_rest(&cp.waves),
    }
    Box::new(b)
}

/// Runs a coupled case, streaming outputs as `run::run` does.
pub fn run(case: &Case, cp: &Coupled, opts: &RunOptions) -> Result<RunReport, Error> {
    let t_total = Instant::now();
    std::fs::create_dir_all(&opts.out_dir).map_err(|e| Error::io(&opts.out_dir, e))?;
    let ts_path = opts.out_dir.join("timeseries.csv");
    let summary_path = opts.out_dir.join("summary.json");
    let x0 = initial_state(cp);
    let st = statics::solve(&case.system, &pose(&x0), &case.water, &case.statics)?;
    let n_lines = case.system.lines.len();
    let choice = opts.backend.unwrap_or(case.spec.simulation.backend);
    let precision = opts.precision.unwrap_or(case.spec.simulation.precision);
    let sel = select_backend(case, &st, 1, choice, precision, None)?;
    if let Some(n) = &sel.note {
        eprintln!("{n}");
    }
    let adapter = sel.adapter;
    let waves_on = !cp.waves.components.is_empty();
    if adapter.is_some() && waves_on && case.spec.simulation.kinematics == KinematicsRefresh::Substep {
        return Err(Error::input(
            &case.path,
            "simulation.kinematics",
            "= \"substep\" is not available on the GPU backend, which holds the wave kinematics over each coupling step",
            "use kinematics = \"coupling\" (the default), or --backend cpu",
        ));
    }
    let backend: Box<dyn LineBackend> = if adapter.is_none() {
        cpu_backend_for(case, cp, &st)
    } else {
        sel.backend
    };
    let mut writer = SeriesWriter::create(&ts_path, channel_names(n_lines), opts.stats_from)?;
    let mut row = vec![0.0; writer.names.len()];
    let mut batch = CoupledBatch::new(case, vec![cp], backend);
    batch.fill_row(0, &mut row);
    writer.write(0.0, &row)?;
    let static_wall = t_total.elapsed().as_secs_f64();
    let n_steps = (case.duration / case.dt - 1e-9).ceil() as usize;
    let t_loop = Instant::now();
    let mut failure = None;
    // On a rayon worker, as in run::run: the backend's fork-join then stays inside the pool.
    rayon::scope(|_| -> Result<(), Error> {
        for n in 0..n_steps {
            if let Err(e) = batch.step() {
                failure = Some(e);
                break;
            }
            if (n + 1) % case.output_every == 0 {
                batch.fill_row(0, &mut row);
                writer.write(batch.time(), &row)?;
            }
        }
        Ok(())
    })?;
    let steps_done = batch.steps_done;
    let CoupledTimings {
        platform: t_platform,
        platform_morison: t_strip_kin,
        mooring: t_mooring,
    } = batch.timings;
    let backend = batch.backend;
    let wall = t_loop.elapsed().as_secs_f64();
    let (h, k) = backend.mooring_step();
    let simulated = steps_done as f64 * case.dt;
    let (channels, steady) = writer.stats_json();
    let mp = &cp.model.mass;
    let summary = json!({
        "case": case.path.display().to_string(),
        "stats_from": opts.stats_from,
        "channels": channels,
        "steady": steady,
        "platform": {
            "mass": mp.mass,
            "cm": [mp.cm.x, mp.cm.y, mp.cm.z],
            "inertia_diagonal": [mp.inertia[(0, 0)], mp.inertia[(1, 1)], mp.inertia[(2, 2)]],
        },
        "run": {
            "version": env!("CARGO_PKG_VERSION"),
            "backend": backend.description(),
            "adapter": adapter,
            "status": if failure.is_some() { "failed" } else { "completed" },
            "steps": steps_done,
            "dt": case.dt,
            "mooring_dt": h,
            "substeps": k,
            "simulated_seconds": simulated,
            "static_wall_seconds": static_wall,
            "wall_seconds": wall,
            "platform_wall_seconds": t_platform,
            "platform_morison_wall_seconds": t_strip_kin,
            "mooring_wall_seconds": t_mooring,
            "mooring_kinematics_wall_seconds": backend.kinematics_seconds(),
            "real_time_factor": simulated / wall.max(1e-12),
            "node_steps_per_second": (steps_done * k * case.system.nodes_per_realization()) as f64 / wall.max(1e-12),
        }
    });
    crate::run::finish(summary, failure, t_total, ts_path, summary_path)
}

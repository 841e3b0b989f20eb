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

/// Runs a coupled case, streaming outputs as `run::run` does.
pub fn run(case: &Case, cp: &Coupled, opts: &RunOptions) -> Result<RunReport, Error> {
    let t_total = Instant::now();
    std::fs::create_dir_all(&opts.out_dir).map_err(|e| Error::io(&opts.out_dir, e))?;
    let ts_path = opts.out_dir.join("timeseries.csv");
    let summary_path = opts.out_dir.join("summary.json");
    let i = cp.initial;
    let x0 = Vector6::new(
        i[0],
        i[1],
        i[2],
        i[3].to_radians(),
        i[4].to_radians(),
        i[5].to_radians(),
    );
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
    let mut backend: Box<dyn LineBackend> = if adapter.is_none() && waves_on {
        // The CPU path with the waves' kinematics at the line nodes.
        let state = BatchState::at_rest(&case.system, &st.positions, 1);
        let mut b = CpuBackend::new(
            case.system.clone(),
            state,
            cp.waves.clone(),
            case.mooring.h,
            case.mooring.substeps,
        );
        b.hold_kinematics = case.spec.simulation.kinematics == KinematicsRefresh::Coupling;
        Box::new(b)
    } else {
        sel.backend
    };
    let mut writer = SeriesWriter::create(&ts_path, channel_names(n_lines), opts.stats_from)?;
    let mut row = vec![0.0; writer.names.len()];
    let mut ps = PlatformState { x: x0, x_prev: x0 };
    let (mut from, mut to) = (vec![V3::ZERO; n_lines], vec![V3::ZERO; n_lines]);
    fairleads(case, &pose(&ps.x), &mut from);
    let mut moor = mooring_load(backend.end_forces(), &from, pose(&ps.x).translation);
    let rpm = cp
        .model
        .rotor
        .as_ref()
        .map(|r| r.speed * 30.0 / std::f64::consts::PI)
        .unwrap_or(0.0);
    let fill = |row: &mut [f64], x: &Vector6<f64>, t: f64, forces: &[EndForces], thrust: f64| {
        for k in 0..3 {
            row[k] = x[k];
            row[3 + k] = x[3 + k].to_degrees();
        }
        row[6] = cp.waves.elevation(0.0, 0.0, t);
        for (l, f) in forces.iter().enumerate() {
            row[7 + l] = f.fairlead.norm();
            row[7 + n_lines + l] = f.anchor_tension;
            row[7 + 2 * n_lines + 3 * l] = f.fairlead.x;
            row[7 + 2 * n_lines + 3 * l + 1] = f.fairlead.y;
            row[7 + 2 * n_lines + 3 * l + 2] = f.fairlead.z;
        }
        let n = row.len();
        row[n - 2] = thrust;
        row[n - 1] = rpm;
    };
    fill(&mut row, &ps.x, 0.0, backend.end_forces(), 0.0);
    writer.write(0.0, &row)?;
    let static_wall = t_total.elapsed().as_secs_f64();
    let n_steps = (case.duration / case.dt - 1e-9).ceil() as usize;
    let (mut t_platform, mut t_mooring, mut t_strip_kin) = (0.0, 0.0, 0.0);
    let t_loop = Instant::now();
    let mut failure = None;
    let mut steps_done = 0;
    // On a rayon worker, as in run::run: the backend's fork-join then stays inside the pool.
    rayon::scope(|_| -> Result<(), Error> {
        for n in 0..n_steps {
            let t0 = n as f64 * case.dt;
            let t1 = t0 + case.dt;
            let tp = Instant::now();
            let (next, loads) = cp.model.step(&ps, case.dt, t0, &cp.waves, &moor);
            let thrust = loads.thrust;
            t_strip_kin += loads.morison_seconds;
            t_platform += tp.elapsed().as_secs_f64();
            if !next.iter().all(|v| v.is_finite()) {
                failure = Some(Error::Statics(format!(
                    "the platform state became non-finite at t = {t1:.3} s"
                )));
                break;
            }
            fairleads(case, &pose(&next), &mut to);
            let tm = Instant::now();
            if let Err(e) = backend.step(t0, &from, &to) {
                failure = Some(e);
                break;
            }
            t_mooring += tm.elapsed().as_secs_f64();
            ps = PlatformState { x: next, x_prev: ps.x };
            std::mem::swap(&mut from, &mut to);
            moor = mooring_load(backend.end_forces(), &from, pose(&ps.x).translation);
            steps_done += 1;
            if (n + 1) % case.output_every == 0 {
                fill(&mut row, &ps.x, t1, backend.end_forces(), thrust);
                writer.write(t1, &row)?;
            }
        }
        Ok(())
    })?;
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

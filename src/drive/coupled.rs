//! The coupled floating system (method.md section 3): per coupling step, (1) the platform advances
//! X^n -> X^{n+1} with the mooring loads of step n, (2) the fairlead positions at t_n and t_{n+1}
//! follow from X^n and X^{n+1}, (3) the line backend runs its k substeps with each fairlead on its
//! path between them, (4) the fairlead forces at t_{n+1} go back to the platform.

use super::channels::{Frame, Layout};
use super::driver::{fairleads, CoupledTimings, Driver};
use crate::backend::LineBackend;
use crate::case::{Case, Coupled};
use crate::line::kernel::EndForces;
use crate::motion::Pose;
use crate::platform::model::PlatformState;
use crate::vec3::V3;
use crate::Error;
use nalgebra::Vector6;
use std::time::Instant;

/// Mooring load on the platform [N, N m], global frame, about the reference point at `origin`.
pub fn mooring_load(forces: &[EndForces], fair: &[V3], origin: V3) -> Vector6<f64> {
    let mut l = Vector6::zeros();
    for (f, p) in forces.iter().zip(fair) {
        let m = (*p - origin).cross(f.fairlead);
        l += Vector6::new(f.fairlead.x, f.fairlead.y, f.fairlead.z, m.x, m.y, m.z);
    }
    l
}

/// The pose of platform state `x` (angles in rad).
pub fn pose(x: &Vector6<f64>) -> Pose {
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

/// `realizations` coupled floating systems advancing together: each its own platform and sea
/// (`seas[r]`), all their lines in one line backend (realization-major, as the backend indexes
/// them). Per coupling step the platforms step (in parallel when there are several), every
/// fairlead's motion goes to the backend at once, and every fairlead force comes back at once.
pub struct CoupledBatch<'a> {
    case: &'a Case,
    seas: Vec<&'a Coupled>,
    layout: Layout,
    pub backend: Box<dyn LineBackend + 'a>,
    states: Vec<PlatformState>,
    from: Vec<V3>,
    to: Vec<V3>,
    next: Vec<Vector6<f64>>,
    moor: Vec<Vector6<f64>>,
    thrust: Vec<f64>,
    singular: Vec<bool>,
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
            layout: Layout::coupled(n_lines),
            backend,
            next: states.iter().map(|s| s.x).collect(),
            states,
            to: from.clone(),
            from,
            moor: vec![Vector6::zeros(); r],
            thrust: vec![0.0; r],
            singular: vec![false; r],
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

    /// The platform steps of every realization into their own slots (nothing allocated per
    /// step), in parallel when there are several.
    fn step_platforms(&mut self, t0: f64) {
        let case = self.case;
        let (seas, states, moor) = (&self.seas, &self.states, &self.moor);
        type Slots<'s> = (((&'s mut Vector6<f64>, &'s mut f64), &'s mut bool), &'s mut f64);
        let step_one = |(r, (((next, thrust), singular), ms)): (usize, Slots<'_>)| {
            let cp = seas[r];
            let (x, loads) = cp.model.step(&states[r], case.dt, t0, &cp.waves, &moor[r]);
            *next = x;
            *thrust = loads.thrust;
            *singular = loads.singular;
            *ms += loads.morison_seconds;
        };
        if seas.len() > 1 {
            use rayon::prelude::*;
            self.next
                .par_iter_mut()
                .zip(self.thrust.par_iter_mut())
                .zip(self.singular.par_iter_mut())
                .zip(self.morison_seconds.par_iter_mut())
                .enumerate()
                .for_each(step_one);
        } else {
            self.next
                .iter_mut()
                .zip(self.thrust.iter_mut())
                .zip(self.singular.iter_mut())
                .zip(self.morison_seconds.iter_mut())
                .enumerate()
                .for_each(step_one);
        }
    }
}

impl Driver for CoupledBatch<'_> {
    fn layout(&self) -> &Layout {
        &self.layout
    }

    fn realizations(&self) -> usize {
        self.seas.len()
    }

    fn steps_done(&self) -> usize {
        self.steps_done
    }

    fn backend(&self) -> &dyn LineBackend {
        self.backend.as_ref()
    }

    /// One coupling step of every realization. On a non-finite platform or line, the error names
    /// the realization.
    fn step(&mut self) -> Result<(), Error> {
        let case = self.case;
        let n_lines = case.system.lines.len();
        let t0 = self.steps_done as f64 * case.dt;
        let t1 = t0 + case.dt;
        let tp = Instant::now();
        self.step_platforms(t0);
        self.timings.platform += tp.elapsed().as_secs_f64();
        self.timings.platform_morison = self.morison_seconds.iter().sum();
        if let Some(r) = self.singular.iter().position(|s| *s) {
            return Err(Error::PlatformSingular {
                realization: r,
                time: t1,
            });
        }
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

    fn frame(&self, r: usize) -> Frame<'_> {
        let n_lines = self.case.system.lines.len();
        let cp = self.seas[r];
        let x = &self.states[r].x;
        let mut dofs = [0.0; 6];
        for k in 0..3 {
            dofs[k] = x[k];
            dofs[3 + k] = x[3 + k].to_degrees();
        }
        Frame {
            forces: &self.backend.end_forces()[r * n_lines..(r + 1) * n_lines],
            dofs,
            wave_elevation: cp.waves.elevation(0.0, 0.0, self.steps_done as f64 * self.case.dt),
            thrust: if self.steps_done == 0 { 0.0 } else { self.thrust[r] },
            rotor_rpm: cp
                .model
                .rotor
                .as_ref()
                .map(|rt| rt.speed * 30.0 / std::f64::consts::PI)
                .unwrap_or(0.0),
        }
    }

    fn timings(&self) -> Option<CoupledTimings> {
        Some(self.timings)
    }
}

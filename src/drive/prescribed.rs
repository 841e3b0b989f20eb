//! The prescribed-motion driver (docs/theory.md section 3 with the platform motion given): per
//! coupling step the fairlead positions at t_n and t_{n+1} go to the line backend, which runs the
//! k mooring substeps.

use super::channels::{Frame, Layout};
use super::driver::{fairleads, CoupledTimings, Driver};
use crate::backend::LineBackend;
use crate::case::Case;
use crate::hydro::excitation::Phasors;
use crate::motion::{Motion, Pose};
use crate::vec3::V3;
use crate::waves::Waves;
use crate::Error;
use std::time::Instant;

/// Realizations of a case whose platform follows a prescribed motion, each in its own sea (one:
/// the case's `[motion]` in its `[waves]`; an ensemble: each realization's RAO-driven motion in
/// its own sea).
pub struct Prescribed<'a> {
    case: &'a Case,
    /// Per realization its motion and its sea.
    members: Vec<(&'a Motion, &'a Waves)>,
    layout: Layout,
    backend: Box<dyn LineBackend + 'a>,
    from: Vec<V3>,
    to: Vec<V3>,
    dofs: Vec<[f64; 6]>,
    steps_done: usize,
    /// Wall time of the motions (`platform`) and of the lines (`mooring`).
    timings: CoupledTimings,
    /// Per realization, for an RAO-driven motion, its sea's phasors at the next step's end.
    phasors: Vec<Option<Phasors>>,
}

impl<'a> Prescribed<'a> {
    /// At t = 0, the lines of `backend` in their static shape at the motion's initial pose.
    pub fn new(case: &'a Case, backend: Box<dyn LineBackend + 'a>) -> Prescribed<'a> {
        Prescribed::batch(case, vec![(&case.motion, &case.sea)], backend)
    }

    /// At t = 0, one realization per entry of `members` (its motion, its sea), the lines of
    /// `backend` (one realization each, in order) at their static shape.
    pub fn batch(
        case: &'a Case,
        members: Vec<(&'a Motion, &'a Waves)>,
        backend: Box<dyn LineBackend + 'a>,
    ) -> Prescribed<'a> {
        let n_lines = case.system.lines.len();
        let dofs: Vec<[f64; 6]> = members.iter().map(|(m, _)| m.dofs_at(0.0)).collect();
        let mut from = vec![V3::ZERO; dofs.len() * n_lines];
        for (d, f) in dofs.iter().zip(from.chunks_mut(n_lines.max(1))) {
            fairleads(case, &Pose::from_dofs_deg(*d), f);
        }
        let waves = members.iter().any(|(_, w)| !w.components.is_empty());
        let phasors = members
            .iter()
            .map(|(m, _)| match m {
                Motion::Rao(r) => Some(r.phasors(case.dt, case.dt)),
                _ => None,
            })
            .collect();
        Prescribed {
            case,
            layout: Layout::prescribed(&case.system, waves),
            members,
            backend,
            to: from.clone(),
            from,
            dofs,
            steps_done: 0,
            timings: CoupledTimings::default(),
            phasors,
        }
    }
}

impl Driver for Prescribed<'_> {
    fn layout(&self) -> &Layout {
        &self.layout
    }

    fn realizations(&self) -> usize {
        self.members.len()
    }

    fn steps_done(&self) -> usize {
        self.steps_done
    }

    fn backend(&self) -> &dyn LineBackend {
        self.backend.as_ref()
    }

    fn step(&mut self) -> Result<(), Error> {
        let case = self.case;
        let t0 = self.steps_done as f64 * case.dt;
        let t1 = (self.steps_done + 1) as f64 * case.dt;
        let n_lines = case.system.lines.len().max(1);
        let tm = Instant::now();
        let each = self.members.iter().zip(&mut self.phasors);
        for (((m, p), d), to) in each.zip(&mut self.dofs).zip(self.to.chunks_mut(n_lines)) {
            *d = match (m.0, p) {
                (Motion::Rao(r), Some(p)) => {
                    let d = r.dofs_at_phasors(p);
                    p.advance();
                    d
                }
                (m, _) => m.dofs_at(t1),
            };
            fairleads(case, &Pose::from_dofs_deg(*d), to);
        }
        let tl = Instant::now();
        self.timings.platform += (tl - tm).as_secs_f64();
        self.backend.step(t0, &self.from, &self.to)?;
        self.timings.mooring += tl.elapsed().as_secs_f64();
        std::mem::swap(&mut self.from, &mut self.to);
        self.steps_done += 1;
        Ok(())
    }

    fn timings(&self) -> Option<CoupledTimings> {
        Some(self.timings)
    }

    fn frame(&self, r: usize) -> Frame<'_> {
        let n_lines = self.case.system.lines.len();
        Frame {
            forces: &self.backend.end_forces()[r * n_lines..(r + 1) * n_lines],
            dofs: self.dofs[r],
            wave_elevation: self.members[r]
                .1
                .elevation(0.0, 0.0, self.steps_done as f64 * self.case.dt),
            thrust: 0.0,
            rotor_rpm: 0.0,
        }
    }
}

//! The prescribed-motion driver (docs/theory.md section 3 with the platform motion given): per
//! coupling step the fairlead positions at t_n and t_{n+1} go to the line backend, which runs the
//! k mooring substeps.

use super::channels::{Frame, Layout};
use super::driver::{fairleads, Driver};
use crate::backend::LineBackend;
use crate::case::Case;
use crate::motion::Pose;
use crate::vec3::V3;
use crate::Error;

/// One realization of a case whose platform follows `[motion]`.
pub struct Prescribed<'a> {
    case: &'a Case,
    layout: Layout,
    backend: Box<dyn LineBackend + 'a>,
    from: Vec<V3>,
    to: Vec<V3>,
    dofs: [f64; 6],
    steps_done: usize,
}

impl<'a> Prescribed<'a> {
    /// At t = 0, the lines of `backend` in their static shape at the motion's initial pose.
    pub fn new(case: &'a Case, backend: Box<dyn LineBackend + 'a>) -> Prescribed<'a> {
        let n_lines = case.system.lines.len();
        let dofs = case.motion.dofs_at(0.0);
        let mut from = vec![V3::ZERO; n_lines];
        fairleads(case, &Pose::from_dofs_deg(dofs), &mut from);
        Prescribed {
            case,
            layout: Layout::prescribed(&case.system, !case.sea.components.is_empty()),
            backend,
            to: from.clone(),
            from,
            dofs,
            steps_done: 0,
        }
    }
}

impl Driver for Prescribed<'_> {
    fn layout(&self) -> &Layout {
        &self.layout
    }

    fn realizations(&self) -> usize {
        1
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
        let dofs = case.motion.dofs_at(t1);
        fairleads(case, &Pose::from_dofs_deg(dofs), &mut self.to);
        self.backend.step(t0, &self.from, &self.to)?;
        std::mem::swap(&mut self.from, &mut self.to);
        self.dofs = dofs;
        self.steps_done += 1;
        Ok(())
    }

    fn frame(&self, _r: usize) -> Frame<'_> {
        Frame {
            forces: self.backend.end_forces(),
            dofs: self.dofs,
            wave_elevation: self.case.sea.elevation(0.0, 0.0, self.steps_done as f64 * self.case.dt),
            thrust: 0.0,
            rotor_rpm: 0.0,
        }
    }
}

//! The one backend factory every driver uses: where a backend request lands on this machine
//! (`auto`, `cpu`, `gpu`, precision), and the CPU or GPU line backend of a case, started from its
//! static shape, with the case's kinematics and fairlead-path options applied in one place.

use crate::backend::cpu::CpuBackend;
use crate::backend::{BackendChoice, KinematicsRefresh, LineBackend};
use crate::case::Case;
use crate::gpu::backend::{GpuBackend, GpuOptions};
use crate::gpu::{AdapterSummary, GpuContext, Precision};
use crate::line::state::BatchState;
use crate::statics::Statics;
use crate::waves::Waves;
use crate::Error;
use std::sync::Arc;

/// Where a backend request lands on this machine.
pub enum Target {
    /// The CPU path, with why `auto` fell back to it, if it did.
    Cpu { note: Option<String> },
    /// The GPU backend on this context, in this precision.
    Gpu { ctx: Arc<GpuContext>, precision: Precision },
}

impl Target {
    /// The adapter, for a GPU target.
    pub fn adapter(&self) -> Option<&AdapterSummary> {
        match self {
            Target::Cpu { .. } => None,
            Target::Gpu { ctx, .. } => Some(&ctx.adapter),
        }
    }

    /// The precision the lines run in (the CPU path is f64).
    pub fn precision(&self) -> Precision {
        match self {
            Target::Cpu { .. } => Precision::F64,
            Target::Gpu { precision, .. } => *precision,
        }
    }

    /// Why `auto` fell back to the CPU, if it did.
    pub fn note(&self) -> Option<&str> {
        match self {
            Target::Cpu { note } => note.as_deref(),
            Target::Gpu { .. } => None,
        }
    }
}

/// Resolves a backend request (`--backend`, `--precision`, else the case's) against the machine.
/// `auto` takes a real GPU when one is present and the CPU path otherwise (a software adapter is
/// slower than the CPU path, so only `gpu` uses one). `ctx` reuses an open device.
pub fn resolve(
    case: &Case,
    choice: Option<BackendChoice>,
    precision: Option<Precision>,
    ctx: Option<Arc<GpuContext>>,
) -> Result<Target, Error> {
    let choice = choice.unwrap_or(case.spec.simulation.backend);
    let precision = precision.unwrap_or(case.spec.simulation.precision);
    let ctx = match (choice, ctx) {
        (BackendChoice::Cpu, _) => {
            if precision == Precision::F32 {
                return Err(Error::input(
                    &case.path,
                    "simulation.precision",
                    "f32 applies to the GPU backend only; the CPU path is f64",
                    "use --precision f64 with --backend cpu",
                ));
            }
            return Ok(Target::Cpu { note: None });
        }
        (_, Some(c)) => c,
        (BackendChoice::Gpu, None) => Arc::new(GpuContext::new(true)?),
        (BackendChoice::Auto, None) => match GpuContext::new(false) {
            Ok(c) => Arc::new(c),
            Err(e) => {
                return Ok(Target::Cpu {
                    note: Some(format!(
                        "backend auto: no real GPU, using the CPU path ({})",
                        e.to_string().lines().next().unwrap_or("")
                    )),
                })
            }
        },
    };
    if choice == BackendChoice::Auto && precision == Precision::F64 && !ctx.adapter.shader_f64 {
        return Ok(Target::Cpu {
            note: Some(format!(
                "backend auto: {} has no f64, using the CPU path (or ask for --precision f32)",
                ctx.adapter.name
            )),
        });
    }
    Ok(Target::Gpu { ctx, precision })
}

/// The sea the lines see: still water with the case's current, one sea for all realizations,
/// or one each (on the GPU).
#[derive(Clone, Copy)]
pub enum Water<'a> {
    Still,
    One(&'a Waves),
    Each(&'a [&'a Waves]),
}

impl<'a> Water<'a> {
    /// The case's own water: its sea when it has waves (the coupled case's, or `[waves]` for
    /// prescribed motion), else still water.
    pub fn of(case: &'a Case) -> Water<'a> {
        let sea = match &case.coupled {
            Some(cp) => &cp.waves,
            None => &case.sea,
        };
        if sea.components.is_empty() {
            Water::Still
        } else {
            Water::One(sea)
        }
    }

    fn waves_on(&self) -> bool {
        match self {
            Water::Still => false,
            Water::One(w) => !w.components.is_empty(),
            Water::Each(s) => s.iter().any(|w| !w.components.is_empty()),
        }
    }
}

/// The line backend of `realizations` copies of the case's static state `st` on `target`, in
/// `water`.
pub fn make(
    case: &Case,
    st: &Statics,
    realizations: usize,
    water: Water<'_>,
    target: &Target,
) -> Result<Box<dyn LineBackend>, Error> {
    match target {
        Target::Cpu { .. } => cpu_backend(case, st, realizations, water),
        Target::Gpu { ctx, precision } => {
            let opts = GpuOptions {
                precision: *precision,
                ..Default::default()
            };
            Ok(Box::new(gpu_backend(case, st, realizations, water, ctx.clone(), opts)?))
        }
    }
}

/// A CPU backend for `realizations` copies of the case, started from `st`, in `water` (one sea
/// for all of them).
pub fn cpu_backend(
    case: &Case,
    st: &Statics,
    realizations: usize,
    water: Water<'_>,
) -> Result<Box<dyn LineBackend>, Error> {
    let state = BatchState::resting(&case.system, &st.positions, &st.anchors, realizations);
    let (h, k) = (case.mooring.h, case.mooring.substeps);
    let one = match water {
        Water::Each([w]) => Water::One(w),
        Water::Each(_) => {
            return Err(Error::input(
                &case.path,
                "simulation.backend",
                "the CPU backend steps one sea at a time",
                "run each realization's sea as its own backend (as `vfmoor ensemble --backend cpu` does)",
            ))
        }
        w => w,
    };
    match one {
        Water::One(waves) if one.waves_on() => {
            let mut b = CpuBackend::new(case.system.clone(), state, waves.clone(), h, k);
            b.parabolic_fairleads = case.parabolic_fairleads();
            match case.kinematics() {
                KinematicsRefresh::Coupling => b.hold_kinematics = true,
                KinematicsRefresh::Substep => b.hold_kinematics = false,
                KinematicsRefresh::Undisplaced => b.hold_at_rest(waves),
            }
            Ok(Box::new(b))
        }
        _ => {
            let mut b = CpuBackend::new(case.system.clone(), state, case.water, h, k);
            b.parabolic_fairleads = case.parabolic_fairleads();
            Ok(Box::new(b))
        }
    }
}

/// A GPU backend for `realizations` copies of the case's static state `st` on `ctx`, in `water`
/// (one sea for all, or one each). The case's kinematics and fairlead-path choices override those
/// of `opts`.
pub fn gpu_backend(
    case: &Case,
    st: &Statics,
    realizations: usize,
    water: Water<'_>,
    ctx: Arc<GpuContext>,
    opts: GpuOptions,
) -> Result<GpuBackend, Error> {
    if water.waves_on() && case.kinematics() == KinematicsRefresh::Substep {
        return Err(Error::input(
            &case.path,
            "simulation.kinematics",
            "= \"substep\" is not available on the GPU backend, which holds the wave kinematics over each coupling step",
            "use kinematics = \"coupling\" or \"undisplaced\" (the default), or --backend cpu",
        ));
    }
    let still = Waves::still(case.system.env.depth, case.water.velocity);
    let one;
    let seas: &[&Waves] = match water {
        Water::Each(s) => s,
        Water::One(w) => {
            one = [w];
            &one
        }
        Water::Still => {
            one = [&still];
            &one
        }
    };
    let state = BatchState::resting(&case.system, &st.positions, &st.anchors, realizations);
    // A coupled case's undisplaced strips in waves are summed on the device with the line nodes.
    let strips = match &case.coupled {
        Some(cp) if water.waves_on() => cp.model.strip_consts().unwrap_or_default(),
        _ => Vec::new(),
    };
    let opts = GpuOptions {
        undisplaced_kinematics: case.kinematics() == KinematicsRefresh::Undisplaced,
        parabolic_fairleads: case.parabolic_fairleads(),
        strips,
        ..opts
    };
    GpuBackend::new(
        ctx,
        case.system.clone(),
        &state,
        seas,
        case.mooring.h,
        case.mooring.substeps,
        opts,
    )
}

//! Criterion bench of the potential-flow loads of one body per coupling step, on the
//! VolturnUS-S in its JONSWAP sea (`cases/iea15_volturnus_jonswap.toml`, 200 components): the
//! sea's phasors moved on one step, the first-order excitation and Newman's slow drift at them,
//! and one step of the radiation memory in each of its forms (the fitted state space the case
//! uses, the repository's `.ss` file, the convolution over 62.84 s). Beside them, the motion of
//! `cases/iea15_volturnus_rao.toml` at one step: its RAOs in the same sea, at the phasors (as a
//! run steps it) and summed exactly.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::path::Path;
use std::sync::Arc;
use vfmoor::case::Case;
use vfmoor::hydro::radiation::{aligned_t_max, Convolution, RadiationKernel};
use vfmoor::hydro::state_space::{StateSpace, StateSpaceState};
use vfmoor::hydro::wamit::read_radiation;
use vfmoor::platform::potential::Memory;

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let sets = ["platform.potential.drift=\"newman\"".to_string()];
    let case = Case::load(&root.join("cases/iea15_volturnus_jonswap.toml"), &sets).expect("the case");
    let pf = case
        .coupled
        .as_ref()
        .and_then(|c| c.model.potential.as_ref())
        .expect("potential flow");
    let (e, d) = (pf.excitation.as_ref().unwrap(), pf.drift.as_ref().unwrap());
    let mut g = c.benchmark_group("volturnus_potential_flow");
    let mut p = e.phasors(0.0, case.dt);
    g.bench_function("phasors_advance", |b| b.iter(|| p.advance()));
    g.bench_function("excitation_load_at", |b| b.iter(|| e.load_at(black_box(&p))));
    g.bench_function("newman_drift_load_at", |b| b.iter(|| d.load_at(black_box(&p))));
    let qd = [0.1, 0.01, 0.05, 0.001, 0.002, 0.0005];
    if let Memory::StateSpace(map) = &pf.coefficients.memory {
        let mut s = StateSpaceState::new(map.clone());
        g.bench_function("memory_fitted_state_space", |b| b.iter(|| s.step(black_box(qd))));
    }
    let hydro = root.join("cases/data/iea15_umainesemi/HydroData/IEA-15-240-RWT-UMaineSemi");
    let ss = StateSpace::read_ss(hydro.with_extension("ss")).expect("the .ss file");
    let mut s = StateSpaceState::new(Arc::new(ss.discretize(case.dt)));
    g.bench_function("memory_ss_file", |b| b.iter(|| s.step(black_box(qd))));
    let rad = read_radiation(hydro.with_extension("1"), 1.0, 1025.0).expect("the .1 file");
    let kernel = RadiationKernel::new(&rad, case.dt, aligned_t_max(&rad, case.dt, 60.0)).expect("kernel");
    let mut conv = Convolution::new(Arc::new(kernel));
    g.bench_function("memory_convolution", |b| b.iter(|| conv.push_and_load(black_box(qd))));
    let rao = Case::load(&root.join("cases/iea15_volturnus_rao.toml"), &[]).expect("the RAO case");
    if let vfmoor::motion::Motion::Rao(m) = &rao.motion {
        let mut p = m.phasors(0.0, rao.dt);
        p.advance();
        g.bench_function("rao_motion_at_phasors", |b| b.iter(|| m.dofs_at_phasors(black_box(&p))));
        g.bench_function("rao_motion_exact", |b| b.iter(|| m.dofs_at(black_box(61.3))));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

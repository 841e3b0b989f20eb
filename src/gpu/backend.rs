//! The GPU implementation of [`LineBackend`]: pipelines, layouts, buffers and bind groups are made
//! once; each coupling step uploads every fairlead's displacement at t_n and t_{n+1}, runs all k
//! mooring substeps in one submission and reads every fairlead force back once.
//!
//! Realizations are split into chunks whose buffers fit the adapter's binding limit (128 MiB on
//! lavapipe); all chunks run in the same submission.

use super::layout::{self, Counts, LineInfo, Substep};
use super::shaders::{self, WG_SIZE};
use super::{GpuContext, Precision};
use crate::backend::LineBackend;
use crate::line::kernel::EndForces;
use crate::line::state::BatchState;
use crate::line::MooringSystem;
use crate::physics::internal_force::StrainMeasure;
use crate::vec3::V3;
use crate::waves::Waves;
use crate::Error;
use std::sync::Arc;
use std::time::Instant;

/// Which stepping kernel runs the substeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// One workgroup per line, held in workgroup memory for all substeps: one dispatch per
    /// coupling step (lines up to `max_wg_nodes` nodes).
    Workgroup,
    /// One thread per element, then one per node: two dispatches per substep.
    TwoPass,
}

/// Options of a [`GpuBackend`].
#[derive(Clone, Copy, Debug)]
pub struct GpuOptions {
    pub precision: Precision,
    /// Kernel; `None` picks [`Kernel::Workgroup`] for small batches whose lines fit it
    /// ([`WORKGROUP_KERNEL_BELOW_LINES`]) and [`Kernel::TwoPass`] otherwise.
    pub kernel: Option<Kernel>,
    /// Cap on realizations per chunk (default: as many as the binding limit allows).
    pub max_realizations_per_chunk: Option<usize>,
    /// Wait for the GPU between stepping and readback, to time them apart (one more wait per step).
    pub profile: bool,
    /// Take the wave kinematics at each node's static position (`simulation.kinematics =
    /// "undisplaced"`) instead of where it is.
    pub undisplaced_kinematics: bool,
    /// Fairleads on the parabola through t_{n-1}, t_n, t_{n+1} instead of the straight line.
    pub parabolic_fairleads: bool,
}

impl Default for GpuOptions {
    fn default() -> Self {
        GpuOptions {
            precision: Precision::F64,
            kernel: None,
            max_realizations_per_chunk: None,
            profile: false,
            undisplaced_kinematics: false,
            parabolic_fairleads: false,
        }
    }
}

/// Wall time spent per phase [s], summed over coupling steps.
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub struct GpuTimings {
    pub steps: u64,
    /// Host-side preparation (fairlead displacements, decoding forces).
    pub host: f64,
    /// `write_buffer` of fairleads and globals.
    pub upload: f64,
    /// Submission to completion of the stepping (only apart from readback with `profile`).
    pub gpu: f64,
    /// Copy to the staging buffer, map and read.
    pub readback: f64,
}

struct Chunk {
    first: usize,
    realizations: usize,
    line_instances: u32,
    nodes_total: u32,
    elems_total: u32,
    nodes: wgpu::Buffer,
    fair: wgpu::Buffer,
    out: wgpu::Buffer,
    flags: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    readback_offset: u64,
}

pub struct GpuBackend {
    ctx: Arc<GpuContext>,
    sys: MooringSystem,
    prec: Precision,
    kernel: Kernel,
    h: f64,
    substeps: usize,
    /// One sea shared by all realizations, or one per realization.
    seas: Vec<Waves>,
    /// Time the component phases were last reduced to [s] (see `SEA_EPOCH`).
    epoch: f64,
    realizations: usize,
    /// Reference node positions of one realization [m], global (f64).
    refs: Vec<V3>,
    step_wg: wgpu::ComputePipeline,
    elements: wgpu::ComputePipeline,
    nodes_pass: wgpu::ComputePipeline,
    end: wgpu::ComputePipeline,
    kinematics: wgpu::ComputePipeline,
    globals: wgpu::Buffer,
    components: wgpu::Buffer,
    components_host: Vec<u8>,
    substep_stride: u32,
    chunks: Vec<Chunk>,
    readback: wgpu::Buffer,
    readback_size: u64,
    fair_host: Vec<u8>,
    /// Fairlead positions at the start of the last coupling step (for the parabolic path).
    fair_prev: Vec<V3>,
    parabolic: bool,
    globals_host: Vec<u8>,
    forces: Vec<EndForces>,
    profile: bool,
    pub timings: GpuTimings,
}

const FLAGS_INIT: [u32; 4] = [0, u32::MAX, u32::MAX, 0];

/// Batches of fewer lines than this use the workgroup kernel by default, larger ones the two-pass
/// kernel. Measured on lavapipe (`vfmoor bench --kernel ...`, OC3, f32): the workgroup kernel is
/// 2.9x faster for 1 realization (3 lines), even at 4 (12 lines), and the two-pass kernel 2.7x
/// faster at 64 realizations and 2.8x at 1024.
pub const WORKGROUP_KERNEL_BELOW_LINES: usize = 12;

/// The component phases on the device are reduced modulo 2 pi at an epoch and advanced by
/// omega (t - t_epoch) in the shader; a new epoch is taken once t - t_epoch passes this [s], so
/// that f32 phases stay within about 3e-6 rad (omega (t - t_e) <= 2.5 rad/s x 20 s).
pub const SEA_EPOCH: f64 = 20.0;

/// Rows of `Globals` (common.wgsl): step, current, seabed, seabed height, wave time (the
/// kinematics' time `t_kin` from the epoch, and itself).
fn globals_rows(sys: &MooringSystem, current: V3, h: f64, t0: f64, t_kin: f64, epoch: f64) -> [[f64; 4]; 5] {
    let sb = &sys.seabed;
    let c = current;
    [
        [h, 1.0 / h, t0, 0.0],
        [c.x, c.y, c.z, 0.0],
        [sb.stiffness, sb.damping, sb.friction, sb.friction_velocity],
        [sb.z, 0.0, 0.0, 0.0],
        [t_kin - epoch, t_kin, 0.0, 0.0],
    ]
}

/// Sea records for `wave_components` (kinematics.wgsl, airy_at): per sea a header (direction,
/// depth, ramp time), then its components with the phases at `epoch` reduced modulo 2 pi in
/// f64.
fn sea_rows(seas: &[Waves], epoch: f64) -> impl Iterator<Item = [f64; 4]> + '_ {
    let tau = 2.0 * std::f64::consts::PI;
    seas.iter().flat_map(move |w| {
        std::iter::once([w.direction.0, w.direction.1, w.depth, w.ramp]).chain(
            w.components
                .iter()
                .map(move |c| [c.amplitude, c.omega, c.k, (c.phase - c.omega * epoch).rem_euclid(tau)]),
        )
    })
}

fn entry(binding: u32, b: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry {
        binding,
        resource: b.as_entire_binding(),
    }
}

fn dims(groups: u32) -> (u32, u32) {
    let x = groups.clamp(1, 65_535);
    (x, groups.div_ceil(x).max(1))
}

fn storage(binding: u32, read_only: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

fn uniform(binding: u32, dynamic: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: dynamic,
            min_binding_size: None,
        },
        count: None,
    }
}

impl GpuBackend {
    /// A backend for `state` (any number of realizations of `sys`) on `ctx`.
    pub fn new(
        ctx: Arc<GpuContext>,
        sys: MooringSystem,
        state: &BatchState,
        seas: &[&Waves],
        h: f64,
        substeps: usize,
        opts: GpuOptions,
    ) -> Result<GpuBackend, Error> {
        let prec = opts.precision;
        ctx.require(prec)?;
        let realizations = state.realizations;
        let count = seas.first().map(|w| w.components.len()).unwrap_or(0);
        if seas.is_empty()
            || (seas.len() != 1 && seas.len() != realizations)
            || seas.iter().any(|w| w.components.len() != count)
        {
            return Err(Error::Gpu {
                problem: format!(
                    "{} seas for {realizations} realizations, with {} to {} components",
                    seas.len(),
                    seas.iter().map(|w| w.components.len()).min().unwrap_or(0),
                    seas.iter().map(|w| w.components.len()).max().unwrap_or(0)
                ),
                fix: "give one sea, or one per realization, all with the same number of components".into(),
            });
        }
        let seas: Vec<Waves> = seas.iter().map(|w| (*w).clone()).collect();
        let water = &seas[0];
        let gpu_err = |problem: String, fix: &str| Error::Gpu {
            problem,
            fix: fix.into(),
        };
        if sys.lines.iter().any(|p| p.strain != StrainMeasure::Engineering) {
            return Err(gpu_err(
                "the GPU kernels implement the engineering strain only".into(),
                "set simulation.strain = \"engineering\", or use --backend cpu",
            ));
        }
        if sys.lines.len() > shaders::MAX_LINES {
            return Err(gpu_err(
                format!(
                    "{} lines per realization; the GPU backend holds at most {}",
                    sys.lines.len(),
                    shaders::MAX_LINES
                ),
                "use --backend cpu",
            ));
        }
        let dev = &ctx.device;
        let npr = sys.nodes_per_realization();
        let epr = sys.elems_per_realization();
        let n_lines = sys.lines.len();
        let v4 = layout::vec4_size(prec);
        let max_nodes = sys.lines.iter().map(|p| p.nodes()).max().unwrap_or(0);
        let wg_bytes = max_nodes as u64 * (3 * v4 + v4 / 2);
        let wg_fits = max_nodes <= shaders::max_wg_nodes(prec)
            && wg_bytes <= ctx.limits.max_compute_workgroup_storage_size as u64;
        let kernel = match opts.kernel {
            Some(Kernel::Workgroup) if !wg_fits => {
                return Err(gpu_err(
                    format!("a line of {max_nodes} nodes does not fit the workgroup kernel"),
                    "use the two-pass kernel",
                ));
            }
            Some(k) => k,
            None if wg_fits && realizations * n_lines < WORKGROUP_KERNEL_BELOW_LINES => Kernel::Workgroup,
            None => Kernel::TwoPass,
        };

        // Pipelines and the one bind group layout they share.
        let module = ctx.shader("vfmoor step", &shaders::step_module(prec))?;
        let bgl = dev.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("vfmoor step"),
            entries: &[
                uniform(0, false),
                uniform(1, false),
                uniform(2, false),
                uniform(3, false),
                storage(4, true),
                storage(5, false),
                storage(6, false),
                storage(7, true),
                storage(8, false),
                uniform(9, true),
                storage(10, false),
                storage(11, true),
                storage(12, false),
            ],
        });
        let pl = dev.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("vfmoor step"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let scope = dev.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = |entry: &str| {
            dev.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry),
                layout: Some(&pl),
                module: &module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        let (step_wg, elements, nodes_pass, end, kinematics) = (
            pipeline("step_wg"),
            pipeline("elements_pass"),
            pipeline("nodes_pass"),
            pipeline("end_forces"),
            pipeline("kinematics_pass"),
        );
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(gpu_err(
                format!("pipeline creation failed: {e}"),
                "report this as a bug",
            ));
        }

        // Buffers shared by all chunks.
        use wgpu::util::DeviceExt;
        let buf = |label: &str, contents: &[u8], usage: wgpu::BufferUsages| {
            dev.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage,
            })
        };
        let u = wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST;
        let s = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::COPY_SRC;
        let sb = &sys.seabed;
        let globals = buf(
            "globals",
            &layout::globals_bytes(prec, globals_rows(&sys, water.current, h, 0.0, 0.0, 0.0)),
            u,
        );
        let waves_on = !water.components.is_empty();
        let mut comp_bytes = Vec::new();
        layout::push_vec4s(prec, sea_rows(&seas, 0.0), &mut comp_bytes);
        let components = buf(
            "wave components",
            &comp_bytes,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        );
        let lines_buf = buf("lines", &layout::lines_bytes(prec, &sys.lines, shaders::MAX_LINES), u);
        let mut infos = vec![LineInfo::default(); shaders::MAX_LINES];
        for (i, p) in sys.lines.iter().enumerate() {
            infos[i] = LineInfo {
                node_offset: sys.node_offset[i] as u32,
                elem_offset: sys.elem_offset[i] as u32,
                segments: p.segments as u32,
                _pad: 0,
            };
        }
        let infos_buf = buf("infos", bytemuck::cast_slice(&infos), u);
        // References: realization 0's node positions (z relative to the seabed), then its
        // element vectors, each tagged with its line.
        let refs: Vec<V3> = state.x[..npr].to_vec();
        let mut ref_bytes = Vec::with_capacity(((npr + epr) as u64 * v4) as usize);
        let line_of_node: Vec<usize> = (0..n_lines)
            .flat_map(|l| std::iter::repeat_n(l, sys.lines[l].nodes()))
            .collect();
        layout::push_vec4s(
            prec,
            refs.iter()
                .zip(&line_of_node)
                .map(|(x, &l)| [x.x, x.y, x.z - sb.z, l as f64]),
            &mut ref_bytes,
        );
        for (l, p) in sys.lines.iter().enumerate() {
            let n0 = sys.node_offset[l];
            layout::push_vec4s(
                prec,
                (0..p.segments).map(|i| {
                    let d = refs[n0 + i + 1] - refs[n0 + i];
                    [d.x, d.y, d.z, l as f64]
                }),
                &mut ref_bytes,
            );
        }
        let refs_buf = buf(
            "refs",
            &ref_bytes,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        );
        let align = ctx.limits.min_uniform_buffer_offset_alignment.max(256);
        let mut sub_bytes = vec![0u8; (align as usize) * substeps];
        for m in 0..substeps {
            let rec = Substep {
                m: m as u32,
                _pad: [0; 3],
            };
            sub_bytes[m * align as usize..m * align as usize + 16].copy_from_slice(bytemuck::bytes_of(&rec));
        }
        let substep_buf = buf("substeps", &sub_bytes, u);

        // Chunks of realizations.
        let max_binding = ctx
            .limits
            .max_storage_buffer_binding_size
            .min(ctx.limits.max_buffer_size);
        let per_r = (npr as u64 * 2 * v4).max(epr as u64 * 2 * v4).max(1);
        let mut per_chunk = ((max_binding / per_r) as usize).max(1);
        if let Some(cap) = opts.max_realizations_per_chunk {
            per_chunk = per_chunk.min(cap.max(1));
        }
        let mut chunks = Vec::new();
        let mut readback_size = 0u64;
        let mut first = 0;
        while first < realizations {
            let nr = per_chunk.min(realizations - first);
            let inst = (nr * n_lines) as u32;
            let counts = Counts {
                substeps: substeps as u32,
                lines_per_realization: n_lines as u32,
                nodes_per_realization: npr as u32,
                elems_per_realization: epr as u32,
                line_instances: inst,
                realizations: nr as u32,
                nodes_total: (nr * npr) as u32,
                elems_total: (nr * epr) as u32,
                wave_count: if waves_on { water.components.len() as u32 } else { 0 },
                kin_held: if !waves_on {
                    0
                } else if opts.undisplaced_kinematics {
                    2
                } else {
                    1
                },
                first_realization: first as u32,
                sea_per_realization: (seas.len() > 1) as u32,
            };
            let counts_buf = buf("counts", bytemuck::bytes_of(&counts), u);
            let mut node_bytes = Vec::with_capacity((nr * npr * 2) * v4 as usize);
            for r in first..first + nr {
                let x = &state.x[r * npr..(r + 1) * npr];
                let xp = &state.x_prev[r * npr..(r + 1) * npr];
                layout::push_vec4s(
                    prec,
                    (0..npr).flat_map(|j| {
                        let d = x[j] - refs[j];
                        let i = x[j] - xp[j];
                        [[d.x, d.y, d.z, 0.0], [i.x, i.y, i.z, 0.0]]
                    }),
                    &mut node_bytes,
                );
            }
            let mut elem_bytes = Vec::with_capacity((nr * epr * 2) * v4 as usize);
            layout::push_vec4s(
                prec,
                (first * epr..(first + nr) * epr).flat_map(|e| [[state.sigma[e], state.length[e], 0.0, 0.0], [0.0; 4]]),
                &mut elem_bytes,
            );
            let nodes = buf("nodes", &node_bytes, s);
            let elems = buf("elems", &elem_bytes, s);
            let fair = dev.create_buffer(&wgpu::BufferDescriptor {
                label: Some("fair"),
                size: inst as u64 * 3 * v4,
                usage: s,
                mapped_at_creation: false,
            });
            let out = dev.create_buffer(&wgpu::BufferDescriptor {
                label: Some("out"),
                size: inst as u64 * 3 * v4,
                usage: s,
                mapped_at_creation: false,
            });
            let flags = buf("flags", bytemuck::cast_slice(&FLAGS_INIT), s);
            let kin_size = if waves_on { (nr * npr) as u64 * 2 * v4 } else { 2 * v4 };
            let kin = dev.create_buffer(&wgpu::BufferDescriptor {
                label: Some("kin"),
                size: kin_size,
                usage: s,
                mapped_at_creation: false,
            });
            let bind_group = dev.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("vfmoor chunk"),
                layout: &bgl,
                entries: &[
                    entry(0, &globals),
                    entry(1, &counts_buf),
                    entry(2, &lines_buf),
                    entry(3, &infos_buf),
                    entry(4, &refs_buf),
                    entry(5, &nodes),
                    entry(6, &elems),
                    entry(7, &fair),
                    entry(8, &out),
                    wgpu::BindGroupEntry {
                        binding: 9,
                        resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                            buffer: &substep_buf,
                            offset: 0,
                            size: wgpu::BufferSize::new(16),
                        }),
                    },
                    entry(10, &flags),
                    entry(11, &components),
                    entry(12, &kin),
                ],
            });
            let readback_offset = readback_size;
            readback_size += inst as u64 * 2 * v4 + 16;
            readback_size = readback_size.div_ceil(256) * 256;
            chunks.push(Chunk {
                first,
                realizations: nr,
                line_instances: inst,
                nodes_total: counts.nodes_total,
                elems_total: counts.elems_total,
                nodes,
                fair,
                out,
                flags,
                bind_group,
                readback_offset,
            });
            first += nr;
        }
        let readback = dev.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: readback_size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        ctx.check()?;
        let mut b = GpuBackend {
            ctx,
            fair_host: Vec::with_capacity(per_chunk * n_lines * 3 * v4 as usize),
            fair_prev: Vec::new(),
            parabolic: opts.parabolic_fairleads,
            globals_host: Vec::with_capacity(4 * v4 as usize),
            forces: vec![EndForces::default(); realizations * n_lines],
            sys,
            prec,
            kernel,
            h,
            substeps,
            seas,
            epoch: 0.0,
            realizations,
            refs,
            step_wg,
            elements,
            nodes_pass,
            end,
            kinematics,
            globals,
            components,
            components_host: Vec::with_capacity(comp_bytes.len()),
            substep_stride: align,
            chunks,
            readback,
            readback_size,
            profile: opts.profile,
            timings: GpuTimings::default(),
        };
        // End forces of the initial state (fairleads where they are).
        let fair: Vec<V3> = (0..realizations * n_lines)
            .map(|i| state.x[(i / n_lines) * npr + b.sys.node_offset[i % n_lines] + b.sys.lines[i % n_lines].segments])
            .collect();
        b.run(0.0, &fair, &fair, false)?;
        b.timings = GpuTimings::default();
        Ok(b)
    }

    /// The kernel in use.
    pub fn kernel(&self) -> Kernel {
        self.kernel
    }

    /// Number of chunks the realizations were split into.
    pub fn chunks(&self) -> usize {
        self.chunks.len()
    }

    /// Fills `globals_host` with the `Globals` of time `t0` (the bytes of `layout::globals_bytes`:
    /// four vec4 records) without allocating.
    fn fill_globals(&mut self, t0: f64, t_kin: f64) {
        self.globals_host.clear();
        let rows = globals_rows(&self.sys, self.seas[0].current, self.h, t0, t_kin, self.epoch);
        layout::push_vec4s(self.prec, rows, &mut self.globals_host);
    }

    /// One coupling step (`stepping = false`: only the end forces of the current state).
    fn run(&mut self, t0: f64, fair_from: &[V3], fair_to: &[V3], stepping: bool) -> Result<(), Error> {
        let n_lines = self.sys.lines.len();
        let npr = self.sys.nodes_per_realization();
        let t_start = Instant::now();
        let ctx = self.ctx.clone();
        let (dev, queue) = (&ctx.device, &ctx.queue);
        // Kinematics are evaluated at the end of this step (the next step's substeps hold them).
        let t_kin = if stepping {
            t0 + self.substeps as f64 * self.h
        } else {
            t0
        };
        let waves_on = !self.seas[0].components.is_empty();
        if waves_on && !(self.epoch..=self.epoch + SEA_EPOCH).contains(&t_kin) {
            self.epoch = t_kin;
            self.components_host.clear();
            layout::push_vec4s(self.prec, sea_rows(&self.seas, self.epoch), &mut self.components_host);
            queue.write_buffer(&self.components, 0, &self.components_host);
        }
        self.fill_globals(t0, t_kin);
        queue.write_buffer(&self.globals, 0, &self.globals_host);
        let mut host = 0.0;
        // The fairleads at t_{n-1} are the last step's starting points (none yet: straight lines),
        // as on the CPU (`fairlead_path` in src/line/kernel.rs).
        let curved = self.parabolic && stepping && self.fair_prev.len() == fair_from.len();
        for ch in &self.chunks {
            let th = Instant::now();
            self.fair_host.clear();
            let prev = &self.fair_prev;
            let rows = (0..ch.realizations * n_lines).flat_map(|i| {
                let idx = ch.first * n_lines + i;
                let l = i % n_lines;
                let r = self.refs[self.sys.node_offset[l] + self.sys.lines[l].segments];
                let (a, b) = (fair_from[idx] - r, fair_to[idx] - r);
                let c = if curved {
                    fair_to[idx] - fair_from[idx] * 2.0 + prev[idx]
                } else {
                    V3::ZERO
                };
                [[a.x, a.y, a.z, 0.0], [b.x, b.y, b.z, 0.0], [c.x, c.y, c.z, 0.0]]
            });
            layout::push_vec4s(self.prec, rows, &mut self.fair_host);
            host += th.elapsed().as_secs_f64();
            queue.write_buffer(&ch.fair, 0, &self.fair_host);
        }
        let upload = t_start.elapsed().as_secs_f64() - host;
        let t_gpu = Instant::now();
        let mut enc = dev.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("vfmoor step"),
        });
        {
            let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("vfmoor step"),
                timestamp_writes: None,
            });
            for ch in &self.chunks {
                if stepping {
                    match self.kernel {
                        Kernel::Workgroup => {
                            pass.set_pipeline(&self.step_wg);
                            pass.set_bind_group(0, &ch.bind_group, &[0]);
                            let (x, y) = dims(ch.line_instances);
                            pass.dispatch_workgroups(x, y, 1);
                        }
                        Kernel::TwoPass => {
                            let (ex, ey) = dims(ch.elems_total.div_ceil(WG_SIZE));
                            let (nx, ny) = dims(ch.nodes_total.div_ceil(WG_SIZE));
                            for m in 0..self.substeps as u32 {
                                pass.set_bind_group(0, &ch.bind_group, &[m * self.substep_stride]);
                                pass.set_pipeline(&self.elements);
                                pass.dispatch_workgroups(ex, ey, 1);
                                pass.set_pipeline(&self.nodes_pass);
                                pass.dispatch_workgroups(nx, ny, 1);
                            }
                        }
                    }
                }
                pass.set_bind_group(0, &ch.bind_group, &[0]);
                if waves_on {
                    pass.set_pipeline(&self.kinematics);
                    let (x, y) = dims(ch.nodes_total.div_ceil(WG_SIZE));
                    pass.dispatch_workgroups(x, y, 1);
                }
                pass.set_pipeline(&self.end);
                let (x, y) = dims(ch.line_instances.div_ceil(WG_SIZE));
                pass.dispatch_workgroups(x, y, 1);
            }
        }
        if self.profile {
            queue.submit([enc.finish()]);
            wait(dev)?;
            enc = dev.create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("vfmoor readback"),
            });
        }
        let gpu_submitted = t_gpu.elapsed().as_secs_f64();
        let t_read = Instant::now();
        let v4 = layout::vec4_size(self.prec);
        for ch in &self.chunks {
            let size = ch.line_instances as u64 * 2 * v4;
            enc.copy_buffer_to_buffer(&ch.out, 0, &self.readback, ch.readback_offset, size);
            enc.copy_buffer_to_buffer(&ch.flags, 0, &self.readback, ch.readback_offset + size, 16);
        }
        queue.submit([enc.finish()]);
        let slice = self.readback.slice(..self.readback_size);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        wait(dev)?;
        rx.recv()
            .map_err(|e| Error::Gpu {
                problem: format!("readback lost: {e}"),
                fix: "report this as a bug".into(),
            })?
            .map_err(|e| Error::Gpu {
                problem: format!("readback failed: {e}"),
                fix: "check the GPU driver".into(),
            })?;
        let mut failure = None;
        {
            let view = slice.get_mapped_range().map_err(|e| Error::Gpu {
                problem: format!("readback range: {e}"),
                fix: "report this as a bug".into(),
            })?;
            let th = Instant::now();
            for ch in &self.chunks {
                let size = (ch.line_instances as u64 * 2 * v4) as usize;
                let o = ch.readback_offset as usize;
                for i in 0..ch.line_instances as usize {
                    let f = layout::vec4_at(self.prec, &view[o..o + size], 2 * i);
                    let a = layout::vec4_at(self.prec, &view[o..o + size], 2 * i + 1);
                    self.forces[ch.first * n_lines + i] = EndForces {
                        fairlead: V3::new(f[0], f[1], f[2]),
                        anchor_tension: f[3],
                        anchor: V3::new(a[0], a[1], a[2]),
                        top_tension: a[3],
                    };
                }
                let fl: Vec<u32> = view[o + size..o + size + 16]
                    .chunks_exact(4)
                    .map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
                    .collect();
                if fl[0] != 0 && failure.is_none() {
                    let g = fl[1] as usize;
                    let (r, ln) = (g / npr, g % npr);
                    let line = self.sys.node_offset.partition_point(|&o| o <= ln) - 1;
                    failure = Some(Error::NonFinite {
                        realization: ch.first + r,
                        line: line + 1,
                        node: ln - self.sys.node_offset[line],
                        time: t0 + (fl[2] as f64 + 1.0) * self.h,
                    });
                }
            }
            host += th.elapsed().as_secs_f64();
        }
        self.readback.unmap();
        ctx.check()?;
        let readback_total = t_read.elapsed().as_secs_f64();
        if stepping {
            let t = &mut self.timings;
            t.steps += 1;
            t.host += host;
            t.upload += upload;
            if self.profile {
                t.gpu += gpu_submitted;
                t.readback += readback_total;
            } else {
                // Stepping and readback complete together: the wait counts as GPU time.
                t.gpu += gpu_submitted + readback_total;
            }
        }
        match failure {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }
}

fn wait(dev: &wgpu::Device) -> Result<(), Error> {
    dev.poll(wgpu::PollType::wait_indefinitely())
        .map(|_| ())
        .map_err(|e| Error::Gpu {
            problem: format!("waiting for the GPU failed: {e}"),
            fix: "check the GPU driver".into(),
        })
}

impl LineBackend for GpuBackend {
    fn description(&self) -> String {
        format!("gpu {}, {:?} kernel, {}", self.prec, self.kernel, self.ctx.adapter.name)
    }

    fn system(&self) -> &MooringSystem {
        &self.sys
    }

    fn realizations(&self) -> usize {
        self.realizations
    }

    fn mooring_step(&self) -> (f64, usize) {
        (self.h, self.substeps)
    }

    fn step(&mut self, t0: f64, fair_from: &[V3], fair_to: &[V3]) -> Result<(), Error> {
        assert_eq!(fair_from.len(), self.realizations * self.sys.lines.len());
        let r = self.run(t0, fair_from, fair_to, true);
        self.fair_prev.clear();
        self.fair_prev.extend_from_slice(fair_from);
        r
    }

    fn end_forces(&self) -> &[EndForces] {
        &self.forces
    }

    fn positions(&self, realization: usize) -> Vec<V3> {
        let npr = self.sys.nodes_per_realization();
        let v4 = layout::vec4_size(self.prec);
        let Some(ch) = self
            .chunks
            .iter()
            .find(|c| realization >= c.first && realization < c.first + c.realizations)
        else {
            return Vec::new();
        };
        let dev = &self.ctx.device;
        let size = npr as u64 * 2 * v4;
        let staging = dev.create_buffer(&wgpu::BufferDescriptor {
            label: Some("positions"),
            size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut enc = dev.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("positions"),
        });
        enc.copy_buffer_to_buffer(&ch.nodes, (realization - ch.first) as u64 * size, &staging, 0, size);
        self.ctx.queue.submit([enc.finish()]);
        let slice = staging.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        if wait(dev).is_err() || !matches!(rx.recv(), Ok(Ok(()))) {
            return Vec::new();
        }
        let Ok(view) = slice.get_mapped_range() else {
            return Vec::new();
        };
        let rows = layout::read_vec4s(self.prec, &view);
        rows.chunks_exact(2)
            .zip(&self.refs)
            .map(|(r, x)| *x + V3::new(r[0][0], r[0][1], r[0][2]))
            .collect()
    }
}

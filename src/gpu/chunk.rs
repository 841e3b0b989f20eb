//! The device buffers of a batch: those every chunk shares (parameters, references, the seas, the
//! per-step globals), and each chunk's own (its realizations' nodes, elements, fairleads and
//! outputs), each built by its own constructor with the bind group that ties them together.
//!
//! Realizations are split into chunks whose buffers fit the adapter's binding limit (128 MiB on
//! lavapipe); all chunks run in the same submission.

use super::layout::{self, Counts, GlobalValues, LineInfo, Substep};
use super::precision::Precision;
use super::shaders::{self, step as bind};
use crate::line::state::BatchState;
use crate::line::MooringSystem;
use crate::platform::morison::StripConst;
use crate::vec3::V3;
use wgpu::util::DeviceExt;

/// Initial value of a chunk's non-finite flag: raised, first event (substep * nodes + node),
/// unused, unused.
pub const FLAGS_INIT: [u32; 4] = [0, u32::MAX, u32::MAX, 0];

const UNIFORM: wgpu::BufferUsages = wgpu::BufferUsages::UNIFORM.union(wgpu::BufferUsages::COPY_DST);
const STORAGE: wgpu::BufferUsages = wgpu::BufferUsages::STORAGE
    .union(wgpu::BufferUsages::COPY_DST)
    .union(wgpu::BufferUsages::COPY_SRC);

fn init(dev: &wgpu::Device, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    dev.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents,
        usage,
    })
}

fn empty(dev: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
    dev.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: STORAGE,
        mapped_at_creation: false,
    })
}

fn entry(binding: u32, b: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry {
        binding,
        resource: b.as_entire_binding(),
    }
}

/// Buffers every chunk binds.
pub struct Shared {
    /// `Globals`, written each coupling step.
    pub globals: wgpu::Buffer,
    /// The seas' components, written at each phase epoch.
    pub components: wgpu::Buffer,
    lines: wgpu::Buffer,
    infos: wgpu::Buffer,
    refs: wgpu::Buffer,
    substeps: wgpu::Buffer,
    /// Bytes between consecutive `Substep` records (the dynamic-offset alignment).
    pub substep_stride: u32,
}

impl Shared {
    /// The shared buffers of `sys` with node references `refs` (realization 0's positions),
    /// `substeps` per coupling step, the seas' component rows `components` and the platform's
    /// Morison strips `strips` (summed by `strips_pass`).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        dev: &wgpu::Device,
        limits: &wgpu::Limits,
        prec: Precision,
        sys: &MooringSystem,
        refs: &[V3],
        substeps: usize,
        globals: &GlobalValues,
        components: &[u8],
        strips: &[StripConst],
    ) -> Shared {
        let npr = sys.nodes_per_realization();
        let epr = sys.elems_per_realization();
        let v4 = layout::vec4_size(prec);
        let globals = init(dev, "globals", &layout::globals_bytes(prec, globals), UNIFORM);
        let components = init(
            dev,
            "wave components",
            components,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        );
        let lines = init(
            dev,
            "lines",
            &layout::lines_bytes(prec, &sys.lines, shaders::MAX_LINES),
            UNIFORM,
        );
        let mut infos = vec![LineInfo::default(); shaders::MAX_LINES];
        for (i, p) in sys.lines.iter().enumerate() {
            infos[i] = LineInfo {
                node_offset: sys.node_offset[i] as u32,
                elem_offset: sys.elem_offset[i] as u32,
                segments: p.segments as u32,
                flags: p.ends[0].is_free() as u32
                    | (p.ends[1].is_free() as u32) << 1
                    | (p.ends[0].point.is_some() as u32) << 2,
            };
        }
        let infos = init(dev, "infos", bytemuck::cast_slice(&infos), UNIFORM);
        // References: realization 0's node positions (z relative to the seabed), then its
        // element vectors, each tagged with its line, then per strip its rest position (z relative
        // to the seabed) and height, and its inertia and drag constants.
        let n_lines = sys.lines.len();
        let mut ref_bytes = Vec::with_capacity(((npr + epr) as u64 * v4) as usize);
        let line_of_node: Vec<usize> = (0..n_lines)
            .flat_map(|l| std::iter::repeat_n(l, sys.lines[l].nodes()))
            .collect();
        let z_bot = sys.seabed.z;
        layout::push_vec4s(
            prec,
            refs.iter()
                .zip(&line_of_node)
                .map(|(x, &l)| [x.x, x.y, x.z - z_bot, l as f64]),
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
        layout::push_vec4s(
            prec,
            strips.iter().flat_map(|c| {
                [
                    [c.rest.x, c.rest.y, c.rest.z - z_bot, c.z],
                    [c.inertia, c.drag, 0.0, 0.0],
                ]
            }),
            &mut ref_bytes,
        );
        layout::push_vec4s(prec, point_records(sys), &mut ref_bytes);
        let refs = init(
            dev,
            "refs",
            &ref_bytes,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        );
        let align = limits.min_uniform_buffer_offset_alignment.max(256);
        let mut sub_bytes = vec![0u8; (align as usize) * substeps];
        for m in 0..substeps {
            let rec = Substep {
                m: m as u32,
                _pad: [0; 3],
            };
            let at = m * align as usize;
            sub_bytes[at..at + 16].copy_from_slice(bytemuck::bytes_of(&rec));
        }
        let substeps = init(dev, "substeps", &sub_bytes, UNIFORM);
        Shared {
            globals,
            components,
            lines,
            infos,
            refs,
            substeps,
            substep_stride: align,
        }
    }
}

/// The realizations `first..first + realizations` of the batch on the device.
pub struct Chunk {
    pub first: usize,
    pub realizations: usize,
    pub line_instances: u32,
    /// Realizations whose platform strips it sums (0 or all of them).
    pub strip_sums: u32,
    pub nodes_total: u32,
    pub elems_total: u32,
    /// `out` records per line.
    pub out_stride: u64,
    pub nodes: wgpu::Buffer,
    pub fair: wgpu::Buffer,
    pub out: wgpu::Buffer,
    pub flags: wgpu::Buffer,
    pub bind_group: wgpu::BindGroup,
    /// Where its outputs go in its group's readback buffer [bytes].
    pub readback_offset: u64,
}

/// What a chunk's `Counts` needs beyond its range.
#[derive(Clone, Copy, Debug)]
pub struct ChunkSpec {
    pub prec: Precision,
    pub substeps: usize,
    /// Wave components per sea (0: still water).
    pub wave_count: usize,
    /// Kinematics held per node: 0 none, 1 where the nodes are, 2 at their static positions.
    pub kin_held: u32,
    /// Whether each realization has its own sea.
    pub sea_per_realization: bool,
    /// Morison strips per realization (0: the host sums them).
    pub strips: usize,
}

impl Chunk {
    /// Realizations `first..first + count` of `state` (node positions relative to `refs`),
    /// bound with `shared` under `layout`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        dev: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        shared: &Shared,
        sys: &MooringSystem,
        state: &BatchState,
        refs: &[V3],
        first: usize,
        count: usize,
        spec: &ChunkSpec,
    ) -> Chunk {
        let prec = spec.prec;
        let v4 = layout::vec4_size(prec);
        let npr = sys.nodes_per_realization();
        let epr = sys.elems_per_realization();
        let inst = (count * sys.lines.len()) as u32;
        let counts = Counts {
            substeps: spec.substeps as u32,
            lines_per_realization: sys.lines.len() as u32,
            nodes_per_realization: npr as u32,
            elems_per_realization: epr as u32,
            line_instances: inst,
            realizations: count as u32,
            nodes_total: (count * npr) as u32,
            elems_total: (count * epr) as u32,
            wave_count: spec.wave_count as u32,
            kin_held: spec.kin_held,
            first_realization: first as u32,
            sea_per_realization: spec.sea_per_realization as u32,
            strips: spec.strips as u32,
            free_points: sys.free.len() as u32,
            points_offset: (npr + epr + 2 * spec.strips) as u32,
            out_stride: out_stride(sys) as u32,
        };
        let counts_buf = init(dev, "counts", bytemuck::bytes_of(&counts), UNIFORM);
        let mut node_bytes = Vec::with_capacity((count * npr * 2) * v4 as usize);
        for r in first..first + count {
            let x = &state.x[r * npr..(r + 1) * npr];
            let xp = &state.x_prev[r * npr..(r + 1) * npr];
            let an = &state.anchor[r * npr..(r + 1) * npr];
            // The friction anchor from the node's reference rides in the w components.
            layout::push_vec4s(
                prec,
                (0..npr).flat_map(|j| {
                    let d = x[j] - refs[j];
                    let i = x[j] - xp[j];
                    let (ax, ay) = (an[j][0] - refs[j].x, an[j][1] - refs[j].y);
                    [[d.x, d.y, d.z, ax], [i.x, i.y, i.z, ay]]
                }),
                &mut node_bytes,
            );
        }
        let mut elem_bytes = Vec::with_capacity((count * epr * 2) * v4 as usize);
        layout::push_vec4s(
            prec,
            (first * epr..(first + count) * epr).flat_map(|e| [[state.sigma[e], state.length[e], 0.0, 0.0], [0.0; 4]]),
            &mut elem_bytes,
        );
        let nodes = init(dev, "nodes", &node_bytes, STORAGE);
        let elems = init(dev, "elems", &elem_bytes, STORAGE);
        let strip_sums = if spec.strips > 0 { count as u32 } else { 0 };
        let fair = empty(dev, "fair", fair_rows(inst, strip_sums) * v4);
        let out = empty(dev, "out", out_bytes(inst, out_stride(sys), strip_sums, prec));
        let flags = init(dev, "flags", bytemuck::cast_slice(&FLAGS_INIT), STORAGE);
        let kin_size = if spec.wave_count > 0 {
            (count * npr) as u64 * 2 * v4
        } else {
            2 * v4
        };
        let kin = empty(dev, "kin", kin_size);
        let bind_group = dev.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("vfmoor chunk"),
            layout,
            entries: &[
                entry(bind::GLOBALS, &shared.globals),
                entry(bind::COUNTS, &counts_buf),
                entry(bind::LINES, &shared.lines),
                entry(bind::INFOS, &shared.infos),
                entry(bind::REFS, &shared.refs),
                entry(bind::NODES, &nodes),
                entry(bind::ELEMS, &elems),
                entry(bind::FAIR, &fair),
                entry(bind::OUT, &out),
                wgpu::BindGroupEntry {
                    binding: bind::SUBSTEP,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &shared.substeps,
                        offset: 0,
                        size: wgpu::BufferSize::new(16),
                    }),
                },
                entry(bind::FLAGS, &flags),
                entry(bind::WAVE_COMPONENTS, &shared.components),
                entry(bind::KIN, &kin),
            ],
        });
        Chunk {
            first,
            realizations: count,
            line_instances: inst,
            strip_sums,
            nodes_total: counts.nodes_total,
            elems_total: counts.elems_total,
            out_stride: out_stride(sys),
            nodes,
            fair,
            out,
            flags,
            bind_group,
            readback_offset: 0,
        }
    }

    /// Bytes of its outputs in the readback buffer.
    pub fn out_bytes(&self, prec: Precision) -> u64 {
        out_bytes(self.line_instances, self.out_stride, self.strip_sums, prec)
    }

    /// Bytes it takes in the readback buffer.
    pub fn readback_bytes(&self, prec: Precision) -> u64 {
        (self.out_bytes(prec) + 16).div_ceil(256) * 256
    }
}

/// The `out` records per line: its end forces (2), and for a network its end positions (4).
pub fn out_stride(sys: &MooringSystem) -> u64 {
    if sys.points.is_empty() {
        2
    } else {
        4
    }
}

/// The free points' records after the strips in `refs` (CPU twin of their reading in
/// `points_pass`, shaders/step.wgsl): per free point its constants (mass, weight, buoyancy,
/// drag), (added, displaced, seabed area, height) and (shear damping, attachments, first
/// attachment, 0); then every attachment (line, end 0 = A or 1 = B, 0, 0).
pub fn point_records(sys: &MooringSystem) -> Vec<[f64; 4]> {
    let mut head = Vec::with_capacity(3 * sys.free.len());
    let mut attach = Vec::new();
    for &pi in &sys.free {
        let pt = &sys.points[pi];
        let c = &pt.own;
        head.push([c.mass, c.weight, c.buoyancy, c.drag]);
        head.push([c.added, c.displaced, c.seabed_area, c.height]);
        head.push([pt.shear_damping, pt.attached.len() as f64, attach.len() as f64, 0.0]);
        for &(l, e) in &pt.attached {
            attach.push([l as f64, (e == crate::line::network::End::B) as u32 as f64, 0.0, 0.0]);
        }
    }
    head.extend(attach);
    head
}

/// Bytes of the outputs of `line_instances` lines (`stride` records each) and `strip_sums`
/// realizations' strips (two records each: F and G).
pub fn out_bytes(line_instances: u32, stride: u64, strip_sums: u32, prec: Precision) -> u64 {
    (line_instances as u64 * stride + strip_sums as u64 * 2) * layout::vec4_size(prec)
}

/// Device bytes one realization of a batch takes: its nodes (state, and the held kinematics
/// with waves), elements, fairlead and strip-frame uploads, outputs and their readback, and its
/// own sea's components (`own_sea`). The shared buffers (line parameters, references, globals)
/// are a few kilobytes per batch.
pub fn bytes_per_realization(sys: &MooringSystem, spec: &ChunkSpec, own_sea: bool) -> u64 {
    let v4 = layout::vec4_size(spec.prec);
    let npr = sys.nodes_per_realization() as u64;
    let epr = sys.elems_per_realization() as u64;
    let lines = sys.lines.len() as u64;
    let strips = (spec.strips > 0) as u64;
    let kin = if spec.wave_count > 0 { 2 * npr } else { 0 };
    let sea = if own_sea { 2 * spec.wave_count as u64 + 1 } else { 0 };
    let out = out_stride(sys) * lines + 2 * strips;
    v4 * (2 * npr + 2 * epr + kin + fair_rows(lines as u32, strips as u32) + 2 * out + sea)
}

/// Records of the uploaded `fair` buffer: three per line (the fairlead's displacement at t_n and
/// t_{n+1}, its path's curvature) and three per realization whose strips are summed (its frame).
pub fn fair_rows(line_instances: u32, strip_sums: u32) -> u64 {
    3 * (line_instances as u64 + strip_sums as u64)
}

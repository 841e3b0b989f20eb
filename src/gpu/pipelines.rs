//! The stepping kernels of one precision and the bind group layout they share, compiled once per
//! device ([`super::context::GpuContext::pipelines`] caches them). The layout comes from the binding table
//! of [`super::shaders`], the same table the WGSL header is generated from.

use super::precision::Precision;
use super::shaders::{self, BindingKind};
use crate::Error;

/// Compiled kernels of `shaders/step.wgsl` and their layout.
pub struct Pipelines {
    pub precision: Precision,
    pub layout: wgpu::BindGroupLayout,
    /// All substeps of a line in one workgroup.
    pub step_wg: wgpu::ComputePipeline,
    /// One substep of every element, then of every node.
    pub elements: wgpu::ComputePipeline,
    pub nodes: wgpu::ComputePipeline,
    /// `step_wg` and `nodes` with the free surface evaluated at the nodes (the `SURFACE`
    /// override), compiled the first time a batch needs them ([`Pipelines::with_surface`]).
    surface: std::sync::OnceLock<[wgpu::ComputePipeline; 2]>,
    module: wgpu::ShaderModule,
    pipeline_layout: wgpu::PipelineLayout,
    /// One substep of every free point of a network (after the nodes).
    pub points: wgpu::ComputePipeline,
    /// Each line's end forces.
    pub end_forces: wgpu::ComputePipeline,
    /// The water kinematics at every node.
    pub kinematics: wgpu::ComputePipeline,
    /// The sums of each realization's platform strips.
    pub strips: wgpu::ComputePipeline,
}

/// The layout entry of one binding of the table.
fn layout_entry(b: &shaders::Binding) -> wgpu::BindGroupLayoutEntry {
    let (ty, has_dynamic_offset) = match b.kind {
        BindingKind::Uniform => (wgpu::BufferBindingType::Uniform, false),
        BindingKind::UniformDynamic => (wgpu::BufferBindingType::Uniform, true),
        BindingKind::StorageRead => (wgpu::BufferBindingType::Storage { read_only: true }, false),
        BindingKind::StorageReadWrite => (wgpu::BufferBindingType::Storage { read_only: false }, false),
    };
    wgpu::BindGroupLayoutEntry {
        binding: b.index,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer {
            ty,
            has_dynamic_offset,
            min_binding_size: None,
        },
        count: None,
    }
}

/// An error with its source (wgpu's shader errors say what is wrong there).
fn error_chain(e: &dyn std::error::Error) -> String {
    match e.source() {
        Some(c) => format!("{e}: {c}"),
        None => e.to_string(),
    }
}

/// Compiles a WGSL module inside an error scope, so that a shader error is an [`Error`].
pub fn compile(dev: &wgpu::Device, label: &str, source: &str) -> Result<wgpu::ShaderModule, Error> {
    let scope = dev.push_error_scope(wgpu::ErrorFilter::Validation);
    let module = dev.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    match pollster::block_on(scope.pop()) {
        None => Ok(module),
        Some(e) => Err(Error::Gpu {
            problem: format!("shader {label} failed to compile: {}", error_chain(&e)),
            fix: "report this as a bug".into(),
        }),
    }
}

impl Pipelines {
    /// Compiles the stepping module in `precision` on `dev`.
    pub fn new(dev: &wgpu::Device, precision: Precision) -> Result<Pipelines, Error> {
        let module = compile(dev, "vfmoor step", &shaders::step_module(precision))?;
        let entries: Vec<_> = shaders::STEP_BINDINGS.iter().map(layout_entry).collect();
        let layout = dev.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("vfmoor step"),
            entries: &entries,
        });
        let pl = dev.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("vfmoor step"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let scope = dev.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = |entry: &str| compute(dev, &pl, &module, entry, false);
        let p = Pipelines {
            precision,
            step_wg: pipeline("step_wg"),
            elements: pipeline("elements_pass"),
            nodes: pipeline("nodes_pass"),
            points: pipeline("points_pass"),
            end_forces: pipeline("end_forces"),
            kinematics: pipeline("kinematics_pass"),
            strips: pipeline("strips_pass"),
            layout,
            surface: std::sync::OnceLock::new(),
            module,
            pipeline_layout: pl,
        };
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu {
                problem: format!("pipeline creation failed: {e}"),
                fix: "report this as a bug".into(),
            });
        }
        Ok(p)
    }

    /// `step_wg` and `nodes_pass` with the free surface evaluated at the nodes, compiled now if
    /// they were not.
    pub fn with_surface(&self, dev: &wgpu::Device) -> Result<&[wgpu::ComputePipeline; 2], Error> {
        if let Some(p) = self.surface.get() {
            return Ok(p);
        }
        let scope = dev.push_error_scope(wgpu::ErrorFilter::Validation);
        let (pl, m) = (&self.pipeline_layout, &self.module);
        let made = [
            compute(dev, pl, m, "step_wg", true),
            compute(dev, pl, m, "nodes_pass", true),
        ];
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu {
                problem: format!("pipeline creation failed: {e}"),
                fix: "report this as a bug".into(),
            });
        }
        Ok(self.surface.get_or_init(|| made))
    }
}

/// The pipeline of `entry`, with the free surface at the nodes or not (the `SURFACE` override).
fn compute(
    dev: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    entry: &str,
    surface: bool,
) -> wgpu::ComputePipeline {
    let constants = [("SURFACE", if surface { 1.0 } else { 0.0 })];
    dev.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(entry),
        layout: Some(layout),
        module,
        entry_point: Some(entry),
        compilation_options: wgpu::PipelineCompilationOptions {
            constants: &constants,
            ..Default::default()
        },
        cache: None,
    })
}

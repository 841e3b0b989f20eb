//! The step and readback path of [`GpuBackend`]: per coupling step, one upload of the globals
//! and every fairlead's path, one submission of all substeps, kinematics and end forces of every
//! chunk, and one readback of every line's end forces and the chunks' non-finite flags.

use super::backend::{global_values, GpuBackend, Kernel, SEA_EPOCH};
use super::chunk::FLAGS_INIT;
use super::layout;
use super::shaders::WG_SIZE;
use crate::line::kernel::EndForces;
use crate::vec3::V3;
use crate::Error;
use std::time::Instant;

/// A dispatch of `groups` workgroups as (x, y), x at most 65,535.
fn dims(groups: u32) -> (u32, u32) {
    let x = groups.clamp(1, 65_535);
    (x, groups.div_ceil(x).max(1))
}

fn lost(what: &str, e: impl std::fmt::Display) -> Error {
    Error::Gpu {
        problem: format!("{what}: {e}"),
        fix: "check the GPU driver; if it persists, report this as a bug with the case file".into(),
    }
}

/// Maps `slice` for reading and waits for it.
fn map_read(ctx: &super::GpuContext, slice: &wgpu::BufferSlice<'_>) -> Result<(), Error> {
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    ctx.wait()?;
    rx.recv()
        .map_err(|e| lost("readback lost", e))?
        .map_err(|e| lost("readback failed", e))
}

impl GpuBackend {
    /// One coupling step (`stepping = false`: only the end forces of the current state).
    pub(super) fn run(&mut self, t0: f64, fair_from: &[V3], fair_to: &[V3], stepping: bool) -> Result<(), Error> {
        let t_start = Instant::now();
        let ctx = self.ctx.clone();
        let c = self.config;
        // Kinematics are evaluated at the end of this step (the next step's substeps hold them).
        let t_kin = if stepping { t0 + c.substeps as f64 * c.h } else { t0 };
        let host = self.upload(t0, t_kin, fair_from, fair_to, stepping);
        let upload = t_start.elapsed().as_secs_f64() - host;
        let t_gpu = Instant::now();
        let mut enc = ctx.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("vfmoor step"),
        });
        self.encode(&mut enc, stepping);
        if c.profile {
            ctx.queue.submit([enc.finish()]);
            ctx.wait()?;
            enc = ctx.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("vfmoor readback"),
            });
        }
        let gpu_submitted = t_gpu.elapsed().as_secs_f64();
        let t_read = Instant::now();
        let (failure, decode) = self.read_back(enc, t0)?;
        let readback_total = t_read.elapsed().as_secs_f64();
        if stepping {
            let t = &mut self.timings;
            t.steps += 1;
            t.host += host + decode;
            t.upload += upload;
            if c.profile {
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

    /// Writes the globals, a new sea epoch when one is due, and every chunk's fairlead paths.
    /// Returns the host time spent preparing them [s].
    fn upload(&mut self, t0: f64, t_kin: f64, fair_from: &[V3], fair_to: &[V3], stepping: bool) -> f64 {
        let queue = &self.ctx.queue;
        let c = self.config;
        let n_lines = self.sys.lines.len();
        if c.waves_on && !(self.seas.epoch..=self.seas.epoch + SEA_EPOCH).contains(&t_kin) {
            self.seas.epoch = t_kin;
            self.scratch.components.clear();
            layout::push_vec4s(c.prec, self.seas.rows_at(t_kin), &mut self.scratch.components);
            queue.write_buffer(&self.buffers.shared.components, 0, &self.scratch.components);
        }
        self.scratch.globals.clear();
        let g = global_values(&self.sys, self.seas.current, c.h, t0, t_kin, self.seas.epoch);
        layout::push_globals(c.prec, &g, &mut self.scratch.globals);
        queue.write_buffer(&self.buffers.shared.globals, 0, &self.scratch.globals);
        let mut host = 0.0;
        // The fairleads at t_{n-1} are the last step's starting points (none yet: straight lines),
        // as on the CPU (`fairlead_path` in src/line/kernel.rs).
        let curved = c.parabolic && stepping && self.fair_prev.len() == fair_from.len();
        for ch in &self.buffers.chunks {
            let th = Instant::now();
            self.scratch.fair.clear();
            let (prev, refs, sys) = (&self.fair_prev, &self.refs, &self.sys);
            let rows = (0..ch.realizations * n_lines).flat_map(|i| {
                let idx = ch.first * n_lines + i;
                let l = i % n_lines;
                let r = refs[sys.node_offset[l] + sys.lines[l].segments];
                let (a, b) = (fair_from[idx] - r, fair_to[idx] - r);
                let k = if curved {
                    fair_to[idx] - fair_from[idx] * 2.0 + prev[idx]
                } else {
                    V3::ZERO
                };
                [[a.x, a.y, a.z, 0.0], [b.x, b.y, b.z, 0.0], [k.x, k.y, k.z, 0.0]]
            });
            layout::push_vec4s(c.prec, rows, &mut self.scratch.fair);
            host += th.elapsed().as_secs_f64();
            queue.write_buffer(&ch.fair, 0, &self.scratch.fair);
        }
        host
    }

    /// Records the stepping (when `stepping`), the kinematics and the end forces of every chunk.
    fn encode(&self, enc: &mut wgpu::CommandEncoder, stepping: bool) {
        let (p, c) = (&self.pipes, self.config);
        let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("vfmoor step"),
            timestamp_writes: None,
        });
        for ch in &self.buffers.chunks {
            if stepping {
                match c.kernel {
                    Kernel::Workgroup => {
                        pass.set_pipeline(&p.step_wg);
                        pass.set_bind_group(0, &ch.bind_group, &[0]);
                        let (x, y) = dims(ch.line_instances);
                        pass.dispatch_workgroups(x, y, 1);
                    }
                    Kernel::TwoPass => {
                        let (ex, ey) = dims(ch.elems_total.div_ceil(WG_SIZE));
                        let (nx, ny) = dims(ch.nodes_total.div_ceil(WG_SIZE));
                        for m in 0..c.substeps as u32 {
                            pass.set_bind_group(0, &ch.bind_group, &[m * self.buffers.shared.substep_stride]);
                            pass.set_pipeline(&p.elements);
                            pass.dispatch_workgroups(ex, ey, 1);
                            pass.set_pipeline(&p.nodes);
                            pass.dispatch_workgroups(nx, ny, 1);
                        }
                    }
                }
            }
            pass.set_bind_group(0, &ch.bind_group, &[0]);
            if c.waves_on {
                pass.set_pipeline(&p.kinematics);
                let (x, y) = dims(ch.nodes_total.div_ceil(WG_SIZE));
                pass.dispatch_workgroups(x, y, 1);
            }
            pass.set_pipeline(&p.end_forces);
            let (x, y) = dims(ch.line_instances.div_ceil(WG_SIZE));
            pass.dispatch_workgroups(x, y, 1);
        }
    }

    /// Copies every chunk's end forces and flags to the readback buffer, submits `enc`, waits,
    /// and decodes them. Returns the first non-finite event and the decoding time [s].
    fn read_back(&mut self, mut enc: wgpu::CommandEncoder, t0: f64) -> Result<(Option<Error>, f64), Error> {
        let ctx = self.ctx.clone();
        let prec = self.config.prec;
        let n_lines = self.sys.lines.len();
        let npr = self.sys.nodes_per_realization();
        let b = &self.buffers;
        for ch in &b.chunks {
            let size = ch.out_bytes(prec);
            enc.copy_buffer_to_buffer(&ch.out, 0, &b.readback, ch.readback_offset, size);
            enc.copy_buffer_to_buffer(&ch.flags, 0, &b.readback, ch.readback_offset + size, 16);
        }
        ctx.queue.submit([enc.finish()]);
        let slice = b.readback.slice(..b.readback_size);
        map_read(&ctx, &slice)?;
        let mut failure = None;
        let th = Instant::now();
        {
            let view = slice.get_mapped_range().map_err(|e| lost("readback range", e))?;
            for ch in &b.chunks {
                let size = ch.out_bytes(prec) as usize;
                let o = ch.readback_offset as usize;
                let out = &view[o..o + size];
                for i in 0..ch.line_instances as usize {
                    let f = layout::vec4_at(prec, out, 2 * i);
                    let a = layout::vec4_at(prec, out, 2 * i + 1);
                    self.forces[ch.first * n_lines + i] = EndForces {
                        fairlead: V3::new(f[0], f[1], f[2]),
                        anchor_tension: f[3],
                        anchor: V3::new(a[0], a[1], a[2]),
                        top_tension: a[3],
                    };
                }
                let word = |k: usize| {
                    let at = o + size + 4 * k;
                    u32::from_ne_bytes([view[at], view[at + 1], view[at + 2], view[at + 3]])
                };
                if word(0) != FLAGS_INIT[0] && failure.is_none() {
                    // One key per event: the earliest substep, its lowest node.
                    let key = word(1) as usize;
                    let total = ch.nodes_total as usize;
                    let (m, g) = (key / total, key % total);
                    let (r, ln) = (g / npr, g % npr);
                    let line = self.sys.node_offset.partition_point(|&o| o <= ln) - 1;
                    failure = Some(Error::NonFinite {
                        realization: ch.first + r,
                        line: line + 1,
                        node: ln - self.sys.node_offset[line],
                        time: t0 + (m as f64 + 1.0) * self.config.h,
                    });
                }
            }
        }
        let decode = th.elapsed().as_secs_f64();
        b.readback.unmap();
        ctx.check()?;
        Ok((failure, decode))
    }

    /// Node positions of `realization` read back from the device [m].
    pub(super) fn read_positions(&self, realization: usize) -> Result<Vec<V3>, Error> {
        let prec = self.config.prec;
        let npr = self.sys.nodes_per_realization();
        let v4 = layout::vec4_size(prec);
        let ch = self
            .buffers
            .chunks
            .iter()
            .find(|c| realization >= c.first && realization < c.first + c.realizations)
            .ok_or_else(|| Error::Gpu {
                problem: format!(
                    "realization {realization} is not in this batch of {}",
                    self.realizations
                ),
                fix: "ask for a realization from 0 to the batch size less one".into(),
            })?;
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
        map_read(&self.ctx, &slice)?;
        let view = slice.get_mapped_range().map_err(|e| lost("positions range", e))?;
        let rows = layout::read_vec4s(prec, &view);
        Ok(rows
            .chunks_exact(2)
            .zip(&self.refs)
            .map(|(r, x)| *x + V3::new(r[0][0], r[0][1], r[0][2]))
            .collect())
    }
}

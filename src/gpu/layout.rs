//! Host mirrors of the WGSL structs in `shaders/common.wgsl` and `shaders/step.wgsl` (keep in
//! sync): `#[repr(C)]`, `bytemuck::Pod`, sizes asserted at compile time. Real-valued structs exist
//! once per precision.

use super::Precision;
use crate::line::LineParams;
use bytemuck::{Pod, Zeroable};

/// `LineInfo` in common.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct LineInfo {
    pub node_offset: u32,
    pub elem_offset: u32,
    pub segments: u32,
    pub _pad: u32,
}

/// `Counts` in common.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct Counts {
    pub substeps: u32,
    pub lines_per_realization: u32,
    pub nodes_per_realization: u32,
    pub elems_per_realization: u32,
    pub line_instances: u32,
    pub realizations: u32,
    pub nodes_total: u32,
    pub elems_total: u32,
    pub wave_count: u32,
    pub kin_held: u32,
    pub first_realization: u32,
    pub sea_per_realization: u32,
}

/// `Substep` in step.wgsl (bound at a dynamic offset).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct Substep {
    pub m: u32,
    pub _pad: [u32; 3],
}

/// `TestCounts` in terms.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct TestCounts {
    pub cases: u32,
    pub _pad: [u32; 3],
}

const _: () = assert!(std::mem::size_of::<LineInfo>() == 16);
const _: () = assert!(std::mem::size_of::<Counts>() == 48);
const _: () = assert!(std::mem::size_of::<Substep>() == 16);
const _: () = assert!(std::mem::size_of::<TestCounts>() == 16);

macro_rules! real_layouts {
    ($module:ident, $r:ty) => {
        /// Real-valued mirrors in one precision.
        pub mod $module {
            use bytemuck::{Pod, Zeroable};

            /// `LineReal` in common.wgsl.
            #[repr(C)]
            #[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
            pub struct LineReal {
                pub axial: [$r; 4],
                pub mass: [$r; 4],
                pub hydro: [$r; 4],
                pub extra: [$r; 4],
            }

            /// `Globals` in common.wgsl.
            #[repr(C)]
            #[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
            pub struct Globals {
                pub step: [$r; 4],
                pub current: [$r; 4],
                pub seabed: [$r; 4],
                pub seabed_z: [$r; 4],
                pub waves: [$r; 4],
            }

            const _: () = assert!(std::mem::size_of::<LineReal>() == 16 * std::mem::size_of::<$r>());
            const _: () = assert!(std::mem::size_of::<Globals>() == 20 * std::mem::size_of::<$r>());

            pub fn v4(a: [f64; 4]) -> [$r; 4] {
                [a[0] as $r, a[1] as $r, a[2] as $r, a[3] as $r]
            }

            impl LineReal {
                pub fn from_f64(a: [[f64; 4]; 4]) -> LineReal {
                    LineReal {
                        axial: v4(a[0]),
                        mass: v4(a[1]),
                        hydro: v4(a[2]),
                        extra: v4(a[3]),
                    }
                }
            }

            impl Globals {
                pub fn from_f64(a: [[f64; 4]; 5]) -> Globals {
                    Globals {
                        step: v4(a[0]),
                        current: v4(a[1]),
                        seabed: v4(a[2]),
                        seabed_z: v4(a[3]),
                        waves: v4(a[4]),
                    }
                }
            }
        }
    };
}

real_layouts!(f32_layout, f32);
real_layouts!(f64_layout, f64);

/// The four vec4 rows of a line's `LineReal`, in f64.
pub fn line_rows(p: &LineParams) -> [[f64; 4]; 4] {
    let m = &p.morison;
    [
        [p.l0, p.inv_l0, p.e_mod, p.area],
        [p.ba, p.xi, p.node_mass, p.wet_weight],
        [m.drag_normal, m.drag_tangential, m.added_normal, m.added_tangential],
        [m.displaced, p.contact_area_share, 0.0, 0.0],
    ]
}

/// Bytes of `LineReal`s for `lines`, padded to `MAX_LINES` entries.
pub fn lines_bytes(prec: Precision, lines: &[LineParams], max_lines: usize) -> Vec<u8> {
    match prec {
        Precision::F32 => {
            let mut v = vec![f32_layout::LineReal::default(); max_lines];
            for (o, p) in v.iter_mut().zip(lines) {
                *o = f32_layout::LineReal::from_f64(line_rows(p));
            }
            bytemuck::cast_slice(&v).to_vec()
        }
        Precision::F64 => {
            let mut v = vec![f64_layout::LineReal::default(); max_lines];
            for (o, p) in v.iter_mut().zip(lines) {
                *o = f64_layout::LineReal::from_f64(line_rows(p));
            }
            bytemuck::cast_slice(&v).to_vec()
        }
    }
}

/// Bytes of a `Globals`.
pub fn globals_bytes(prec: Precision, rows: [[f64; 4]; 5]) -> Vec<u8> {
    match prec {
        Precision::F32 => bytemuck::bytes_of(&f32_layout::Globals::from_f64(rows)).to_vec(),
        Precision::F64 => bytemuck::bytes_of(&f64_layout::Globals::from_f64(rows)).to_vec(),
    }
}

/// Appends `vec4<real>` records to `out`.
pub fn push_vec4s(prec: Precision, rows: impl IntoIterator<Item = [f64; 4]>, out: &mut Vec<u8>) {
    for r in rows {
        match prec {
            Precision::F32 => out.extend_from_slice(bytemuck::bytes_of(&f32_layout::v4(r))),
            Precision::F64 => out.extend_from_slice(bytemuck::bytes_of(&f64_layout::v4(r))),
        }
    }
}

/// The `i`-th `vec4<real>` record of `bytes`, decoded element by element (a mapped range need not
/// be aligned for a cast).
pub fn vec4_at(prec: Precision, bytes: &[u8], i: usize) -> [f64; 4] {
    match prec {
        Precision::F32 => {
            let c = &bytes[16 * i..16 * i + 16];
            let f = |k: usize| f32::from_ne_bytes([c[4 * k], c[4 * k + 1], c[4 * k + 2], c[4 * k + 3]]) as f64;
            [f(0), f(1), f(2), f(3)]
        }
        Precision::F64 => {
            let c = &bytes[32 * i..32 * i + 32];
            let f = |k: usize| {
                let mut b = [0u8; 8];
                b.copy_from_slice(&c[8 * k..8 * k + 8]);
                f64::from_ne_bytes(b)
            };
            [f(0), f(1), f(2), f(3)]
        }
    }
}

/// Reads all `vec4<real>` records.
pub fn read_vec4s(prec: Precision, bytes: &[u8]) -> Vec<[f64; 4]> {
    (0..bytes.len() / vec4_size(prec) as usize)
        .map(|i| vec4_at(prec, bytes, i))
        .collect()
}

/// Bytes of one `vec4<real>`.
pub fn vec4_size(prec: Precision) -> u64 {
    match prec {
        Precision::F32 => 16,
        Precision::F64 => 32,
    }
}

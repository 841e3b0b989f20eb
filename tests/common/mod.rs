//! Shared helpers of the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use vfmoor::case::Case;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A file under tests/data (copied from shared/validation so that a bare checkout has it).
pub fn data(name: &str) -> PathBuf {
    root().join("tests/data").join(name)
}

/// A shipped case with overrides.
pub fn case(name: &str, sets: &[&str]) -> Case {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Case::load(&root().join("cases").join(name), &sets).unwrap_or_else(|e| panic!("{e}"))
}

/// A case from TOML text, named `path` in messages.
pub fn case_text(text: &str, path: &Path) -> Case {
    Case::from_str(text, path, &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// Relative difference |a - b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A one-line case: one line type, one line, platform fixed.
pub struct SingleLine<'a> {
    pub depth: f64,
    pub rho: f64,
    pub g: f64,
    /// Body of the `[[line_types]]` table (name "t" is added).
    pub line_type: &'a str,
    pub anchor: [f64; 3],
    pub fairlead: [f64; 3],
    pub length: f64,
    pub segments: usize,
    /// Appended verbatim (more tables).
    pub extra: &'a str,
}

impl SingleLine<'_> {
    pub fn toml(&self) -> String {
        let SingleLine {
            depth,
            rho,
            g,
            line_type,
            anchor,
            fairlead,
            length,
            segments,
            extra,
        } = self;
        format!(
            "[simulation]\nduration = 10.0\ndt = 0.01\n[environment]\ndepth = {depth}\nrho_water = {rho}\ngravity = {g}\n\
             [[line_types]]\nname = \"t\"\n{line_type}\n[[lines]]\ntype = \"t\"\nanchor = {anchor:?}\nfairlead = {fairlead:?}\n\
             length = {length}\nsegments = {segments}\n{extra}\n"
        )
    }
}

/// The shared GPU context of this test binary (one device per binary). `None` when there is no
/// adapter, after saying so loudly; with `VFMOOR_REQUIRE_GPU=1` (set by CI) that is a failure.
pub fn gpu() -> Option<std::sync::Arc<vfmoor::gpu::GpuContext>> {
    use std::sync::{Arc, OnceLock};
    static CTX: OnceLock<Result<Arc<vfmoor::gpu::GpuContext>, String>> = OnceLock::new();
    match CTX.get_or_init(|| {
        vfmoor::gpu::GpuContext::new(true)
            .map(Arc::new)
            .map_err(|e| e.to_string())
    }) {
        Ok(c) => Some(c.clone()),
        Err(e) => {
            if std::env::var("VFMOOR_REQUIRE_GPU").as_deref() == Ok("1") {
                panic!("VFMOOR_REQUIRE_GPU=1 but no GPU adapter could be opened: {e}");
            }
            eprintln!("SKIPPED: no GPU adapter ({e}); install mesa-vulkan-drivers, or set VFMOOR_REQUIRE_GPU=1 to fail instead");
            None
        }
    }
}

/// A small deterministic generator (SplitMix64) for random but reproducible test inputs.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A random unit vector.
    pub fn unit(&mut self) -> vfmoor::vec3::V3 {
        loop {
            let v = vfmoor::vec3::V3::new(self.range(-1.0, 1.0), self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
}

/// Max, min, mean and (population) std of a series.
pub fn stats(x: &[f64]) -> [f64; 4] {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let std = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    [
        x.iter().cloned().fold(f64::MIN, f64::max),
        x.iter().cloned().fold(f64::MAX, f64::min),
        mean,
        std,
    ]
}

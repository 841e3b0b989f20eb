//! Every shader module compiles and validates, in both precisions, without a device (naga, the
//! same front end wgpu uses), and lowers to SPIR-V.

use vfmoor::gpu::{shaders, Precision};

fn validate(label: &str, src: &str) {
    let module = naga::front::wgsl::parse_str(src).unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(src)));
    let mut v = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all());
    let info = v
        .validate(&module)
        .unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(src)));
    let spv = naga::back::spv::write_vec(&module, &info, &naga::back::spv::Options::default(), None)
        .unwrap_or_else(|e| panic!("{label}: SPIR-V: {e}"));
    assert!(spv.len() > 100);
}

#[test]
fn step_module_compiles_in_both_precisions() {
    for p in [Precision::F32, Precision::F64] {
        validate(&format!("step {p}"), &shaders::step_module(p));
    }
}

#[test]
fn terms_module_compiles_in_both_precisions() {
    for p in [Precision::F32, Precision::F64] {
        validate(&format!("terms {p}"), &shaders::terms_module(p));
    }
}

#[test]
fn header_carries_the_shared_constants() {
    let h = shaders::header(Precision::F64);
    assert!(h.contains("alias real = f64;"));
    assert!(h.contains(&format!("const WG_SIZE: u32 = {}u;", shaders::WG_SIZE)));
    assert!(h.contains(&format!(
        "const MAX_WG_NODES: u32 = {}u;",
        shaders::max_wg_nodes(Precision::F64)
    )));
}

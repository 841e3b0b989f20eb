//! Every shader module compiles and validates, in both precisions, without a device (naga, the
//! same front end wgpu uses), and lowers to SPIR-V.

use vfmoor::gpu::{shaders, Precision};

fn validate(label: &str, src: &str) {
    let module = naga::front::wgsl::parse_str(src).unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(src)));
    let mut v = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all());
    let info = v
        .validate(&module)
        .unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(src)));
    // The stepping module's pipelines are made with its SURFACE override both ways.
    let values = if module.overrides.is_empty() {
        vec![None]
    } else {
        vec![Some(0.0), Some(1.0)]
    };
    for v in values {
        let constants = naga::back::PipelineConstants::from_iter(v.map(|v| ("SURFACE".to_string(), v)));
        let (module, info) = naga::back::pipeline_constants::process_overrides(&module, &info, None, &constants)
            .unwrap_or_else(|e| panic!("{label}: overrides: {e}"));
        let spv = naga::back::spv::write_vec(&module, &info, &naga::back::spv::Options::default(), None)
            .unwrap_or_else(|e| panic!("{label}: SPIR-V: {e}"));
        assert!(spv.len() > 100);
    }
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
    let h = shaders::header(Precision::F64, &shaders::STEP_BINDINGS);
    assert!(h.contains("alias real = f64;"));
    assert!(h.contains(&format!("const WG_SIZE: u32 = {}u;", shaders::WG_SIZE)));
    assert!(h.contains(&format!(
        "const MAX_WG_NODES: u32 = {}u;",
        shaders::max_wg_nodes(Precision::F64)
    )));
}

/// Every resource variable of `src` is in `table`, at its index, bound as the table says (the
/// bind group layouts and the bind groups are made from the same table), and every table entry
/// is declared.
fn bindings_match(label: &str, src: &str, table: &[shaders::Binding]) {
    use naga::{AddressSpace, StorageAccess};
    use shaders::BindingKind::*;
    let module = naga::front::wgsl::parse_str(src).unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(src)));
    let mut seen = 0;
    for (_, var) in module.global_variables.iter() {
        let Some(rb) = &var.binding else { continue };
        let name = var.name.as_deref().unwrap_or("?");
        let b = table
            .iter()
            .find(|b| b.var == name)
            .unwrap_or_else(|| panic!("{label}: `{name}` is not in the binding table"));
        assert_eq!((rb.group, rb.binding), (0, b.index), "{label}: `{name}`");
        let ok = match (var.space, b.kind) {
            (AddressSpace::Uniform, Uniform | UniformDynamic) => true,
            (AddressSpace::Storage { access }, StorageRead) => !access.contains(StorageAccess::STORE),
            (AddressSpace::Storage { access }, StorageReadWrite) => access.contains(StorageAccess::STORE),
            _ => false,
        };
        assert!(
            ok,
            "{label}: `{name}` is {:?} but the table says {:?}",
            var.space, b.kind
        );
        seen += 1;
    }
    assert_eq!(
        seen,
        table.len(),
        "{label}: the table lists buffers the module does not declare"
    );
}

#[test]
fn binding_tables_match_the_modules() {
    for p in [Precision::F32, Precision::F64] {
        bindings_match(&format!("step {p}"), &shaders::step_module(p), &shaders::STEP_BINDINGS);
        bindings_match(
            &format!("terms {p}"),
            &shaders::terms_module(p),
            &shaders::TERM_BINDINGS,
        );
    }
}

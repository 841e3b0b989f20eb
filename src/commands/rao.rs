//! `vfmoor rao`: the displacement RAOs of a platform case in the frequency domain, as the CSV
//! that `[motion] kind = "rao"` reads.

use super::Input;
use anyhow::{Context, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct RaoArgs {
    #[command(flatten)]
    input: Input,
    /// Where to write the RAO table (CSV).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
}

/// `vfmoor rao`: the RAOs at every WAMIT frequency and heading, the mooring linearised at the
/// case's initial pose; prints the natural periods.
pub fn rao(a: RaoArgs) -> Result<()> {
    let c = a.input.load(false)?;
    let r = vfmoor::case::rao::compute(&c)?;
    let text = vfmoor::case::rao_csv::write(&r.table, &r.comments);
    vfmoor::output::write_atomic(&a.out, text.as_bytes()).with_context(|| format!("writing {}", a.out.display()))?;
    let periods: Vec<String> = r.natural_periods.iter().map(|t| format!("{t:.2}")).collect();
    println!(
        "{}: RAOs at {} frequencies x {} headings ({:.3} to {:.3} rad/s), mooring linearised at the initial pose",
        c.path.display(),
        r.table.omega.len(),
        r.table.headings.len(),
        r.table.omega.first().copied().unwrap_or(0.0),
        r.table.omega.last().copied().unwrap_or(0.0),
    );
    println!(
        "  undamped natural periods, coupled modes with A(w_n), longest first [s]: {}",
        periods.join(", ")
    );
    println!("  left out: quadratic damping, Morison drag, rotor thrust (not linear)");
    println!("results: {}", a.out.display());
    Ok(())
}

//! The `vfmoor` command line: the commands, each run by its function in [`commands`].

mod commands;

use anyhow::Result;
use clap::{Parser, Subcommand};
use commands::*;

#[derive(Parser)]
#[command(name = "vfmoor", version, about = "VFIFE mooring-line dynamics for floating offshore wind turbines", long_about = None)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Validate a case and print what it resolves to: nodes, masses, wet weight, the stable mooring
    /// step with the term that limits it, and the step that will be used.
    Check(CheckArgs),
    /// Solve the static equilibrium with the platform at an offset and print per line the fairlead
    /// force, tension, H, V, anchor tension and laid length, and the total 6-DOF load on the
    /// platform reference point.
    Statics(StaticsArgs),
    /// The mooring's 6x6 stiffness at a pose, by central differences of static equilibria.
    Stiffness(StiffnessArgs),
    /// The offset curve: fairlead tensions and the restoring force against a horizontal offset.
    Offsets(OffsetsArgs),
    /// List the channels `run` writes for a case (timeseries.csv's columns), with units.
    Channels(ChannelsArgs),
    /// Run the case in time and write DIR/timeseries.csv (streamed) and DIR/summary.json.
    Run(RunArgs),
    /// Run N realizations of the case's random sea together (one GPU batch, or spread over the CPU
    /// cores) and write DIR/realizations.csv (statistics and fatigue damage per realization),
    /// DIR/ensemble.json (statistics across them: maxima, Gumbel fits, damage per hour) and
    /// DIR/plots/*.png. Each finished realization is kept in DIR/realizations/, so a killed run
    /// continues with --resume.
    Ensemble(EnsembleArgs),
    /// Write the TOML case equivalent to a MoorDyn input deck (v1 or v2) or an OpenFAST model (.fst
    /// with ElastoDyn, HydroDyn, SeaState and MoorDyn files): each value commented with the file,
    /// line and entry it came from, and a header listing what the input asks for that vfmoor reads
    /// differently or does not carry over. The case written loads to the input's run.
    Convert(ConvertArgs),
    /// Compute a platform case's displacement RAOs in the frequency domain (its mooring
    /// linearised at the initial pose, without drag) and write them as the CSV that
    /// `[motion] kind = "rao"` reads; print the natural periods.
    Rao(RaoArgs),
    /// Merge ensemble shards (folders of `vfmoor ensemble` runs of the same case with disjoint
    /// --first/--realizations ranges) into the outputs one run would give.
    Merge(MergeArgs),
    /// Plot channels of one or more runs' timeseries.csv into a PNG or SVG (one panel per channel, one
    /// line per run).
    Plot(PlotArgs),
    /// Measure throughput: node-steps per second, real-time factor and realization-seconds per
    /// wall second for each backend, precision, batch size and thread count, side by side, with
    /// the GPU/CPU ratio and the GPU's time split into upload, stepping, readback and host work.
    Bench(BenchArgs),
}

fn main() {
    if let Err(e) = real_main() {
        eprintln!("error: {e:#}");
        // 130, as a shell reports a process stopped by Ctrl-C.
        let interrupted = matches!(e.downcast_ref(), Some(vfmoor::Error::Interrupted { .. }));
        std::process::exit(if interrupted { 130 } else { 1 });
    }
}

fn real_main() -> Result<()> {
    match Cli::parse().cmd {
        Cmd::Check(a) => check(a),
        Cmd::Statics(a) => statics(a),
        Cmd::Stiffness(a) => stiffness(a),
        Cmd::Offsets(a) => offsets(a),
        Cmd::Channels(a) => channels(a),
        Cmd::Run(a) => run_case(a),
        Cmd::Ensemble(a) => ensemble(a),
        Cmd::Convert(a) => convert(a),
        Cmd::Rao(a) => rao(a),
        Cmd::Merge(a) => merge(a),
        Cmd::Plot(a) => plot(a),
        Cmd::Bench(a) => bench(a),
    }
}

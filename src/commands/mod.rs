//! What each command of `vfmoor` does with its arguments: each command's arguments and the
//! function that runs it, `src/main.rs` choosing between them.

use anyhow::{bail, Context, Result};
use std::path::PathBuf;
use vfmoor::backend::BackendChoice;
use vfmoor::bench::{BenchLength, BenchPlan};
use vfmoor::case::Case;
use vfmoor::drive::{run, RunOptions};
use vfmoor::gpu::backend::Kernel;
use vfmoor::gpu::Precision;
use vfmoor::motion::Pose;
use vfmoor::statics::Statics;

mod rao;
pub use rao::{rao, RaoArgs};

/// The case a command reads, and its overrides.
#[derive(clap::Args)]
pub struct Input {
    /// Case file: TOML, or a MoorDyn input deck (v1 or v2, told by its content).
    case: PathBuf,
    /// Override a case key by its dotted path, e.g. `--set simulation.duration=60` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
}

impl Input {
    /// The case, its notes said on stderr unless `quiet`.
    fn load(&self, quiet: bool) -> Result<Case> {
        Ok(if quiet {
            Case::load(&self.case, &self.sets)?
        } else {
            Case::load_noted(&self.case, &self.sets)?
        })
    }
}

/// Says the warnings on the case's static equilibrium `st` on stderr.
fn warn(c: &Case, st: &Statics) {
    vfmoor::drive::warn_statics(c, st);
}

/// The pose of `--offset`, else the motion's at t = 0 [m, deg].
fn pose_dofs(c: &Case, offset: Option<String>) -> Result<[f64; 6]> {
    match offset {
        Some(s) => vfmoor::statics::parse_dofs(&s).map_err(|e| anyhow::anyhow!("--offset `{s}`: {e}")),
        None => Ok(c.motion.dofs_at(0.0)),
    }
}

/// `value` as pretty JSON with `--json`, else the table `text` gives.
fn print_json_or<T: serde::Serialize>(json: bool, value: &T, text: impl FnOnce() -> String) -> Result<()> {
    if json {
        println!("{}", serde_json::to_string_pretty(value)?);
    } else {
        print!("{}", text());
    }
    Ok(())
}

#[derive(clap::Args)]
pub struct CheckArgs {
    #[command(flatten)]
    input: Input,
    /// Print nothing but warnings and errors.
    #[arg(long)]
    quiet: bool,
}

/// `vfmoor check`: what the case resolves to, then the warnings on its static equilibrium at the
/// initial pose.
pub fn check(a: CheckArgs) -> Result<()> {
    let c = a.input.load(a.quiet)?;
    if !a.quiet {
        print!("{}", vfmoor::case::describe(&c));
    }
    let st = vfmoor::drive::initial_statics(&c).context("the static equilibrium at the initial pose")?;
    warn(&c, &st);
    if !a.quiet {
        print!("{}", vfmoor::case::describe::linearised(&c)?);
    }
    Ok(())
}

#[derive(clap::Args)]
pub struct StaticsArgs {
    #[command(flatten)]
    input: Input,
    /// Platform offset surge,sway,heave [m],roll,pitch,yaw [deg], e.g. `--offset -10,0,0,0,0,0`.
    #[arg(long, value_name = "S,S,H,R,P,Y", allow_hyphen_values = true)]
    offset: Option<String>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Print nothing but warnings and errors.
    #[arg(long, conflicts_with = "json")]
    quiet: bool,
}

/// `vfmoor statics`: the static equilibrium at `--offset`, its warnings on stderr.
pub fn statics(a: StaticsArgs) -> Result<()> {
    let c = a.input.load(a.quiet)?;
    let dofs = pose_dofs(&c, a.offset)?;
    let st = vfmoor::statics::solve(&c.system, &Pose::from_dofs_deg(dofs), &c.water, &c.statics)?;
    warn(&c, &st);
    if a.quiet {
        return Ok(());
    }
    let json = vfmoor::statics::StaticsJson::new(&st, &c.system);
    print_json_or(a.json, &json, || vfmoor::statics::describe(&st, &c.system))
}

#[derive(clap::Args)]
pub struct StiffnessArgs {
    #[command(flatten)]
    input: Input,
    /// Platform pose surge,sway,heave [m],roll,pitch,yaw [deg] (default: the motion at t = 0).
    #[arg(long, value_name = "S,S,H,R,P,Y", allow_hyphen_values = true)]
    offset: Option<String>,
    /// Step of the differences in translation [m].
    #[arg(long, default_value_t = 2.0)]
    step_m: f64,
    /// Step of the differences in rotation [deg].
    #[arg(long, default_value_t = 2.0)]
    step_deg: f64,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// `vfmoor stiffness`.
pub fn stiffness(a: StiffnessArgs) -> Result<()> {
    let c = a.input.load(false)?;
    let dofs = pose_dofs(&c, a.offset)?;
    let k = vfmoor::statics::stiffness(&c.system, dofs, &c.water, &c.statics, a.step_m, a.step_deg)?;
    print_json_or(a.json, &k, || vfmoor::statics::describe_stiffness(&k))
}

#[derive(clap::Args)]
pub struct OffsetsArgs {
    #[command(flatten)]
    input: Input,
    /// Offsets [m]: FROM:TO:STEP or a comma-separated list.
    #[arg(long, default_value = "-20:20:2", allow_hyphen_values = true)]
    surge: String,
    /// Direction of the offsets from +x toward +y [deg].
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    direction: f64,
    /// Also draw the curve into this PNG.
    #[arg(long)]
    png: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// `vfmoor offsets`.
pub fn offsets(a: OffsetsArgs) -> Result<()> {
    let c = a.input.load(false)?;
    let text = vfmoor::drive::offsets::offsets(&c, &a.surge, a.direction, a.png.as_deref(), a.json);
    print!("{}", text.map_err(anyhow::Error::msg)?);
    Ok(())
}

#[derive(clap::Args)]
pub struct ChannelsArgs {
    #[command(flatten)]
    input: Input,
}

/// `vfmoor channels`.
pub fn channels(a: ChannelsArgs) -> Result<()> {
    print!("{}", vfmoor::drive::outputs::channel_table(&a.input.load(false)?));
    Ok(())
}

#[derive(clap::Args)]
pub struct RunArgs {
    #[command(flatten)]
    input: Input,
    /// Output folder (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Start of the `steady` statistics window [s].
    #[arg(long, default_value_t = 0.0)]
    stats_from: f64,
    /// Line backend: auto (a real GPU if present, else cpu), cpu, or gpu (any adapter,
    /// software Vulkan included). Default: the case's `simulation.backend`.
    #[arg(long)]
    backend: Option<BackendChoice>,
    /// GPU precision, f32 or f64. Default: the case's `simulation.precision`.
    #[arg(long)]
    precision: Option<Precision>,
    /// No progress, notes or summary (warnings and errors still show).
    #[arg(long)]
    quiet: bool,
    /// Replace the outputs of an earlier run in DIR (without it, a folder with files is refused).
    #[arg(long)]
    force: bool,
    /// Also write DIR/<case>.out, MoorDyn's whitespace table of the deck's OUTPUTS (or of
    /// `output.channels`; default every channel).
    #[arg(long)]
    moordyn_out: bool,
}

/// `vfmoor run`.
pub fn run_case(a: RunArgs) -> Result<()> {
    let c = a.input.load(a.quiet)?;
    vfmoor::drive::interrupt::install();
    let opts = RunOptions {
        out_dir: a.out.clone(),
        stats_from: a.stats_from,
        progress: !a.quiet,
        backend: a.backend,
        precision: a.precision,
        moordyn_out: a.moordyn_out,
        force: a.force,
        quiet: a.quiet,
    };
    let rep = run(&c, &opts)?;
    if !a.quiet {
        print!("{}", rep.console(&a.input.case));
    }
    Ok(())
}

#[derive(clap::Args)]
pub struct EnsembleArgs {
    #[command(flatten)]
    input: Input,
    /// Number of realizations.
    #[arg(long)]
    realizations: usize,
    /// First realization index (for shards: --first 100 --realizations 100 runs 100..199).
    #[arg(long, default_value_t = 0)]
    first: usize,
    /// Output folder (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Line backend: auto, cpu or gpu. Default: the case's `simulation.backend`.
    #[arg(long)]
    backend: Option<BackendChoice>,
    /// GPU precision, f32 or f64. Default: the case's `simulation.precision`.
    #[arg(long)]
    precision: Option<Precision>,
    /// Comma-separated realization indexes whose time series are written
    /// (DIR/series/r000017/timeseries.csv).
    #[arg(long, value_delimiter = ',')]
    keep_series: Vec<usize>,
    /// Continue the ensemble already in DIR, skipping the realizations it holds.
    #[arg(long)]
    resume: bool,
    /// Realizations per GPU batch (default: the case's `ensemble.batch`, else up to 4096).
    #[arg(long)]
    batch: Option<usize>,
    /// Groups per GPU batch: the host steps one group's platforms while the GPU steps
    /// another's lines (default 2).
    #[arg(long)]
    groups: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// `vfmoor ensemble`.
pub fn ensemble(a: EnsembleArgs) -> Result<()> {
    let opts = vfmoor::ensemble::EnsembleOptions {
        backend: a.backend,
        precision: a.precision,
        keep_series: a.keep_series,
        resume: a.resume,
        progress: !a.quiet,
        batch: a.batch,
        groups: a.groups,
        ..vfmoor::ensemble::EnsembleOptions::new(a.out.clone(), a.first, a.realizations)
    };
    let doc = vfmoor::ensemble::run(&a.input.case, &a.input.sets, &opts)?;
    print!("{}", doc.console_summary(&a.out));
    Ok(())
}

#[derive(clap::Args)]
pub struct ConvertArgs {
    /// MoorDyn input deck, or OpenFAST driver file (`.fst`).
    deck: PathBuf,
    /// TOML case to write.
    #[arg(long)]
    out: PathBuf,
}

/// `vfmoor convert`: the TOML case of a deck or an OpenFAST model, loaded back to check it.
pub fn convert(a: ConvertArgs) -> Result<()> {
    let (deck, out) = (&a.deck, &a.out);
    let text = std::fs::read_to_string(deck).with_context(|| format!("{}: cannot read", deck.display()))?;
    let toml = vfmoor::case::convert_to(&text, deck, out)?;
    std::fs::write(out, toml).with_context(|| format!("{}: cannot write", out.display()))?;
    // The case written must load as the input does.
    let c = Case::load(out, &[])?;
    let fst = vfmoor::case::openfast::is_fst(&text);
    let (what, platform) = if fst {
        ("OpenFAST model", ", a coupled platform")
    } else {
        ("MoorDyn deck", "")
    };
    println!(
        "wrote {} from the {what} {}: {} line(s), {} nodes{platform}; what was not carried over is listed in its header",
        out.display(),
        deck.display(),
        c.system.lines.len(),
        c.system.nodes_per_realization()
    );
    Ok(())
}

#[derive(clap::Args)]
pub struct MergeArgs {
    /// Shard folders.
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// Output folder (new, or without an ensemble's outputs).
    #[arg(long)]
    out: PathBuf,
}

/// `vfmoor merge`.
pub fn merge(a: MergeArgs) -> Result<()> {
    let doc = vfmoor::ensemble::merge(&a.dirs, &a.out)?;
    print!("{}", doc.console_summary(&a.out));
    Ok(())
}

#[derive(clap::Args)]
pub struct PlotArgs {
    /// Runs, each a run folder or a CSV file (`DIR/timeseries.csv`), optionally `=label`.
    #[arg(required = true)]
    runs: Vec<String>,
    /// Comma-separated channels, e.g. PtfmSurge,PtfmPitch,FairTen1.
    #[arg(long, value_delimiter = ',', required = true)]
    channels: Vec<String>,
    /// Plot from this time on [s].
    #[arg(long, default_value_t = 0.0)]
    from: f64,
    /// Title [default: the runs' labels].
    #[arg(long)]
    title: Option<String>,
    /// Output file: SVG for a .svg name, else PNG (its folder is made).
    #[arg(long)]
    out: PathBuf,
}

/// `vfmoor plot`.
pub fn plot(a: PlotArgs) -> Result<()> {
    let runs = vfmoor::plot::run_args(&a.runs)
        .into_iter()
        .map(|(d, l)| vfmoor::plot::read_run(&d, &l))
        .collect::<Result<Vec<_>, _>>()?;
    let title = a.title.unwrap_or_else(|| {
        let labels: Vec<&str> = runs.iter().map(|r| r.label.as_str()).collect();
        labels.join(", ")
    });
    vfmoor::plot::plot(&runs, &a.channels, a.from, &title, &a.out)?;
    println!("wrote {}", a.out.display());
    Ok(())
}

#[derive(clap::Args)]
pub struct BenchArgs {
    /// Case file (default cases/oc3_mooring.toml: OC3 case (b)).
    #[arg(default_value = "cases/oc3_mooring.toml")]
    case: PathBuf,
    /// Comma-separated backends: cpu, gpu.
    #[arg(long, default_value = "cpu", value_delimiter = ',')]
    backend: Vec<BackendChoice>,
    /// Comma-separated GPU precisions.
    #[arg(long, default_value = "f64", value_delimiter = ',')]
    precision: Vec<Precision>,
    /// Comma-separated batch sizes.
    #[arg(long, default_value = "1", value_delimiter = ',')]
    realizations: Vec<usize>,
    /// Comma-separated CPU thread counts (default: 1 and all cores).
    #[arg(long, value_delimiter = ',')]
    threads: Vec<usize>,
    /// Each measurement runs at least this wall time [s] (and 20 coupling steps)...
    #[arg(long, default_value_t = 1.0)]
    min_wall: f64,
    /// ...unless it reaches this many simulated seconds first.
    #[arg(long, default_value_t = 60.0)]
    duration: f64,
    /// Repeats per configuration; the fastest is reported.
    #[arg(long, default_value_t = 3)]
    repeat: usize,
    /// GPU kernel: workgroup or two-pass (default: workgroup where the lines fit).
    #[arg(long)]
    kernel: Option<String>,
    /// Print JSON rows instead of a table.
    #[arg(long)]
    json: bool,
    /// Measure ensembles instead, coupled or with a prescribed (RAO-driven) motion (default case
    /// cases/oc3_lc3.toml): realization-seconds per wall second for each --realizations size on
    /// each --backend, `--duration` simulated seconds per realization.
    #[arg(long)]
    ensemble: bool,
    /// With --ensemble: comma-separated realization groups per GPU batch to compare (the
    /// host and the GPU overlap between groups).
    #[arg(long, default_value = "2", value_delimiter = ',')]
    groups: Vec<usize>,
    /// Override a case key by its dotted path, e.g. `--set simulation.duration=60` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
}

/// `vfmoor bench`: ensembles (coupled or prescribed) with `--ensemble`, else the stepping loop.
pub fn bench(a: BenchArgs) -> Result<()> {
    if a.ensemble {
        bench_ensembles(a)
    } else {
        bench_stepping(a)
    }
}

/// `vfmoor bench --ensemble` (default case cases/oc3_lc3.toml).
fn bench_ensembles(a: BenchArgs) -> Result<()> {
    let case = if a.case == std::path::Path::new("cases/oc3_mooring.toml") {
        PathBuf::from("cases/oc3_lc3.toml")
    } else {
        a.case
    };
    let rows = vfmoor::bench::ensemble_sweep(
        &case,
        &a.sets,
        &a.backend,
        &a.precision,
        &a.realizations,
        &a.groups,
        a.duration,
    )?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        println!(
            "{}: ensembles, {} s simulated per realization",
            case.display(),
            a.duration
        );
        print!("{}", vfmoor::bench::ensemble_table(&rows));
    }
    Ok(())
}

/// `vfmoor bench`: the stepping loop for every backend, precision, batch and thread count.
fn bench_stepping(a: BenchArgs) -> Result<()> {
    let c = Case::load_noted(&a.case, &a.sets)?;
    let threads = if a.threads.is_empty() {
        let all = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
        if all > 1 {
            vec![1, all]
        } else {
            vec![1]
        }
    } else {
        a.threads
    };
    let kernel = match a.kernel.as_deref() {
        None => None,
        Some("workgroup") => Some(Kernel::Workgroup),
        Some("two-pass") => Some(Kernel::TwoPass),
        Some(k) => bail!("--kernel `{k}`: use workgroup or two-pass"),
    };
    let plan = BenchPlan {
        backends: a.backend,
        precisions: a.precision,
        realizations: a.realizations,
        threads,
        repeat: a.repeat,
        length: BenchLength {
            min_steps: 20,
            min_wall: a.min_wall,
            max_simulated: a.duration,
        },
        kernel,
    };
    let rows = vfmoor::bench::sweep(&c, &plan)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        println!(
            "{}: {} nodes per realization, mooring step {:.4} ms ({} per coupling step of {} s)",
            a.case.display(),
            c.system.nodes_per_realization(),
            1e3 * c.mooring.h,
            c.mooring.substeps,
            c.dt
        );
        print!("{}", vfmoor::bench::table(&rows));
    }
    Ok(())
}

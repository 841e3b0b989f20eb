//! The `vfmoor` command line.

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};
use std::path::PathBuf;
use vfmoor::case::Case;
use vfmoor::motion::Pose;
use vfmoor::run::{run, RunOptions};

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
    Check {
        /// Case file (TOML).
        case: PathBuf,
        /// Override a case key: `--set simulation.duration=60` (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
    },
    /// Solve the static equilibrium with the platform at an offset and print per line the fairlead
    /// force, tension, H, V, anchor tension and laid length, and the total 6-DOF load on the
    /// platform reference point.
    Statics {
        case: PathBuf,
        /// Platform offset surge,sway,heave [m],roll,pitch,yaw [deg]; negative values as `--offset=-1,0,0,0,0,0`.
        #[arg(long, value_name = "S,S,H,R,P,Y", allow_hyphen_values = true)]
        offset: Option<String>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
    },
    /// Run the case in time and write DIR/timeseries.csv (streamed) and DIR/summary.json.
    Run {
        case: PathBuf,
        /// Output folder (created if missing).
        #[arg(long)]
        out: PathBuf,
        /// Start of the `steady` statistics window [s].
        #[arg(long, default_value_t = 0.0)]
        stats_from: f64,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
        /// No progress output.
        #[arg(long)]
        quiet: bool,
    },
    /// Measure throughput: node-steps per second and real-time factor of the case's time loop for
    /// each number of realizations and threads.
    Bench {
        /// Case file (default cases/oc3_mooring.toml: OC3 case (b)).
        #[arg(default_value = "cases/oc3_mooring.toml")]
        case: PathBuf,
        /// Simulated seconds per measurement.
        #[arg(long, default_value_t = 60.0)]
        duration: f64,
        /// Comma-separated batch sizes.
        #[arg(long, default_value = "1", value_delimiter = ',')]
        realizations: Vec<usize>,
        /// Comma-separated thread counts (default: 1 and all cores).
        #[arg(long, value_delimiter = ',')]
        threads: Vec<usize>,
        /// Repeats per configuration; the fastest is reported.
        #[arg(long, default_value_t = 3)]
        repeat: usize,
        /// Print JSON rows instead of a table.
        #[arg(long)]
        json: bool,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
    },
}

fn main() {
    if let Err(e) = real_main() {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}

fn parse_offset(s: &str) -> Result<[f64; 6]> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("--offset `{s}`: not six comma-separated numbers"))?;
    if v.len() != 6 {
        bail!(
            "--offset `{s}`: give six values surge,sway,heave,roll,pitch,yaw (m and deg), e.g. --offset=-1,0,0,0,0,0"
        );
    }
    Ok([v[0], v[1], v[2], v[3], v[4], v[5]])
}

fn real_main() -> Result<()> {
    let cli = Cli::parse();
    match cli.cmd {
        Cmd::Check { case, sets } => {
            let c = Case::load(&case, &sets)?;
            print!("{}", vfmoor::case::describe(&c));
        }
        Cmd::Statics {
            case,
            offset,
            json,
            sets,
        } => {
            let c = Case::load(&case, &sets)?;
            let dofs = match offset {
                Some(s) => parse_offset(&s)?,
                None => c.motion.dofs_at(0.0),
            };
            let st = vfmoor::statics::solve(&c.system, &Pose::from_dofs_deg(dofs), &c.water, &c.statics)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&st)?);
            } else {
                print!("{}", vfmoor::statics::describe(&st));
            }
        }
        Cmd::Run {
            case,
            out,
            stats_from,
            sets,
            quiet,
        } => {
            let c = Case::load(&case, &sets)?;
            let rep = run(
                &c,
                &RunOptions {
                    out_dir: out.clone(),
                    stats_from,
                    progress: !quiet,
                },
            )?;
            let r = &rep.summary["run"];
            println!(
                "{}: {} s simulated in {:.2} s ({:.0}x real time, {:.3e} node-steps/s, mooring step {:.4} ms x {} per coupling step)",
                case.display(),
                r["simulated_seconds"],
                r["wall_seconds"].as_f64().unwrap_or(0.0),
                r["real_time_factor"].as_f64().unwrap_or(0.0),
                r["node_steps_per_second"].as_f64().unwrap_or(0.0),
                1e3 * r["mooring_dt"].as_f64().unwrap_or(0.0),
                r["substeps"]
            );
            for (name, s) in rep.summary["channels"]
                .as_object()
                .into_iter()
                .flatten()
                .filter(|(n, _)| n.starts_with("FairTen"))
            {
                println!(
                    "  {name}: min {:.1} kN, max {:.1} kN, mean {:.1} kN",
                    s["min"].as_f64().unwrap_or(0.0) / 1e3,
                    s["max"].as_f64().unwrap_or(0.0) / 1e3,
                    s["mean"].as_f64().unwrap_or(0.0) / 1e3
                );
            }
            println!(
                "results: {} and {}",
                rep.timeseries.display(),
                rep.summary_path.display()
            );
        }
        Cmd::Bench {
            case,
            duration,
            realizations,
            threads,
            repeat,
            json,
            sets,
        } => {
            let c = Case::load(&case, &sets)?;
            let threads = if threads.is_empty() {
                let all = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
                if all > 1 {
                    vec![1, all]
                } else {
                    vec![1]
                }
            } else {
                threads
            };
            let rows = vfmoor::bench::sweep(&c, &realizations, &threads, duration, repeat)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&rows)?);
            } else {
                println!(
                    "{}: {} nodes per realization, mooring step {:.4} ms ({} per coupling step of {} s)",
                    case.display(),
                    c.system.nodes_per_realization(),
                    1e3 * c.mooring.h,
                    c.mooring.substeps,
                    c.dt
                );
                println!(
                    "| backend | realizations | threads | node-steps/s | real-time factor | realization-s per wall s |"
                );
                println!("|---|---:|---:|---:|---:|---:|");
                for r in rows {
                    println!(
                        "| {} | {} | {} | {:.3e} | {:.0} | {:.0} |",
                        r.backend,
                        r.realizations,
                        r.threads,
                        r.node_steps_per_second,
                        r.real_time_factor,
                        r.realization_seconds_per_wall_second
                    );
                }
            }
        }
    }
    Ok(())
}

//! `eigengait`: the command-line tool over `eigengait-core`. One file per command family;
//! this file only parses arguments and reports errors.

mod commands;
mod model_file;
mod output;
mod rule_args;
mod set_file;

use clap::{Parser, Subcommand};
use eigengait_core::export::Keep;
use eigengait_core::fuzzy::{DEFAULT_ALPHA, DEFAULT_DIMS};
use model_file::{model_path, DEFAULT_DATA, DEFAULT_MODEL};
use std::io::IsTerminal;
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "eigengait",
    version,
    about = "Real gait cycles -> PCA model -> fuzzy evaluation -> genetic algorithm -> crowds of distinct gaits"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Build or inspect the PCA gait model.
    Model {
        #[command(subcommand)]
        command: ModelCommand,
    },
    /// Rebuild sample J of the model from its first K components and write it as BVH.
    Reconstruct {
        #[arg(long)]
        model: Option<PathBuf>,
        #[arg(long)]
        sample: usize,
        /// Number of components (default: all).
        #[arg(long)]
        components: Option<usize>,
        #[arg(long)]
        out: PathBuf,
    },
    /// Read score vectors (one JSON array per line) from standard input; print Y and the winning sample.
    Evaluate {
        #[arg(long)]
        model: Option<PathBuf>,
        #[arg(long, default_value_t = DEFAULT_ALPHA)]
        alpha: f64,
        #[arg(long, default_value_t = DEFAULT_DIMS)]
        dims: usize,
    },
    /// Generate a set of distinct natural individuals.
    Generate(commands::generate::GenerateArgs),
    /// Write individuals of a generated set as BVH or GLB, with the export options.
    Export(commands::export::ExportArgs),
    /// Foot-sliding tables: the samples against their raw capture, generated gaits locked vs not.
    Sliding {
        #[command(subcommand)]
        command: SlidingCommand,
    },
    /// Print the naturalness table (foot skating, penetration, joint range, loop jump).
    Metrics(commands::metrics::MetricsArgs),
}

#[derive(Subcommand)]
enum SlidingCommand {
    /// Every sample of the model rebuilt with all its components, against its raw capture.
    Samples {
        #[arg(long)]
        model: Option<PathBuf>,
        #[arg(long, default_value = DEFAULT_DATA)]
        data: PathBuf,
        /// One JSON array instead of the table.
        #[arg(long)]
        json: bool,
        /// Another model file of the same samples (e.g. before a change), shown beside it.
        #[arg(long)]
        baseline: Option<PathBuf>,
    },
    /// What --foot-lock does: every sample and the gaits of a GA run, locked against unlocked
    /// (sliding, joint acceleration, pins, floor, root drop).
    Footlock(GaitRun),
    /// Gaits of a GA run exported with and without --foot-lock.
    Generated(GaitRun),
}

/// The gaits a sliding table measures: a GA run of `count` (default parameters, `seed`), each
/// exported at `fps`.
#[derive(clap::Args)]
struct GaitRun {
    #[arg(long)]
    model: Option<PathBuf>,
    #[arg(long, default_value_t = 200)]
    count: usize,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[arg(long, default_value_t = 30)]
    fps: u32,
    /// What resampling keeps exactly, as `export --keep`: stride or speed.
    #[arg(long, default_value = "stride", value_parser = keep_arg)]
    keep: Keep,
}

/// `--keep`, with the core's message for a bad value.
fn keep_arg(text: &str) -> Result<Keep, String> {
    Keep::parse(text).map_err(|e| e.to_string())
}

#[derive(Subcommand)]
enum ModelCommand {
    /// Build the model from the raw motion files, deterministically.
    Build {
        #[arg(long, default_value = DEFAULT_DATA)]
        data: PathBuf,
        #[arg(long, default_value = DEFAULT_MODEL)]
        out: PathBuf,
        /// Take every complete gait cycle of each trial instead of one.
        #[arg(long)]
        all_cycles: bool,
        #[command(flatten)]
        features: commands::model::FeatureArgs,
    },
    /// Print the model's summary.
    Info {
        #[arg(long)]
        model: Option<PathBuf>,
        /// One JSON object on standard output.
        #[arg(long)]
        json: bool,
    },
}

/// Parses the arguments; help, version and usage errors are written the way every other
/// output is, so that `--help > /dev/full` is an error too (clap alone ignores it).
fn parse() -> Cli {
    let e = match Cli::try_parse() {
        Ok(cli) => return cli,
        Err(e) => e,
    };
    if e.use_stderr() || std::io::stdout().is_terminal() {
        e.exit();
    }
    match output::print(&e.render().to_string()) {
        Ok(()) => std::process::exit(e.exit_code()),
        Err(err) if err.is::<output::ClosedPipe>() => std::process::exit(e.exit_code()),
        Err(err) => {
            output::warn(&format!("eigengait: {err}"));
            std::process::exit(1);
        }
    }
}

fn main() {
    let cli = parse();
    let result = match cli.command {
        Command::Model { command: ModelCommand::Build { data, out, all_cycles, features } } => {
            commands::model::build(&data, &out, all_cycles, &features)
        }
        Command::Model { command: ModelCommand::Info { model, json } } => {
            commands::model::info(&model_path(model), json)
        }
        Command::Reconstruct { model, sample, components, out } => {
            commands::model::reconstruct(&model_path(model), sample, components, &out)
        }
        Command::Evaluate { model, alpha, dims } => {
            commands::evaluate::run(&model_path(model), alpha, dims)
        }
        Command::Generate(args) => commands::generate::run(args),
        Command::Export(args) => {
            let model = model_path(args.model.clone());
            commands::export::run(args, &model)
        }
        Command::Sliding { command: SlidingCommand::Samples { model, data, json, baseline } } => {
            commands::sliding::samples(&model_path(model), &data, json, baseline.as_deref())
        }
        Command::Sliding {
            command: SlidingCommand::Footlock(GaitRun { model, count, seed, fps, keep }),
        } => commands::footlock::run(&model_path(model), count, seed, fps, keep),
        Command::Sliding {
            command: SlidingCommand::Generated(GaitRun { model, count, seed, fps, keep }),
        } => commands::sliding::generated(&model_path(model), count, seed, fps, keep),
        Command::Metrics(args) => commands::metrics::run(args),
    };
    if let Err(e) = result {
        if e.is::<output::ClosedPipe>() {
            return;
        }
        output::warn(&format!("eigengait: {e}"));
        std::process::exit(1);
    }
}

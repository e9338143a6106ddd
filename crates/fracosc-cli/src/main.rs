//! The `fracosc` command line: Mittag-Leffler values, Green's functions, responses, Coiflet
//! filters and tables, and the paper's figures. The contract for commands, flags and JSON
//! keys is in `docs/cli.md`.
//!
//! Exit codes: 0 success; 2 bad input; 1 a computation that could not meet its target.
//! Nothing is printed on stdout on failure.

mod cmd;
mod common;
mod error;
mod input;
mod plot;
mod stream;

use clap::{Parser, Subcommand};
use common::Format;
use error::CliError;
use std::io::Write;
use std::process::ExitCode;

/// Motion of the fractional oscillator m y'' + c D^α y + k y = f(t).
#[derive(Debug, Parser)]
#[command(name = "fracosc", version, about, long_about = None)]
struct Cli {
    /// Output format.
    #[arg(long, global = true, value_enum, default_value = "csv")]
    format: Format,
    /// Worker threads for the computation (default: all cores); the output is the same for
    /// every N.
    #[arg(long, global = true, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=1024))]
    threads: Option<u16>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Mittag-Leffler function E_{α,β}(z), its derivatives and the Prabhakar function.
    Ml(cmd::ml::MlArgs),
    /// Green's function G, G' or G'' of 1/(m s² + c s^α + k).
    Green(cmd::green::GreenArgs),
    /// Coiflet filters and tables of the scaling function and its integral.
    Coiflet(cmd::coiflet::CoifletArgs),
    /// Response y(t), y'(t) to initial conditions and a force.
    Response(Box<cmd::response::ResponseArgs>),
    /// Recompute the paper's Figures 1–4 (SVG, PNG, PDF and CSV).
    Figure(cmd::figure::FigureArgs),
    /// Several degrees of freedom M y'' + C D^α y + K y = F(t) from a JSON model file.
    Mdof(Box<cmd::mdof::MdofArgs>),
    /// Frequency response H(iω) = 1/(k − mω² + c(iω)^α), damper element, resonance.
    Frf(Box<cmd::frf::FrfArgs>),
    /// Random vibration: stationary variances, or variances from rest under white noise.
    Random(Box<cmd::random::RandomArgs>),
    /// Plot columns of a CSV file (SVG, PNG or PDF).
    Plot(cmd::plot::PlotArgs),
}

fn run(cli: Cli) -> Result<String, CliError> {
    match cli.command {
        Command::Ml(a) => cmd::ml::run(&a, cli.format),
        Command::Green(a) => cmd::green::run(&a, cli.format),
        Command::Coiflet(a) => cmd::coiflet::run(&a, cli.format),
        Command::Response(a) => cmd::response::run(&a, cli.format),
        Command::Figure(a) => cmd::figure::run(&a, cli.format),
        Command::Mdof(a) => cmd::mdof::run(&a, cli.format),
        Command::Frf(a) => cmd::frf::run(&a, cli.format),
        Command::Random(a) => cmd::random::run(&a, cli.format),
        Command::Plot(a) => cmd::plot::run(&a, cli.format),
    }
}

/// Condenses clap's multi-line error into one line without the usage block; a "did you
/// mean" tip stays, after a semicolon.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let mut parts = Vec::new();
    for line in text.lines() {
        let l = line.trim();
        if l.is_empty() || l.starts_with("Usage:") || l.starts_with("For more information") {
            continue;
        }
        if let Some(tip) = l.strip_prefix("tip:") {
            parts.push(format!("(tip:{tip})"));
            continue;
        }
        parts.push(l.trim_start_matches("error: ").to_string());
    }
    parts.join(" ")
}

/// Writes to stdout; a closed pipe (`| head`) ends the output quietly.
fn print_out(text: &str) {
    let mut stdout = std::io::stdout().lock();
    let _ = stdout.write_all(text.as_bytes());
    let _ = stdout.flush();
}

/// Writes one error line to stderr (ignoring a closed stderr).
fn print_err(message: &str) {
    let mut stderr = std::io::stderr().lock();
    let _ = writeln!(stderr, "fracosc: error: {message}");
}

fn main() -> ExitCode {
    // Panics are bugs; if one happens, report it in one line instead of a backtrace.
    std::panic::set_hook(Box::new(|_| {}));
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    print_out(&e.render().to_string());
                    ExitCode::SUCCESS
                }
                // `fracosc` alone (or a command without its subcommand): the normal help,
                // on stderr since nothing was computed, and exit 2
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    let mut stderr = std::io::stderr().lock();
                    let _ = write!(stderr, "{}", e.render());
                    ExitCode::from(2)
                }
                _ => {
                    print_err(&one_line(&e));
                    ExitCode::from(2)
                }
            };
        }
    };
    let threads = match cli.threads {
        Some(n) => usize::from(n),
        None => std::thread::available_parallelism().map_or(1, std::num::NonZero::get),
    };
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(p) => p,
        Err(e) => {
            print_err(&format!("cannot start {threads} threads (--threads): {e}"));
            return ExitCode::from(1);
        }
    };
    // A command that streams its output writes it itself and returns an empty text.
    let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| pool.install(|| run(cli))));
    match out {
        Ok(Ok(text)) => {
            print_out(&text);
            ExitCode::SUCCESS
        }
        Ok(Err(CliError::Closed)) => ExitCode::SUCCESS,
        Ok(Err(e)) => {
            print_err(&e.to_string());
            ExitCode::from(e.exit_code())
        }
        Err(_) => {
            print_err("internal failure (please report with the command line)");
            ExitCode::from(1)
        }
    }
}

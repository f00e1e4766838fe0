//! `raceway report DIR`: an HTML page with the plots of a run directory (see [`crate::report`]).

use crate::report::{ReportOptions, write_report_with};
use anyhow::Result;
use std::path::PathBuf;

/// Write DIR/report.html with PNG plots in DIR/report/: run facts, rotor orbit and time traces,
/// spectra of the lateral and axial displacement and of the bearing force with the expected
/// lines marked (1×, 2×, each bearing's f_VC = Z f_c at its operating contact angles, the
/// first lateral pair and bending frequency), ball contact angles and slip speeds, cage orbit
/// and speed. Sections whose channels the run did not record
/// are listed as absent.
#[derive(clap::Args, Debug, Clone)]
pub struct ReportArgs {
    /// Run directory (written by `raceway run SCENE --out DIR`), or a sweep directory (`raceway
    /// sweep`, `raceway merge`: amplitude against speed, its peaks and the waterfall).
    pub dir: PathBuf,
    /// Write report.html and its report/ images here instead of DIR (created if missing).
    #[arg(long, short)]
    pub out: Option<PathBuf>,
    /// Also write every plot panel as SVG (text in the viewer's sans-serif font).
    #[arg(long)]
    pub svg: bool,
}

/// Runs `raceway report`.
pub fn run(args: ReportArgs) -> Result<()> {
    if crate::report::sweep::is_sweep(&args.dir) {
        let r = crate::report::sweep::write_sweep_report(&args.dir, args.out.as_deref())?;
        eprintln!("wrote {} (sweep: amplitude against speed, peaks, waterfall)", r.html.display());
        return Ok(());
    }
    let summary = write_report_with(&args.dir, &ReportOptions { out_dir: args.out, svg: args.svg })?;
    let drawn: Vec<&str> = summary.sections.iter().filter(|s| s.drawn).map(|s| s.id.as_str()).collect();
    let absent: Vec<&str> = summary.sections.iter().filter(|s| !s.drawn).map(|s| s.id.as_str()).collect();
    eprintln!(
        "wrote {} with {} images; sections drawn: {}{}",
        summary.html.display(),
        summary.images.len() + summary.svgs.len(),
        if drawn.is_empty() { "none".to_string() } else { drawn.join(", ") },
        if absent.is_empty() { String::new() } else { format!("; absent: {}", absent.join(", ")) }
    );
    for n in &summary.notes {
        eprintln!("note: {n}");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::{Parser, Subcommand};

    /// The command as `src/cli/mod.rs` wires it.
    #[derive(Parser, Debug)]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand, Debug)]
    enum Command {
        /// Write an HTML report of a run directory.
        Report(ReportArgs),
    }

    #[test]
    fn arguments_parse() {
        let c = Cli::try_parse_from(["raceway", "report", "out/run", "--out", "r", "--svg"]).unwrap();
        let Command::Report(a) = c.command;
        assert_eq!(a.dir, PathBuf::from("out/run"));
        assert_eq!(a.out, Some(PathBuf::from("r")));
        assert!(a.svg);
        assert!(Cli::try_parse_from(["raceway", "report"]).is_err());
    }
}

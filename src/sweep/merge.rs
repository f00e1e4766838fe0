//! Joining shards (`raceway merge`): every shard of the same plan, each case once, then the
//! assembly.

use super::*;

/// The first field in which two plans differ, for the message of a mismatch.
pub(super) fn first_difference(a: &Plan, b: &Plan) -> String {
    let (a, b) = (serde_json::to_value(a).unwrap_or_default(), serde_json::to_value(b).unwrap_or_default());
    if let (Some(a), Some(b)) = (a.as_object(), b.as_object()) {
        for (k, v) in a {
            if b.get(k) != Some(v) {
                return format!("`{k}`: {} against {}", v, b.get(k).cloned().unwrap_or_default());
            }
        }
    }
    "the plans differ".into()
}

/// Copies a directory's files (recursively) into `to`.
pub(super) fn copy_dir(from: &Path, to: &Path) -> Result<()> {
    if to.exists() {
        std::fs::remove_dir_all(to).map_err(io_err(to))?;
    }
    std::fs::create_dir_all(to).map_err(io_err(to))?;
    for entry in std::fs::read_dir(from).map_err(io_err(from))? {
        let entry = entry.map_err(io_err(from))?;
        let (src, dst) = (entry.path(), to.join(entry.file_name()));
        if entry.file_name().to_string_lossy().starts_with(".raceway.") {
            continue; // a run folder's lock belongs to that folder
        }
        if entry.file_type().map_err(io_err(&src))?.is_dir() {
            copy_dir(&src, &dst)?;
        } else {
            std::fs::copy(&src, &dst)
                .map_err(|e| anyhow::anyhow!("cannot copy {} to {}: {e}", src.display(), dst.display()))?;
        }
    }
    Ok(())
}

/// Joins the shard directories `dirs` (each the `--out` of `raceway sweep --shard K/N`) into
/// `out`: copies every case directory into `out/cases/` and [`assemble`]s the sweep, so `out`
/// holds exactly the files a sweep run at once writes.
///
/// # Errors
/// A directory without `shard.json`; shards of different sweeps (their plans differ) or of a
/// different N; a shard given twice; a case in two directories or in none (the message names
/// the shards to run); a case directory that is missing or has no `summary.json`; `out` being
/// one of the shard directories.
pub fn merge(out: &Path, dirs: &[PathBuf]) -> Result<Outcome> {
    if dirs.is_empty() {
        bail!("give the shard directories to merge: raceway merge OUT DIR1 DIR2 ...");
    }
    let mut shards: Vec<(PathBuf, ShardFile)> = Vec::new();
    for d in dirs {
        let path = d.join("shard.json");
        if !path.exists() {
            bail!(
                "{} has no shard.json: is it the --out of `raceway sweep --shard K/N`?{}",
                d.display(),
                if d.join("sweep.json").exists() { " (it holds a whole sweep already)" } else { "" }
            );
        }
        let text =
            std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
        let file: ShardFile = serde_json::from_str(&text)
            .with_context(|| format!("{} is not a shard file of raceway sweep", path.display()))?;
        shards.push((d.clone(), file));
    }
    let out_canon = std::fs::canonicalize(out).ok();
    for (d, _) in &shards {
        if out_canon.is_some() && std::fs::canonicalize(d).ok() == out_canon {
            bail!(
                "the output directory {} is one of the shard directories: merge into a new directory",
                out.display()
            );
        }
    }
    let (first_dir, first) = (&shards[0].0, &shards[0].1);
    let plan = first.sweep.clone();
    let mut holder: BTreeMap<usize, &Path> = BTreeMap::new();
    let mut seen_shards: BTreeMap<usize, &Path> = BTreeMap::new();
    for (d, s) in &shards {
        if s.sweep != plan {
            bail!(
                "{} and {} are shards of different sweeps: {}",
                first_dir.display(),
                d.display(),
                first_difference(&plan, &s.sweep)
            );
        }
        if s.shard.count != first.shard.count {
            bail!(
                "{} is shard {}/{} but {} is shard {}/{}: merge the shards of one split",
                d.display(),
                s.shard.index,
                s.shard.count,
                first_dir.display(),
                first.shard.index,
                first.shard.count
            );
        }
        if let Some(other) = seen_shards.insert(s.shard.index, d) {
            bail!(
                "shard {}/{} is given twice: {} and {}",
                s.shard.index,
                s.shard.count,
                other.display(),
                d.display()
            );
        }
        for &i in &s.shard.cases {
            let Some(case) = plan.cases.get(i) else {
                bail!("{}: case {i} is not in the sweep of {} cases", d.display(), plan.cases.len());
            };
            if let Some(other) = holder.insert(i, d) {
                bail!(
                    "case {i} ({}) is in two shard directories: {} and {}",
                    case.label,
                    other.display(),
                    d.display()
                );
            }
        }
    }
    let missing: Vec<usize> = (0..plan.cases.len()).filter(|i| !holder.contains_key(i)).collect();
    if !missing.is_empty() {
        let n = first.shard.count;
        let mut to_run: Vec<usize> = missing.iter().map(|i| i % n + 1).collect();
        to_run.sort_unstable();
        to_run.dedup();
        let listed: Vec<String> = missing.iter().take(10).map(|i| i.to_string()).collect();
        bail!(
            "{} of the {} cases are in no shard directory (cases {}{}): run and merge shard{} {}",
            missing.len(),
            plan.cases.len(),
            listed.join(", "),
            if missing.len() > 10 { ", …" } else { "" },
            if to_run.len() > 1 { "s" } else { "" },
            to_run.iter().map(|k| format!("{k}/{n}")).collect::<Vec<_>>().join(", ")
        );
    }
    for (d, s) in &shards {
        if !s.shard.finished {
            let open: Vec<String> = s
                .shard
                .status
                .iter()
                .filter(|(_, st)| *st != "completed" && *st != "failed")
                .take(10)
                .map(|(i, st)| format!("{i} ({st})"))
                .collect();
            bail!(
                "shard {}/{} in {} did not finish (cases {}): run its `raceway sweep ... --shard {}/{}` again \
                 with --resume and the same --out, then merge",
                s.shard.index,
                s.shard.count,
                d.display(),
                open.join(", "),
                s.shard.index,
                s.shard.count
            );
        }
    }
    for (&i, d) in &holder {
        let dir = d.join("cases").join(&plan.cases[i].dir);
        if !dir.join("summary.json").exists() {
            bail!(
                "case {i} ({}): {} is missing: did that shard finish?",
                plan.cases[i].label,
                dir.join("summary.json").display()
            );
        }
    }
    let cases_dir = out.join("cases");
    std::fs::create_dir_all(&cases_dir).with_context(|| format!("cannot create {}", cases_dir.display()))?;
    for (&i, d) in &holder {
        let dir = &plan.cases[i].dir;
        copy_dir(&d.join("cases").join(dir), &cases_dir.join(dir))?;
    }
    let _ = std::fs::remove_file(out.join("shard.json"));
    claim_folder(out, &plan, false)?;
    assemble(out, &plan)
}

//! Assembling a sweep from its cases on disk: `sweep.csv`, `sweep.json`, the per-case spectra and
//! the waterfall files, the same bytes however the cases were run.

use super::*;

/// One case read back for the assembly.
pub(super) struct Assembled {
    /// `completed`, `failed`, ... (`summary.json`)
    pub(super) status: String,
    /// the failure
    pub(super) message: Option<String>,
    /// the analysed record, of a completed case
    pub(super) analysis: Option<Analysis>,
    /// the numbers the components derive from a completed case's record
    /// ([`super::results::scalar_columns`])
    pub(super) results: Vec<(String, f64)>,
}

/// `sweep.json`: the plan with how each case ended, and the waterfall's channel as chosen.
#[derive(Serialize)]
pub(super) struct SweepJson<'a> {
    pub(super) scene: &'a str,
    pub(super) scene_name: &'a Option<String>,
    pub(super) speeds: &'a str,
    pub(super) speeds_rpm: &'a [f64],
    pub(super) varies: &'a [Vary],
    pub(super) sets: &'a [String],
    pub(super) duration: &'a Option<String>,
    pub(super) settle: &'a Option<String>,
    pub(super) speed_keys: &'a [String],
    pub(super) channels: &'a [ChannelInfo],
    pub(super) waterfall: &'a ChannelInfo,
    pub(super) order: &'a str,
    pub(super) cases: Vec<CaseJson<'a>>,
}

#[derive(Serialize)]
pub(super) struct CaseJson<'a> {
    #[serde(flatten)]
    pub(super) case: &'a Case,
    pub(super) status: &'a str,
    pub(super) message: &'a Option<String>,
}

/// The status and message of a case from its `summary.json`.
pub(super) fn case_status(dir: &Path) -> Result<(String, Option<String>)> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("{} is not a run summary", path.display()))?;
    let status = v.get("status").and_then(|s| s.as_str()).unwrap_or("unknown").to_string();
    let message = v.get("message").and_then(|s| s.as_str()).map(str::to_string);
    Ok((status, message))
}

/// Writes the sweep's files in `out` from its case directories `out/cases/<dir>`: `sweep.csv`,
/// `sweep.json`, `waterfall.npy`, `waterfall_frequencies.npy`, `waterfall_speeds.npy`,
/// `waterfall.png`. Everything is computed from the files, in case order, so the result does not
/// depend on how (or where) the cases were run.
///
/// # Errors
/// A missing or unreadable case directory, a channel a case did not record, a record too short
/// for a spectrum, a file that cannot be written.
pub fn assemble(out: &Path, plan: &Plan) -> Result<Outcome> {
    let names = analysed_names(plan);
    let analysed: Vec<Result<Assembled>> = plan
        .cases
        .par_iter()
        .map(|case| {
            let dir = out.join("cases").join(&case.dir);
            let (status, message) =
                case_status(&dir).with_context(|| format!("case {} ({})", case.index, case.label))?;
            let context = || format!("case {} ({})", case.index, case.label);
            let (a, results) = if status == "completed" {
                let r = results::run_results_in(&dir).with_context(context)?;
                (
                    Some(analyse(&dir, &names).with_context(context)?),
                    results::scalar_columns(&results::results_object(&r)),
                )
            } else {
                (None, Vec::new())
            };
            Ok(Assembled { status, message, analysis: a, results })
        })
        .collect();
    let analysed: Vec<Assembled> = analysed.into_iter().collect::<Result<_>>()?;
    let mut files = Vec::new();

    // sweep.csv
    let mut csv = String::from("case,label,speed_rpm");
    for v in &plan.varies {
        csv.push(',');
        csv.push_str(&csv_field(&v.key));
    }
    csv.push_str(",status");
    for c in &plan.channels {
        let n = &c.name;
        for stat in ["mean", "amplitude", "rms"] {
            csv.push_str(&format!(",{}", csv_field(&format!("{n}.{stat}"))));
        }
        for k in 1..=PEAKS {
            csv.push_str(&format!(
                ",{},{}",
                csv_field(&format!("{n}.peak{k}_hz")),
                csv_field(&format!("{n}.peak{k}_amplitude"))
            ));
        }
    }
    // the components' numbers: every column any case has, in the order first met
    let mut derived: Vec<&str> = Vec::new();
    for (name, _) in analysed.iter().flat_map(|a| &a.results) {
        if !derived.contains(&name.as_str()) {
            derived.push(name);
        }
    }
    for name in &derived {
        csv.push(',');
        csv.push_str(&csv_field(name));
    }
    csv.push('\n');
    let missing = ChannelStats::missing();
    for (case, Assembled { status, analysis: a, results: r, .. }) in plan.cases.iter().zip(&analysed) {
        let _ = write!(csv, "{},{},{}", case.index, csv_field(&case.label), num(case.speed_rpm));
        for v in &case.values {
            csv.push(',');
            csv.push_str(&csv_field(v));
        }
        csv.push(',');
        csv.push_str(&csv_field(status));
        for i in 0..plan.channels.len() {
            let s = a.as_ref().map_or(&missing, |a| &a.stats[i]);
            let _ = write!(csv, ",{},{},{}", num(s.mean), num(s.amplitude), num(s.rms));
            for k in 0..PEAKS {
                let (f, amp) = s.peaks.get(k).map_or((f64::NAN, f64::NAN), |p| (p.frequency, p.amplitude));
                let _ = write!(csv, ",{},{}", num(f), num(amp));
            }
        }
        for name in &derived {
            let v = r.iter().find(|(n, _)| n == name).map_or(f64::NAN, |(_, v)| *v);
            let _ = write!(csv, ",{}", num(v));
        }
        csv.push('\n');
    }
    write_atomic(&out.join("sweep.csv"), csv.as_bytes())?;
    files.push("sweep.csv".to_string());

    // the waterfall's channel: as asked, else the first measured one that moves
    let first = analysed.iter().find_map(|c| c.analysis.as_ref());
    let wf = plan.waterfall.clone().unwrap_or_else(|| {
        let moving = first.and_then(|a| a.stats[..plan.channels.len()].iter().position(|s| s.rms > 0.0));
        plan.channels[moving.unwrap_or(0)].clone()
    });
    let cases_json: Vec<CaseJson> = plan
        .cases
        .iter()
        .zip(&analysed)
        .map(|(case, c)| CaseJson { case, status: &c.status, message: &c.message })
        .collect();
    let json = SweepJson {
        scene: &plan.scene,
        scene_name: &plan.scene_name,
        speeds: &plan.speeds,
        speeds_rpm: &plan.speeds_rpm,
        varies: &plan.varies,
        sets: &plan.sets,
        duration: &plan.duration,
        settle: &plan.settle,
        speed_keys: &plan.speed_keys,
        channels: &plan.channels,
        waterfall: &wf,
        order: &plan.order,
        cases: cases_json,
    };
    write_atomic(&out.join("sweep.json"), (serde_json::to_string_pretty(&json)? + "\n").as_bytes())?;
    files.push("sweep.json".to_string());

    // waterfall: the grid of the shortest record (fewest seconds; the first such case)
    let w = names.iter().position(|n| *n == wf.name).expect("analysed");
    let shortest = analysed
        .iter()
        .filter_map(|c| c.analysis.as_ref())
        .min_by(|x, y| (x.samples as f64 / x.rate).total_cmp(&(y.samples as f64 / y.rate)));
    let Some(shortest) = shortest else {
        eprintln!("warning: no case completed, so there is no waterfall");
        return Ok(Outcome {
            cases: plan.cases.len(),
            failed: failures(plan, &analysed),
            files,
            ..Outcome::default()
        });
    };
    let grid = shortest.spectra[w].frequencies.clone();
    let rows: Vec<Vec<f64>> = analysed
        .iter()
        .map(|c| match &c.analysis {
            Some(a) => resample(&a.spectra[w].frequencies, &a.spectra[w].amplitudes, &grid),
            None => vec![f64::NAN; grid.len()],
        })
        .collect();
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    let speeds: Vec<f64> = plan.cases.iter().map(|c| c.speed_rpm).collect();
    for (name, bytes) in [
        ("waterfall.npy", files::npy_bytes(&[rows.len(), grid.len()], &flat)),
        ("waterfall_frequencies.npy", files::npy_bytes(&[grid.len()], &grid)),
        ("waterfall_speeds.npy", files::npy_bytes(&[speeds.len()], &speeds)),
    ] {
        write_atomic(&out.join(name), &bytes)?;
        files.push(name.to_string());
    }
    // one panel per combination of the varied values: consecutive runs of the speed grid
    let n = plan.speeds_rpm.len();
    let panels: Vec<waterfall::Panel> = plan
        .cases
        .chunks(n)
        .zip(rows.chunks(n))
        .map(|(cs, rs)| waterfall::Panel {
            title: plan
                .varies
                .iter()
                .zip(&cs[0].values)
                .map(|(v, x)| format!("{}={x}", v.key))
                .collect::<Vec<_>>()
                .join(", "),
            speeds_rpm: cs.iter().map(|c| c.speed_rpm).collect(),
            rows: rs.to_vec(),
        })
        .collect();
    waterfall::save(&out.join("waterfall.png"), &wf.name, &wf.unit, &grid, &panels)?;
    files.push("waterfall.png".to_string());
    Ok(Outcome { cases: plan.cases.len(), failed: failures(plan, &analysed), files, ..Outcome::default() })
}

pub(super) fn failures(plan: &Plan, analysed: &[Assembled]) -> Vec<(usize, String, String)> {
    plan.cases
        .iter()
        .zip(analysed)
        .filter(|(_, a)| a.status != "completed")
        .map(|(c, a)| (c.index, c.label.clone(), a.message.clone().unwrap_or_else(|| a.status.clone())))
        .collect()
}

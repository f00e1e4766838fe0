//! Planning a sweep: the grid of cases, the overrides of each case (declared speeds, `--set`,
//! `--duration`, `--settle`, `--vary`), every case loaded once so that a mistake stops the sweep
//! before it runs, and the channels resolved on the first case's model.

use super::*;

/// The numbering of cases, as `sweep.json` states it.
pub(super) const ORDER: &str = "index = ((v1 * n2 + v2) * n3 + ...) * n_speeds + speed: the first --vary varies slowest, \
                     the speed fastest";

pub(super) fn parse_overrides(set: &[String]) -> Result<Vec<Override>> {
    set.iter().map(|s| Override::parse(s).map_err(anyhow::Error::msg)).collect()
}

pub(super) fn toml_string(s: &str) -> String {
    toml::Value::String(s.trim().to_string()).to_string()
}

/// Checks a time option: positive, or (`zero_ok`) not negative.
pub(super) fn check_time(option: &str, s: &str, zero_ok: bool) -> Result<()> {
    let t = Time::parse(s).map_err(|e| anyhow::anyhow!("{option} {s:?}: {e}"))?.value();
    if t.is_nan() || t < 0.0 || (!zero_ok && t == 0.0) {
        bail!("{option} {s:?} must be {}", if zero_ok { "zero or positive" } else { "positive" });
    }
    Ok(())
}

/// The overrides of one case, in the order they apply: speeds, `--set`, `--duration`,
/// `--settle`, the `--vary` values.
pub(super) fn case_overrides(plan: &Plan, case: &Case) -> Result<Vec<Override>> {
    let mut o = speeds::speed_overrides(&plan.speed_keys, case.speed_rpm);
    o.extend(parse_overrides(&plan.sets)?);
    if let Some(d) = &plan.duration {
        o.push(Override { path: "simulation.duration".into(), value: toml_string(d) });
    }
    if let Some(t) = &plan.settle {
        o.push(Override { path: "output.start".into(), value: toml_string(t) });
    }
    for (v, value) in plan.varies.iter().zip(&case.values) {
        o.extend(v.values_per_key(value).into_iter().map(|(path, value)| Override { path, value }));
    }
    Ok(o)
}

/// A loaded scene ready to sweep: the plan and the scene text.
#[derive(Debug)]
pub struct Sweep {
    /// The plan (what `sweep.json` records).
    pub plan: Plan,
    /// The scene file's text as read when the sweep was planned: every case runs that, even if
    /// the file changes while the sweep runs.
    pub(super) text: String,
}

impl Sweep {
    pub(super) fn load_case(&self, case: &Case) -> Result<LoadedScene> {
        let overrides = case_overrides(&self.plan, case)?;
        let path = Path::new(&self.plan.scene);
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        LoadedScene::from_str(&self.text, &self.plan.scene, dir, &overrides).map_err(|e| {
            let e = e.to_string().replace(
                "(set with --set)",
                "(set by the sweep: --set, --vary, --duration, --settle or the speed)",
            );
            anyhow::anyhow!("case {} ({}): {e}", case.index, case.label)
        })
    }
}

/// Resolves `name` among `recorded`: the exact name, or the only one it is a prefix of.
pub(super) fn resolve(name: &str, recorded: &[ChannelInfo], all: &[String]) -> Result<ChannelInfo> {
    let name = name.trim();
    if let Some(c) = recorded.iter().find(|c| c.name == name) {
        return Ok(c.clone());
    }
    let matches: Vec<&ChannelInfo> = recorded.iter().filter(|c| c.name.starts_with(name)).collect();
    let list = |v: &[&str]| {
        let mut s: Vec<String> = v.iter().take(8).map(|n| format!("`{n}`")).collect();
        if v.len() > 8 {
            s.push(format!("… ({} more)", v.len() - 8));
        }
        s.join(", ")
    };
    match matches.as_slice() {
        [c] => Ok((*c).clone()),
        [] => {
            let exists = all.iter().any(|n| n == name || n.starts_with(name));
            let names: Vec<&str> = recorded.iter().map(|c| c.name.as_str()).collect();
            if exists {
                bail!(
                    "channel `{name}` is not recorded by the scene's [output] channels; record it with \
                     --set 'output.channels=[...]' (recorded: {})",
                    list(&names)
                )
            }
            bail!("no channel `{name}`; the scene records {}", list(&names))
        }
        many => {
            let names: Vec<&str> = many.iter().map(|c| c.name.as_str()).collect();
            bail!("channel `{name}` is ambiguous: it starts {} channels: {}", many.len(), list(&names))
        }
    }
}

/// Plans a sweep: parses the grid and the `--vary` lists, loads the scene (with `--set`), finds
/// its speeds, loads every case (so a mistake in any value stops the sweep before it runs), and
/// resolves the channels on the first case's model.
///
/// # Errors
/// A bad grid or `--vary`, a scene without speeds, a scene mistake in any case, an unknown or
/// ambiguous channel.
pub fn plan(spec: &SweepSpec) -> Result<Sweep> {
    let speeds_rpm = parse_speeds(&spec.speeds)?;
    let varies: Vec<Vary> = spec.varies.iter().map(|v| Vary::parse(v)).collect::<Result<_>>()?;
    for (i, v) in varies.iter().enumerate() {
        if varies[..i].iter().any(|w| w.key == v.key) {
            bail!("--vary {} is given twice: give all its values in one --vary", v.key);
        }
    }
    if let Some(d) = &spec.duration {
        check_time("--duration", d, false)?;
    }
    if let Some(t) = &spec.settle {
        check_time("--settle", t, true)?;
    }
    let text = std::fs::read_to_string(&spec.scene)
        .with_context(|| format!("cannot read the scene file {}", spec.scene.display()))?;
    let dir = spec.scene.parent().map(Path::to_path_buf).unwrap_or_default();
    let base =
        LoadedScene::from_str(&text, &spec.scene.display().to_string(), dir, &parse_overrides(&spec.sets)?)
            .map_err(|e| anyhow::anyhow!("{e}"))?;
    let speed_keys = speeds::speed_keys(&base).with_context(|| spec.scene.display().to_string())?;
    let cases = grid::cases(&speeds_rpm, &varies)?;
    let mut plan = Plan {
        scene: spec.scene.display().to_string(),
        scene_name: base.scene.name.clone(),
        speeds: spec.speeds.trim().to_string(),
        speeds_rpm,
        varies,
        sets: spec.sets.clone(),
        duration: spec.duration.as_ref().map(|s| s.trim().to_string()),
        settle: spec.settle.as_ref().map(|s| s.trim().to_string()),
        speed_keys,
        channels: Vec::new(),
        waterfall: None,
        order: ORDER.into(),
        cases,
    };
    let sweep = Sweep { plan: plan.clone(), text };
    let first = sweep.load_case(&plan.cases[0])?;
    for case in &plan.cases[1..] {
        sweep.load_case(case)?;
    }
    let model = first.build().map_err(|e| anyhow::anyhow!("case 0 ({}): {e}", plan.cases[0].label))?;
    let all = model.channels();
    let recorded = select_channels(&all, &first.scene.output.channels)
        .map_err(|m| anyhow::anyhow!("{}", first.error("output.channels", m)))?;
    let info: Vec<ChannelInfo> =
        recorded.iter().map(|c| ChannelInfo { name: c.name.clone(), unit: c.unit.clone() }).collect();
    let all_names: Vec<String> = all.iter().map(|c| c.name.clone()).collect();
    plan.channels = if spec.channels.is_empty() {
        recorded
            .iter()
            .filter(|c| matches!(c.source, ChannelSource::State(_) | ChannelSource::Element(..)))
            .map(|c| ChannelInfo { name: c.name.clone(), unit: c.unit.clone() })
            .collect()
    } else {
        let mut v: Vec<ChannelInfo> = Vec::new();
        for name in spec.channels.iter().flat_map(|c| c.split(',')).filter(|c| !c.trim().is_empty()) {
            let c = resolve(name, &info, &all_names).context("--channels")?;
            if !v.contains(&c) {
                v.push(c);
            }
        }
        v
    };
    if plan.channels.is_empty() {
        bail!("the scene records no state entry or element signal to measure: name channels with --channels");
    }
    plan.waterfall = match &spec.waterfall {
        Some(w) => Some(resolve(w, &info, &all_names).context("--waterfall")?),
        None => None,
    };
    Ok(Sweep { plan, text: sweep.text })
}

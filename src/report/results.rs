//! The declared sections' result kinds ([`SectionItem::Results`], [`SectionItem::ResultCurve`]):
//! tables and curves of what a component derives from the run
//! ([`raceway_core::model::Component::run_results`], read through [`crate::sweep::results`]),
//! each value named by a JSON pointer into the component's object. Nothing here names a
//! plugin's key.

use super::Report;
use super::html::Block;
use crate::plot::{Chart, Series};
use raceway_core::model::{Declarations, ResultValue, SectionItem};
use serde_json::Value;

/// What a result item draws.
pub(super) enum Drawn {
    /// A panel of the component's figure.
    Chart(Chart),
    /// A table under it.
    Block(Block),
}

/// A number as the report's tables write it: four significant digits, thousands kept whole.
fn cell(v: &Value) -> String {
    match v {
        Value::Number(n) => {
            let x = n.as_f64().unwrap_or(f64::NAN);
            if x.abs() >= 1e4 || x == x.trunc() { format!("{x:.0}") } else { format!("{x:.4}") }
        }
        Value::Null => "—".into(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// The numbers of an array value.
fn numbers(v: &Value) -> Option<Vec<f64>> {
    v.as_array()?.iter().map(|x| x.as_f64().or(x.is_null().then_some(f64::NAN))).collect()
}

impl Report<'_> {
    /// The run results of the component named `name`: its object, or why there is none.
    fn results_of(&self, name: &str) -> Result<&Value, String> {
        let all = self.results.get_or_init(|| match self.info.loaded.as_ref() {
            Some(l) => crate::sweep::results::run_results(self.run, l),
            None => Vec::new(),
        });
        match all.iter().find(|(n, _)| n == name) {
            Some((_, Ok(v))) => Ok(v),
            Some((_, Err(e))) => Err(format!("`{name}` derived nothing from the run: {e}")),
            None => Err(format!("`{name}` derived nothing from the run (the scene could not be rebuilt)")),
        }
    }

    /// Draws a result item of component `d`; `Err` says why it cannot.
    pub(super) fn result_item(&self, d: &Declarations, item: &SectionItem) -> Result<Drawn, String> {
        let object = self.results_of(&d.name)?;
        let at = |v: &ResultValue| object.pointer(&v.pointer).ok_or_else(|| format!("no `{}`", v.pointer));
        match item {
            SectionItem::Results { title, rows } => {
                let rows = rows
                    .iter()
                    .map(|r| Ok(vec![r.label.clone(), cell(at(r)?), r.unit.clone()]))
                    .collect::<Result<Vec<_>, String>>()?;
                let header = vec![title.clone(), "value".into(), "unit".into()];
                Ok(Drawn::Block(Block::Table(header, rows)))
            }
            SectionItem::ResultCurve { title, x, y } => {
                let (Some(mut xs), Some(ys)) = (numbers(at(x)?), numbers(at(y)?)) else {
                    return Err(format!(
                        "`{}`: {title}: `{}` or `{}` holds no numbers (see the table for why)",
                        d.name, x.pointer, y.pointer
                    ));
                };
                let mut x_label = format!("{} ({})", x.label, x.unit);
                if x.unit == "s" {
                    xs.iter_mut().for_each(|t| *t *= 1e3);
                    x_label = format!("{} (ms)", x.label);
                }
                let chart = Chart::new(
                    &format!("{}: {title}", d.name),
                    &x_label,
                    &format!("{} ({})", y.label, y.unit),
                )
                .series(Series::line("", xs, ys));
                Ok(Drawn::Chart(chart))
            }
            _ => Err("not a result item".into()),
        }
    }
}

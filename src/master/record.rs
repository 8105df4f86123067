//! Recorded results: named columns sampled at output instants, and their CSV.
use std::fmt::Write as _;

use super::description::VarType;
use super::system::{Probe, System};

/// Rows of (time, values...) with column names.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectory {
    /// "time", then the recorded variables.
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Trajectory {
    /// The index of a column.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// A column by name.
    pub fn column(&self, name: &str) -> Result<Vec<f64>, String> {
        let k = self
            .index(name)
            .ok_or_else(|| format!("nothing recorded as {name:?}"))?;
        Ok(self.rows.iter().map(|r| r[k]).collect())
    }

    /// Comma-separated, a header line, every number with 17 significant digits.
    pub fn csv(&self) -> String {
        let mut s = self.names.join(",");
        s.push('\n');
        for row in &self.rows {
            for (i, v) in row.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                let _ = write!(s, "{v:.16e}");
            }
            s.push('\n');
        }
        s
    }
}

/// What to record from a system: (column name, component.variable).
pub struct Recorder {
    columns: Vec<(String, String)>,
    /// The columns' variables, resolved at the first sample.
    probes: Vec<Probe>,
    pub trajectory: Trajectory,
}

impl Recorder {
    /// Every Real input, state and output of every FMU (states that are outputs once).
    /// With one FMU the columns are the bare variable names; otherwise `component.variable`.
    pub fn all(sys: &System) -> Recorder {
        let single = sys.fmus().count() == 1;
        let mut columns = Vec::new();
        for i in sys.fmus() {
            let md = i.md;
            let states = md.states();
            let reals = || {
                md.variables
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.var_type == VarType::Real)
            };
            let picked = reals()
                .filter(|(_, v)| v.causality == "input")
                .chain(states.iter().map(|&k| (k, &md.variables[k])))
                .chain(reals().filter(|(k, v)| v.causality == "output" && !states.contains(k)));
            for (_, v) in picked {
                let path = format!("{}.{}", i.name, v.name);
                let name = if single { v.name.clone() } else { path.clone() };
                if !columns.iter().any(|(n, _)| *n == name) {
                    columns.push((name, path));
                }
            }
        }
        Recorder::with(columns)
    }

    /// The given columns.
    pub fn with(columns: Vec<(String, String)>) -> Recorder {
        let names = std::iter::once("time".to_string())
            .chain(columns.iter().map(|c| c.0.clone()))
            .collect();
        Recorder {
            columns,
            probes: Vec::new(),
            trajectory: Trajectory {
                names,
                rows: Vec::new(),
            },
        }
    }

    /// One row at time t (the system evaluated at t).
    pub fn sample(&mut self, sys: &mut System, t: f64) -> Result<(), String> {
        if self.probes.len() != self.columns.len() {
            self.probes = self
                .columns
                .iter()
                .map(|(_, path)| sys.probe(path))
                .collect::<Result<_, _>>()?;
        }
        let mut row = Vec::with_capacity(self.columns.len() + 1);
        row.push(t);
        for &p in &self.probes {
            row.push(sys.read_probe(t, p)?);
        }
        self.trajectory.rows.push(row);
        Ok(())
    }
}

//! The one scenario format of `scenarios/*.toml`, read with `toml` + `serde`: named fields,
//! unknown keys refused with the key and its line.
//!
//! ```toml
//! name = "fig11"
//! stop_time = 18.0          # s
//! output_interval = 0.01    # s
//! rtol = 1e-8               # default 1e-8
//! atol = 1e-10              # default 1e-10
//! method = "dop853"         # optional: "dopri5" or "dop853" (default: by rtol, integrate::method_for)
//! fmu = "target/fmu/OrigamiRobot.fmu"   # optional, relative to the project root
//! outputs = ["x_G", "y_G"]  # optional: the recorded columns (default: every input, state, output)
//! [parameters]              # any parameter of the FMU, by name (Integer ones as whole numbers)
//! [start]                   # start values of states or other variables
//! [inputs]                  # a number, or { offset, sines = [[a, omega, phase]], ramps = [[t0, t1, rise]], steps = [[t, height]] }
//! [profile]                 # time = [...] and a column per input: piecewise linear
//! [forcing]                 # the paper's soil force delta1 sin(omega1 t + rho) + delta2 sin(omega2 t + rho) on F_A, F_B;
//!                           # where = "always": the FMU's built-in force if it has one, or via = "inputs"
//! [terrain]                 # patches = [[x_min, x_max, y_min, y_max], ...] where the forcing acts
//! [sweep]                   # key = "...", values = [...] or linspace = [first, last, count]
//! [analysis]                # transient, window_end, section_period, lyapunov, spectrum, asymmetry, lyapunov_d0
//! ```
use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;

use super::signal::{Analytic, Signal};
use crate::integrate::Method;
use crate::terrain::SoilForcing;

fn default_rtol() -> f64 {
    1e-8
}
fn default_atol() -> f64 {
    1e-10
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: String,
    #[serde(default)]
    fmu: Option<String>,
    #[serde(default)]
    outputs: Option<Vec<String>>,
    stop_time: f64,
    output_interval: f64,
    #[serde(default = "default_rtol")]
    rtol: f64,
    #[serde(default = "default_atol")]
    atol: f64,
    #[serde(default)]
    method: Option<MethodName>,
    #[serde(default)]
    parameters: BTreeMap<String, f64>,
    #[serde(default)]
    start: BTreeMap<String, f64>,
    #[serde(default)]
    inputs: BTreeMap<String, Signal>,
    #[serde(default)]
    profile: Option<ProfileFile>,
    #[serde(default)]
    forcing: Option<Forcing>,
    #[serde(default)]
    terrain: Option<TerrainFile>,
    #[serde(default)]
    sweep: Option<SweepFile>,
    #[serde(default)]
    analysis: Option<AnalysisFile>,
}

/// The integrator pairs by name.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
enum MethodName {
    Dopri5,
    Dop853,
}

impl From<MethodName> for Method {
    fn from(m: MethodName) -> Method {
        match m {
            MethodName::Dopri5 => Method::Dopri5,
            MethodName::Dop853 => Method::Dop853,
        }
    }
}

#[derive(Debug, Deserialize)]
struct ProfileFile {
    time: Vec<f64>,
    #[serde(flatten)]
    columns: BTreeMap<String, Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TerrainFile {
    patches: Vec<[f64; 4]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    key: String,
    #[serde(default)]
    values: Option<Vec<f64>>,
    #[serde(default)]
    linspace: Option<(f64, f64, usize)>,
    #[serde(default)]
    plateau_index: usize,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct AnalysisFile {
    #[serde(default)]
    transient: f64,
    #[serde(default)]
    window_end: Option<f64>,
    #[serde(default)]
    section_period: Option<f64>,
    #[serde(default)]
    lyapunov: bool,
    /// The runner also computes the full Lyapunov spectrum from the tangent dynamics.
    #[serde(default)]
    spectrum: bool,
    #[serde(default)]
    asymmetry: f64,
    #[serde(default)]
    lyapunov_d0: Option<f64>,
}

/// Where the paper's soil forcing acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Where {
    None,
    Patches,
    Always,
}

/// How the master applies a forcing that acts all the time (`where = "always"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Via {
    /// The FMU's built-in soil force (its parameters delta1 .. rho) when it declares one,
    /// else the inputs F_A, F_B.
    #[default]
    Auto,
    /// The inputs F_A, F_B, set by the master at every evaluation (Model Exchange) or
    /// communication point (Co-Simulation).
    Inputs,
}

/// The soil force of Sec. 5 of the paper, per wheel i:
/// F_i = delta1 sin(omega1 t + rho) + delta2_i sin(omega2 t + rho).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Forcing {
    #[serde(rename = "where")]
    pub place: Where,
    #[serde(default = "Forcing::d1")]
    pub delta1: f64,
    #[serde(default = "Forcing::w1")]
    pub omega1: f64,
    #[serde(default = "Forcing::w2")]
    pub omega2: f64,
    #[serde(default, rename = "delta2_A")]
    pub delta2_a: f64,
    #[serde(default, rename = "delta2_B")]
    pub delta2_b: f64,
    #[serde(default)]
    pub rho: f64,
    #[serde(default)]
    pub via: Via,
}

impl Forcing {
    fn d1() -> f64 {
        10.0
    }
    fn w1() -> f64 {
        200.0
    }
    fn w2() -> f64 {
        300.0
    }

    /// The same force as the terrain model evaluates it (soil patches, `Terrain.fmu`).
    pub fn soil(&self) -> SoilForcing {
        SoilForcing {
            delta1: self.delta1,
            omega1: self.omega1,
            delta2: [self.delta2_a, self.delta2_b],
            omega2: self.omega2,
            rho: self.rho,
        }
    }

    /// The force on wheel A (`a`) or B as a signal (`where = "always"`): the terms of
    /// [`SoilForcing::force`] as sinusoids, so that the master evaluates them inside the
    /// right-hand side with its other signals.
    pub fn signal(&self, a: bool) -> Signal {
        let d2 = if a { self.delta2_a } else { self.delta2_b };
        Signal::Analytic(Analytic {
            sines: vec![
                [self.delta1, self.omega1, self.rho],
                [d2, self.omega2, self.rho],
            ],
            ..Analytic::default()
        })
    }
}

/// A soil patch [x_min, x_max, y_min, y_max] in m (the terrain model's).
pub use crate::terrain::Patch;

#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub key: String,
    pub values: Vec<f64>,
    pub plateau_index: usize,
}

/// A checked scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    pub name: String,
    /// The FMU file, relative to the project root (None: the robot).
    pub fmu: Option<String>,
    /// The recorded columns besides the time (None: every input, state and output). Leaving
    /// out the costly outputs (the robot's contact forces) makes a run with fine output
    /// cheaper.
    pub outputs: Option<Vec<String>>,
    pub stop_time: f64,
    pub output_interval: f64,
    pub rtol: f64,
    pub atol: f64,
    /// The Model Exchange integrator (None: chosen by rtol, [`crate::integrate::method_for`]).
    pub method: Option<Method>,
    pub parameters: Vec<(String, f64)>,
    pub start: Vec<(String, f64)>,
    /// Inputs driven by signals (constants, analytic terms, profile columns).
    pub inputs: Vec<(String, Signal)>,
    pub profile_time: Vec<f64>,
    pub forcing: Option<Forcing>,
    pub patches: Vec<Patch>,
    pub sweep: Option<Sweep>,
    pub transient: f64,
    pub window_end: f64,
    pub section_period: f64,
    pub lyapunov: bool,
    /// The full spectrum of the dynamic states over the window ([`super::lyapunov::spectrum`]).
    pub spectrum: bool,
    pub asymmetry: f64,
    pub lyapunov_d0: f64,
    /// Whether the run samples Poincaré sections (the file has an [analysis] section).
    pub sections: bool,
}

/// The default section period: 2 pi / 100 s, the common period of the 200 and 300 rad/s
/// components of the paper's forcing.
pub const SECTION_PERIOD: f64 = 2.0 * std::f64::consts::PI / 100.0;
/// Default initial separation of the Lyapunov twin [m].
pub const LYAPUNOV_D0: f64 = 1e-7;

impl Scenario {
    pub fn load(path: &Path) -> Result<Scenario, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Scenario::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    pub fn parse(text: &str) -> Result<Scenario, String> {
        let f: File = toml::from_str(text).map_err(|e| e.to_string())?;
        let mut inputs: Vec<(String, Signal)> = f.inputs.into_iter().collect();
        let mut profile_time = vec![];
        if let Some(p) = f.profile {
            if p.columns.is_empty() {
                return Err("[profile] has a time column and nothing else".into());
            }
            for (name, values) in p.columns {
                if inputs.iter().any(|(n, _)| *n == name) {
                    return Err(format!("{name} is in both [inputs] and [profile]"));
                }
                let s = Signal::table(p.time.clone(), values)
                    .map_err(|e| format!("[profile] {name}: {e}"))?;
                inputs.push((name, s));
            }
            profile_time = p.time;
        }
        if let Some(fc) = f
            .forcing
            .filter(|fc| fc.via != Via::Auto && fc.place != Where::Always)
        {
            return Err(format!(
                "[forcing] via = {:?} applies to where = \"always\" only",
                fc.via
            ));
        }
        let forcing = f.forcing.filter(|fc| fc.place != Where::None);
        if forcing.is_some() {
            for name in ["F_A", "F_B"] {
                if inputs.iter().any(|(n, _)| n == name) {
                    return Err(format!("{name} is given in [inputs] and by [forcing]"));
                }
            }
        }
        let sections = f.analysis.is_some();
        let a = f.analysis.unwrap_or(AnalysisFile {
            transient: 0.0,
            window_end: None,
            section_period: None,
            lyapunov: false,
            spectrum: false,
            asymmetry: 0.0,
            lyapunov_d0: None,
        });
        let sweep = match f.sweep {
            None => None,
            Some(s) => {
                let values = match (s.values, s.linspace) {
                    (Some(v), None) => v,
                    (None, Some((a, b, n))) if n >= 2 => (0..n)
                        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
                        .collect(),
                    (None, Some(_)) => {
                        return Err("[sweep] linspace = [first, last, count >= 2]".into())
                    }
                    _ => return Err("[sweep] needs values or linspace (one of them)".into()),
                };
                Some(Sweep {
                    key: s.key,
                    values,
                    plateau_index: s.plateau_index,
                })
            }
        };
        let sc = Scenario {
            name: f.name,
            fmu: f.fmu,
            stop_time: f.stop_time,
            output_interval: f.output_interval,
            rtol: f.rtol,
            atol: f.atol,
            method: f.method.map(Method::from),
            parameters: f.parameters.into_iter().collect(),
            start: f.start.into_iter().collect(),
            inputs,
            profile_time,
            forcing,
            patches: f
                .terrain
                .map(|t| t.patches.iter().map(|&p| Patch::from(p)).collect())
                .unwrap_or_default(),
            sweep,
            transient: a.transient,
            window_end: a.window_end.unwrap_or(f.stop_time),
            section_period: a.section_period.unwrap_or(SECTION_PERIOD),
            lyapunov: a.lyapunov,
            spectrum: a.spectrum,
            asymmetry: a.asymmetry,
            lyapunov_d0: a.lyapunov_d0.unwrap_or(LYAPUNOV_D0),
            sections,
            outputs: f.outputs,
        };
        sc.validate()?;
        Ok(sc)
    }

    /// The Model Exchange integrator of the runs at the scenario's own tolerances (as the
    /// runner runs them): `method`, or the one for `rtol`.
    pub fn integrator(&self) -> Method {
        crate::integrate::Options {
            rtol: self.rtol,
            method: self.method,
            ..Default::default()
        }
        .chosen_method()
    }

    pub fn validate(&self) -> Result<(), String> {
        let finite_pos = |v: f64| v.is_finite() && v > 0.0;
        if !finite_pos(self.stop_time) {
            return Err(format!("stop_time = {} must be > 0", self.stop_time));
        }
        if !finite_pos(self.output_interval) || self.output_interval > self.stop_time {
            return Err("output_interval must be in (0, stop_time]".into());
        }
        if !(finite_pos(self.rtol) && finite_pos(self.atol)) {
            return Err("rtol and atol must be > 0".into());
        }
        for (name, v) in self.parameters.iter().chain(&self.start) {
            if !v.is_finite() {
                return Err(format!("{name} = {v} is not a finite number"));
            }
        }
        for p in &self.patches {
            p.check().map_err(|e| {
                format!("patch {p:?}: {e} (a patch is [x_min, x_max, y_min, y_max])")
            })?;
        }
        if self.forcing.is_some_and(|f| f.place == Where::Patches) && self.patches.is_empty() {
            return Err("[forcing] where = \"patches\" needs [terrain] patches".into());
        }
        if !self.patches.is_empty() && !self.forcing.is_some_and(|f| f.place == Where::Patches) {
            return Err("[terrain] patches need [forcing] where = \"patches\"".into());
        }
        if !(self.lyapunov_d0 > 0.0 && self.lyapunov_d0 < 1e-3) {
            return Err("lyapunov_d0 must be in (0, 1e-3) m".into());
        }
        if !finite_pos(self.section_period) {
            return Err("section_period must be > 0".into());
        }
        if !(self.transient >= 0.0 && self.transient < self.window_end)
            || self.window_end > self.stop_time * (1.0 + 1e-12)
        {
            return Err("need 0 <= transient < window_end <= stop_time".into());
        }
        if let Some(s) = &self.sweep {
            if s.values.is_empty() {
                return Err("[sweep] has no values".into());
            }
            if s.key == "plateau" && s.plateau_index + 1 >= self.profile_time.len() {
                return Err("[sweep] plateau_index must point inside the profile".into());
            }
        }
        Ok(())
    }

    /// The constant value of an input (its value at t = 0), or `default`.
    pub fn input(&self, name: &str, default: f64) -> f64 {
        self.inputs
            .iter()
            .find(|(k, _)| k == name)
            .map_or(default, |(_, s)| s.value(0.0))
    }

    /// The signal driving an input.
    pub fn signal(&self, name: &str) -> Option<&Signal> {
        self.inputs.iter().find(|(k, _)| k == name).map(|(_, s)| s)
    }

    pub fn parameter(&self, name: &str) -> Option<f64> {
        self.parameters
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| *v)
    }

    pub fn set_parameter(&mut self, name: &str, value: f64) {
        match self.parameters.iter_mut().find(|(k, _)| k == name) {
            Some(p) => p.1 = value,
            None => self.parameters.push((name.to_string(), value)),
        }
    }

    /// Replace (or add) the signal of an input.
    pub fn set_input(&mut self, name: &str, signal: Signal) {
        match self.inputs.iter_mut().find(|(k, _)| k == name) {
            Some(p) => p.1 = signal,
            None => self.inputs.push((name.to_string(), signal)),
        }
    }

    /// The value of input `name` at t, or `default` when it is not driven.
    pub fn input_at(&self, name: &str, t: f64, default: f64) -> f64 {
        self.signal(name).map_or(default, |s| s.value(t))
    }

    /// The scenario of one sweep case (`value` of the sweep key): a forcing amplitude or
    /// phase (`delta2` on both wheels, `delta2_A`, `delta2_B`, `delta1`, `rho`), the length
    /// of a profile plateau (`plateau`: later profile points shift), or a parameter.
    pub fn case(&self, value: f64) -> Scenario {
        let mut c = self.clone();
        c.sweep = None;
        let Some(s) = &self.sweep else {
            return c;
        };
        let f = c.forcing.as_mut();
        match (s.key.as_str(), f) {
            ("delta2", Some(f)) => {
                f.delta2_a = value;
                f.delta2_b = value;
            }
            ("delta2_A", Some(f)) => f.delta2_a = value,
            ("delta2_B", Some(f)) => f.delta2_b = value,
            ("delta1", Some(f)) => f.delta1 = value,
            ("rho", Some(f)) => f.rho = value,
            ("plateau", _) => {
                let k = s.plateau_index;
                let old = c.profile_time.clone();
                let shift = value - (old[k + 1] - old[k]);
                for t in c.profile_time.iter_mut().skip(k + 1) {
                    *t += shift;
                }
                for (_, sig) in &mut c.inputs {
                    if let Signal::Table { time, .. } = sig {
                        if *time == old {
                            time.clone_from(&c.profile_time);
                        }
                    }
                }
            }
            (parameter, _) => c.set_parameter(parameter, value),
        }
        c
    }

    /// Every case (one, without a sweep), with its sweep value (NaN without a sweep).
    pub fn cases(&self) -> Vec<(f64, Scenario)> {
        match &self.sweep {
            Some(s) => s.values.iter().map(|&v| (v, self.case(v))).collect(),
            None => vec![(f64::NAN, self.clone())],
        }
    }

    /// The instants in (0, stop_time] where a driven input has a corner or a jump.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut b: Vec<f64> = self
            .inputs
            .iter()
            .flat_map(|(_, s)| s.breakpoints())
            .filter(|&t| t > 0.0 && t <= self.stop_time)
            .collect();
        b.sort_by(f64::total_cmp);
        b.dedup();
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MIN: &str = "name = \"s\"\nstop_time = 2.0\noutput_interval = 0.5\n";

    #[test]
    fn unknown_keys_are_named_with_their_line() {
        for (extra, key, line) in [
            ("stop_tme = 1.0\n", "stop_tme", 4),
            ("[forcing]\nwhere = \"always\"\ndelta3 = 1.0\n", "delta3", 6),
            ("[analysis]\n\nlyapunuv = true\n", "lyapunuv", 6),
            ("[inputs]\nT_A = { offset = 288.0, sine = [] }\n", "sine", 5),
        ] {
            let e = Scenario::parse(&format!("{MIN}{extra}")).unwrap_err();
            assert!(
                e.contains(key) && e.contains(&format!("line {line}")),
                "{extra}: {e}"
            );
        }
    }

    #[test]
    fn the_integrator_is_named_or_chosen_by_the_tolerance() {
        let sc = |extra: &str| Scenario::parse(&format!("{MIN}{extra}"));
        assert_eq!(sc("").unwrap().method, None);
        assert_eq!(sc("").unwrap().integrator(), Method::Dopri5);
        assert_eq!(sc("rtol = 1e-10\n").unwrap().integrator(), Method::Dop853);
        assert_eq!(
            sc("method = \"dop853\"\n").unwrap().integrator(),
            Method::Dop853
        );
        assert_eq!(
            sc("rtol = 1e-10\nmethod = \"dopri5\"\n")
                .unwrap()
                .integrator(),
            Method::Dopri5
        );
        let e = sc("method = \"rk4\"\n").unwrap_err();
        assert!(e.contains("rk4") && e.contains("dop853"), "{e}");
    }

    #[test]
    fn every_section_reads_into_signals() {
        let sc = Scenario::parse(&format!(
            "{MIN}[parameters]\ndrive_mode = 2\n[inputs]\nv_ref = 2.0\ntau_A = {{ steps = [[1.0, 0.5]] }}\n\
             [profile]\ntime = [0.0, 1.0, 2.0]\nT_A = [288.0, 360.0, 360.0]\n\
             [forcing]\nwhere = \"always\"\ndelta2_A = 0.5\n[sweep]\nkey = \"rho\"\nlinspace = [0.0, 1.0, 3]\n"
        ))
        .unwrap();
        assert_eq!(sc.parameter("drive_mode"), Some(2.0));
        assert_eq!(sc.input("v_ref", 0.0), 2.0);
        assert_eq!(sc.input_at("tau_A", 1.5, 9.0), 0.5);
        assert_eq!(sc.input_at("T_A", 0.5, 0.0), 324.0);
        assert_eq!(sc.input_at("T_B", 0.5, 288.0), 288.0);
        assert_eq!(sc.breakpoints(), vec![1.0, 2.0]);
        let f = sc.forcing.unwrap();
        assert_eq!(
            (f.delta1, f.omega1, f.omega2, f.delta2_a),
            (10.0, 200.0, 300.0, 0.5)
        );
        let t: f64 = 0.0123;
        let want = 10.0 * (200.0 * t).sin() + 0.5 * (300.0 * t).sin();
        assert!((f.signal(true).value(t) - want).abs() < 1e-12);
        assert_eq!(sc.sweep.as_ref().unwrap().values, vec![0.0, 0.5, 1.0]);
        let cases = sc.cases();
        assert_eq!(cases.len(), 3);
        assert_eq!(cases[2].1.forcing.unwrap().rho, 1.0);
        assert!(cases[2].1.sweep.is_none());
        assert_eq!(sc.window_end, 2.0);
    }

    #[test]
    fn a_plateau_sweep_shifts_the_later_profile_points() {
        let sc = Scenario::parse(&format!(
            "{MIN}[profile]\ntime = [0.0, 1.0, 2.0, 3.0]\nT_A = [288.0, 360.0, 360.0, 288.0]\n\
             [sweep]\nkey = \"plateau\"\nplateau_index = 1\nvalues = [0.5]\n"
        ))
        .unwrap();
        let c = &sc.cases()[0].1;
        assert_eq!(c.profile_time, vec![0.0, 1.0, 1.5, 2.5]);
        assert!((c.input_at("T_A", 1.6, 0.0) - 352.8).abs() < 1e-9);
        let d = sc.case(7.0);
        assert_eq!(d.parameter("plateau"), None);
        let p = Scenario::parse(&format!("{MIN}[sweep]\nkey = \"xi\"\nvalues = [0.5]\n")).unwrap();
        assert_eq!(p.cases()[0].1.parameter("xi"), Some(0.5));
    }

    #[test]
    fn a_linspace_sweep_runs_from_first_to_last() {
        let sweep =
            |l: &str| Scenario::parse(&format!("{MIN}[sweep]\nkey = \"xi\"\nlinspace = {l}\n"));
        let values = sweep("[1.0, 3.0, 5]").unwrap().sweep.unwrap().values;
        assert_eq!(values, vec![1.0, 1.5, 2.0, 2.5, 3.0]);
        let e = sweep("[1.0, 3.0, 1]").unwrap_err();
        assert!(e.contains("count >= 2"), "{e}");
    }

    #[test]
    fn inconsistent_scenarios_are_refused() {
        for (extra, why) in [
            ("[forcing]\nwhere = \"patches\"\n", "needs [terrain]"),
            (
                "[terrain]\npatches = [[0.0, 1.0, 0.0, 1.0]]\n",
                "need [forcing]",
            ),
            (
                "[inputs]\nT_A = 1.0\n[profile]\ntime = [0.0]\nT_A = [1.0]\n",
                "both",
            ),
            (
                "[inputs]\nF_A = 1.0\n[forcing]\nwhere = \"always\"\n",
                "F_A",
            ),
            (
                "[profile]\ntime = [0.0, 0.0]\nT_A = [1.0, 2.0]\n",
                "increase",
            ),
            ("[analysis]\ntransient = 3.0\n", "transient"),
            ("[sweep]\nkey = \"rho\"\n", "values or linspace"),
            ("[forcing]\nwhere = \"sometimes\"\n", "sometimes"),
            (
                "[forcing]\nwhere = \"none\"\nvia = \"inputs\"\n",
                "via = Inputs applies to where = \"always\" only",
            ),
            ("[forcing]\nwhere = \"always\"\nvia = \"fmu\"\n", "fmu"),
        ] {
            let e = Scenario::parse(&format!("{MIN}{extra}")).unwrap_err();
            assert!(e.contains(why), "{extra}: {e}");
        }
        for via in ["inputs", "auto"] {
            let text = format!("{MIN}[forcing]\nwhere = \"always\"\nvia = \"{via}\"\n");
            let f = Scenario::parse(&text).unwrap().forcing.unwrap();
            assert_eq!(f.via == Via::Inputs, via == "inputs", "{text}");
        }
        Scenario::parse(&format!(
            "{MIN}[forcing]\nwhere = \"none\"\nvia = \"auto\"\n"
        ))
        .unwrap();
        let e =
            Scenario::parse("name = \"s\"\nstop_time = -1.0\noutput_interval = 0.5\n").unwrap_err();
        assert!(e.contains("stop_time"), "{e}");
    }
}

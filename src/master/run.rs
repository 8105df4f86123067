//! One scenario through one FMU (the robot by default): the system of the FMU, its input
//! signals and, when the forcing acts on soil patches, the terrain block; run through Model
//! Exchange or Co-Simulation; output rows, stroboscopic Poincaré samples and, on request,
//! the largest Lyapunov exponent from a twin system.
use std::time::{Duration, Instant};

use super::cs::CsSim;
use super::description::VarType;
use super::instance::Interface;
use super::loader::Fmu;
use super::me::{initialize, MeSim};
use super::record::{Recorder, Trajectory};
use super::scenario::{Forcing, Patch, Scenario, Via, Where};
use super::system::{Block, System};
use crate::integrate::{Options, Stats};
use crate::robot_fmu::{built_in_forcing_values, BUILT_IN_FORCING};
use crate::terrain::{SoilForcing, TerrainParams};

/// The soil patches as a block of the master: the forcing acts on a wheel while its contact
/// point is on a patch ([`crate::terrain::forces`], the model `Terrain.fmu` evaluates).
/// Inputs: the contact points; outputs: the soil forces F_A, F_B.
pub struct Terrain {
    pub patches: Vec<Patch>,
    pub soil: SoilForcing,
}

impl Terrain {
    pub fn on_patch(&self, x: f64, y: f64) -> bool {
        crate::terrain::on_patch(&self.patches, x, y)
    }
}

/// The robot's outputs a terrain reads, and its inputs a terrain drives.
pub const CONTACTS: [&str; 4] = ["x_contact_A", "y_contact_A", "x_contact_B", "y_contact_B"];
pub const SOIL_FORCES: [&str; 2] = ["F_A", "F_B"];

impl Block for Terrain {
    fn inputs(&self) -> &[&'static str] {
        &CONTACTS
    }
    fn outputs(&self) -> &[&'static str] {
        &SOIL_FORCES
    }
    fn eval(&mut self, t: f64, u: &[f64], y: &mut [f64]) {
        y.copy_from_slice(&crate::terrain::forces(&self.patches, &self.soil, t, u));
    }
}

/// Whether a forcing that acts all the time is applied by the FMU's built-in soil force: with
/// `via = "auto"` when the FMU declares its parameters (the robot's `delta1` .. `rho`) and
/// the inputs F_A, F_B it adds the force to. In Model Exchange that is the forcing through
/// the inputs bit for bit, without an input set per evaluation; in Co-Simulation it is exact
/// inside every step, where inputs are only ramped.
pub fn built_in_forcing(fmu: &Fmu, f: &Forcing) -> bool {
    let declares = |name: &str, causality: &str| {
        fmu.md
            .variable(name)
            .is_ok_and(|v| v.causality == causality && v.var_type == VarType::Real)
    };
    f.place == Where::Always
        && f.via == Via::Auto
        && BUILT_IN_FORCING.iter().all(|n| declares(n, "parameter"))
        && SOIL_FORCES.iter().all(|n| declares(n, "input"))
}

/// Every name `sc` uses (parameters, start values, inputs and profile columns, the recorded
/// outputs) checked against the FMU's model description, with the closest name suggested.
pub fn check_names(fmu: &Fmu, sc: &Scenario) -> Result<(), String> {
    let md = &fmu.md;
    let sections = [
        (
            "[parameters]",
            sc.parameters
                .iter()
                .map(|p| p.0.as_str())
                .collect::<Vec<_>>(),
        ),
        ("[start]", sc.start.iter().map(|p| p.0.as_str()).collect()),
        (
            "[inputs] / [profile]",
            sc.inputs.iter().map(|p| p.0.as_str()).collect(),
        ),
        (
            "outputs",
            sc.outputs.iter().flatten().map(String::as_str).collect(),
        ),
    ];
    for (section, names) in sections {
        for n in names {
            md.variable(n).map_err(|e| format!("{section}: {e}"))?;
        }
    }
    Ok(())
}

/// [`check_names`], and every value `sc` sets taken by the FMU: the scenario's system is
/// built (instantiated, set, wired) and dropped, nothing run.
pub fn check(
    fmu: &Fmu,
    terrain: Option<&Fmu>,
    sc: &Scenario,
    interface: Interface,
) -> Result<(), String> {
    check_names(fmu, sc)?;
    scenario_system_with(fmu, terrain, sc, interface).map(drop)
}

/// The component name of the FMU in a scenario's system.
pub const COMPONENT: &str = "robot";

/// The FMU of a scenario with its parameters, start values, signals and terrain, not yet
/// initialized.
pub fn scenario_system<'a>(
    fmu: &'a Fmu,
    sc: &Scenario,
    interface: Interface,
) -> Result<System<'a>, String> {
    scenario_system_with(fmu, None, sc, interface)
}

/// [`scenario_system`] with the soil patches simulated by `terrain`, a `Terrain.fmu`
/// (component `terrain`, its parameters from the scenario's `[terrain]` and `[forcing]`),
/// instead of the built-in [`Terrain`] block when given.
pub fn scenario_system_with<'a>(
    fmu: &'a Fmu,
    terrain: Option<&'a Fmu>,
    sc: &Scenario,
    interface: Interface,
) -> Result<System<'a>, String> {
    let inst = fmu.instantiate(COMPONENT, interface)?;
    for (k, v) in sc.parameters.iter().chain(&sc.start) {
        inst.set_number(k, *v)?;
    }
    let built_in = sc.forcing.is_some_and(|f| built_in_forcing(fmu, &f));
    if let Some(f) = sc.forcing.filter(|_| built_in) {
        if let Some((k, _)) = sc
            .parameters
            .iter()
            .find(|(k, _)| BUILT_IN_FORCING.contains(&k.as_str()))
        {
            return Err(format!(
                "[parameters] {k} and [forcing] where = \"always\" both set the FMU's built-in \
                 soil force (via = \"inputs\" applies the forcing through F_A, F_B)"
            ));
        }
        for (k, v) in built_in_forcing_values(&f.soil()) {
            inst.set_number(k, v)?;
        }
    }
    let mut sys = System::new();
    sys.add_fmu(inst);
    for (k, s) in &sc.inputs {
        sys.drive(&format!("{COMPONENT}.{k}"), s.clone())?;
    }
    if let Some(f) = sc.forcing {
        match f.place {
            Where::Always if built_in => {}
            Where::Always => {
                sys.drive(&format!("{COMPONENT}.F_A"), f.signal(true))?;
                sys.drive(&format!("{COMPONENT}.F_B"), f.signal(false))?;
            }
            Where::Patches => {
                match terrain {
                    None => {
                        sys.add_block(
                            "terrain",
                            Box::new(Terrain {
                                patches: sc.patches.clone(),
                                soil: f.soil(),
                            }),
                        );
                    }
                    Some(t) => {
                        let p = TerrainParams::from_patches(&sc.patches, f.soil())
                            .map_err(|e| format!("[terrain]: {e}"))?;
                        let inst = t.instantiate("terrain", interface)?;
                        for (k, v) in crate::terrain_fmu::parameter_values(&p) {
                            inst.set_number(k, v)?;
                        }
                        sys.add_fmu(inst);
                    }
                }
                for v in CONTACTS {
                    sys.connect(&format!("{COMPONENT}.{v}"), &format!("terrain.{v}"))?;
                }
                for v in SOIL_FORCES {
                    sys.connect(&format!("terrain.{v}"), &format!("{COMPONENT}.{v}"))?;
                }
            }
            Where::None => {}
        }
    }
    sys.order()?;
    Ok(sys)
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    pub interface: Interface,
    /// Scales the scenario's rtol and atol (Model Exchange).
    pub tol_factor: f64,
    /// Estimate the largest Lyapunov exponent with a twin (Model Exchange).
    pub lyapunov: bool,
    /// Largest integrator step [s] (Model Exchange).
    pub h_max: f64,
    /// Communication step [s] (Co-Simulation; None: the output interval, at most a hundredth
    /// of the period of the fastest sinusoid the scenario drives).
    pub communication_step: Option<f64>,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            interface: Interface::ModelExchange,
            tol_factor: 1.0,
            lyapunov: false,
            h_max: 2e-3,
            communication_step: None,
        }
    }
}

/// Everything a run produces.
#[derive(Debug, Clone, Default)]
pub struct Run {
    pub trajectory: Trajectory,
    /// The state names, in the FMU's order.
    pub state_names: Vec<String>,
    /// Stroboscopic samples (t, states) at k section_period in [transient, window_end].
    pub sections: Vec<(f64, Vec<f64>)>,
    /// The same at every half section period.
    pub half_sections: Vec<(f64, Vec<f64>)>,
    /// Largest Lyapunov exponent [1/s] over [transient, window_end], when asked.
    pub lyapunov: Option<f64>,
    /// ln(d / d0) of each renormalisation period, with the period's end time.
    pub lyap_log: Vec<(f64, f64)>,
    pub stats: Stats,
    /// fmi2DoStep calls (Co-Simulation).
    pub do_steps: usize,
    /// The run failed (time, reason).
    pub failed: Option<(f64, String)>,
    /// The run ended early because an FMU asked it to (time, message), e.g. a wheel lifting
    /// off with `lift_off = stop`; the trajectory ends there.
    pub stopped: Option<(f64, String)>,
    /// What the FMUs logged with fmi2Warning or worse (instance, message), in order.
    pub messages: Vec<(String, String)>,
    /// State events the Model Exchange master located.
    pub state_events: usize,
    pub wall: Duration,
}

/// Weights of the distance between two robot states [m]: radii, radial rates over OMEGA,
/// forward speed over OMEGA and the yaw rate times d over OMEGA; the position and heading
/// (x, y, Phi) do not count (a shift along the path is neutral).
pub const OMEGA: f64 = 250.0;
pub fn state_weight(name: &str) -> f64 {
    match name {
        "R_A" | "R_B" => 1.0,
        "R_A_dot" | "R_B_dot" | "v" => 1.0 / OMEGA,
        "Phi_dot" => 0.25 / OMEGA,
        _ => 0.0,
    }
}

/// The weighted distance of two states.
pub fn distance(weights: &[f64], a: &[f64], b: &[f64]) -> f64 {
    weights
        .iter()
        .zip(a.iter().zip(b))
        .map(|(w, (p, q))| (w * (p - q)).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The instants of a run: output rows, half-section instants (with whether they are full
/// sections), all in (0, stop_time].
struct Instants {
    times: Vec<f64>,
    n_out: usize,
    sections: Vec<(f64, bool)>,
}

fn instants(sc: &Scenario, with_breakpoints: bool) -> Instants {
    let p = sc.section_period;
    let n_out = (sc.stop_time / sc.output_interval * (1.0 + 1e-12)).floor() as usize;
    let mut times: Vec<f64> = (1..=n_out).map(|k| k as f64 * sc.output_interval).collect();
    let k0 = (2.0 * sc.transient / p - 1e-9).ceil().max(1.0) as usize;
    let k1 = (2.0 * sc.window_end / p + 1e-9).floor() as usize;
    let sections: Vec<(f64, bool)> = if sc.sections {
        (k0..=k1)
            .map(|k| (k as f64 * p / 2.0, k % 2 == 0))
            .collect()
    } else {
        vec![]
    };
    times.extend(sections.iter().map(|s| s.0));
    if with_breakpoints {
        times.extend(sc.breakpoints());
    }
    times.push(sc.stop_time);
    times.retain(|&t| t > 0.0 && t <= sc.stop_time * (1.0 + 1e-12));
    // Sorted; an instant listed twice is reached once (advancing to where the run is does
    // nothing but evaluate).
    times.sort_by(f64::total_cmp);
    Instants {
        times,
        n_out,
        sections,
    }
}

/// Run a scenario.
pub fn run(fmu: &Fmu, sc: &Scenario, opts: RunOptions) -> Run {
    run_with(fmu, None, sc, opts)
}

/// Run a scenario, its soil patches simulated by `terrain` (a `Terrain.fmu`) when given
/// (see [`scenario_system_with`]).
pub fn run_with(fmu: &Fmu, terrain: Option<&Fmu>, sc: &Scenario, opts: RunOptions) -> Run {
    let wall = Instant::now();
    let mut out = Run::default();
    if let Err(e) = run_into(fmu, terrain, sc, opts, &mut out) {
        out.failed = Some((out.trajectory.rows.last().map_or(0.0, |r| r[0]), e));
    }
    out.wall = wall.elapsed();
    out
}

/// The messages every FMU of `sys` logged with fmi2Warning or worse.
fn messages(sys: &super::system::System) -> Vec<(String, String)> {
    sys.fmus()
        .flat_map(|i| i.messages().into_iter().map(|m| (i.name.clone(), m.1)))
        .collect()
}

fn options(sc: &Scenario, opts: &RunOptions) -> Options {
    Options {
        rtol: sc.rtol * opts.tol_factor,
        atol: sc.atol * opts.tol_factor,
        h_init: 1e-5,
        h_max: opts.h_max,
        method: sc.method,
        ..Options::default()
    }
}

fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(1.0)
}

/// The output interval, at most a hundredth of the period of the fastest sinusoid the
/// master drives: the inputs' and the forcing's, unless the FMU applies the forcing itself
/// (`built_in`, [`built_in_forcing`]: exact inside its steps).
pub fn default_communication_step(sc: &Scenario, built_in: bool) -> f64 {
    let w = sc
        .inputs
        .iter()
        .map(|(_, s)| s.max_omega())
        .chain(
            sc.forcing
                .filter(|_| !built_in)
                .map(|f| f.signal(true).max_omega().max(f.signal(false).max_omega())),
        )
        .fold(0.0, f64::max);
    if w > 0.0 {
        sc.output_interval
            .min(2.0 * std::f64::consts::PI / w / 100.0)
    } else {
        sc.output_interval
    }
}

/// The scenario with its asymmetry turned into a start value of R_A: the radius the FMU
/// initializes to (a first instance, initialized and freed) plus the asymmetry. The same
/// for both interfaces (R_A is a state with initial="exact").
pub(super) fn with_asymmetry(
    fmu: &Fmu,
    terrain: Option<&Fmu>,
    sc: &Scenario,
    interface: Interface,
) -> Result<Scenario, String> {
    let mut sys = scenario_system_with(fmu, terrain, sc, interface)?;
    initialize(&mut sys, 0.0, sc.stop_time, None)?;
    let r0 = sys.value(0.0, &format!("{COMPONENT}.R_A"))?;
    for i in sys.fmus() {
        i.terminate().map_err(|e| e.to_string())?;
    }
    let mut c = sc.clone();
    c.start.retain(|(k, _)| k != "R_A");
    c.start.push(("R_A".into(), r0 + sc.asymmetry));
    c.asymmetry = 0.0;
    Ok(c)
}

fn run_into(
    fmu: &Fmu,
    terrain: Option<&Fmu>,
    sc: &Scenario,
    opts: RunOptions,
    out: &mut Run,
) -> Result<(), String> {
    let shifted;
    let sc = if sc.asymmetry != 0.0 {
        shifted = with_asymmetry(fmu, terrain, sc, opts.interface)?;
        &shifted
    } else {
        sc
    };
    let md = &fmu.md;
    out.state_names = md
        .states()
        .iter()
        .map(|&k| md.variables[k].name.clone())
        .collect();
    let weights: Vec<f64> = out.state_names.iter().map(|n| state_weight(n)).collect();
    let mut sys = scenario_system_with(fmu, terrain, sc, opts.interface)?;
    let cs = opts.interface == Interface::CoSimulation;
    initialize(&mut sys, 0.0, sc.stop_time, cs.then_some(sc.rtol))?;
    let mut rec = match &sc.outputs {
        Some(names) => Recorder::with(
            names
                .iter()
                .map(|n| (n.clone(), format!("{COMPONENT}.{n}")))
                .collect(),
        ),
        None => Recorder::all(&sys),
    };
    let plan = instants(sc, cs);
    if cs {
        if opts.lyapunov {
            return Err("the Lyapunov estimate needs Model Exchange".into());
        }
        let h = opts.communication_step.unwrap_or_else(|| {
            default_communication_step(sc, sc.forcing.is_some_and(|f| built_in_forcing(fmu, &f)))
        });
        let mut sim = CsSim::new(sys, 0.0);
        rec.sample(&mut sim.sys, 0.0)?;
        let mut next_out = 1;
        let mut sec = plan.sections.iter().peekable();
        let states: Vec<String> = out
            .state_names
            .iter()
            .map(|n| format!("{COMPONENT}.{n}"))
            .collect();
        let result = (|| -> Result<(), String> {
            for &t in &plan.times {
                sim.advance_to(t, h)?;
                if let Some((ts, _)) = sim.stopped {
                    rec.sample(&mut sim.sys, ts)?;
                    break;
                }
                if sec.peek().is_some_and(|s| same_time(s.0, t)) {
                    let full = sec.next().is_some_and(|s| s.1);
                    let x = states
                        .iter()
                        .map(|p| sim.sys.value(t, p))
                        .collect::<Result<Vec<f64>, _>>()?;
                    if full {
                        out.sections.push((t, x.clone()));
                    }
                    out.half_sections.push((t, x));
                }
                if next_out <= plan.n_out && same_time(next_out as f64 * sc.output_interval, t) {
                    next_out += 1;
                    rec.sample(&mut sim.sys, t)?;
                }
            }
            Ok(())
        })();
        out.do_steps = sim.steps;
        out.trajectory = std::mem::take(&mut rec.trajectory);
        out.stopped = sim.stopped.clone();
        out.messages = messages(&sim.sys);
        result?;
        for i in sim.sys.fmus() {
            i.terminate().map_err(|e| e.to_string())?;
        }
        return Ok(());
    }
    let mut sim = MeSim::new(sys, 0.0, sc.stop_time, options(sc, &opts))?;
    rec.sample(&mut sim.sys, 0.0)?;
    let mut twin = if opts.lyapunov {
        let mut s = scenario_system_with(fmu, terrain, sc, Interface::ModelExchange)?;
        initialize(&mut s, 0.0, sc.stop_time, None)?;
        Some(MeSim::new(s, 0.0, sc.stop_time, options(sc, &opts))?)
    } else {
        None
    };
    let mut twin_started = false;
    let (mut lyap_sum, mut lyap_time) = (0.0, 0.0);
    let d0 = sc.lyapunov_d0;
    let neutral: Vec<bool> = weights.iter().map(|&w| w == 0.0).collect();
    let mut next_out = 1;
    let mut sec = plan.sections.iter().peekable();
    let result = (|| -> Result<(), String> {
        for &t in &plan.times {
            sim.advance_to(t)?;
            if sim.stopped.is_some() {
                rec.sample(&mut sim.sys, sim.t)?;
                break;
            }
            if let Some(tw) = twin.as_mut().filter(|_| twin_started) {
                tw.advance_to(t)
                    .map_err(|e| format!("the Lyapunov twin: {e}"))?;
            }
            if sec.peek().is_some_and(|s| same_time(s.0, t)) {
                let full = sec.next().is_some_and(|s| s.1);
                out.half_sections.push((t, sim.x.clone()));
                if full {
                    out.sections.push((t, sim.x.clone()));
                    if let Some(tw) = twin.as_mut() {
                        let x = &sim.x;
                        let mut y = tw.x.clone();
                        if !twin_started {
                            // The twin starts here, d0 away in R_A.
                            y.copy_from_slice(x);
                            let k = out.state_names.iter().position(|n| n == "R_A").unwrap_or(0);
                            y[k] += d0;
                            tw.t = t;
                            twin_started = true;
                        } else {
                            let d = distance(&weights, x, &y);
                            lyap_sum += (d / d0).ln();
                            out.lyap_log.push((t, (d / d0).ln()));
                            lyap_time += sc.section_period;
                            // Back to distance d0 along the current separation; the neutral
                            // coordinates follow the reference.
                            for i in 0..y.len() {
                                y[i] = if neutral[i] {
                                    x[i]
                                } else {
                                    x[i] + (y[i] - x[i]) * d0 / d.max(1e-300)
                                };
                            }
                        }
                        tw.set_states(&y);
                        tw.refresh()
                            .map_err(|e| format!("the Lyapunov twin: {e}"))?;
                    }
                }
            }
            if next_out <= plan.n_out && same_time(next_out as f64 * sc.output_interval, t) {
                next_out += 1;
                rec.sample(&mut sim.sys, t)?;
            }
        }
        Ok(())
    })();
    out.stats = sim.stats();
    out.stopped = sim.stopped.clone();
    out.messages = messages(&sim.sys);
    out.state_events = sim.state_events;
    if lyap_time > 0.0 {
        out.lyapunov = Some(lyap_sum / lyap_time);
    }
    out.trajectory = std::mem::take(&mut rec.trajectory);
    result?;
    for i in sim.sys.fmus() {
        i.terminate().map_err(|e| e.to_string())?;
    }
    if let Some(tw) = &twin {
        for i in tw.sys.fmus() {
            i.terminate().map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sc(extra: &str) -> Scenario {
        Scenario::parse(&format!(
            "name = \"s\"\nstop_time = 1.0\noutput_interval = 0.01\n{extra}"
        ))
        .unwrap()
    }

    #[test]
    fn the_communication_step_resolves_the_fastest_sinusoid() {
        assert_eq!(default_communication_step(&sc(""), false), 0.01);
        let forced = sc("[forcing]\nwhere = \"always\"\n");
        let want = 2.0 * std::f64::consts::PI / 300.0 / 100.0;
        assert!((default_communication_step(&forced, false) - want).abs() < 1e-15);
        // A forcing the FMU applies itself leaves the output interval.
        assert_eq!(default_communication_step(&forced, true), 0.01);
        let input = sc("[inputs]\nT_A = { offset = 300.0, sines = [[1.0, 5000.0, 0.0]] }\n");
        let want = 2.0 * std::f64::consts::PI / 5000.0 / 100.0;
        assert!((default_communication_step(&input, true) - want).abs() < 1e-15);
        // Slow sinusoids leave the output interval.
        let slow = sc("[inputs]\nT_A = { offset = 300.0, sines = [[1.0, 1.0, 0.0]] }\n");
        assert_eq!(default_communication_step(&slow, false), 0.01);
    }

    #[test]
    fn instants_hold_outputs_sections_and_corners() {
        let s = sc(
            "[profile]\ntime = [0.0, 0.123, 1.0]\nT_A = [300.0, 310.0, 310.0]\n\
                    [analysis]\ntransient = 0.5\nsection_period = 0.2\n",
        );
        let me = instants(&s, false);
        let cs = instants(&s, true);
        assert_eq!(me.n_out, 100);
        assert!(!me.times.contains(&0.123) && cs.times.contains(&0.123));
        let secs: Vec<(f64, bool)> = me.sections.clone();
        assert_eq!(secs.len(), 6);
        assert!((secs[0].0 - 0.5).abs() < 1e-12 && !secs[0].1);
        assert!((secs[1].0 - 0.6).abs() < 1e-12 && secs[1].1);
        assert_eq!(*me.times.last().unwrap(), 1.0);
        assert!(me.times.windows(2).all(|w| w[0] <= w[1]));
        assert!(instants(&sc(""), false).sections.is_empty());
    }

    #[test]
    fn the_distance_weighs_radii_and_rates_not_position() {
        let names = [
            "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
        ];
        let w: Vec<f64> = names.iter().map(|n| state_weight(n)).collect();
        let a = [0.0; 9];
        let mut b = [0.0; 9];
        b[0] = 5.0;
        b[2] = 1.0;
        assert_eq!(distance(&w, &a, &b), 0.0);
        b[3] = 3e-3;
        b[4] = 4e-3;
        assert!((distance(&w, &a, &b) - 5e-3).abs() < 1e-15);
        b[7] = OMEGA;
        assert!((distance(&w, &a, &b) - (25e-6_f64 + 1.0).sqrt()).abs() < 1e-12);
        b[6] = OMEGA;
        assert!((distance(&w, &a, &b) - (25e-6_f64 + 1.0 + 0.0625).sqrt()).abs() < 1e-12);
    }
}

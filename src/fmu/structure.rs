//! The sparsity of a model's Jacobian, for `ModelStructure`: which states and inputs each
//! derivative and output depends on, found with exact dual-number derivatives at sample points.
use super::table::{Access, At, FmuModel};
use crate::model::ModelError;

/// Per unknown value reference: the known value references it depends on, each with a flag
/// "the partial derivative is exactly 1 at every sample point" (dependenciesKind constant).
pub type DependencyTable = Vec<(u32, Vec<(u32, bool)>)>;

/// The dependencies of unknown `vr` in `table`, if it is one of its unknowns.
pub fn deps_of(table: &DependencyTable, vr: u32) -> Option<&[(u32, bool)]> {
    table
        .iter()
        .find(|(u, _)| *u == vr)
        .map(|(_, l)| l.as_slice())
}

/// The value references (table positions) of the variables whose access `keep` accepts.
fn value_references<M: FmuModel>(keep: impl Fn(&Access<M>) -> bool) -> Vec<u32> {
    M::info()
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| keep(&v.access))
        .map(|(i, _)| i as u32)
        .collect()
}

/// Dependencies of the derivatives and exact outputs on the states and inputs: the union of
/// the nonzero partial derivatives over the model's structure samples, and of the model's
/// declared dependencies ([`FmuModel::declared_dependencies`]).
pub fn dependencies<M: FmuModel>() -> Result<DependencyTable, ModelError> {
    let info = M::info();
    let knowns: Vec<(u32, Access<M>)> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.access, Access::State(_) | Access::Input(_)))
        .map(|(i, v)| (i as u32, v.access))
        .collect();
    let unknowns = value_references::<M>(|a| {
        matches!(
            a,
            Access::Derivative(_) | Access::Output { .. } | Access::Costly { .. }
        )
    });
    let mut nonzero = vec![vec![false; knowns.len()]; unknowns.len()];
    let mut unit = vec![vec![true; knowns.len()]; unknowns.len()];
    let disc = vec![0.0; info.nd];
    for sample in M::structure_samples()? {
        let model = M::build(&sample.params)?;
        let mut disc = disc.clone();
        model.start_discrete(&mut disc);
        for (x, u) in &sample.points {
            let at = At {
                t: 0.0,
                x,
                u,
                disc: &disc,
            };
            for (k, (_, acc)) in knowns.iter().enumerate() {
                let mut sx = vec![0.0; info.nx];
                let mut su = vec![0.0; info.nu];
                match *acc {
                    Access::State(i) => sx[i] = 1.0,
                    Access::Input(i) => su[i] = 1.0,
                    _ => unreachable!("knowns are states and inputs"),
                }
                let point = model.eval_dual(&at, &sx, &su);
                for (j, &uvr) in unknowns.iter().enumerate() {
                    let e = match info.variables[uvr as usize].access {
                        Access::Derivative(i) => M::dual_derivative(&point, i),
                        Access::Output { exact, .. } => exact(&point).eps,
                        Access::Costly { exact, .. } => exact(&model, &at, &sx, &su),
                        _ => unreachable!("unknowns are derivatives and exact outputs"),
                    };
                    if e != 0.0 {
                        nonzero[j][k] = true;
                    }
                    if e != 1.0 {
                        unit[j][k] = false;
                    }
                }
            }
        }
    }
    for (unknown, on) in M::declared_dependencies() {
        let j = unknowns
            .iter()
            .position(|&vr| info.variables[vr as usize].name == *unknown)
            .unwrap_or_else(|| panic!("declared dependency: {unknown} is no output or derivative"));
        for known in *on {
            match knowns
                .iter()
                .position(|(vr, _)| info.variables[*vr as usize].name == *known)
            {
                Some(k) => {
                    nonzero[j][k] = true;
                    unit[j][k] = false;
                }
                // A parameter: a known of Initialization Mode only (initial_dependencies).
                None => assert!(
                    !declared_parameters::<M>(known).is_empty(),
                    "declared dependency: {known} is no state, input, parameter or array"
                ),
            }
        }
    }
    Ok(unknowns
        .iter()
        .enumerate()
        .map(|(j, &uvr)| {
            let deps = knowns
                .iter()
                .enumerate()
                .filter(|(k, _)| nonzero[j][*k])
                .map(|(k, (kvr, _))| (*kvr, unit[j][k]))
                .collect();
            (uvr, deps)
        })
        .collect())
}

/// Dependencies of the initial unknowns (outputs, calculated parameters, state derivatives,
/// discrete outputs) on the knowns of Initialization Mode: the states and inputs (as in
/// [`dependencies`]) and the parameters. A parameter counts when changing it alone changes
/// the unknown at some sample point (each real parameter nudged by a relative 1e-6, each
/// integer parameter set to the neighbouring values the model accepts), or when the model
/// declares it ([`FmuModel::declared_dependencies`] may name parameters and arrays: a
/// dependency through a discontinuity or on a later segment of a profile of time). Values
/// are compared bit for bit, so an unknown the parameter does not enter is never listed. The
/// layer's count of held inputs depends on nothing. Ordered by value reference.
pub fn initial_dependencies<M: FmuModel>() -> Result<DependencyTable, ModelError> {
    let info = M::info();
    let jacobian = dependencies::<M>()?;
    let unknowns = value_references::<M>(|a| {
        matches!(
            a,
            Access::Derivative(_)
                | Access::Output { .. }
                | Access::Costly { .. }
                | Access::Calculated(_)
                | Access::Discrete(_)
                | Access::InputsHeld
        )
    });
    let params =
        value_references::<M>(|a| matches!(a, Access::Param { .. } | Access::Integer { .. }));
    // The parameter sets and points to probe: the structure samples (two points each), or
    // the defaults where the model has none.
    let d = super::Defaults::<M>::new()?;
    let mut probes: Vec<(M::Params, Vec<Point>)> = M::structure_samples()?
        .into_iter()
        .map(|s| (s.params, s.points.into_iter().take(2).collect()))
        .collect();
    if probes.is_empty() {
        probes.push((d.params, vec![(d.x.clone(), d.u.clone())]));
    }
    let mut on_param = vec![vec![false; params.len()]; unknowns.len()];
    for (base, points) in &probes {
        let Ok(model) = M::build(base) else { continue };
        for (x, u) in points {
            let reference = unknown_values::<M>(&model, &unknowns, x, u);
            for (k, &pvr) in params.iter().enumerate() {
                for p in nudged::<M>(base, &info.variables[pvr as usize]) {
                    let Ok(m) = M::build(&p) else { continue };
                    let values = unknown_values::<M>(&m, &unknowns, x, u);
                    for (j, (a, b)) in reference.iter().zip(&values).enumerate() {
                        if a.to_bits() != b.to_bits() {
                            on_param[j][k] = true;
                        }
                    }
                }
            }
        }
    }
    for (unknown, on) in M::declared_dependencies() {
        let Some(j) = unknowns
            .iter()
            .position(|&vr| info.variables[vr as usize].name == *unknown)
        else {
            continue;
        };
        for known in *on {
            for vr in declared_parameters::<M>(known) {
                if let Some(k) = params.iter().position(|&p| p == vr) {
                    on_param[j][k] = true;
                }
            }
        }
    }
    Ok(unknowns
        .iter()
        .enumerate()
        .map(|(j, &uvr)| {
            let mut deps: Vec<(u32, bool)> = deps_of(&jacobian, uvr)
                .map(<[_]>::to_vec)
                .unwrap_or_default();
            deps.extend(
                params
                    .iter()
                    .enumerate()
                    .filter(|(k, _)| on_param[j][*k])
                    .map(|(_, &pvr)| (pvr, false)),
            );
            deps.sort_by_key(|(vr, _)| *vr);
            (uvr, deps)
        })
        .collect())
}

/// The parameters a declared dependency names: a parameter, or every element of an array
/// (`ModelInfo::arrays`) by the array's name.
fn declared_parameters<M: FmuModel>(name: &str) -> Vec<u32> {
    let info = M::info();
    let param = |vr: usize| {
        matches!(
            info.variables[vr].access,
            Access::Param { .. } | Access::Integer { .. }
        )
    };
    if let Some(g) = info.arrays.iter().find(|g| g.name == name) {
        return (0..g.len).map(|k| g.element(k)).collect();
    }
    info.vr_of(name)
        .filter(|&vr| param(vr as usize))
        .into_iter()
        .collect()
}

/// A sample point: states and inputs.
type Point = (Vec<f64>, Vec<f64>);

/// A probe time away from 0, where a forcing sin(omega t + rho) with rho = 0 vanishes.
const PROBE_TIME: f64 = 0.123;

/// The values of `unknowns` for `model` at (x, u) (NaN where the model cannot evaluate).
fn unknown_values<M: FmuModel>(model: &M, unknowns: &[u32], x: &[f64], u: &[f64]) -> Vec<f64> {
    let info = M::info();
    let mut disc = vec![0.0; info.nd];
    model.start_discrete(&mut disc);
    let at = At {
        t: PROBE_TIME,
        x,
        u,
        disc: &disc,
    };
    let mut dx = vec![0.0; info.nx];
    let derived = model.derivatives(&at, &mut dx).ok();
    let outputs = derived.as_ref().map(|d| model.outputs(&at, d));
    let costly = derived
        .as_ref()
        .and_then(|d| model.costly_outputs(&at, d).ok());
    unknowns
        .iter()
        .map(|&vr| match info.variables[vr as usize].access {
            Access::Derivative(i) if derived.is_some() => dx[i],
            Access::Output { get, .. } => outputs.as_ref().map_or(f64::NAN, get),
            Access::Costly { get, .. } => costly.as_ref().map_or(f64::NAN, get),
            Access::Calculated(f) => f(model),
            Access::Discrete(i) => disc[i],
            _ => f64::NAN,
        })
        .collect()
}

/// `base` with parameter `v` moved a little: a real one by a relative 1e-6 (or 1e-6 from 0),
/// an integer one to each neighbouring value its setter accepts.
fn nudged<M: FmuModel>(base: &M::Params, v: &super::Variable<M>) -> Vec<M::Params> {
    match v.access {
        Access::Param { get, set } => {
            let x = get(base);
            let y = if x == 0.0 { 1e-6 } else { x * (1.0 + 1e-6) };
            let y = if v.in_bounds(y) { y } else { x * (1.0 - 1e-6) };
            let mut p = *base;
            set(&mut p, y);
            vec![p]
        }
        Access::Integer { get, set, .. } => {
            let x = get(base);
            [x - 1, x + 1]
                .into_iter()
                .filter_map(|y| {
                    let mut p = *base;
                    set(&mut p, y).ok().map(|_| p)
                })
                .collect()
        }
        _ => Vec::new(),
    }
}

//! The sparsity of a model's Jacobian, for `ModelStructure`: which states and inputs each
//! derivative and output depends on, found with exact dual-number derivatives at sample points.
use super::table::{Access, At, FmuModel};
use crate::model::ModelError;

/// Per unknown value reference: the known value references it depends on, each with a flag
/// "the partial derivative is exactly 1 at every sample point" (dependenciesKind constant).
pub type DependencyTable = Vec<(u32, Vec<(u32, bool)>)>;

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
    let unknowns: Vec<u32> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            matches!(
                v.access,
                Access::Derivative(_) | Access::Output { .. } | Access::Costly { .. }
            )
        })
        .map(|(i, _)| i as u32)
        .collect();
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
            let k = knowns
                .iter()
                .position(|(vr, _)| info.variables[*vr as usize].name == *known)
                .unwrap_or_else(|| panic!("declared dependency: {known} is no state or input"));
            nonzero[j][k] = true;
            unit[j][k] = false;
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

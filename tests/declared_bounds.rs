//! Declared bounds mean what they say: for every FMU, every real input and parameter accepts
//! exactly the values its `min`/`max` in the model description allow (one value at a time,
//! the others at their defaults). An input is judged by the model's `check_inputs`, a
//! parameter by the model's own validation (`build`); a value the XML allows but the model
//! refuses, or the other way round, is a defect an importer cannot see coming. The one
//! exception is a relation between parameters (2 M < m_W, T_open < T_close, x_min < x_max of
//! a patch): no bound of one variable can say it, so a refusal that names the other
//! parameter of the relation is the model telling the truth.
use origami_robot::fmu::{Access, Defaults, FmuModel, Variable};
use origami_robot::heater_fmu::HeaterFmu;
use origami_robot::robot_fmu::RobotFmu;
use origami_robot::steering_fmu::SteeringFmu;
use origami_robot::terrain_fmu::TerrainFmu;

/// The next representable value beyond a bound (`f64::next_up` / `next_down`, which the
/// crate's minimum Rust version lacks).
fn beyond(bound: f64, up: bool) -> f64 {
    if bound == 0.0 {
        let tiny = f64::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let bits = bound.to_bits();
    // Away from zero is +1 on the bits, towards zero -1.
    let away = (bound > 0.0) == up;
    f64::from_bits(if away { bits + 1 } else { bits - 1 })
}

/// Whether the model takes `value` for `v` (the other values at their defaults).
fn accepted<M: FmuModel>(d: &Defaults<M>, v: &Variable<M>, value: f64) -> Result<(), String> {
    // What the FMI layer refuses before the model sees it (fmi2SetReal, state blobs).
    if !value.is_finite() || !v.in_bounds(value) {
        return Err("outside the declared range".into());
    }
    match v.access {
        Access::Input(i) => {
            let mut u = d.u.clone();
            u[i] = value;
            M::check_inputs(&u).map_err(|e| e.to_string())
        }
        Access::Param { set, .. } => {
            let mut p = d.params;
            set(&mut p, value);
            M::build(&p).map(|_| ()).map_err(|e| e.to_string())
        }
        _ => unreachable!("only inputs and real parameters are probed"),
    }
}

/// Every mismatch between the declared and the enforced range of `M`'s inputs and real
/// parameters.
fn mismatches<M: FmuModel>() -> Vec<String> {
    let d = Defaults::<M>::new().expect("defaults");
    let id = M::info().identifier;
    let mut found = Vec::new();
    let mut check = |v: &Variable<M>, value: f64, want: bool, what: &str| {
        let got = accepted(&d, v, value);
        let relation = got
            .as_ref()
            .is_err_and(|e| names_another_parameter::<M>(e, v.name));
        if got.is_ok() != want && !(want && relation) {
            found.push(format!(
                "{id}.{} = {value:?} ({what}): declared {}, model says {:?}",
                v.name,
                if want { "valid" } else { "invalid" },
                got
            ));
        }
    };
    for v in M::info().variables {
        if !matches!(v.access, Access::Input(_) | Access::Param { .. }) {
            continue;
        }
        match v.min {
            Some(m) => {
                check(v, m, true, "the declared min");
                check(v, beyond(m, false), false, "just below min");
            }
            None => check(v, -1e300, true, "no min declared"),
        }
        match v.max {
            Some(m) => {
                check(v, m, true, "the declared max");
                check(v, beyond(m, true), false, "just above max");
            }
            None => check(v, 1e300, true, "no max declared"),
        }
        check(v, f64::NAN, false, "NaN");
        check(v, f64::INFINITY, false, "infinity");
    }
    found
}

/// Whether a refusal of `name`'s value names another parameter of the table (a relation).
fn names_another_parameter<M: FmuModel>(message: &str, name: &str) -> bool {
    let word = |w: &str| {
        message.match_indices(w).any(|(i, _)| {
            let before = message[..i].chars().next_back();
            let after = message[i + w.len()..].chars().next();
            let edge = |c: Option<char>| c.map_or(true, |c| !(c.is_alphanumeric() || c == '_'));
            edge(before) && edge(after)
        })
    };
    let base = |n: &str| n.split('[').next().unwrap_or(n).to_string();
    M::info()
        .variables
        .iter()
        .filter(|v| matches!(v.access, Access::Param { .. } | Access::Integer { .. }))
        .map(|v| base(v.name))
        .any(|n| n != base(name) && word(&n))
        || message.contains("of the same patch")
}

#[test]
fn every_declared_range_is_the_enforced_range() {
    let mut all = mismatches::<RobotFmu>();
    all.extend(mismatches::<HeaterFmu>());
    all.extend(mismatches::<SteeringFmu>());
    all.extend(mismatches::<TerrainFmu>());
    assert!(
        all.is_empty(),
        "{} mismatches:\n{}",
        all.len(),
        all.join("\n")
    );
}

#[test]
fn the_probes_are_the_neighbours_of_the_bounds() {
    for b in [0.0, 1.0, -1.0, 288.15, -100.0, 1e-300, f64::MIN_POSITIVE] {
        let (lo, hi) = (beyond(b, false), beyond(b, true));
        assert!(lo < b && b < hi, "{lo} < {b} < {hi}");
        // One ulp: stepping back lands on the bound again.
        assert_eq!(beyond(lo, true), b, "{b}");
        assert_eq!(beyond(hi, false), b, "{b}");
    }
}

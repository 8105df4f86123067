//! Table entries written once for every model: an output whose one formula serves GetReal
//! (on the model's f64 outputs) and the exact directional derivatives (on its dual point,
//! which holds the same outputs on dual numbers in a field `outputs`), and a real parameter
//! that is a field of the model's parameter record.

/// `table_output!(Outputs, DualPoint, "name", "unit", "description", |o| o.field)`.
#[macro_export]
macro_rules! table_output {
    ($outputs:ty, $dual:ty, $name:literal, $unit:literal, $desc:literal, |$o:ident| $get:expr) => {
        $crate::fmu::Variable::new(
            $name,
            $unit,
            $desc,
            $crate::fmu::Access::Output {
                get: |$o: &$outputs| $get,
                exact: |p: &$dual| {
                    let $o = &p.outputs;
                    $get
                },
            },
        )
    };
}

/// `table_param!(Params, "name", "unit", "description", field.path)`.
#[macro_export]
macro_rules! table_param {
    ($params:ty, $name:literal, $unit:literal, $desc:literal, $($field:ident).+) => {
        $crate::fmu::Variable::new(
            $name,
            $unit,
            $desc,
            $crate::fmu::Access::Param {
                get: |p: &$params| p.$($field).+,
                set: |p: &mut $params, v: f64| p.$($field).+ = v,
            },
        )
    };
}

/// `table_invalid_inputs!(Params, field.path)`: the `invalid_inputs` parameter
/// ([`crate::fmu::InvalidInputs`]) of an FMU whose parameters keep it at `field.path`.
#[macro_export]
macro_rules! table_invalid_inputs {
    ($params:ty, $($field:ident).+) => {
        $crate::fmu::Variable::new(
            $crate::fmu::INVALID_INPUTS_NAME,
            "",
            $crate::fmu::INVALID_INPUTS_DESCRIPTION,
            $crate::fmu::Access::Integer {
                get: |p: &$params| p.$($field).+ as i32,
                set: |p: &mut $params, v: i32| {
                    p.$($field).+ = $crate::fmu::InvalidInputs::from_int(v)
                        .ok_or($crate::fmu::INVALID_INPUTS_CODES)?;
                    Ok(())
                },
                enumeration: Some("InvalidInputs"),
            },
        )
    };
}

/// `table_max_steps!(Params, field.path)`: the `max_steps` parameter ([`crate::fmu::Policy`])
/// of an FMU whose parameters keep it at `field.path` (a `u32`, at least 1).
#[macro_export]
macro_rules! table_max_steps {
    ($params:ty, $($field:ident).+) => {
        $crate::fmu::Variable::new(
            $crate::fmu::MAX_STEPS_NAME,
            "",
            "Most internal steps (accepted, rejected or discarded trials of the embedded solver, \
             and time events) one DoStep may take; a step that needs more stops with fmi2Discard \
             at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow",
            $crate::fmu::Access::Integer {
                get: |p: &$params| p.$($field).+ as i32,
                set: |p: &mut $params, v: i32| {
                    if v >= 1 {
                        p.$($field).+ = v as u32;
                        Ok(())
                    } else {
                        Err("must be at least 1".to_string())
                    }
                },
                enumeration: None,
            },
        )
    };
}

/// `table_inputs_held!()`: the output counting the input values held so far under
/// `invalid_inputs = hold` (kept by the FMI layer, not the model).
#[macro_export]
macro_rules! table_inputs_held {
    () => {
        $crate::fmu::Variable::new(
            $crate::fmu::INPUTS_HELD_NAME,
            "",
            "Input values held so far under invalid_inputs = hold (a value that could not be \
             used, replaced by the input's previous one): a master can watch it for stale \
             inputs",
            $crate::fmu::Access::InputsHeld,
        )
    };
}

/// `table_count!(Params, "name", "description", MAX, field.path)`: an integer parameter in
/// 1 ..= MAX stored as a `usize` at `field.path` (how many entries of a fixed-size array are
/// used).
#[macro_export]
macro_rules! table_count {
    ($params:ty, $name:literal, $desc:literal, $max:expr, $($field:ident).+) => {
        $crate::fmu::Variable::new(
            $name,
            "",
            $desc,
            $crate::fmu::Access::Integer {
                get: |p: &$params| p.$($field).+ as i32,
                set: |p: &mut $params, v: i32| {
                    if (1..=$max as i32).contains(&v) {
                        p.$($field).+ = v as usize;
                        Ok(())
                    } else {
                        Err(format!("must be in 1 .. {}", $max))
                    }
                },
                enumeration: None,
            },
        )
    };
}

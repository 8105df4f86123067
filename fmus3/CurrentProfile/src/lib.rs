//! `CurrentProfile.so` of the FMI 3.0 FMU (built as `libCurrentProfile3.so`): the FMI 3.0 functions of
//! Model Exchange and Co-Simulation (the model, the variable table and the FMI layers are in
//! the `origami_robot` crate).
#![allow(non_snake_case)]
origami_robot::fmi3_functions!(
    #[no_mangle]
    origami_robot::profile_fmu::ProfileFmu
);

//! `CurrentProfile.so`: the 44 FMI 2.0 functions of the heater-current profile (the model, the variable table
//! and the FMI layer are in the `origami_robot` crate).
#![allow(non_snake_case)]
origami_robot::fmi2_functions!(
    #[no_mangle]
    origami_robot::profile_fmu::ProfileFmu
);

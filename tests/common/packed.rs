//! The packed robot FMU and scenario runs through the crate's master, for the tests that
//! load the FMU as an importer does.
use std::path::PathBuf;

use origami_robot::master::{self, Fmu, Interface, RunOptions, Scenario};

/// Pack the robot FMU into `target/<folder>/` (one folder per test binary, so that
/// concurrent test binaries never share a file) and return its path.
pub fn pack(folder: &str) -> PathBuf {
    let dir = origami_robot::packaging::default_fmu_dir()
        .expect("target dir")
        .with_file_name(folder);
    origami_robot::packaging::build_fmu::<origami_robot::robot_fmu::RobotFmu>(&dir)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Run a scenario through `interface`; a failed run fails the test.
pub fn run_ok(fmu: &Fmu, sc: &Scenario, interface: Interface) -> master::Run {
    let r = master::run(
        fmu,
        sc,
        RunOptions {
            interface,
            ..RunOptions::default()
        },
    );
    assert!(r.failed.is_none(), "{:?}", r.failed);
    r
}

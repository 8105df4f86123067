//! What the blob fuzz targets do with their bytes, shared with `tests/fuzz_regressions.rs`
//! (which replays every input the fuzzer found): restore the bytes as a serialized FMU state
//! into a fresh Co-Simulation instance and step it once. Returns the statuses of the calls;
//! a panic inside the FMU would come back as fmi2Fatal (and abort the fuzzer).
#![allow(dead_code)]
use origami_robot::fmu::FmuModel;
use std::ffi::CString;
use std::ptr::{null, null_mut};

pub mod robot2 {
    origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);
}
pub mod steering2 {
    origami_robot::fmi2_functions!(origami_robot::steering_fmu::SteeringFmu);
}
pub mod robot3 {
    origami_robot::fmi3_functions!(origami_robot::robot_fmu::RobotFmu);
}

/// FNV-1a 32, the blobs' checksum.
fn fnv1a_32(bytes: &[u8]) -> u32 {
    bytes.iter().fold(0x811c_9dc5, |h, &b| {
        (h ^ u32::from(b)).wrapping_mul(0x0100_0193)
    })
}

/// The blob a fuzz input stands for: a mode byte, then the bytes; with an odd mode byte the
/// size field and the checksum are made right, so that the fuzzer reaches the checks of the
/// values behind them.
pub fn blob(data: &[u8]) -> Vec<u8> {
    let Some((&mode, rest)) = data.split_first() else {
        return Vec::new();
    };
    let mut b = rest.to_vec();
    if mode & 1 == 1 && b.len() >= 20 {
        let size = (b.len() + 4) as u64;
        b[12..20].copy_from_slice(&size.to_le_bytes());
        let sum = fnv1a_32(&b);
        b.extend_from_slice(&sum.to_le_bytes());
    }
    b
}

macro_rules! restore_and_step {
    ($m:ident, $model:ty, $data:expr) => {{
        use origami_robot::fmi2::types::*;
        let name = CString::new("fuzz").unwrap();
        let guid = CString::new(<$model>::info().guid).unwrap();
        let mut statuses = Vec::new();
        unsafe {
            let c = $m::fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                null(),
                0,
                0,
            );
            assert!(!c.is_null());
            let mut s = null_mut();
            let st = $m::fmi2DeSerializeFMUstate(
                c,
                $data.as_ptr() as *const fmi2Byte,
                $data.len(),
                &mut s,
            );
            statuses.push(st as i32);
            if st == fmi2Status::fmi2OK {
                statuses.push($m::fmi2SetFMUstate(c, s) as i32);
                let (mut t, mut size) = (0.0, 0);
                statuses.push($m::fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) as i32);
                statuses.push($m::fmi2DoStep(c, t, 1e-3, 0) as i32);
                statuses.push($m::fmi2SerializedFMUstateSize(c, s, &mut size) as i32);
                statuses.push($m::fmi2FreeFMUstate(c, &mut s) as i32);
            }
            $m::fmi2FreeInstance(c);
        }
        statuses
    }};
}

/// The FMI 2.0 target: the robot and the controller.
pub fn fmi2(data: &[u8]) -> Vec<i32> {
    let b = blob(data);
    let mut st = restore_and_step!(robot2, origami_robot::robot_fmu::RobotFmu, b);
    st.extend(restore_and_step!(
        steering2,
        origami_robot::steering_fmu::SteeringFmu,
        b
    ));
    st
}

/// The FMI 3.0 target: the robot.
pub fn fmi3(data: &[u8]) -> Vec<i32> {
    use origami_robot::fmi3::types::*;
    let b = blob(data);
    let name = CString::new("fuzz").unwrap();
    let token = CString::new(origami_robot::robot_fmu::RobotFmu::info().token).unwrap();
    let mut statuses = Vec::new();
    unsafe {
        let c = robot3::fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        let mut s = null_mut();
        let st = robot3::fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), &mut s);
        statuses.push(st as i32);
        if st == fmi3Status::fmi3OK {
            statuses.push(robot3::fmi3SetFMUState(c, s) as i32);
            let vr = origami_robot::fmi3::view::time_vr::<origami_robot::robot_fmu::RobotFmu>();
            let mut t = 0.0;
            statuses.push(robot3::fmi3GetFloat64(c, &vr, 1, &mut t, 1) as i32);
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            statuses.push(robot3::fmi3DoStep(
                c, t, 1e-3, 0, &mut e, &mut term, &mut early, &mut last,
            ) as i32);
            statuses.push(robot3::fmi3FreeFMUState(c, &mut s) as i32);
        }
        robot3::fmi3FreeInstance(c);
    }
    statuses
}

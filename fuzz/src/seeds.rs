//! `cargo run --release --bin seeds` (in `fuzz/`): writes the seed corpora of the fuzz targets
//! into `fuzz/corpus/<target>/` from the project's own files: FMU-state blobs of the robot and
//! the controller at a few points of real runs (FMI 2.0 and 3.0), the committed model
//! descriptions, small SSP archives made by the project's SSP writer's zip layout, the
//! scenario files and a start-values file. Run it after a change of the blob layout.
use origami_robot::fmi2::types::*;
use origami_robot::fmu::FmuModel;
use std::ffi::CString;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};

mod robot2 {
    origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);
}
mod steering2 {
    origami_robot::fmi2_functions!(origami_robot::steering_fmu::SteeringFmu);
}
mod robot3 {
    origami_robot::fmi3_functions!(origami_robot::robot_fmu::RobotFmu);
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn write(target: &str, name: &str, bytes: &[u8]) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("corpus").join(target);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(name), bytes).unwrap();
}

/// FMI 2.0 blobs of a Co-Simulation run of `M` after 0, 3 and 30 steps of 10 ms.
macro_rules! fmi2_blobs {
    ($m:ident, $model:ty, $label:literal) => {{
        let name = CString::new("seed").unwrap();
        let guid = CString::new(<$model>::info().guid).unwrap();
        let mut out = Vec::new();
        unsafe {
            let c = $m::fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0);
            assert!(!c.is_null());
            $m::fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0);
            $m::fmi2EnterInitializationMode(c);
            $m::fmi2ExitInitializationMode(c);
            for k in 0..=30 {
                if k == 0 || k == 3 || k == 30 {
                    let mut s = null_mut();
                    assert_eq!($m::fmi2GetFMUstate(c, &mut s), fmi2Status::fmi2OK);
                    let mut size = 0;
                    $m::fmi2SerializedFMUstateSize(c, s, &mut size);
                    let mut b = vec![0 as fmi2Byte; size];
                    assert_eq!($m::fmi2SerializeFMUstate(c, s, b.as_mut_ptr(), size), fmi2Status::fmi2OK);
                    out.push((format!("{}-{k}.bin", $label), b.iter().map(|&x| x as u8).collect::<Vec<u8>>()));
                    $m::fmi2FreeFMUstate(c, &mut s);
                }
                $m::fmi2DoStep(c, k as f64 * 0.01, 0.01, 0);
            }
            $m::fmi2FreeInstance(c);
        }
        out
    }};
}

fn fmi3_blobs() -> Vec<(String, Vec<u8>)> {
    use origami_robot::fmi3::types::*;
    let name = CString::new("seed").unwrap();
    let token = CString::new(origami_robot::robot_fmu::RobotFmu::info().token).unwrap();
    let mut out = Vec::new();
    unsafe {
        let c = robot3::fmi3InstantiateCoSimulation(
            name.as_ptr(), token.as_ptr(), null(), 0, 0, 0, 0, null(), 0, null_mut(), None, None,
        );
        assert!(!c.is_null());
        robot3::fmi3EnterInitializationMode(c, 1, 1e-6, 0.0, 0, 0.0);
        robot3::fmi3ExitInitializationMode(c);
        let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
        for k in 0..=3 {
            let mut s = null_mut();
            assert_eq!(robot3::fmi3GetFMUState(c, &mut s), fmi3Status::fmi3OK);
            let mut size = 0;
            robot3::fmi3SerializedFMUStateSize(c, s, &mut size);
            let mut b = vec![0u8; size];
            robot3::fmi3SerializeFMUState(c, s, b.as_mut_ptr(), size);
            out.push((format!("robot3-{k}.bin"), b));
            robot3::fmi3FreeFMUState(c, &mut s);
            robot3::fmi3DoStep(c, k as f64 * 0.01, 0.01, 0, &mut e, &mut term, &mut early, &mut last);
        }
        robot3::fmi3FreeInstance(c);
    }
    out
}

/// The blob targets read a mode byte first: 0 = the bytes as they are, 1 = the target sets the
/// size field and appends the checksum. One seed of each.
fn blob_seeds(target: &str, name: &str, blob: &[u8]) {
    let mut raw = vec![0u8];
    raw.extend_from_slice(blob);
    write(target, &format!("raw-{name}"), &raw);
    let mut repaired = vec![1u8];
    repaired.extend_from_slice(&blob[..blob.len() - 4]);
    write(target, &format!("fixed-{name}"), &repaired);
}

/// A zip archive of `files` (name, bytes), as the SSP writer lays them out.
fn zip(files: &[(&str, &[u8])]) -> Vec<u8> {
    let mut z = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (n, d) in files {
        z.start_file(*n, zip::write::SimpleFileOptions::default()).unwrap();
        z.write_all(d).unwrap();
    }
    z.finish().unwrap().into_inner()
}

fn ssd_of(archive: &Path) -> Vec<(String, Vec<u8>)> {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::fs::File::open(archive).unwrap()).unwrap();
    (0..z.len())
        .filter_map(|i| {
            let mut f = z.by_index(i).unwrap();
            let keep = f.name().ends_with(".ssd") || f.name().ends_with(".ssv");
            keep.then(|| {
                let mut b = Vec::new();
                f.read_to_end(&mut b).unwrap();
                (f.name().to_string(), b)
            })
        })
        .collect()
}

fn main() {
    for (n, b) in fmi2_blobs!(robot2, origami_robot::robot_fmu::RobotFmu, "robot2")
        .into_iter()
        .chain(fmi2_blobs!(steering2, origami_robot::steering_fmu::SteeringFmu, "steering2"))
    {
        blob_seeds("blob_fmi2", &n, &b);
    }
    for (n, b) in fmi3_blobs() {
        blob_seeds("blob_fmi3", &n, &b);
    }
    for dir in ["modelDescription", "modelDescription/fmi3"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "xml") {
                let tag = if dir.ends_with("fmi3") { "fmi3-" } else { "" };
                write("model_description", &format!("{tag}{}", p.file_name().unwrap().to_string_lossy()), &std::fs::read(&p).unwrap());
            }
        }
    }
    for e in std::fs::read_dir(root().join("scenarios")).unwrap() {
        let p = e.unwrap().path();
        write("scenario", &p.file_name().unwrap().to_string_lossy(), &std::fs::read(&p).unwrap());
    }
    // The systems' SSD and SSV without their FMUs (small seeds; the FMUs would be megabytes),
    // and one archive with an entry that leaves the folder.
    let systems = root().join("target").join("systems");
    for e in std::fs::read_dir(&systems).expect("build the systems first: cargo run --release --bin build-systems") {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "ssp") {
            let files = ssd_of(&p);
            let refs: Vec<(&str, &[u8])> = files.iter().map(|(n, b)| (n.as_str(), b.as_slice())).collect();
            write("ssp_archive", &p.file_name().unwrap().to_string_lossy(), &zip(&refs));
        }
    }
    write("ssp_archive", "zip-slip.ssp", &zip(&[("SystemStructure.ssd", b"<x/>"), ("../outside.txt", b"x")]));
    write(
        "start_values",
        "robot.txt",
        origami_robot::fmi2::start_file::write(&[("drive_mode", "2"), ("v", "2.0"), ("v_ref", "2.0"), ("invalid_inputs", "2")]).as_bytes(),
    );
    println!("seeds written to fuzz/corpus/");
}

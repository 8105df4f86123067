//! A configured FMU as the SSP archives carry it (`ssp::configured_fmu`: start values in the
//! XML and in `resources/start_values.txt`), packed, loaded and instantiated by the master:
//! its values are the instance's from fmi2Instantiate on; a start file the FMU cannot use
//! fails the master's instantiation with the FMU's reason. (The file's rules, in process:
//! `tests/start_file.rs`.)
use std::io::{Cursor, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use origami_robot::master::{Fmu, Interface};
use origami_robot::packaging::build_fmu;
use origami_robot::robot_fmu::RobotFmu;
use origami_robot::ssp::configured_fmu;

fn packed() -> &'static PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let dir = origami_robot::packaging::default_fmu_dir()
            .unwrap()
            .with_file_name("fmu-start-values");
        build_fmu::<RobotFmu>(&dir).unwrap()
    })
}

fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// The packed robot with `text` as its start file, put in by hand (no XML change).
fn with_start_file(text: &str) -> Vec<u8> {
    let bytes = std::fs::read(packed()).unwrap();
    let mut zin = zip::ZipArchive::new(Cursor::new(bytes)).unwrap();
    let mut out = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default();
    for k in 0..zin.len() {
        let mut f = zin.by_index(k).unwrap();
        let name = f.name().to_string();
        if name.ends_with('/') {
            continue;
        }
        let mut data = Vec::new();
        f.read_to_end(&mut data).unwrap();
        out.start_file(name, opts).unwrap();
        out.write_all(&data).unwrap();
    }
    out.start_file("resources/start_values.txt", opts).unwrap();
    out.write_all(text.as_bytes()).unwrap();
    out.finish().unwrap().into_inner()
}

/// Into initialization mode, where getters are legal (nothing set since instantiation).
fn initializing(inst: &origami_robot::master::Instance<'_>) {
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
}

fn scratch(test: &str) -> PathBuf {
    packed().with_file_name(test)
}

#[test]
fn the_configured_values_are_the_instances_from_instantiate_on() {
    let values = [
        ("m_G".to_string(), "0.2".to_string()),
        ("invalid_inputs".to_string(), "2".to_string()),
        ("T_A".to_string(), "330".to_string()),
    ];
    let bytes = configured_fmu(&std::fs::read(packed()).unwrap(), &values).unwrap();
    let path = write(&scratch("configured"), "OrigamiRobot.fmu", &bytes);
    let fmu = Fmu::load(&path).unwrap();
    for interface in [Interface::ModelExchange, Interface::CoSimulation] {
        let inst = fmu.instantiate("configured", interface).unwrap();
        initializing(&inst);
        // Nothing set since fmi2Instantiate: the values of the file.
        assert_eq!(inst.get_number("m_G").unwrap(), 0.2);
        assert_eq!(inst.get_number("invalid_inputs").unwrap(), 2.0);
        assert_eq!(inst.get_number("T_A").unwrap(), 330.0);
        // What is not in the file keeps the model's default.
        assert_eq!(inst.get_number("T_B").unwrap(), 288.0);
        // hold is in force: a 0 K temperature is kept out, not refused.
        inst.set_number("T_A", 0.0).unwrap();
        assert_eq!(inst.get_number("T_A").unwrap(), 330.0);
        assert_eq!(inst.get_number("inputs_held").unwrap(), 1.0);
    }
    // The unconfigured FMU is unchanged.
    let plain = Fmu::load(packed()).unwrap();
    let inst = plain
        .instantiate("plain", Interface::ModelExchange)
        .unwrap();
    initializing(&inst);
    assert_eq!(inst.get_number("m_G").unwrap(), 0.1);
    assert!(inst.set_number("T_A", 0.0).is_err());
}

#[test]
fn a_start_file_the_fmu_cannot_use_fails_instantiate_with_its_reason() {
    for (k, (text, reason)) in [
        (
            "no_such_variable = 1\n",
            "no_such_variable is not a variable",
        ),
        ("drive_mode = 1.5\n", "is not an integer"),
        ("m_G = -1\n", "m_G"),
        ("T_A = 0\n", "T_A"),
        ("m_G 0.2\n", "start_values.txt"),
    ]
    .into_iter()
    .enumerate()
    {
        let dir = scratch(&format!("bad-start-{k}"));
        let path = write(&dir, "OrigamiRobot.fmu", &with_start_file(text));
        let fmu = Fmu::load(&path).unwrap();
        let err = match fmu.instantiate("bad", Interface::CoSimulation) {
            Ok(_) => panic!("{text:?} was accepted"),
            Err(e) => e,
        };
        assert!(err.contains(reason), "{text:?}: {err}");
    }
}

//! Load the packed FMI 3.0 `OrigamiRobot.fmu` with the `fmi` crate's FMI 3.0 importer
//! (feature `fmi3`: it unzips the archive, parses the XML with `fmi-schema`, dlopens
//! `binaries/x86_64-linux/OrigamiRobot.so` and binds the functions), run Model Exchange and
//! Co-Simulation through it, and compare with the model and with the FMI 2.0 layer.
//!
//! `fmi-schema` 0.8.0 (the XML reader of `fmi` 0.8.0) cannot parse our FMI 3.0 model
//! descriptions, which the FMI 3.0 XSD, fmpy and fmutool accept: it refuses unknown
//! attributes, reads the `<BaseUnit>` exponents of kelvin and ampere as `k` and `a` (the
//! schema spells them `K` and `A`), and its `Float64` has no `unit`, `displayUnit` or
//! `nominal`. `the_fmi_crate_refuses_our_fmi3_xml` pins that down; the other tests load a
//! copy of the FMU whose XML has those spelled `k`/`a` and the three attributes left out (the
//! library never reads the XML), so that the importer drives the real binary.
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet, ModelExchange};
use fmi::traits::FmiImport;
use fmi::EventFlags;
use origami_robot::fmu::{At, Defaults, FmuModel};
use origami_robot::packaging::{build_fmu3, default_fmu_dir};
use origami_robot::robot_fmu::RobotFmu;
use std::path::PathBuf;
use std::sync::OnceLock;

mod r2 {
    origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);
}

/// Pack the FMI 3.0 FMU once per test process into target/fmu3-importer-test/.
fn fmu() -> &'static PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let dir = default_fmu_dir()
            .expect("target dir")
            .with_file_name("fmu3-importer-test");
        build_fmu3::<RobotFmu>(&dir).unwrap_or_else(|e| panic!("{e}"))
    })
}

/// The FMU with the XML cut down to what fmi-schema 0.8.0 reads (module doc).
fn patched_fmu() -> &'static PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        use std::io::{Read, Write};
        let src = fmu();
        let out = src.with_file_name("OrigamiRobot-lowercase-base-units.fmu");
        let mut zin = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
        let mut zout = zip::ZipWriter::new(std::fs::File::create(&out).unwrap());
        for i in 0..zin.len() {
            let mut f = zin.by_index(i).unwrap();
            let name = f.name().to_owned();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            if name == "modelDescription.xml" {
                let xml = String::from_utf8(data).unwrap();
                let fixed: Vec<String> = xml
                    .lines()
                    .map(|l| {
                        let t = l.trim_start();
                        let cut = ["unit=\"", "displayUnit=\"", "nominal=\""]
                            .iter()
                            .any(|a| t.starts_with(a));
                        if cut {
                            // Keep what follows the attribute's closing quote ("/>", ">").
                            let rest = &t[t.find('"').unwrap() + 1..];
                            rest[rest.find('"').unwrap() + 1..].to_owned()
                        } else if t.starts_with("<BaseUnit") {
                            l.replace(" K=", " k=").replace(" A=", " a=")
                        } else {
                            l.to_owned()
                        }
                    })
                    .collect();
                data = (fixed.join("\n") + "\n").into_bytes();
            }
            zout.start_file(name, zip::write::SimpleFileOptions::default())
                .unwrap();
            zout.write_all(&data).unwrap();
        }
        zout.finish().unwrap();
        out
    })
}

fn import() -> Fmi3Import {
    fmi::import::from_path(patched_fmu()).expect("the fmi crate loads the FMI 3.0 FMU")
}

#[test]
fn the_fmi_crate_refuses_our_fmi3_xml() {
    let err = fmi::import::from_path::<Fmi3Import>(fmu()).expect_err(
        "fmi-schema now reads <BaseUnit K=...>: drop the lower-case copy from these tests",
    );
    let text = format!("{err:?}");
    assert!(
        text.contains("BaseUnit") && text.contains("\"K\""),
        "another reason: {text}"
    );
}

fn vr(name: &str) -> u32 {
    RobotFmu::info().vr_of(name).unwrap()
}

#[test]
fn the_importer_reads_the_model_description() {
    let imp = import();
    let md = imp.model_description();
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(md.instantiation_token, RobotFmu::info().token);
    assert_eq!(md.model_name, "OrigamiRobot");
}

#[test]
fn model_exchange_through_the_importer_gives_the_model_derivatives() {
    let imp = import();
    let mut me = imp
        .instantiate_me("robot3", false, true)
        .expect("instantiate");
    me.set_float64(&[vr("tau_A")], &[0.03]).unwrap();
    me.enter_initialization_mode(Some(1e-6), 0.0, None).unwrap();
    me.exit_initialization_mode().unwrap();
    let mut flags = EventFlags::default();
    me.update_discrete_states(&mut flags).unwrap();
    assert!(!flags.discrete_states_need_update && !flags.terminate_simulation);
    me.enter_continuous_time_mode().unwrap();
    assert_eq!(me.get_number_of_continuous_states().unwrap(), 9);
    let nx = RobotFmu::info().nx;
    let mut x = vec![0.0; nx];
    let mut dx = vec![0.0; nx];
    me.get_continuous_states(&mut x).unwrap();
    // Move the state a little and compare with the model itself, bit for bit.
    x[3] += 1e-3;
    x[5] = 0.2;
    me.set_continuous_states(&x).unwrap();
    me.set_time(0.5).unwrap();
    me.get_continuous_state_derivatives(&mut dx).unwrap();
    let d = Defaults::<RobotFmu>::new().unwrap();
    let mut u = d.u.clone();
    u[RobotFmu::info().variables[vr("tau_A") as usize].access_input_index()] = 0.03;
    let mut expect = vec![0.0; nx];
    d.model
        .derivatives(
            &At {
                t: 0.5,
                x: &x,
                u: &u,
                disc: &d.disc,
            },
            &mut expect,
        )
        .unwrap();
    assert_eq!(dx, expect);
    let (mut enter, mut stop) = (true, true);
    me.completed_integrator_step(true, &mut enter, &mut stop)
        .unwrap();
    assert!(!enter && !stop);
    // (fmi 0.8's FMI 3.0 importer has no call for directional or adjoint derivatives;
    // tests/fmi3_layer.rs checks them in process.)
    me.terminate().unwrap();
}

#[test]
fn co_simulation_through_the_importer_equals_fmi2() {
    use origami_robot::fmi2::types::fmi2Status;
    let imp = import();
    let mut cs = imp
        .instantiate_cs("robot3cs", false, true, false, false, &[])
        .expect("instantiate");
    let torque = [vr("tau_A"), vr("tau_B")];
    cs.set_float64(&torque, &[0.02, 0.01]).unwrap();
    cs.enter_initialization_mode(None, 0.0, Some(2.0)).unwrap();
    cs.exit_initialization_mode().unwrap();
    let log = Box::new(std::cell::RefCell::new(Vec::new()));
    let f = Box::new(common_callbacks(&log));
    let name = std::ffi::CString::new("r2").unwrap();
    let guid = std::ffi::CString::new(RobotFmu::info().guid).unwrap();
    let c2 = unsafe {
        r2::fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &*f, 0, 0)
    };
    unsafe {
        r2::fmi2SetReal(c2, torque.as_ptr(), 2, [0.02, 0.01].as_ptr());
        r2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 1, 2.0);
        r2::fmi2EnterInitializationMode(c2);
        r2::fmi2ExitInitializationMode(c2);
    }
    let outs: Vec<u32> = ["x", "y", "Phi", "v"].iter().map(|n| vr(n)).collect();
    let mut t = 0.0;
    for _ in 0..100 {
        let (mut event, mut term, mut early, mut last) = (false, false, false, 0.0);
        cs.do_step(t, 0.02, true, &mut event, &mut term, &mut early, &mut last)
            .unwrap();
        assert!(!event && !term && !early);
        assert_eq!(
            unsafe { r2::fmi2DoStep(c2, t, 0.02, 1) },
            fmi2Status::fmi2OK
        );
        t = last;
    }
    assert!((t - 2.0).abs() < 1e-12);
    let mut a = vec![0.0; outs.len()];
    cs.get_float64(&outs, &mut a).unwrap();
    let mut b = vec![0.0; outs.len()];
    unsafe { r2::fmi2GetReal(c2, outs.as_ptr(), outs.len(), b.as_mut_ptr()) };
    assert_eq!(a, b);
    assert!(a[0].abs() > 1e-3, "the robot moved: {a:?}");
    unsafe { r2::fmi2FreeInstance(c2) };
}

mod common;
fn common_callbacks(log: &common::log::Log) -> origami_robot::fmi2::types::fmi2CallbackFunctions {
    common::log::callbacks(log)
}

/// The input index of a table entry (the test needs it for the model call).
trait InputIndex {
    fn access_input_index(&self) -> usize;
}

impl InputIndex for origami_robot::fmu::Variable<RobotFmu> {
    fn access_input_index(&self) -> usize {
        match self.access {
            origami_robot::fmu::Access::Input(i) => i,
            _ => panic!("{} is not an input", self.name),
        }
    }
}

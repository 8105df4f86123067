//! The terrain model (`src/terrain/`) and `Terrain.fmu` through its FMI 2.0 functions in
//! process: the same forces as the runner's terrain block on and off the patches, the event
//! indicators' sign is the on-patch flag and they are continuous, the declared
//! ModelStructure dependencies, and the refusal of bad parameters and inputs.
use origami_robot::fmu::FmuModel;
use origami_robot::master::run::Terrain as TerrainBlock;
use origami_robot::master::{Block, Instance, Interface, ModelDescription, Scenario};
use origami_robot::terrain::{on_patch, patch_indicator, Patch, SoilForcing};
use origami_robot::terrain_fmu::TerrainFmu;

mod terrain {
    origami_robot::fmi2_functions!(origami_robot::terrain_fmu::TerrainFmu);
}

mod common;
use common::Rng;

fn description() -> ModelDescription {
    ModelDescription::parse(&origami_robot::terrain_fmu::model_description_xml().unwrap()).unwrap()
}

/// The fig14 scenario's case delta2 = 1 N (its patches and forcing).
fn fig14() -> Scenario {
    let sc = Scenario::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/fig14.toml"
    )))
    .unwrap();
    sc.case(1.0)
}

/// An initialized Model Exchange instance with the scenario's patches and forcing.
fn instance<'a>(
    api: &'a origami_robot::master::Api,
    md: &'a ModelDescription,
    sc: &Scenario,
) -> Instance<'a> {
    let i = Instance::new(
        api,
        md,
        "terrain",
        Interface::ModelExchange,
        None,
        false,
        true,
    )
    .unwrap();
    let f = sc.forcing.unwrap();
    let p = origami_robot::terrain::TerrainParams::from_patches(&sc.patches, f.soil()).unwrap();
    for (k, v) in origami_robot::terrain_fmu::parameter_values(&p) {
        i.set_number(k, v).unwrap();
    }
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.enter_continuous_time_mode().unwrap();
    i
}

/// A random contact pair around the fig14 patches (a third of the points on a patch).
fn contacts(rng: &mut Rng) -> [f64; 4] {
    [
        rng.uniform(-8.0, 9.0),
        rng.uniform(2.0, 16.0),
        rng.uniform(-8.0, 9.0),
        rng.uniform(2.0, 16.0),
    ]
}

#[test]
fn the_fmu_gives_the_forces_of_the_runners_block_on_and_off_the_patches() {
    let sc = fig14();
    let f = sc.forcing.unwrap();
    let api = origami_robot::fmi2_api!(terrain);
    let md = description();
    let inst = instance(&api, &md, &sc);
    let mut block = TerrainBlock {
        patches: sc.patches.clone(),
        soil: f.soil(),
    };
    let inputs: Vec<u32> = ["x_contact_A", "y_contact_A", "x_contact_B", "y_contact_B"]
        .iter()
        .map(|n| md.real_vr(n).unwrap())
        .collect();
    let outputs: Vec<u32> = ["F_A", "F_B", "on_patch_A", "on_patch_B"]
        .iter()
        .map(|n| md.real_vr(n).unwrap())
        .collect();
    let mut rng = Rng(14);
    let (mut on, mut off) = (0, 0);
    for _ in 0..2000 {
        let t = rng.uniform(0.0, 18.0);
        let u = contacts(&mut rng);
        inst.set_time(t).unwrap();
        inst.set_real(&inputs, &u).unwrap();
        let mut y = [0.0; 4];
        inst.get_real(&outputs, &mut y).unwrap();
        let mut want = [0.0; 2];
        block.eval(t, &u, &mut want);
        // The same numbers, bit for bit: one function computes both.
        assert_eq!(y[..2], want, "t = {t}, contacts {u:?}");
        for w in 0..2 {
            let here = on_patch(&sc.patches, u[2 * w], u[2 * w + 1]);
            assert_eq!(y[2 + w], if here { 1.0 } else { 0.0 });
            if here {
                on += 1;
                // The paper's force, and the runner's signal for `where = "always"`.
                let s = f.signal(w == 0).value(t);
                assert!(
                    (y[w] - s).abs() <= 1e-12 * s.abs().max(1.0),
                    "{} vs {s}",
                    y[w]
                );
                let d2 = if w == 0 { f.delta2_a } else { f.delta2_b };
                let paper = 10.0 * (200.0 * t).sin() + d2 * (300.0 * t).sin();
                assert!((y[w] - paper).abs() < 1e-12, "{} vs {paper}", y[w]);
                assert!(y[w] != 0.0);
            } else {
                off += 1;
                assert_eq!(y[w], 0.0);
            }
        }
    }
    assert!(on > 500 && off > 500, "{on} points on a patch, {off} off");
    // The force changes with time alone (the same inputs, a new time: a new value).
    inst.set_real(&inputs, &[3.0, 5.0, 3.0, 5.0]).unwrap();
    let mut seen = Vec::new();
    for t in [0.01, 0.02, 0.03] {
        inst.set_time(t).unwrap();
        let mut y = [0.0; 2];
        inst.get_real(&outputs[..2], &mut y).unwrap();
        assert_eq!(y[0], f.soil().force(0, t), "t = {t}");
        seen.push(y[0]);
    }
    assert!(seen[0] != seen[1] && seen[1] != seen[2], "{seen:?}");
}

#[test]
fn the_event_indicators_are_the_on_patch_flag_and_continuous() {
    let sc = fig14();
    let api = origami_robot::fmi2_api!(terrain);
    let md = description();
    assert_eq!(md.n_event_indicators, 2);
    let inst = instance(&api, &md, &sc);
    let inputs: Vec<u32> = ["x_contact_A", "y_contact_A", "x_contact_B", "y_contact_B"]
        .iter()
        .map(|n| md.real_vr(n).unwrap())
        .collect();
    let mut rng = Rng(16);
    for _ in 0..2000 {
        let u = contacts(&mut rng);
        inst.set_real(&inputs, &u).unwrap();
        let mut z = [0.0; 2];
        inst.get_event_indicators(&mut z).unwrap();
        for w in 0..2 {
            let (x, y) = (u[2 * w], u[2 * w + 1]);
            assert_eq!(
                z[w] >= 0.0,
                on_patch(&sc.patches, x, y),
                "({x}, {y}): {}",
                z[w]
            );
            assert_eq!(z[w], patch_indicator(&sc.patches, x, y));
        }
    }
    // Exact values: inside the distance to the nearest edge, outside minus the distance.
    let p = &sc.patches;
    assert_eq!(patch_indicator(p, 3.0, 5.0), 1.0);
    assert_eq!(patch_indicator(p, 7.0, 5.0), 0.0);
    assert_eq!(
        patch_indicator(p, 10.0, 10.0),
        -((10.0_f64 - 7.0).hypot(10.0 - 6.5))
    );
    // Between the patches, 0.5 m from both.
    assert_eq!(patch_indicator(p, 1.5, 5.0), -0.5);
    // Continuity (1-Lipschitz) along segments across the boundaries, with overlapping and
    // touching patches too.
    let mut patches = sc.patches.clone();
    patches.push(Patch {
        x_min: 0.0,
        x_max: 3.0,
        y_min: 5.0,
        y_max: 8.0,
    });
    patches.push(Patch {
        x_min: 7.0,
        x_max: 8.0,
        y_min: 4.0,
        y_max: 6.5,
    });
    let mut crossings = 0;
    for _ in 0..500 {
        let (x0, y0) = (rng.uniform(-8.0, 10.0), rng.uniform(2.0, 16.0));
        let (x1, y1) = (rng.uniform(-8.0, 10.0), rng.uniform(2.0, 16.0));
        let n = 400;
        let mut prev = patch_indicator(&patches, x0, y0);
        for k in 1..=n {
            let s = k as f64 / n as f64;
            let (x, y) = (x0 + s * (x1 - x0), y0 + s * (y1 - y0));
            let z = patch_indicator(&patches, x, y);
            let step = (x1 - x0).hypot(y1 - y0) / n as f64;
            assert!(
                (z - prev).abs() <= step * (1.0 + 1e-9),
                "jump {prev} -> {z} at ({x}, {y})"
            );
            if (z >= 0.0) != (prev >= 0.0) {
                crossings += 1;
            }
            assert_eq!(z >= 0.0, on_patch(&patches, x, y));
            prev = z;
        }
    }
    assert!(crossings > 200, "{crossings} boundary crossings");
}

#[test]
fn the_forces_depend_on_each_wheels_own_contact_point() {
    let md = description();
    for (out, on) in [
        ("F_A", ["x_contact_A", "y_contact_A"]),
        ("on_patch_A", ["x_contact_A", "y_contact_A"]),
        ("F_B", ["x_contact_B", "y_contact_B"]),
        ("on_patch_B", ["x_contact_B", "y_contact_B"]),
    ] {
        let deps: Vec<String> = md
            .input_dependencies(md.index_of(out).unwrap())
            .iter()
            .map(|&k| md.variables[k].name.clone())
            .collect();
        assert_eq!(deps, on, "{out}");
    }
    let xml = origami_robot::terrain_fmu::model_description_xml().unwrap();
    assert!(xml.contains("dependencies=\"1 2\" dependenciesKind=\"dependent dependent\""));
    // The other FMUs declare by hand only what no sample can see: the robot's 0/1 flag
    // contact_ok; the controller nothing (its structure stays sampled).
    let robot = origami_robot::robot_fmu::RobotFmu::declared_dependencies();
    assert_eq!(
        robot.iter().map(|(u, _)| *u).collect::<Vec<_>>(),
        ["contact_ok"]
    );
    assert!(origami_robot::steering_fmu::SteeringFmu::declared_dependencies().is_empty());
}

/// The message of a refused call.
fn refused(r: Result<(), origami_robot::master::CallError>) -> String {
    let e = r.expect_err("refused");
    e.message.unwrap_or_default()
}

#[test]
fn bad_parameters_and_inputs_are_refused_with_their_names() {
    let api = origami_robot::fmi2_api!(terrain);
    let md = description();
    let fresh = || {
        Instance::new(
            &api,
            &md,
            "terrain",
            Interface::ModelExchange,
            None,
            false,
            true,
        )
        .unwrap()
    };
    let init = |i: &Instance| {
        i.setup_experiment(None, 0.0, None)?;
        i.enter_initialization_mode()?;
        i.exit_initialization_mode()
    };
    for (name, value, want) in [
        ("x_min[1]", 8.0, "x_min"),
        ("y_min[2]", 20.0, "y_min"),
        ("x_max[1]", f64::NAN, "x_max"),
        ("delta2_B", f64::INFINITY, "delta2_B"),
    ] {
        let i = fresh();
        let set = i.set_number(name, value);
        let m = match set {
            Err(e) => e,
            Ok(()) => refused(init(&i)),
        };
        assert!(m.contains(want), "{name} = {value}: {m}");
    }
    for n in [0.0, 17.0] {
        let e = fresh().set_number("n_patches", n).unwrap_err();
        assert!(e.contains("n_patches") && e.contains("1 .. 16"), "{e}");
    }
    // A patch past n_patches is not checked; with n_patches = 3 it is.
    let i = fresh();
    i.set_number("x_min[3]", 5.0).unwrap();
    i.set_number("x_max[3]", 1.0).unwrap();
    init(&i).unwrap();
    let i = fresh();
    i.set_number("n_patches", 3.0).unwrap();
    i.set_number("x_min[3]", 5.0).unwrap();
    i.set_number("x_max[3]", 1.0).unwrap();
    assert!(refused(init(&i)).contains("x_min"));
    // Non-finite contact points.
    let vr = md.real_vr("y_contact_B").unwrap();
    for bad in [f64::NAN, f64::INFINITY] {
        let i = fresh();
        init(&i).unwrap();
        let m = refused(i.set_real(&[vr], &[bad]));
        assert!(m.contains("y_contact_B"), "{m}");
    }
    // The model's own checks, as the runner's scenario sees them.
    let bad = Patch {
        x_min: 1.0,
        x_max: 1.0,
        y_min: 0.0,
        y_max: 1.0,
    };
    let e = origami_robot::terrain::TerrainParams::from_patches(&[bad], SoilForcing::default())
        .unwrap_err();
    assert!(e.to_string().contains("x_min"), "{e}");
    let many = vec![bad; 17];
    let e = origami_robot::terrain::TerrainParams::from_patches(&many, SoilForcing::default())
        .unwrap_err();
    assert!(e.to_string().contains("n_patches"), "{e}");
    let _ = TerrainFmu::info();
}

//! The committed `modelDescription/OrigamiRobot.xml` must equal the one generated from the
//! variable table, and the GUID compiled into the library must be the one of that XML.
//! Regenerate with: UPDATE_MODEL_DESCRIPTION=1 cargo test --release --test model_description
use origami_robot::fmi2::guid::{guid_attribute, guid_of_xml};
use origami_robot::fmu::{Access, Defaults, FmuModel};
use origami_robot::model::{idx, Robot, RobotParams, NX};
use origami_robot::robot_fmu::GUID;
use origami_robot::robot_fmu::{model_description_xml, FmuParams, RobotFmu, VARIABLES};

const HOW: &str = "regenerate it with `UPDATE_MODEL_DESCRIPTION=1 cargo test --release --test \
                   model_description`, rebuild, and commit modelDescription/*.xml";

fn generated() -> String {
    model_description_xml().expect("the XML can be generated")
}

/// Every FMU of the project: identifier, generated XML, GUID compiled into the library.
fn models() -> Vec<(&'static str, String, &'static str)> {
    vec![
        ("OrigamiRobot", generated(), GUID),
        (
            "SmaHeater",
            origami_robot::heater_fmu::model_description_xml().expect("heater XML"),
            origami_robot::heater_fmu::GUID,
        ),
        (
            "Steering",
            origami_robot::steering_fmu::model_description_xml().expect("controller XML"),
            origami_robot::steering_fmu::GUID,
        ),
        (
            "Terrain",
            origami_robot::terrain_fmu::model_description_xml().expect("terrain XML"),
            origami_robot::terrain_fmu::GUID,
        ),
        (
            "CurrentProfile",
            origami_robot::profile_fmu::model_description_xml().expect("profile XML"),
            origami_robot::profile_fmu::GUID,
        ),
    ]
}

#[test]
fn committed_xml_equals_generated() {
    for (id, xml, _) in models() {
        let path = format!("{}/modelDescription/{id}.xml", env!("CARGO_MANIFEST_DIR"));
        if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
            std::fs::write(&path, &xml).expect("write the committed XML");
            eprintln!("wrote {path}; now rebuild so that the library gets the new GUID");
            continue;
        }
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("{path} is missing: {HOW}"));
        assert!(
            committed == xml,
            "{path} differs from the XML generated from the variable table of {id}: {HOW}"
        );
    }
}

#[test]
fn compiled_guid_is_the_guid_of_the_xml() {
    for (id, xml, compiled) in models() {
        let attr = guid_attribute(&xml).expect("guid attribute");
        assert_eq!(Some(attr.to_owned()), guid_of_xml(&xml));
        assert_eq!(
            attr, compiled,
            "{id}: the library was compiled with another GUID than the generated XML has: {HOW}"
        );
        assert!(
            regex_like_uuid(attr),
            "GUID {attr} is not formatted like a UUID"
        );
    }
    let xml = generated();
    let attr = guid_attribute(&xml).expect("guid attribute");
    // The GUID changes with any content change (here: one character of a description).
    let edited = xml.replacen(
        "Radius of the origami wheel A",
        "Radius of the origami wheel a",
        1,
    );
    assert_ne!(guid_of_xml(&edited), guid_of_xml(&xml));
    // ... but not with the guid value itself.
    let reguid = xml.replacen(attr, "{whatever}", 1);
    assert_eq!(guid_of_xml(&reguid), guid_of_xml(&xml));
}

fn regex_like_uuid(s: &str) -> bool {
    let inner = s.strip_prefix('{').and_then(|s| s.strip_suffix('}'));
    let Some(inner) = inner else { return false };
    let parts: Vec<&str> = inner.split('-').collect();
    parts.iter().map(|p| p.len()).collect::<Vec<_>>() == [8, 4, 4, 4, 12]
        && parts
            .iter()
            .all(|p| p.chars().all(|c| c.is_ascii_hexdigit()))
}

/// The ScalarVariable elements in order, with their type element.
fn scalar_variables<'a, 'i>(
    doc: &'a roxmltree::Document<'i>,
) -> Vec<(roxmltree::Node<'a, 'i>, roxmltree::Node<'a, 'i>)> {
    doc.descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .map(|sv| {
            (
                sv,
                sv.children()
                    .find(|c| c.is_element())
                    .expect("a type element"),
            )
        })
        .collect()
}

/// The `<Unknown>`s of a `<ModelStructure>` section.
fn unknowns<'a, 'i>(
    doc: &'a roxmltree::Document<'i>,
    section: &str,
) -> Vec<roxmltree::Node<'a, 'i>> {
    doc.descendants()
        .filter(|n| {
            n.has_tag_name(section) && n.parent().is_some_and(|p| p.has_tag_name("ModelStructure"))
        })
        .flat_map(|s| s.children().filter(|c| c.has_tag_name("Unknown")))
        .collect()
}

#[test]
fn starts_come_from_the_model_defaults() {
    let xml = generated();
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let d = Defaults::<RobotFmu>::new().unwrap();
    let svs = scalar_variables(&doc);
    assert_eq!(svs.len(), VARIABLES.len());
    for (vr, (v, (sv, ty))) in VARIABLES.iter().zip(&svs).enumerate() {
        assert_eq!(sv.attribute("name"), Some(v.name));
        assert_eq!(
            sv.attribute("valueReference"),
            Some(vr.to_string().as_str())
        );
        let start = ty.attribute("start");
        assert_eq!(start.map(str::to_owned), d.start_value(v), "{}", v.name);
        if let Some(s) = start {
            if let Access::State(i) = v.access {
                assert_eq!(s.parse::<f64>().unwrap().to_bits(), d.x[i].to_bits());
            }
            if let Access::Param { get, .. } = v.access {
                assert_eq!(
                    s.parse::<f64>().unwrap(),
                    get(&FmuParams::default()),
                    "{}",
                    v.name
                );
            }
        }
        assert!(
            sv.attribute("description").is_some_and(|s| !s.is_empty()),
            "{}",
            v.name
        );
    }
    // The states start at the model's default state.
    let robot = Robot::new(RobotParams::default()).unwrap();
    let x0 = robot.default_state().unwrap();
    assert!(x0[idx::R_A] > 0.0);
    assert_eq!(d.x, x0);
    let tol = format!("tolerance=\"{:?}\"", RobotFmu::info().experiment.tolerance);
    assert!(xml.contains(&tol));
}

#[test]
fn model_structure_is_consistent() {
    let xml = generated();
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let n_outputs = VARIABLES
        .iter()
        .filter(|v| {
            matches!(
                v.access,
                Access::State(_)
                    | Access::Output { .. }
                    | Access::Costly { .. }
                    | Access::InputsHeld
            )
        })
        .count();
    let (outputs, derivatives) = (unknowns(&doc, "Outputs"), unknowns(&doc, "Derivatives"));
    assert_eq!(outputs.len(), n_outputs);
    assert_eq!(derivatives.len(), NX);
    // Derivative indices point at the states, in state order.
    let svs = scalar_variables(&doc);
    for (sv, ty) in &svs {
        if let Some(d) = ty.attribute("derivative") {
            let target = svs[d.parse::<usize>().unwrap() - 1].0;
            let name = sv.attribute("name").unwrap();
            assert_eq!(format!("der({})", target.attribute("name").unwrap()), name);
        }
    }
    // Single spaces, no empty kinds, as many kinds as dependencies.
    let all: Vec<_> = outputs.iter().chain(&derivatives).collect();
    for u in all.iter().filter(|u| u.has_attribute("dependencies")) {
        let deps = u.attribute("dependencies").unwrap();
        assert!(
            !deps.contains("  ") && !deps.starts_with(' ') && !deps.ends_with(' '),
            "{deps:?}"
        );
        let kinds = u.attribute("dependenciesKind").unwrap_or("");
        assert_eq!(
            deps.split(' ').count(),
            kinds.split(' ').count(),
            "{deps:?}"
        );
    }
    let idx_of = |n: &str| (VARIABLES.iter().position(|v| v.name == n).unwrap() + 1).to_string();
    let deps_of = |n: &str| -> Vec<String> {
        let i = idx_of(n);
        let u = derivatives
            .iter()
            .find(|u| u.attribute("index") == Some(i.as_str()))
            .unwrap_or_else(|| panic!("{n} is not listed under Derivatives"));
        u.attribute("dependencies")
            .unwrap()
            .split(' ')
            .map(String::from)
            .collect()
    };
    // der(x) = v cos(Phi): depends on Phi and v only.
    assert_eq!(deps_of("der(x)"), vec![idx_of("Phi"), idx_of("v")]);
    // der(v) depends on the torques (torque mode) and on v_ref (speed mode).
    let deps = deps_of("der(v)");
    for n in ["tau_A", "tau_B", "v_ref", "R_A", "v"] {
        assert!(deps.contains(&idx_of(n)), "der(v) must depend on {n}");
    }
    assert!(!deps.contains(&idx_of("x")));
}

#[test]
fn the_fmi_crate_parses_the_xml() {
    use std::str::FromStr;
    let xml = generated();
    let md = fmi::schema::fmi2::Fmi2ModelDescription::from_str(&xml).expect("fmi-schema parses it");
    assert_eq!(md.guid, GUID);
    assert_eq!(md.num_states(), NX);
    assert_eq!(md.model_variables.variables.len(), VARIABLES.len());
}

/// The dual-number outputs (used for directional derivatives and dependencies) must be the
/// same functions as `Robot::outputs`: compare the values at random points, both drive modes.
#[test]
fn exact_outputs_equal_the_model_outputs() {
    use origami_robot::model::DriveMode;
    use origami_robot::robot_fmu::{eval_dual, sample_points, NU};
    let mut compared = 0;
    for mode in [DriveMode::Torque, DriveMode::Speed] {
        let robot = Robot::new(RobotParams {
            drive_mode: mode,
            ..RobotParams::default()
        })
        .unwrap();
        for (x, u) in sample_points(&robot, 20, 7 + mode as u64) {
            let out = robot.outputs(&x, &u).unwrap();
            let point = eval_dual(&robot, &x, &u, &[0.0; NX], &[0.0; NU]);
            for v in VARIABLES {
                if let Access::Output { get, exact: f } = v.access {
                    let (a, b) = (get(&out), f(&point).re);
                    assert!(
                        (a - b).abs() <= 1e-13 * a.abs().max(b.abs()) + 1e-300,
                        "{mode:?} {}: Robot::outputs {a} vs dual {b}",
                        v.name
                    );
                    compared += 1;
                }
            }
        }
    }
    assert!(compared >= 40 * 20);
}

/// docs/VARIABLES.md is generated from the variable table; regenerate it with
/// `UPDATE_DOCS=1 cargo test --release --test model_description`.
#[test]
fn the_variables_page_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/VARIABLES.md");
    let readme = std::fs::read_to_string(path).unwrap();
    let (begin, end) = ("<!-- variables:begin -->\n", "<!-- variables:end -->");
    let i = readme
        .find(begin)
        .expect("docs/VARIABLES.md lacks the variables:begin marker")
        + begin.len();
    let j = readme
        .find(end)
        .expect("docs/VARIABLES.md lacks the variables:end marker");
    let table = origami_robot::fmu::variables_markdown::<RobotFmu>().unwrap();
    if std::env::var_os("UPDATE_DOCS").is_some() {
        let new = format!("{}{}{}", &readme[..i], table, &readme[j..]);
        std::fs::write(path, new).unwrap();
        return;
    }
    assert!(
        readme[i..j] == table,
        "docs/VARIABLES.md is stale: run UPDATE_DOCS=1 cargo test --release --test model_description"
    );
}

/// The outputs with exact directional derivatives, as the documentation and the error
/// messages list them: every real output, nothing else.
#[test]
fn exact_outputs_are_every_real_output() {
    let names = RobotFmu::info().exact_output_names();
    assert_eq!(names.len(), 36, "{names:?}");
    for n in [
        "theta",
        "F_A_applied",
        "E_kin",
        "E_total",
        "x_G",
        "L1_A_dot",
        "P_diss",
        "N_A",
        "F_lat",
        "contact_ok",
    ] {
        assert!(names.contains(&n), "{n} missing from {names:?}");
    }
    assert!(!names
        .iter()
        .any(|n| n.is_empty() || *n == "x" || *n == "der(x)"));
}

/// Every FMU of the project as FMI 3.0: identifier, generated XML, token compiled in.
fn models3() -> Vec<(&'static str, String, &'static str)> {
    use origami_robot::fmi3::xml::model_description_xml as xml3;
    vec![
        (
            "OrigamiRobot",
            xml3::<RobotFmu>().expect("robot FMI 3.0 XML"),
            origami_robot::robot_fmu::TOKEN,
        ),
        (
            "SmaHeater",
            xml3::<origami_robot::heater_fmu::HeaterFmu>().expect("heater FMI 3.0 XML"),
            origami_robot::heater_fmu::TOKEN,
        ),
        (
            "Steering",
            xml3::<origami_robot::steering_fmu::SteeringFmu>().expect("controller FMI 3.0 XML"),
            origami_robot::steering_fmu::TOKEN,
        ),
        (
            "Terrain",
            xml3::<origami_robot::terrain_fmu::TerrainFmu>().expect("terrain FMI 3.0 XML"),
            origami_robot::terrain_fmu::TOKEN,
        ),
        (
            "CurrentProfile",
            xml3::<origami_robot::profile_fmu::ProfileFmu>().expect("profile FMI 3.0 XML"),
            origami_robot::profile_fmu::TOKEN,
        ),
    ]
}

#[test]
fn fmi3_committed_xml_equals_generated() {
    for (id, xml, _) in models3() {
        let path = format!(
            "{}/modelDescription/fmi3/{id}.xml",
            env!("CARGO_MANIFEST_DIR")
        );
        if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
            std::fs::create_dir_all(std::path::Path::new(&path).parent().unwrap()).unwrap();
            std::fs::write(&path, &xml).expect("write the committed XML");
            eprintln!("wrote {path}; now rebuild so that the library gets the new token");
            continue;
        }
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("{path} is missing: {HOW}"));
        assert!(
            committed == xml,
            "{path} differs from the FMI 3.0 XML generated from the variable table of {id}: {HOW}"
        );
    }
}

#[test]
fn compiled_token_is_the_token_of_the_xml() {
    use origami_robot::fmi2::guid::{token_attribute, token_of_xml};
    for ((id, xml, compiled), (_, xml2, guid)) in models3().into_iter().zip(models()) {
        let attr = token_attribute(&xml).expect("instantiationToken attribute");
        assert_eq!(Some(attr.to_owned()), token_of_xml(&xml));
        assert_eq!(
            attr, compiled,
            "{id}: the library was compiled with another instantiationToken than the generated \
             XML has: {HOW}"
        );
        assert!(
            regex_like_uuid(attr),
            "token {attr} is not formatted like a UUID"
        );
        // The FMI 2.0 and 3.0 descriptions differ, and so do their identities.
        assert_ne!(attr, guid, "{id}");
        assert_eq!(guid_attribute(&xml2), Some(guid));
        // Any content change changes the token; the token's own value does not.
        let edited = xml.replacen("causality=\"output\"", "causality=\"output\" ", 1);
        assert_ne!(token_of_xml(&edited), token_of_xml(&xml), "{id}");
        let retoken = xml.replacen(attr, "whatever", 1);
        assert_eq!(token_of_xml(&retoken), token_of_xml(&xml));
    }
}

/// The initial unknowns list their real dependencies (not "everything", which OMSimulator
/// reads as an algebraic loop between the robot and the terrain): checked on outputs whose
/// formula is known.
#[test]
fn initial_unknowns_name_their_dependencies() {
    use origami_robot::fmu::initial_dependencies;
    let names = |table: &[(u32, Vec<(u32, bool)>)], name: &str| -> Vec<&'static str> {
        let vr = VARIABLES.iter().position(|v| v.name == name).unwrap() as u32;
        let (_, deps) = table.iter().find(|(u, _)| *u == vr).unwrap();
        deps.iter()
            .map(|(k, _)| VARIABLES[*k as usize].name)
            .collect()
    };
    let t = initial_dependencies::<RobotFmu>().unwrap();
    // m_t = m_G + 2 m_W; x_G from the floor point H, the heading, both radii and d; the
    // applied soil force from the input and the built-in force's parameters.
    assert_eq!(names(&t, "m_t"), ["m_G", "m_W"]);
    assert_eq!(names(&t, "x_G"), ["x", "Phi", "R_A", "R_B", "d"]);
    assert_eq!(
        names(&t, "F_A_applied"),
        ["F_A", "delta1", "omega1", "delta2_A", "omega2", "rho"]
    );
    assert!(names(&t, "inputs_held").is_empty());
    // The robot's position outputs depend on no input, so no loop closes through the terrain.
    for n in ["x_contact_A", "y_contact_A", "x_contact_B", "y_contact_B"] {
        assert!(!names(&t, n).contains(&"F_A"), "{n}");
    }
    // Every initial unknown of every FMU has a dependencies attribute.
    for (id, xml, _) in models() {
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let list = doc
            .descendants()
            .find(|n| n.has_tag_name("InitialUnknowns"))
            .unwrap_or_else(|| panic!("{id} has no InitialUnknowns"));
        for u in list.children().filter(|n| n.is_element()) {
            assert!(
                u.has_attribute("dependencies"),
                "{id}: {:?}",
                u.attribute("index")
            );
        }
    }
}

/// Angles and angular rates are shown in degrees, temperatures in degrees Celsius: every Real
/// of unit rad, rad/s or K (both versions, every FMU) names the display unit, and the unit
/// definition converts by the right factor and offset (display = factor * value + offset).
#[test]
fn angles_show_in_degrees_and_temperatures_in_celsius() {
    let expected = [
        ("rad", "deg", 180.0 / std::f64::consts::PI, 0.0),
        ("rad/s", "deg/s", 180.0 / std::f64::consts::PI, 0.0),
        ("K", "degC", 1.0, -273.15),
    ];
    let mut checked = 0;
    for (id, xml, _) in models().into_iter().chain(models3()) {
        let doc = roxmltree::Document::parse(&xml).unwrap();
        for (unit, display, factor, offset) in expected {
            let used: Vec<_> = doc
                .descendants()
                .filter(|n| n.is_element() && n.attribute("unit") == Some(unit))
                .filter(|n| n.tag_name().name() != "Unit")
                .collect();
            if used.is_empty() {
                continue;
            }
            for n in &used {
                assert_eq!(
                    n.attribute("displayUnit"),
                    Some(display),
                    "{id}: {unit} variable"
                );
                checked += 1;
            }
            let def = doc
                .descendants()
                .find(|n| n.has_tag_name("Unit") && n.attribute("name") == Some(unit))
                .unwrap_or_else(|| panic!("{id}: no Unit {unit}"));
            let d = def
                .children()
                .find(|c| c.has_tag_name("DisplayUnit"))
                .unwrap_or_else(|| panic!("{id}: {unit} has no DisplayUnit"));
            assert_eq!(d.attribute("name"), Some(display));
            let num =
                |a: &str, default: f64| d.attribute(a).map_or(default, |v| v.parse().unwrap());
            assert_eq!(
                (num("factor", 1.0), num("offset", 0.0)),
                (factor, offset),
                "{id} {unit}"
            );
        }
    }
    // The robot's Phi, Phi_dot, theta, alpha_0 and rates, every temperature of every FMU.
    assert!(checked >= 30, "{checked}");
}

//! Packs the FMU: `modelDescription.xml` (generated from [`crate::variables`]),
//! `binaries/linux64/OrigamiRobot.so` (cargo's cdylib, renamed) and `documentation/index.html`
//! (generated from the same variable table).
//!
//! Used by `cargo run --release --bin build-fmu` and by any other binary or test of this
//! package: the shared library is looked up in the cargo profile directory of the running
//! executable (`target/<profile>/` or `target/<profile>/deps/`).
use crate::fmi2::guid::guid_attribute;
use crate::variables::{
    exact_output_names, model_description_xml, start_value, Access, Causality, Defaults, Variable,
    DEFAULT_EXPERIMENT, DRIVE_MODES, MODEL_IDENTIFIER, VARIABLES,
};
use crate::GUID;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// How cargo names the cdylib of this package.
pub const LIBRARY_FILE: &str = "libOrigamiRobot.so";

/// The FMU file name.
pub fn fmu_file_name() -> String {
    format!("{MODEL_IDENTIFIER}.fmu")
}

/// The cargo profile directory (`target/<profile>`) of the running executable.
pub fn profile_dir() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate the executable: {e}"))?;
    let mut dir = exe
        .parent()
        .ok_or_else(|| format!("{} has no parent directory", exe.display()))?
        .to_path_buf();
    if dir
        .file_name()
        .is_some_and(|n| n == "deps" || n == "examples")
    {
        dir.pop();
    }
    Ok(dir)
}

/// `target/fmu` next to the profile directory of the running executable.
pub fn default_fmu_dir() -> Result<PathBuf, String> {
    let profile = profile_dir()?;
    let target = profile
        .parent()
        .ok_or_else(|| format!("{} has no parent directory", profile.display()))?;
    Ok(target.join("fmu"))
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}

/// The shared library built together with the running executable, checked to carry the
/// GUID compiled into this crate (otherwise it was built from another model description).
pub fn find_library() -> Result<PathBuf, String> {
    let profile = profile_dir()?;
    let candidates = [
        profile.join(LIBRARY_FILE),
        profile.join("deps").join(LIBRARY_FILE),
    ];
    let mut found = Vec::new();
    let mut stale = Vec::new();
    for path in candidates.iter().filter(|p| p.is_file()) {
        let bytes =
            std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let modified = std::fs::metadata(path)
            .and_then(|m| m.modified())
            .map_err(|e| format!("cannot stat {}: {e}", path.display()))?;
        if contains(&bytes, GUID.as_bytes()) {
            found.push((modified, path.clone()));
        } else {
            stale.push(path.display().to_string());
        }
    }
    found.sort();
    match found.pop() {
        Some((_, path)) => Ok(path),
        None if !stale.is_empty() => Err(format!(
            "{} is stale: it was not built from the current modelDescription.xml (GUID {GUID}); \
             rebuild it with `cargo build --release`",
            stale.join(" and ")
        )),
        None => Err(format!(
            "{LIBRARY_FILE} not found in {} or its deps/ folder; build it with \
             `cargo build --release` (cargo builds the cdylib together with the binaries)",
            profile.display()
        )),
    }
}

/// The generated model description, checked against the GUID compiled into the library.
pub fn checked_model_description() -> Result<String, String> {
    let xml = model_description_xml().map_err(|e| format!("cannot generate the XML: {e}"))?;
    let guid = guid_attribute(&xml).unwrap_or("");
    if guid != GUID {
        return Err(format!(
            "the library was compiled with GUID {GUID}, but the model description generated now \
             has {guid}: regenerate the committed XML with \
             `UPDATE_MODEL_DESCRIPTION=1 cargo test --release --test model_description`, then rebuild"
        ));
    }
    Ok(xml)
}

/// Build `<out_dir>/OrigamiRobot.fmu` and return its path.
pub fn build_fmu(out_dir: &Path) -> Result<PathBuf, String> {
    let xml = checked_model_description()?;
    let library = find_library()?;
    let so =
        std::fs::read(&library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    let html =
        documentation_html().map_err(|e| format!("cannot generate the documentation: {e}"))?;
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let path = out_dir.join(fmu_file_name());
    // Write next to the target and rename, so that a reader never sees half an archive.
    // Unique per process, thread and call, so that concurrent builds never share a file.
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let thread = format!("{:?}", std::thread::current().id());
    let thread: String = thread.chars().filter(char::is_ascii_digit).collect();
    let tmp = out_dir.join(format!(
        ".{}.{}.{thread}.{nanos}.tmp",
        fmu_file_name(),
        std::process::id()
    ));
    let result = write_zip(
        &tmp,
        &[
            ("modelDescription.xml", xml.as_bytes(), 0o644),
            (
                &format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
                &so,
                0o755,
            ),
            ("documentation/index.html", html.as_bytes(), 0o644),
        ],
    )
    .and_then(|_| {
        std::fs::rename(&tmp, &path)
            .map_err(|e| format!("cannot move the FMU to {}: {e}", path.display()))
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map(|_| path)
}

fn write_zip(path: &Path, files: &[(&str, &[u8], u32)]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("cannot write {}: {e}", path.display());
    let file = std::fs::File::create(path).map_err(|e| err(&e))?;
    let mut zip = zip::ZipWriter::new(file);
    for (name, data, mode) in files {
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(*mode);
        zip.start_file(*name, options).map_err(|e| err(&e))?;
        zip.write_all(data).map_err(|e| err(&e))?;
    }
    zip.finish().map_err(|e| err(&e))?;
    Ok(())
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn table(out: &mut String, title: &str, vars: &[(usize, &Variable)], d: &Defaults, start: bool) {
    let _ = writeln!(out, "<h2>{title}</h2>\n<table>");
    let _ = write!(
        out,
        "<tr><th>name</th><th>value reference</th><th>unit</th>"
    );
    if start {
        out.push_str("<th>start / default</th>");
    }
    out.push_str("<th>description</th></tr>\n");
    for (vr, v) in vars {
        let _ = write!(
            out,
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td>",
            html_escape(v.name),
            html_escape(v.unit)
        );
        if start {
            let s = match v.access {
                Access::Calculated(f) => format!("{:?}", f(&d.robot)),
                _ => start_value(v, d).unwrap_or_default(),
            };
            let _ = write!(out, "<td>{}</td>", html_escape(&s));
        }
        let _ = writeln!(out, "<td>{}</td></tr>", html_escape(v.description));
    }
    out.push_str("</table>\n");
}

/// The variable table of the README (Markdown), from the variable table; a test keeps the
/// README's copy between `<!-- variables:begin -->` and `<!-- variables:end -->` current.
pub fn variables_markdown() -> Result<String, crate::model::ModelError> {
    let d = Defaults::new()?;
    let mut o = String::new();
    type Pick<'a> = &'a dyn Fn(&Variable) -> bool;
    let groups: [(&str, Pick); 5] = [
        ("Inputs", &|v| v.causality() == Causality::Input),
        (
            "Continuous states (also outputs; `initial=\"exact\"`)",
            &|v| matches!(v.access, Access::State(_)),
        ),
        ("Outputs", &|v| matches!(v.access, Access::Output { .. })),
        (
            "Parameters (fixed: set them before the end of initialization)",
            &|v| v.causality() == Causality::Parameter,
        ),
        ("Calculated parameters", &|v| {
            matches!(v.access, Access::Calculated(_))
        }),
    ];
    for (title, pick) in groups {
        let _ = writeln!(
            o,
            "**{title}**\n\n| name | unit | start / value | description |\n|---|---|---|---|"
        );
        for v in VARIABLES.iter().filter(|v| pick(v)) {
            let start = match v.access {
                Access::Calculated(f) => format!("{:.6}", f(&d.robot)),
                Access::Output { .. } => String::new(),
                _ => start_value(v, &d).unwrap_or_default(),
            };
            let _ = writeln!(
                o,
                "| `{}` | {} | {} | {} |",
                v.name,
                v.unit,
                start,
                v.description.replace('|', "\\|")
            );
        }
        o.push('\n');
    }
    o.push_str("`drive_mode`: ");
    let modes: Vec<String> = DRIVE_MODES
        .iter()
        .map(|(m, name, desc)| format!("{} = `{name}` ({desc})", *m as i32))
        .collect();
    o.push_str(&modes.join("; "));
    o.push('\n');
    Ok(o)
}

/// `documentation/index.html` of the FMU, from the variable table.
pub fn documentation_html() -> Result<String, crate::model::ModelError> {
    let d = Defaults::new()?;
    let pick = |f: &dyn Fn(&Variable) -> bool| -> Vec<(usize, &'static Variable)> {
        VARIABLES.iter().enumerate().filter(|(_, v)| f(v)).collect()
    };
    let mut o = String::new();
    let _ = write!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{id}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #aaa;padding:2px 6px;text-align:left}}</style></head>\n<body>\n\
         <h1>{id}: the origami-wheel robot (FMI 2.0 Model Exchange)</h1>\n\
         <p>A two-wheeled robot whose wheels are rigid-foldable waterbomb origami cylinders, after \
         Fonseca &amp; Savi, <i>Int. J. Non-Linear Mech.</i> 125 (2020). Shape-memory-alloy (SMA) \
         springs around each wheel change its radius when heated (inputs <code>T_A</code>, \
         <code>T_B</code>), against an axial bias spring. The chassis rolls on the floor without \
         slipping; the 9 continuous states are the position and heading of the robot, the two \
         wheel radii and their rates. The wheels are driven either by torques \
         (<code>drive_mode = torque</code>, inputs <code>tau_A</code>, <code>tau_B</code>) or by \
         a speed servo (<code>drive_mode = speed</code>, input <code>v_ref</code>).</p>\n\
         <h2>Use</h2>\n<ul>\n<li>Model Exchange only, no events, no event indicators; \
         GUID <code>{guid}</code>.</li>\n\
         <li>Set parameters before or during initialization; the states start at the \
         model's default state for the default parameters (setting a parameter does not move \
         them; set the states explicitly if needed).</li>\n\
         <li>A state outside the range where the origami cell exists (e.g. a radius outside \
         [<code>R_closed</code>, <code>R_open</code>]) makes <code>fmi2GetDerivatives</code> \
         return <code>fmi2Discard</code>: reduce the step size.</li>\n\
         <li>Exact directional derivatives (dual numbers) of the state derivatives and of the \
         outputs {exact} with respect to states and inputs; FMU state get/set and \
         serialization are supported.</li>\n\
         <li>Default experiment: {t0} s to {t1} s, relative tolerance {tol}.</li>\n</ul>\n",
        id = MODEL_IDENTIFIER,
        guid = GUID,
        t0 = DEFAULT_EXPERIMENT.start_time,
        t1 = DEFAULT_EXPERIMENT.stop_time,
        tol = DEFAULT_EXPERIMENT.tolerance,
        exact = exact_output_names()
            .iter()
            .map(|n| format!("<code>{n}</code>"))
            .collect::<Vec<_>>()
            .join(", "),
    );
    table(
        &mut o,
        "Inputs",
        &pick(&|v| v.causality() == Causality::Input),
        &d,
        true,
    );
    table(
        &mut o,
        "Continuous states (outputs)",
        &pick(&|v| matches!(v.access, Access::State(_))),
        &d,
        true,
    );
    table(
        &mut o,
        "Outputs",
        &pick(&|v| matches!(v.access, Access::Output { .. })),
        &d,
        false,
    );
    table(
        &mut o,
        "Parameters",
        &pick(&|v| v.causality() == Causality::Parameter),
        &d,
        true,
    );
    o.push_str("<p><code>drive_mode</code>: ");
    for (m, name, desc) in DRIVE_MODES {
        let _ = write!(
            o,
            "{} = <code>{name}</code> ({}); ",
            *m as i32,
            html_escape(desc)
        );
    }
    o.push_str("</p>\n");
    table(
        &mut o,
        "Calculated parameters (value at the default parameters)",
        &pick(&|v| v.causality() == Causality::CalculatedParameter),
        &d,
        true,
    );
    table(
        &mut o,
        "State derivatives",
        &pick(&|v| matches!(v.access, Access::Derivative(_))),
        &d,
        false,
    );
    o.push_str("</body>\n</html>\n");
    Ok(o)
}

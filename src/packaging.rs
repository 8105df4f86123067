//! Packs the FMUs: `modelDescription.xml` (generated from the model's variable table),
//! `binaries/linux64/<id>.so` (the cdylib of the model's crate under `fmus/`, renamed) and
//! `documentation/index.html` (generated from the same table); and the FMI 3.0 FMUs the same
//! way into `target/fmu3/`, with `binaries/x86_64-linux/<id>.so` from the crates under
//! `fmus3/` (cargo library `lib<id>3.so`, so that the two libraries of one model do not
//! collide in `target/<profile>/`).
//!
//! [`build_fmus`] only packs: the libraries must have been built (`cargo build --release
//! --workspace`, or [`cargo_build_libraries`], which `cargo run --release --bin build-fmu`
//! calls first). They are looked up in the cargo profile directory of the running
//! executable (`target/<profile>/`).
use crate::fmi2::guid::guid_attribute;
use crate::fmu::{documentation_html, FmuModel};
use crate::heater_fmu::HeaterFmu;
use crate::robot_fmu::RobotFmu;
use crate::steering_fmu::SteeringFmu;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The FMUs of the project: cargo package of the library and model identifier.
pub const FMUS: &[(&str, &str)] = &[
    ("fmu-origami-robot", "OrigamiRobot"),
    ("fmu-sma-heater", "SmaHeater"),
    ("fmu-steering", "Steering"),
];

/// The FMI 3.0 FMUs: cargo package of the library and model identifier.
pub const FMUS3: &[(&str, &str)] = &[
    ("fmu3-origami-robot", "OrigamiRobot"),
    ("fmu3-sma-heater", "SmaHeater"),
    ("fmu3-steering", "Steering"),
];

/// The FMI version an FMU is packed for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
}

impl Fmi {
    /// The platform folder under `binaries/`.
    pub fn platform(self) -> &'static str {
        match self {
            Fmi::V2 => "linux64",
            Fmi::V3 => "x86_64-linux",
        }
    }

    /// How cargo names the cdylib of a model for this version.
    pub fn library_file(self, identifier: &str) -> String {
        match self {
            Fmi::V2 => format!("lib{identifier}.so"),
            Fmi::V3 => format!("lib{identifier}3.so"),
        }
    }

    /// The identity compiled into the library (GUID or instantiationToken).
    fn identity<M: FmuModel>(self) -> &'static str {
        match self {
            Fmi::V2 => M::info().guid,
            Fmi::V3 => M::info().token,
        }
    }
}

/// How cargo names the cdylib of a model.
pub fn library_file(identifier: &str) -> String {
    Fmi::V2.library_file(identifier)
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

/// `target/fmu3`: where the FMI 3.0 FMUs go.
pub fn default_fmu3_dir() -> Result<PathBuf, String> {
    Ok(default_fmu_dir()?.with_file_name("fmu3"))
}

/// Build the FMU libraries with cargo, in the profile of the running executable (the
/// `xtask` way: `cargo run --bin build-fmu` builds the binary, which builds the libraries).
pub fn cargo_build_libraries() -> Result<(), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let profile = profile_dir()?;
    let release = profile.file_name().is_some_and(|n| n == "release");
    let mut cmd = std::process::Command::new(&cargo);
    cmd.arg("build")
        .arg("--manifest-path")
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"));
    if release {
        cmd.arg("--release");
    }
    for (package, _) in FMUS.iter().chain(FMUS3) {
        cmd.args(["-p", package]);
    }
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {}: {e}", cargo.to_string_lossy()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "cargo build of the FMU libraries failed ({status})"
        ))
    }
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}

/// The shared library of model `M` built in this profile, checked to carry the GUID
/// compiled into this crate (otherwise it was built from another model description).
pub fn find_library<M: FmuModel>() -> Result<PathBuf, String> {
    find_library_for::<M>(Fmi::V2)
}

/// [`find_library`] for one FMI version (checked for its GUID or instantiationToken).
pub fn find_library_for<M: FmuModel>(fmi: Fmi) -> Result<PathBuf, String> {
    let info = M::info();
    let file = fmi.library_file(info.identifier);
    let identity = fmi.identity::<M>();
    let profile = profile_dir()?;
    let path = profile.join(&file);
    if !path.is_file() {
        return Err(format!(
            "{file} not found in {}; build it with `cargo build --release --workspace` or \
             `cargo run --release --bin build-fmu`",
            profile.display()
        ));
    }
    let bytes = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    if !contains(&bytes, identity.as_bytes()) {
        return Err(format!(
            "{} is stale: it was not built from the current model description of {} ({}); \
             rebuild it with `cargo build --release --workspace`",
            path.display(),
            info.identifier,
            identity
        ));
    }
    Ok(path)
}

/// The generated FMI 2.0 model description, checked against the GUID compiled in.
pub fn checked_model_description<M: FmuModel>() -> Result<String, String> {
    let info = M::info();
    let xml = crate::fmi2::xml::model_description_xml::<M>()
        .map_err(|e| format!("cannot generate the XML of {}: {e}", info.identifier))?;
    let guid = guid_attribute(&xml).unwrap_or("");
    if guid != info.guid {
        return Err(format!(
            "the library was compiled with GUID {}, but the model description of {} generated \
             now has {guid}: regenerate the committed XML with \
             `UPDATE_MODEL_DESCRIPTION=1 cargo test --release --test model_description`, then \
             rebuild",
            info.guid, info.identifier
        ));
    }
    Ok(xml)
}

/// The generated FMI 3.0 model description, checked against the token compiled in.
pub fn checked_model_description3<M: FmuModel>() -> Result<String, String> {
    let info = M::info();
    let xml = crate::fmi3::xml::model_description_xml::<M>().map_err(|e| {
        format!(
            "cannot generate the FMI 3.0 XML of {}: {e}",
            info.identifier
        )
    })?;
    let token = crate::fmi2::guid::token_attribute(&xml).unwrap_or("");
    if token != info.token {
        return Err(format!(
            "the library was compiled with instantiationToken {}, but the FMI 3.0 model \
             description of {} generated now has {token}: regenerate the committed XML with \
             `UPDATE_MODEL_DESCRIPTION=1 cargo test --release --test model_description`, then \
             rebuild",
            info.token, info.identifier
        ));
    }
    Ok(xml)
}

/// Build `<out_dir>/<id>.fmu` for model `M` and return its path.
pub fn build_fmu<M: FmuModel>(out_dir: &Path) -> Result<PathBuf, String> {
    build_fmu_for::<M>(out_dir, Fmi::V2)
}

/// [`build_fmu`] for one FMI version.
pub fn build_fmu_for<M: FmuModel>(out_dir: &Path, fmi: Fmi) -> Result<PathBuf, String> {
    let id = M::info().identifier;
    let (xml, what) = match fmi {
        Fmi::V2 => (
            checked_model_description::<M>()?,
            "FMI 2.0 Model Exchange and Co-Simulation (an embedded error-controlled \
             Dormand–Prince 5(4) solver), binaries for linux64",
        ),
        Fmi::V3 => (
            checked_model_description3::<M>()?,
            "FMI 3.0 Model Exchange and Co-Simulation (the same embedded error-controlled \
             Dormand–Prince 5(4) solver as the FMI 2.0 FMU), binaries for x86_64-linux",
        ),
    };
    let library = find_library_for::<M>(fmi)?;
    let so =
        std::fs::read(&library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    let html = documentation_html::<M>(id, what)
        .map_err(|e| format!("cannot generate the documentation: {e}"))?;
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{id}.fmu"));
    // Write next to the target and rename, so that a reader never sees half an archive.
    // Unique per process, thread and call, so that concurrent builds never share a file.
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let thread = format!("{:?}", std::thread::current().id());
    let thread: String = thread.chars().filter(char::is_ascii_digit).collect();
    let tmp = out_dir.join(format!(
        ".{id}.fmu.{}.{thread}.{nanos}.tmp",
        std::process::id()
    ));
    let result = write_zip(
        &tmp,
        &[
            ("modelDescription.xml", xml.as_bytes(), 0o644),
            (&format!("binaries/{}/{id}.so", fmi.platform()), &so, 0o755),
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

/// Pack every FMU of the project into `out_dir`.
pub fn build_fmus(out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    Ok(vec![
        build_fmu::<RobotFmu>(out_dir)?,
        build_fmu::<HeaterFmu>(out_dir)?,
        build_fmu::<SteeringFmu>(out_dir)?,
    ])
}

/// Pack every FMI 3.0 FMU of the project into `out_dir` (`target/fmu3` by default).
pub fn build_fmus3(out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    Ok(vec![
        build_fmu_for::<RobotFmu>(out_dir, Fmi::V3)?,
        build_fmu_for::<HeaterFmu>(out_dir, Fmi::V3)?,
        build_fmu_for::<SteeringFmu>(out_dir, Fmi::V3)?,
    ])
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

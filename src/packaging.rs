//! Packs the FMUs: `modelDescription.xml` (generated from the model's variable table),
//! one binary per platform (`binaries/linux64/<id>.so`, `binaries/win64/<id>.dll`: the
//! cdylib of the model's crate under `fmus/`, renamed; [`crate::platform`]) and
//! `documentation/index.html` (generated from the same table); and the FMI 3.0 FMUs the same
//! way into `target/fmu3/`, with `binaries/x86_64-linux/<id>.so` (`x86_64-windows/<id>.dll`)
//! from the crates under `fmus3/` (cargo library `<id>3`, so that the two libraries of one
//! model do not collide in `target/<profile>/`; renamed when packed).
//!
//! [`build_fmus`] only packs: the libraries must have been built (`cargo build --release
//! --workspace`, or [`cargo_build_libraries`], which `cargo run --release --bin build-fmu`
//! calls first, for the host and for every other platform whose toolchain is installed).
//! They are looked up in the cargo profile directory of the running executable
//! (`target/<profile>/`, `target/<triple>/<profile>/` for a cross build).
use crate::fmi2::guid::guid_attribute;
use crate::fmu::{documentation_html, FmuModel};
use crate::heater_fmu::HeaterFmu;
use crate::platform::{self, Platform};
use crate::profile_fmu::ProfileFmu;
use crate::robot_fmu::RobotFmu;
use crate::steering_fmu::SteeringFmu;
use crate::terrain_fmu::TerrainFmu;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The FMUs of the project: cargo package of the library and model identifier.
pub const FMUS: &[(&str, &str)] = &[
    ("fmu-origami-robot", "OrigamiRobot"),
    ("fmu-sma-heater", "SmaHeater"),
    ("fmu-steering", "Steering"),
    ("fmu-terrain", "Terrain"),
    ("fmu-current-profile", "CurrentProfile"),
];

/// The FMI 3.0 FMUs: cargo package of the library and model identifier.
pub const FMUS3: &[(&str, &str)] = &[
    ("fmu3-origami-robot", "OrigamiRobot"),
    ("fmu3-sma-heater", "SmaHeater"),
    ("fmu3-steering", "Steering"),
    ("fmu3-terrain", "Terrain"),
    ("fmu3-current-profile", "CurrentProfile"),
];

/// The FMI version an FMU is packed for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
}

impl Fmi {
    /// cargo's library name of a model's cdylib for this version (`<id>`, `<id>3`).
    pub fn library_name(self, identifier: &str) -> String {
        match self {
            Fmi::V2 => identifier.to_owned(),
            Fmi::V3 => format!("{identifier}3"),
        }
    }

    /// The identity compiled into the library (GUID or instantiationToken).
    fn identity<M: FmuModel>(self) -> &'static str {
        match self {
            Fmi::V2 => M::info().guid,
            Fmi::V3 => M::info().token,
        }
    }

    /// The archive entry of platform `p`'s binary, where this version has a folder for it.
    fn binary_entry(self, p: &Platform, identifier: &str) -> Option<String> {
        match self {
            Fmi::V2 => p.fmi2_binary(identifier),
            Fmi::V3 => Some(p.fmi3_binary(identifier)),
        }
    }

    fn packages(self) -> &'static [(&'static str, &'static str)] {
        match self {
            Fmi::V2 => FMUS,
            Fmi::V3 => FMUS3,
        }
    }
}

/// How cargo names the FMI 2.0 cdylib of a model on the host.
pub fn library_file(identifier: &str) -> String {
    host_platform().library_file(identifier)
}

/// The platform of the running program (packaging runs on one of [`platform::PLATFORMS`]).
pub fn host_platform() -> &'static Platform {
    platform::host().unwrap_or(&platform::LINUX_X86_64)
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
/// `xtask` way: `cargo run --bin build-fmu` builds the binary, which builds the libraries):
/// for the host, then for every other FMI 2.0 platform whose toolchain is installed
/// ([`platform::fmi2_cross_platforms`]). Prints one line naming the platforms left out and
/// how to add them. Returns the platforms built, the host first.
pub fn cargo_build_libraries() -> Result<Vec<&'static Platform>, String> {
    let (cross, left_out) = platform::fmi2_cross_platforms();
    cargo_build_for(None)?;
    for p in &cross {
        cargo_build_for(Some(p))?;
    }
    if let Some(line) = platform::left_out_line(&left_out, true) {
        println!("{line}");
    }
    let mut built = vec![host_platform()];
    built.extend(cross);
    Ok(built)
}

/// `cargo build [--release] [--target <triple>] -p <each FMU crate>` (FMI 2.0 and 3.0).
pub fn cargo_build_for(target: Option<&Platform>) -> Result<(), String> {
    let packages: Vec<&str> = FMUS
        .iter()
        .chain(FMUS3)
        .map(|(package, _)| *package)
        .collect();
    cargo_build_packages(target, &packages)
}

/// `cargo build [--release] [--target <triple>] -p <package>...` in the profile of the
/// running executable.
pub fn cargo_build_packages(target: Option<&Platform>, packages: &[&str]) -> Result<(), String> {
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
    if let Some(p) = target {
        cmd.args(["--target", p.triple]);
    }
    for package in packages {
        cmd.args(["-p", package]);
    }
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {}: {e}", cargo.to_string_lossy()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "cargo build of the FMU libraries{} failed ({status})",
            target.map_or(String::new(), |p| format!(" for {}", p.triple))
        ))
    }
}

/// The platforms to pack from libraries built before (`build-fmu --no-cargo`): the host,
/// and the other FMI 2.0 platforms whose toolchain is installed and whose libraries of
/// every FMU are there. Prints the same one line as [`cargo_build_libraries`] for the
/// platforms left out.
pub fn built_platforms() -> Vec<&'static Platform> {
    let (cross, left_out) = platform::fmi2_cross_platforms();
    if let Some(line) = platform::left_out_line(&left_out, true) {
        println!("{line}");
    }
    let mut built = vec![host_platform()];
    built.extend(cross.into_iter().filter(|p| {
        [Fmi::V2, Fmi::V3].iter().all(|&fmi| {
            fmi.packages().iter().all(|(_, id)| {
                platform_library_path(p, &fmi.library_name(id)).is_ok_and(|path| path.is_file())
            })
        })
    }));
    built
}

/// Where the library whose cargo name is `name` for platform `p` is built in this profile.
pub fn platform_library_path(p: &Platform, name: &str) -> Result<PathBuf, String> {
    let profile = profile_dir()?;
    let (Some(profile_name), Some(target)) = (profile.file_name(), profile.parent()) else {
        return Err(format!(
            "{} is no cargo profile directory",
            profile.display()
        ));
    };
    let dir = p.profile_dir(target, &profile_name.to_string_lossy());
    Ok(dir.join(p.library_file(name)))
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}

/// The shared library of model `M` built in this profile for the host, checked to carry
/// the GUID compiled into this crate (otherwise it was built from another model
/// description).
pub fn find_library<M: FmuModel>() -> Result<PathBuf, String> {
    find_platform_library::<M>(host_platform())
}

/// [`find_library`] for platform `p`.
pub fn find_platform_library<M: FmuModel>(p: &Platform) -> Result<PathBuf, String> {
    find_library_for::<M>(p, Fmi::V2)
}

/// The library of model `M` for platform `p` and FMI version `fmi`, checked to carry the
/// GUID (FMI 2.0) or instantiationToken (FMI 3.0) compiled into this crate.
pub fn find_library_for<M: FmuModel>(p: &Platform, fmi: Fmi) -> Result<PathBuf, String> {
    let info = M::info();
    let path = platform_library_path(p, &fmi.library_name(info.identifier))?;
    let identity = fmi.identity::<M>();
    let build = if p.is_host() {
        "`cargo build --release --workspace` or `cargo run --release --bin build-fmu`".to_owned()
    } else {
        format!(
            "`cargo run --release --bin build-fmu` (with the {} toolchain)",
            p.triple
        )
    };
    if !path.is_file() {
        return Err(format!(
            "{} not found; build it with {build}",
            path.display()
        ));
    }
    let bytes = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    if !contains(&bytes, identity.as_bytes()) {
        return Err(format!(
            "{} is stale: it was not built from the current model description of {} ({}); \
             rebuild it with {build}",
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

/// Build `<out_dir>/<id>.fmu` (FMI 2.0) for model `M` with the host's binary only, and
/// return its path.
pub fn build_fmu<M: FmuModel>(out_dir: &Path) -> Result<PathBuf, String> {
    build_fmu_for::<M>(out_dir, &[host_platform()], Fmi::V2)
}

/// [`build_fmu`] for FMI 3.0.
pub fn build_fmu3<M: FmuModel>(out_dir: &Path) -> Result<PathBuf, String> {
    build_fmu_for::<M>(out_dir, &[host_platform()], Fmi::V3)
}

/// The platforms an FMI 2.0 FMU carries, for its documentation: `linux64, win64`.
pub fn platform_list(platforms: &[&Platform]) -> String {
    let dirs: Vec<&str> = platforms.iter().filter_map(|p| p.fmi2_dir).collect();
    dirs.join(", ")
}

/// The platforms an FMI 3.0 FMU carries: `x86_64-linux, x86_64-windows`.
pub fn platform_list3(platforms: &[&Platform]) -> String {
    let dirs: Vec<&str> = platforms.iter().map(|p| p.fmi3_dir).collect();
    dirs.join(", ")
}

/// Build `<out_dir>/<id>.fmu` for model `M` and FMI version `fmi` with a binary for each of
/// `platforms` (for FMI 2.0 each must have an FMI 2.0 folder), and return its path.
pub fn build_fmu_for<M: FmuModel>(
    out_dir: &Path,
    platforms: &[&Platform],
    fmi: Fmi,
) -> Result<PathBuf, String> {
    let id = M::info().identifier;
    let (xml, what) = match fmi {
        Fmi::V2 => (
            checked_model_description::<M>()?,
            format!(
                "FMI 2.0 Model Exchange and Co-Simulation (an embedded error-controlled \
                 Dormand–Prince 5(4) or 8(5,3) solver), binaries for {}",
                platform_list(platforms)
            ),
        ),
        Fmi::V3 => (
            checked_model_description3::<M>()?,
            format!(
                "FMI 3.0 Model Exchange and Co-Simulation (the same embedded error-controlled \
                 solver as the FMI 2.0 FMU), binaries for {}",
                platform_list3(platforms)
            ),
        ),
    };
    let mut binaries = vec![];
    for p in platforms {
        let entry = fmi
            .binary_entry(p, id)
            .ok_or_else(|| format!("FMI 2.0 has no binaries folder for {}", p.triple))?;
        let library = find_library_for::<M>(p, fmi)?;
        let bytes = std::fs::read(&library)
            .map_err(|e| format!("cannot read {}: {e}", library.display()))?;
        binaries.push((entry, bytes));
    }
    let html = documentation_html::<M>(id, &what)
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
    let mut files: Vec<(&str, &[u8], u32)> = vec![("modelDescription.xml", xml.as_bytes(), 0o644)];
    for (entry, bytes) in &binaries {
        files.push((entry, bytes, 0o755));
    }
    files.push(("documentation/index.html", html.as_bytes(), 0o644));
    let result = write_zip(&tmp, &files).and_then(|_| {
        std::fs::rename(&tmp, &path)
            .map_err(|e| format!("cannot move the FMU to {}: {e}", path.display()))
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map(|_| path)
}

/// Pack every FMU of the project into `out_dir` with the host's binaries only.
pub fn build_fmus(out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    build_fmus_for(out_dir, &[host_platform()])
}

/// Pack every FMU of the project into `out_dir`, with a binary for each of `platforms`.
pub fn build_fmus_for(out_dir: &Path, platforms: &[&Platform]) -> Result<Vec<PathBuf>, String> {
    build_all(out_dir, platforms, Fmi::V2)
}

/// Pack every FMI 3.0 FMU of the project into `out_dir` (`target/fmu3` by default) with the
/// host's binaries only.
pub fn build_fmus3(out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    build_fmus3_for(out_dir, &[host_platform()])
}

/// Pack every FMI 3.0 FMU of the project into `out_dir`, a binary for each of `platforms`.
pub fn build_fmus3_for(out_dir: &Path, platforms: &[&Platform]) -> Result<Vec<PathBuf>, String> {
    build_all(out_dir, platforms, Fmi::V3)
}

fn build_all(out_dir: &Path, platforms: &[&Platform], fmi: Fmi) -> Result<Vec<PathBuf>, String> {
    Ok(vec![
        build_fmu_for::<RobotFmu>(out_dir, platforms, fmi)?,
        build_fmu_for::<HeaterFmu>(out_dir, platforms, fmi)?,
        build_fmu_for::<SteeringFmu>(out_dir, platforms, fmi)?,
        build_fmu_for::<TerrainFmu>(out_dir, platforms, fmi)?,
        build_fmu_for::<ProfileFmu>(out_dir, platforms, fmi)?,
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

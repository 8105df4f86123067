//! The platforms an FMU carries binaries for, with what building for each needs: the Rust
//! target, the `binaries/` folder of FMI 2.0 and of FMI 3.0, cargo's name of a cdylib, the
//! cross linker and the Debian package that brings it. The packagers ([`crate::packaging`],
//! and the FMI 3.0 one) and the master's loader read this list; nothing else names a
//! platform.
//!
//! The cross linkers are also set in the project's `.cargo/config.toml` (with the Windows
//! C runtime linked statically), so that a plain `cargo build --target <triple>` works;
//! a unit test keeps the two in step.
use std::path::{Path, PathBuf};

/// One platform an FMU can carry a binary for.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The Rust target triple (`rustup target add <triple>`).
    pub triple: &'static str,
    /// The folder under `binaries/` in an FMI 2.0 FMU; `None` where FMI 2.0 names none
    /// (it knows only win32/win64, linux32/linux64, darwin32/darwin64).
    pub fmi2_dir: Option<&'static str>,
    /// The folder under `binaries/` in an FMI 3.0 FMU (`<arch>-<sys>`, FMI 3.0 §2.5.1.1).
    pub fmi3_dir: &'static str,
    /// cargo's file name of a cdylib is `<lib_prefix><name>.<lib_suffix>`.
    pub lib_prefix: &'static str,
    /// The library suffix without the dot: `so`, `dll`.
    pub lib_suffix: &'static str,
    /// The C compiler that links for this target when it is not the host; `None` for the
    /// host itself.
    pub cross_linker: Option<&'static str>,
    /// The Debian packages that bring the cross linker.
    pub debian_packages: &'static [&'static str],
}

/// Linux on x86_64 (the host of the project's machines).
pub const LINUX_X86_64: Platform = Platform {
    triple: "x86_64-unknown-linux-gnu",
    fmi2_dir: Some("linux64"),
    fmi3_dir: "x86_64-linux",
    lib_prefix: "lib",
    lib_suffix: "so",
    cross_linker: None,
    debian_packages: &[],
};

/// 64-bit Windows, cross-built with MinGW-w64 (the C runtime linked statically).
pub const WINDOWS_X86_64: Platform = Platform {
    triple: "x86_64-pc-windows-gnu",
    fmi2_dir: Some("win64"),
    fmi3_dir: "x86_64-windows",
    lib_prefix: "",
    lib_suffix: "dll",
    cross_linker: Some("x86_64-w64-mingw32-gcc"),
    debian_packages: &["gcc-mingw-w64-x86-64"],
};

/// Linux on 64-bit ARM: FMI 3.0 only (FMI 2.0 has no folder for it).
pub const LINUX_AARCH64: Platform = Platform {
    triple: "aarch64-unknown-linux-gnu",
    fmi2_dir: None,
    fmi3_dir: "aarch64-linux",
    lib_prefix: "lib",
    lib_suffix: "so",
    cross_linker: Some("aarch64-linux-gnu-gcc"),
    debian_packages: &["gcc-aarch64-linux-gnu"],
};

/// Every platform the project knows, the host first.
pub const PLATFORMS: &[&Platform] = &[&LINUX_X86_64, &WINDOWS_X86_64, &LINUX_AARCH64];

/// The environment variable that restricts the platforms packed (a comma-separated list of
/// FMI 2.0 or 3.0 folder names or triples, e.g. `linux64`); unset: every one that can be
/// built here.
pub const PLATFORMS_ENV: &str = "ORIGAMI_FMU_PLATFORMS";

/// The platform this program was compiled for, if it is one of [`PLATFORMS`].
pub const HOST: Option<&Platform> = if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
    Some(&LINUX_X86_64)
} else if cfg!(all(windows, target_arch = "x86_64")) {
    Some(&WINDOWS_X86_64)
} else if cfg!(all(target_os = "linux", target_arch = "aarch64")) {
    Some(&LINUX_AARCH64)
} else {
    None
};

/// [`HOST`].
pub fn host() -> Option<&'static Platform> {
    HOST
}

/// The platform with this triple or FMI 2.0 / FMI 3.0 folder name.
pub fn by_name(name: &str) -> Option<&'static Platform> {
    PLATFORMS
        .iter()
        .copied()
        .find(|p| p.triple == name || p.fmi2_dir == Some(name) || p.fmi3_dir == name)
}

/// What a cross build for a platform lacks on this machine.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Missing {
    /// `rustup target add <triple>` was not run (no standard library for the target).
    RustTarget,
    /// The cross linker is not on `PATH`.
    Linker(String),
}

impl Platform {
    /// Whether this is the platform the running program was compiled for.
    pub fn is_host(&self) -> bool {
        host() == Some(self)
    }

    /// cargo's file name of the cdylib whose library name is `name`.
    pub fn library_file(&self, name: &str) -> String {
        format!("{}{name}.{}", self.lib_prefix, self.lib_suffix)
    }

    /// `binaries/<fmi2_dir>/<id>.<suffix>` in an FMI 2.0 FMU.
    pub fn fmi2_binary(&self, identifier: &str) -> Option<String> {
        self.fmi2_dir
            .map(|d| format!("binaries/{d}/{identifier}.{}", self.lib_suffix))
    }

    /// `binaries/<fmi3_dir>/<id>.<suffix>` in an FMI 3.0 FMU.
    pub fn fmi3_binary(&self, identifier: &str) -> String {
        format!(
            "binaries/{}/{identifier}.{}",
            self.fmi3_dir, self.lib_suffix
        )
    }

    /// Where cargo puts this platform's artifacts of `profile` (`release`, `debug`) under
    /// the target directory: `target/<profile>` for the host, `target/<triple>/<profile>`
    /// for a cross build.
    pub fn profile_dir(&self, target_dir: &Path, profile: &str) -> PathBuf {
        if self.is_host() {
            target_dir.join(profile)
        } else {
            target_dir.join(self.triple).join(profile)
        }
    }

    /// The cross linker cargo will use: `CARGO_TARGET_<TRIPLE>_LINKER` if set, else
    /// [`Platform::cross_linker`].
    pub fn linker(&self) -> Option<String> {
        let var = format!(
            "CARGO_TARGET_{}_LINKER",
            self.triple.to_ascii_uppercase().replace('-', "_")
        );
        std::env::var(var)
            .ok()
            .or_else(|| self.cross_linker.map(str::to_owned))
    }

    /// What is missing on this machine to build for this platform (empty: nothing; the
    /// host lacks nothing).
    pub fn missing(&self) -> Vec<Missing> {
        if self.is_host() {
            return vec![];
        }
        let mut missing = vec![];
        if !rust_target_installed(self.triple) {
            missing.push(Missing::RustTarget);
        }
        if let Some(linker) = self.linker() {
            if find_program(&linker).is_none() {
                missing.push(Missing::Linker(linker));
            }
        }
        missing
    }

    /// The commands that add what [`Platform::missing`] reported.
    pub fn install_hint(&self, missing: &[Missing]) -> String {
        let mut steps = vec![];
        if missing.contains(&Missing::RustTarget) {
            steps.push(format!("rustup target add {}", self.triple));
        }
        if missing.iter().any(|m| matches!(m, Missing::Linker(_))) {
            steps.push(format!(
                "apt-get install {}",
                self.debian_packages.join(" ")
            ));
        }
        steps.join(" && ")
    }
}

/// Whether the standard library of `triple` is installed for the `rustc` cargo uses.
fn rust_target_installed(triple: &str) -> bool {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let out = std::process::Command::new(rustc)
        .args(["--print", "target-libdir", "--target", triple])
        .output();
    let Ok(out) = out else { return false };
    if !out.status.success() {
        return false;
    }
    let dir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    std::fs::read_dir(dir).is_ok_and(|entries| {
        entries.flatten().any(|e| {
            let name = e.file_name();
            let name = name.to_string_lossy();
            name.starts_with("libstd-") && name.ends_with(".rlib")
        })
    })
}

/// `program` on `PATH` (or as given, if it holds a path separator).
pub fn find_program(program: &str) -> Option<PathBuf> {
    let p = Path::new(program);
    if p.components().count() > 1 {
        return p.is_file().then(|| p.to_path_buf());
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(program))
        .find(|f| f.is_file())
}

/// Platforms that can be built here, and platforms left out with what they lack.
pub type Split = (
    Vec<&'static Platform>,
    Vec<(&'static Platform, Vec<Missing>)>,
);

/// The FMI 2.0 platforms to pack besides the host (those with an FMI 2.0 folder).
pub fn fmi2_cross_platforms() -> Split {
    cross_platforms(true)
}

/// The platforms to pack besides the host, after [`PLATFORMS_ENV`]: for FMI 2.0 (`fmi2`)
/// only those with an FMI 2.0 folder, for FMI 3.0 all of them.
pub fn cross_platforms(fmi2: bool) -> Split {
    let wanted = std::env::var(PLATFORMS_ENV).ok();
    let selected = |p: &Platform| match &wanted {
        None => true,
        Some(list) => list
            .split(',')
            .map(str::trim)
            .any(|n| by_name(n) == Some(p)),
    };
    let mut ready = vec![];
    let mut left_out = vec![];
    for &p in PLATFORMS {
        if p.is_host() || (fmi2 && p.fmi2_dir.is_none()) || !selected(p) {
            continue;
        }
        let missing = p.missing();
        if missing.is_empty() {
            ready.push(p);
        } else {
            left_out.push((p, missing));
        }
    }
    (ready, left_out)
}

/// The one line that says which platforms were left out and how to add them.
pub fn left_out_line(left_out: &[(&Platform, Vec<Missing>)], fmi2: bool) -> Option<String> {
    if left_out.is_empty() {
        return None;
    }
    let parts: Vec<String> = left_out
        .iter()
        .map(|(p, m)| {
            let dir = if fmi2 {
                p.fmi2_dir.unwrap_or(p.fmi3_dir)
            } else {
                p.fmi3_dir
            };
            format!("{dir} (add it: {})", p.install_hint(m))
        })
        .collect();
    Some(format!(
        "FMUs built without {}; set {PLATFORMS_ENV}=linux64 to stop asking",
        parts.join(", ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_files() {
        assert_eq!(host(), Some(&LINUX_X86_64));
        assert_eq!(by_name("win64"), Some(&WINDOWS_X86_64));
        assert_eq!(by_name("x86_64-windows"), Some(&WINDOWS_X86_64));
        assert_eq!(by_name("aarch64-unknown-linux-gnu"), Some(&LINUX_AARCH64));
        assert_eq!(by_name("darwin64"), None);
        assert_eq!(
            WINDOWS_X86_64.fmi2_binary("OrigamiRobot").as_deref(),
            Some("binaries/win64/OrigamiRobot.dll")
        );
        assert_eq!(
            LINUX_X86_64.fmi2_binary("OrigamiRobot").as_deref(),
            Some("binaries/linux64/OrigamiRobot.so")
        );
        assert_eq!(LINUX_AARCH64.fmi2_binary("OrigamiRobot"), None);
        assert_eq!(
            LINUX_AARCH64.fmi3_binary("OrigamiRobot"),
            "binaries/aarch64-linux/OrigamiRobot.so"
        );
        assert_eq!(WINDOWS_X86_64.library_file("Steering"), "Steering.dll");
        assert_eq!(LINUX_X86_64.library_file("Steering"), "libSteering.so");
        let t = Path::new("/t");
        assert_eq!(LINUX_X86_64.profile_dir(t, "release"), t.join("release"));
        assert_eq!(
            WINDOWS_X86_64.profile_dir(t, "release"),
            t.join("x86_64-pc-windows-gnu/release")
        );
        assert!(LINUX_X86_64.missing().is_empty());
    }

    #[test]
    fn left_out_is_one_line_with_the_commands() {
        let line = left_out_line(
            &[(
                &WINDOWS_X86_64,
                vec![
                    Missing::RustTarget,
                    Missing::Linker("x86_64-w64-mingw32-gcc".into()),
                ],
            )],
            true,
        )
        .unwrap();
        assert_eq!(
            line,
            "FMUs built without win64 (add it: rustup target add x86_64-pc-windows-gnu && \
             apt-get install gcc-mingw-w64-x86-64); set ORIGAMI_FMU_PLATFORMS=linux64 to stop \
             asking"
        );
        assert!(!line.contains('\n'));
        assert_eq!(left_out_line(&[], true), None);
    }

    /// `.cargo/config.toml` names the same cross linkers, and links Windows' C runtime
    /// statically.
    #[test]
    fn cargo_config_agrees() {
        let text =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/.cargo/config.toml"))
                .unwrap();
        let config: toml::Table = toml::from_str(&text).unwrap();
        for p in PLATFORMS.iter().filter(|p| !p.is_host()) {
            let section = &config["target"][p.triple];
            assert_eq!(section["linker"].as_str(), p.cross_linker, "{}", p.triple);
        }
        let flags = config["target"][WINDOWS_X86_64.triple]["rustflags"]
            .as_array()
            .unwrap();
        assert!(flags
            .iter()
            .any(|f| f.as_str() == Some("target-feature=+crt-static")));
    }
}

//! The project's FMU loader: unpack what this platform needs of a `.fmu` into a temporary
//! folder, read its model description, load the binary of this platform and resolve the
//! FMI 2.0 functions.
//! Pure Rust over `zip`, `roxmltree`, `tempfile` and `libloading`: it builds with no system
//! package. (The `fmi` crate stays in the tests as an independent importer.)
use std::ffi::CString;
use std::io::Read;
use std::path::{Path, PathBuf};

use super::api::Api;
use super::description::ModelDescription;
use super::instance::{Instance, Interface};

/// The FMI 2.0 `binaries/` folder and library suffix of this platform
/// ([`crate::platform::HOST`]).
pub const PLATFORM: (&str, &str) = match crate::platform::HOST {
    Some(p) => match p.fmi2_dir {
        Some(dir) => (dir, p.lib_suffix),
        None => (p.fmi3_dir, p.lib_suffix),
    },
    None => ("unknown-platform", "so"),
};

/// A loaded binary and its functions (the table is valid while the library is loaded:
/// every Instance borrows the Fmu that owns both).
struct Library {
    api: Api,
    _lib: libloading::Library,
}

/// An unpacked FMU with its binary loaded. Instances borrow it.
pub struct Fmu {
    pub md: ModelDescription,
    /// Where the archive was unpacked (removed on drop).
    dir: tempfile::TempDir,
    resources: CString,
    me: Option<Library>,
    cs: Option<Library>,
    /// Every status other than fmi2OK from a call of its instances is an error (as fmusim
    /// and OMSimulator treat it), not only those worse than fmi2Warning.
    pub strict: bool,
}

// A loaded library and C function pointers are usable from any thread; every instance made
// from an Fmu is confined to the thread that made it (Instance is not Send).
unsafe impl Send for Fmu {}
unsafe impl Sync for Fmu {}

/// The `file:` URI of an absolute path of this platform: `file:///abs/path` on POSIX,
/// `file:///C:/dir` or `file://server/share` on Windows, every byte outside RFC 3986's
/// unreserved set (and '/') escaped ([`crate::fmi2::uri::file_uri`]).
pub fn file_uri(path: &Path) -> String {
    crate::fmi2::uri::file_uri(
        path.as_os_str().as_encoded_bytes(),
        crate::fmi2::uri::Convention::HOST,
    )
}

fn open_library(dir: &Path, identifier: &str) -> Result<Library, String> {
    let (platform, suffix) = PLATFORM;
    let so: PathBuf = dir
        .join("binaries")
        .join(platform)
        .join(format!("{identifier}.{suffix}"));
    if !so.is_file() {
        return Err(format!(
            "the FMU has no binary for this platform (binaries/{platform}/{identifier}.{suffix})"
        ));
    }
    // SAFETY: loading runs the library's initialisers; an FMU binary is trusted code, as
    // for any importer.
    let lib = unsafe { libloading::Library::new(&so) }
        .map_err(|e| format!("cannot load {}: {e}", so.display()))?;
    // SAFETY: an FMI 2.0 binary; the table lives no longer than `lib` (both in Library).
    let api = unsafe { Api::resolve(&lib) };
    Ok(Library { api, _lib: lib })
}

/// The most bytes the entries of one archive may unpack to (an FMU of this project is about
/// 1 MB, an SSP archive 2 MB): a zip bomb is refused before it fills the disk.
pub const MAX_UNPACKED_BYTES: u64 = 1 << 30;
/// The most entries one archive may have.
pub const MAX_ENTRIES: usize = 100_000;

/// Unpack the entries of the zip archive at `path` (an FMU, an SSP) whose names `keep`
/// accepts into a new temporary folder. An entry whose name would leave the folder (an
/// absolute path, `..`) is an error, kept or not, and so is an archive with more than
/// [`MAX_ENTRIES`] entries or whose kept entries unpack to more than [`MAX_UNPACKED_BYTES`]
/// (counted as they are written: a size the archive declares may lie).
pub(super) fn unpack(
    path: &Path,
    prefix: &str,
    keep: impl Fn(&str) -> bool,
) -> Result<tempfile::TempDir, String> {
    unpack_within(path, prefix, keep, MAX_UNPACKED_BYTES)
}

/// [`unpack`] with `budget` bytes for the kept entries.
fn unpack_within(
    path: &Path,
    prefix: &str,
    keep: impl Fn(&str) -> bool,
    mut budget: u64,
) -> Result<tempfile::TempDir, String> {
    let file =
        std::fs::File::open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| format!("{}: not a zip archive: {e}", path.display()))?;
    let dir = tempfile::Builder::new()
        .prefix(prefix)
        .tempdir()
        .map_err(|e| format!("cannot make a temporary folder: {e}"))?;
    let fail = |e: &dyn std::fmt::Display| format!("cannot unpack {}: {e}", path.display());
    if zip.len() > MAX_ENTRIES {
        return Err(fail(&format!(
            "{} entries, more than an FMU or SSP archive may have ({MAX_ENTRIES})",
            zip.len()
        )));
    }
    let limit = budget;
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| fail(&e))?;
        let Some(relative) = entry.enclosed_name() else {
            return Err(fail(&format!(
                "{:?} is not a path inside the archive",
                entry.name()
            )));
        };
        if !keep(entry.name()) {
            continue;
        }
        let out = dir.path().join(relative);
        if entry.is_dir() {
            std::fs::create_dir_all(&out).map_err(|e| fail(&e))?;
            continue;
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent).map_err(|e| fail(&e))?;
        }
        let mut w = std::fs::File::create(&out).map_err(|e| fail(&e))?;
        let name = entry.name().to_string();
        let written =
            std::io::copy(&mut (&mut entry).take(budget + 1), &mut w).map_err(|e| fail(&e))?;
        if written > budget {
            return Err(fail(&format!(
                "{name}: the archive unpacks to more than {limit} bytes"
            )));
        }
        budget -= written;
    }
    Ok(dir)
}

/// The entries of an FMU an importer on this platform needs: the model description, the
/// resources and this platform's binaries (not other platforms', sources or documentation).
fn needed_by_this_platform(name: &str) -> bool {
    let binaries = format!("binaries/{}/", PLATFORM.0);
    name == "modelDescription.xml" || name.starts_with("resources/") || name.starts_with(&binaries)
}

impl Fmu {
    /// Unpack and load the FMU at `path`.
    pub fn load(path: &Path) -> Result<Fmu, String> {
        let dir = unpack(path, "origami-fmu-", needed_by_this_platform)?;
        let mut xml = String::new();
        std::fs::File::open(dir.path().join("modelDescription.xml"))
            .and_then(|mut f| f.read_to_string(&mut xml))
            .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
        let md = ModelDescription::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))?;
        let me = md
            .model_exchange
            .as_deref()
            .map(|id| open_library(dir.path(), id))
            .transpose()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let cs = match (&md.co_simulation, &md.model_exchange) {
            (Some(c), Some(m)) if c == m => None,
            (Some(c), _) => {
                Some(open_library(dir.path(), c).map_err(|e| format!("{}: {e}", path.display()))?)
            }
            (None, _) => None,
        };
        let resources = CString::new(file_uri(&dir.path().join("resources")))
            .map_err(|_| "the temporary path holds a NUL byte")?;
        Ok(Fmu {
            md,
            dir,
            resources,
            me,
            cs,
            strict: false,
        })
    }

    /// The function table used for `interface`.
    pub fn api(&self, interface: Interface) -> Result<&Api, String> {
        let lib = match interface {
            Interface::ModelExchange => self.me.as_ref(),
            Interface::CoSimulation => self.cs.as_ref().or(self.me.as_ref()),
        };
        lib.map(|l| &l.api)
            .ok_or_else(|| format!("{} has no {interface:?} interface", self.md.model_name))
    }

    /// The unpacked archive.
    pub fn dir(&self) -> &Path {
        self.dir.path()
    }

    /// fmi2Instantiate; the FMU's warnings and errors are printed (everything it logs
    /// when the environment variable `ORIGAMI_FMU_LOG` is set); with [`Fmu::strict`] any
    /// status other than fmi2OK is an error.
    pub fn instantiate(&self, name: &str, interface: Interface) -> Result<Instance<'_>, String> {
        Instance::new(
            self.api(interface)?,
            &self.md,
            name,
            interface,
            Some(&self.resources),
            std::env::var_os("ORIGAMI_FMU_LOG").is_some(),
            self.strict,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn archive(names: &[&str]) -> tempfile::NamedTempFile {
        let f = tempfile::NamedTempFile::new().unwrap();
        let mut z = zip::ZipWriter::new(f.reopen().unwrap());
        for n in names {
            z.start_file(*n, zip::write::SimpleFileOptions::default())
                .unwrap();
            z.write_all(n.as_bytes()).unwrap();
        }
        z.finish().unwrap();
        f
    }

    #[test]
    fn an_fmu_is_unpacked_as_far_as_this_platform_needs() {
        let (platform, _) = PLATFORM;
        let ours = format!("binaries/{platform}/M.so");
        let a = archive(&[
            "modelDescription.xml",
            &ours,
            "binaries/other64/M.dll",
            "resources/table.csv",
            "documentation/index.html",
            "sources/model.c",
        ]);
        let dir = unpack(a.path(), "origami-test-", needed_by_this_platform).unwrap();
        let has = |n: &str| dir.path().join(n).is_file();
        for n in ["modelDescription.xml", ours.as_str(), "resources/table.csv"] {
            assert!(has(n), "{n} missing");
            assert_eq!(std::fs::read_to_string(dir.path().join(n)).unwrap(), n);
        }
        for n in [
            "binaries/other64/M.dll",
            "documentation/index.html",
            "sources/model.c",
        ] {
            assert!(!has(n), "{n} unpacked");
        }
        // Everything, for an archive whose every file is read (an SSP).
        let all = unpack(a.path(), "origami-test-", |_| true).unwrap();
        assert!(all.path().join("sources/model.c").is_file());
    }

    #[test]
    fn an_archive_that_unpacks_past_the_budget_is_refused() {
        // 4 MB of zeros deflate to a few kB: a small zip bomb against a 1 MB budget.
        let f = tempfile::NamedTempFile::new().unwrap();
        let mut z = zip::ZipWriter::new(f.reopen().unwrap());
        let deflate = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        z.start_file("modelDescription.xml", deflate).unwrap();
        z.write_all(b"<x/>").unwrap();
        z.start_file("resources/zeros.bin", deflate).unwrap();
        z.write_all(&vec![0u8; 4 << 20]).unwrap();
        z.finish().unwrap();
        assert!(std::fs::metadata(f.path()).unwrap().len() < 64 << 10);
        let e = unpack_within(f.path(), "origami-test-", |_| true, 1 << 20).unwrap_err();
        assert!(
            e.contains("resources/zeros.bin") && e.contains("more than 1048576 bytes"),
            "{e}"
        );
        // Within the budget it unpacks, and exactly at it too (4 + 4 MiB bytes).
        for budget in [5 << 20, (4 << 20) + 4] {
            let d = unpack_within(f.path(), "origami-test-", |_| true, budget).unwrap();
            assert_eq!(
                std::fs::metadata(d.path().join("resources/zeros.bin"))
                    .unwrap()
                    .len(),
                4 << 20
            );
        }
        // The budget is for the whole archive: one byte short refuses it.
        assert!(unpack_within(f.path(), "origami-test-", |_| true, (4 << 20) + 3).is_err());
        // Two entries, each within the budget, past it together.
        let g = tempfile::NamedTempFile::new().unwrap();
        let mut z = zip::ZipWriter::new(g.reopen().unwrap());
        for name in ["resources/a.bin", "resources/b.bin"] {
            z.start_file(name, deflate).unwrap();
            z.write_all(&vec![0u8; 600 << 10]).unwrap();
        }
        z.finish().unwrap();
        let e = unpack_within(g.path(), "origami-test-", |_| true, 1 << 20).unwrap_err();
        assert!(e.contains("resources/b.bin"), "{e}");
    }

    #[test]
    fn an_archive_of_too_many_entries_is_refused() {
        let entries = |n: usize| {
            let f = tempfile::NamedTempFile::new().unwrap();
            let mut z = zip::ZipWriter::new(f.reopen().unwrap());
            let stored = zip::write::SimpleFileOptions::default()
                .compression_method(zip::CompressionMethod::Stored);
            for k in 0..n {
                z.start_file(format!("resources/{k}"), stored).unwrap();
            }
            z.finish().unwrap();
            f
        };
        let e = unpack(entries(MAX_ENTRIES + 1).path(), "origami-test-", |_| false).unwrap_err();
        assert!(
            e.contains("more than an FMU or SSP archive may have"),
            "{e}"
        );
        // At the limit it is read (nothing kept: no files written).
        unpack(entries(MAX_ENTRIES).path(), "origami-test-", |_| false).unwrap();
    }

    #[test]
    fn an_entry_that_leaves_the_folder_is_refused() {
        let a = archive(&["modelDescription.xml", "../outside.txt"]);
        let e = unpack(a.path(), "origami-test-", |_| false).unwrap_err();
        assert!(
            e.contains("outside.txt") && e.contains("not a path inside"),
            "{e}"
        );
    }
}

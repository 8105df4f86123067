//! Issue 13: the FMUs' Windows binaries (`binaries/win64/<id>.dll`), checked here on Linux:
//! their export and import tables (MinGW's objdump), and under Wine the project's runner
//! cross-built for Windows running the Fig. 11 scenario through the packed FMU's DLL (Model
//! Exchange and Co-Simulation) against the same run on Linux, and `fmu-probe` (resource
//! URIs with drive letters, backslashes and UNC hosts, non-ASCII instance names).
//!
//! They need the Windows toolchain, Wine and the Windows builds, so they are ignored in a
//! plain `cargo test`; `scripts/test` installs what they need, builds
//! `cargo build --release --target x86_64-pc-windows-gnu --bin origami-robot -p fmu-probe`
//! and runs them with `--ignored`. The Wine prefix is `target/wine/prefix`, made once
//! (wineboot) and reused; it gets the test-only stand-in `bcryptprimitives.dll` built from
//! `tests/wine/bcryptprimitives.c` (see there), which no FMU carries.
use std::collections::BTreeSet;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;
use std::time::Instant;

use origami_robot::master::Api;
use origami_robot::platform::WINDOWS_X86_64;

/// The model identifiers of the project's FMUs.
fn fmus() -> impl Iterator<Item = &'static str> {
    origami_robot::packaging::FMUS.iter().map(|(_, id)| *id)
}

/// DLLs every Windows 10 or newer has (KnownDLLs; bcryptprimitives.dll is where ProcessPrng
/// lives), besides the `api-ms-win-core-*` API sets.
const SYSTEM_DLLS: [&str; 7] = [
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "advapi32.dll",
    "bcryptprimitives.dll",
    "ws2_32.dll",
    "userenv.dll",
];

/// Whether a Windows machine has this imported DLL.
fn is_system_dll(name: &str) -> bool {
    SYSTEM_DLLS.contains(&name) || name.starts_with("api-ms-win-core-")
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn target() -> PathBuf {
    root().join("target")
}

/// A Windows program of the project, cross-built in release.
fn windows_exe(name: &str) -> PathBuf {
    let p = target()
        .join(WINDOWS_X86_64.triple)
        .join("release")
        .join(format!("{name}.exe"));
    assert!(
        p.is_file(),
        "{} is missing: cargo build --release --target {} --bin origami-robot -p fmu-probe",
        p.display(),
        WINDOWS_X86_64.triple
    );
    p
}

/// `Z:\...`: how a Windows program under Wine names a path of the Linux file system.
fn z_path(p: &Path) -> String {
    format!("Z:{}", p.to_str().unwrap().replace('/', "\\"))
}

fn program(candidates: &[&str]) -> PathBuf {
    candidates
        .iter()
        .find_map(|c| origami_robot::platform::find_program(c))
        .unwrap_or_else(|| panic!("none of {candidates:?} found (scripts/test installs them)"))
}

/// The Wine prefix with the stand-in DLL, made once per test process.
struct Wine {
    wine: PathBuf,
    prefix: PathBuf,
}

fn wine() -> &'static Wine {
    static WINE: OnceLock<Wine> = OnceLock::new();
    WINE.get_or_init(|| {
        // Debian's wine64 package installs /usr/lib/wine/wine64 and no command on PATH.
        let wine = program(&["wine64", "wine", "/usr/lib/wine/wine64"]);
        let dir = target().join("wine");
        let prefix = dir.join("prefix");
        std::fs::create_dir_all(&dir).unwrap();
        let w = Wine { wine, prefix };
        let system32 = w.prefix.join("drive_c/windows/system32");
        if !system32.join("kernel32.dll").is_file() {
            let t = Instant::now();
            let out = w.command().args(["wineboot", "--init"]).output().unwrap();
            assert!(out.status.success(), "wineboot: {}", text(&out));
            eprintln!("made the Wine prefix in {:.1} s", t.elapsed().as_secs_f64());
        }
        let dll = dir.join("bcryptprimitives.dll");
        let gcc = program(&[WINDOWS_X86_64.cross_linker.unwrap()]);
        let out = Command::new(gcc)
            .args(["-shared", "-O2", "-Wall", "-Werror", "-o"])
            .arg(&dll)
            .arg(root().join("tests/wine/bcryptprimitives.c"))
            .arg("-ladvapi32")
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "building the stand-in: {}",
            text(&out)
        );
        std::fs::copy(&dll, system32.join("bcryptprimitives.dll")).unwrap();
        w
    })
}

impl Wine {
    fn command(&self) -> Command {
        let mut c = Command::new(&self.wine);
        c.env("WINEPREFIX", &self.prefix)
            .env("WINEDEBUG", "-all")
            // No Mono or Gecko installer at the prefix's first start.
            .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
        c
    }
}

fn text(out: &Output) -> String {
    format!(
        "{}\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

/// The packed FMU written by `build-fmu` (with its win64 binary).
fn packed(id: &str) -> PathBuf {
    let p = target().join("fmu").join(format!("{id}.fmu"));
    assert!(
        p.is_file(),
        "{} missing: cargo run --release --bin build-fmu",
        p.display()
    );
    p
}

fn zip_entry(fmu: &Path, name: &str) -> Vec<u8> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut e = z
        .by_name(name)
        .unwrap_or_else(|_| panic!("{} has no {name}", fmu.display()));
    let mut v = vec![];
    e.read_to_end(&mut v).unwrap();
    v
}

/// The exported names and the imported DLLs of a PE file, from `objdump -p`.
fn pe_tables(dll: &Path) -> (BTreeSet<String>, BTreeSet<String>) {
    let objdump = program(&["x86_64-w64-mingw32-objdump"]);
    let out = Command::new(objdump).arg("-p").arg(dll).output().unwrap();
    assert!(out.status.success(), "objdump: {}", text(&out));
    let listing = String::from_utf8_lossy(&out.stdout);
    let imports = listing
        .lines()
        .filter_map(|l| l.trim().strip_prefix("DLL Name: "))
        .map(|n| n.to_ascii_lowercase())
        .collect();
    // The name table: "[Ordinal/Name Pointer] Table" followed by "\t[   0] fmi2CancelStep".
    let names = listing
        .split("[Ordinal/Name Pointer] Table")
        .nth(1)
        .unwrap_or("");
    let exports = names
        .lines()
        .skip(1)
        .map_while(|l| {
            let l = l.trim();
            l.strip_prefix('[')
                .and_then(|r| r.split_once(']'))
                .map(|(_, n)| n.trim().to_owned())
        })
        .collect();
    (exports, imports)
}

/// Every FMU carries a win64 DLL beside its linux64 library, both built from the same
/// model description (the GUID is in both), exporting exactly the 44 FMI 2.0 functions
/// and importing only DLLs that every Windows 10 or newer has: no MinGW runtime DLLs.
#[test]
#[ignore = "needs MinGW-w64, Wine and the Windows builds: scripts/test runs it"]
fn win64_binaries_export_the_fmi2_functions_and_import_only_system_dlls() {
    // The crate's list (checked against the standard's by the Linux conformance tests).
    let wanted: BTreeSet<String> = origami_robot::fmi2::FUNCTION_NAMES
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(wanted.len(), 44);
    // The master's table is a subset (it resolves the functions it calls).
    assert!(Api::SYMBOLS.iter().all(|s| wanted.contains(*s)));
    let dir = tempfile::tempdir().unwrap();
    for id in fmus() {
        let fmu = packed(id);
        let dll_bytes = zip_entry(&fmu, &format!("binaries/win64/{id}.dll"));
        let so_bytes = zip_entry(&fmu, &format!("binaries/linux64/{id}.so"));
        let md = String::from_utf8(zip_entry(&fmu, "modelDescription.xml")).unwrap();
        let guid = origami_robot::fmi2::guid::guid_attribute(&md).unwrap();
        for (what, bytes) in [("dll", &dll_bytes), ("so", &so_bytes)] {
            assert!(
                bytes.windows(guid.len()).any(|w| w == guid.as_bytes()),
                "{id}.{what} lacks the GUID {guid}"
            );
        }
        let dll = dir.path().join(format!("{id}.dll"));
        std::fs::write(&dll, &dll_bytes).unwrap();
        let (exports, imports) = pe_tables(&dll);
        assert_eq!(exports, wanted, "{id}.dll exports");
        for i in &imports {
            assert!(
                is_system_dll(i),
                "{id}.dll imports {i}, which a Windows machine may lack: {imports:?}"
            );
        }
        assert!(imports.contains("kernel32.dll"), "{imports:?}");
        let docs = String::from_utf8(zip_entry(&fmu, "documentation/index.html")).unwrap();
        assert!(
            docs.contains("binaries for linux64, win64;"),
            "{id}: documentation"
        );
    }
}

/// The FMI 3.0 FMUs carry the same platform as `binaries/x86_64-windows/<id>.dll` (the
/// crates under `fmus3/`, renamed): the instantiationToken in both binaries, exactly the
/// FMI 3.0 functions exported, only system DLLs imported.
#[test]
#[ignore = "needs MinGW-w64 and the Windows builds: scripts/test runs it"]
fn fmi3_windows_binaries_export_the_fmi3_functions_and_import_only_system_dlls() {
    let wanted: BTreeSet<String> = origami_robot::fmi3::FUNCTION_NAMES
        .iter()
        .map(|s| s.to_string())
        .collect();
    let dir = tempfile::tempdir().unwrap();
    for id in fmus() {
        let fmu = target().join("fmu3").join(format!("{id}.fmu"));
        assert!(fmu.is_file(), "{} missing: build-fmu", fmu.display());
        let dll_bytes = zip_entry(&fmu, &format!("binaries/x86_64-windows/{id}.dll"));
        let so_bytes = zip_entry(&fmu, &format!("binaries/x86_64-linux/{id}.so"));
        let md = String::from_utf8(zip_entry(&fmu, "modelDescription.xml")).unwrap();
        let token = origami_robot::fmi2::guid::token_attribute(&md).unwrap();
        for (what, bytes) in [("dll", &dll_bytes), ("so", &so_bytes)] {
            assert!(
                bytes.windows(token.len()).any(|w| w == token.as_bytes()),
                "{id}.{what} (FMI 3.0) lacks the token {token}"
            );
        }
        let dll = dir.path().join(format!("{id}.dll"));
        std::fs::write(&dll, &dll_bytes).unwrap();
        let (exports, imports) = pe_tables(&dll);
        assert_eq!(exports, wanted, "{id}.dll (FMI 3.0) exports");
        assert!(
            imports.iter().all(|i| is_system_dll(i)),
            "{id}.dll (FMI 3.0) imports {imports:?}"
        );
        let docs = String::from_utf8(zip_entry(&fmu, "documentation/index.html")).unwrap();
        assert!(
            docs.contains("binaries for x86_64-linux, x86_64-windows"),
            "{id}: FMI 3.0 documentation"
        );
    }
}

/// A CSV as its header and rows of numbers.
fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

/// The summary lines of the runner that must agree exactly (steps, rejections,
/// evaluations, final values).
fn summary(stdout: &str) -> Vec<String> {
    stdout
        .lines()
        .filter(|l| {
            [
                "final",
                "smallest radii",
                "integrator",
                "Co-Simulation",
                "scenario finished",
            ]
            .iter()
            .any(|k| l.trim_start().starts_with(k))
        })
        .map(str::to_owned)
        .collect()
}

/// The runner's own "run time = 0.338 s" line.
fn run_time(stdout: &str) -> f64 {
    stdout
        .lines()
        .find_map(|l| l.trim().strip_prefix("run time"))
        .and_then(|r| r.trim_start_matches([' ', '=']).split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN)
}

/// Fig. 11 through `interface_flag` ("" for ME, "--cs") with the runner built for Linux and
/// with the one built for Windows under Wine (the packed FMU's win64 DLL): the same CSV
/// columns and times, the same integrator statistics, and values that differ by far less
/// than the integrator's tolerance (rtol 1e-8, atol 1e-10 in scenarios/fig11.toml).
fn fig11_agrees(interface_flag: &str) {
    let w = wine();
    let exe = windows_exe("origami-robot");
    let fmu = packed("OrigamiRobot");
    let scenario = root().join("scenarios/fig11.toml");
    let out = tempfile::Builder::new()
        .prefix("fig11-")
        .tempdir_in(target().join("wine"))
        .unwrap();
    let (linux_dir, win_dir) = (out.path().join("linux"), out.path().join("win64"));
    let flags: Vec<&str> = [interface_flag]
        .into_iter()
        .filter(|f| !f.is_empty())
        .collect();

    let t = Instant::now();
    let linux = Command::new(env!("CARGO_BIN_EXE_origami-robot"))
        .args(["fig11", "--no-build"])
        .args(&flags)
        .arg("--fmu")
        .arg(&fmu)
        .arg("--scenario")
        .arg(&scenario)
        .arg("--out")
        .arg(&linux_dir)
        .output()
        .unwrap();
    let linux_wall = t.elapsed().as_secs_f64();
    assert!(linux.status.success(), "Linux run: {}", text(&linux));

    let t = Instant::now();
    let win = w
        .command()
        .arg(&exe)
        .args(["fig11", "--no-build"])
        .args(&flags)
        .args(["--fmu", &z_path(&fmu), "--scenario", &z_path(&scenario)])
        .args(["--out", &z_path(&win_dir)])
        .output()
        .unwrap();
    let win_wall = t.elapsed().as_secs_f64();
    assert!(win.status.success(), "Wine run: {}", text(&win));

    let (lo, wo) = (
        String::from_utf8_lossy(&linux.stdout),
        String::from_utf8_lossy(&win.stdout),
    );
    assert!(!summary(&lo).is_empty(), "{lo}");
    assert_eq!(summary(&lo), summary(&wo), "the runs' summaries differ");

    let (lh, lrows) = read_csv(&linux_dir.join("fig11.csv"));
    let (wh, wrows) = read_csv(&win_dir.join("fig11.csv"));
    assert_eq!(lh, wh);
    assert_eq!(lrows.len(), wrows.len());
    assert!(lrows.len() > 1000, "{} rows", lrows.len());
    let (rtol, atol) = (1e-8, 1e-10);
    let mut worst = (0.0, 0.0, String::new());
    let mut identical = 0usize;
    let mut cells = 0usize;
    for (j, name) in lh.iter().enumerate() {
        let scale = lrows.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
        let diff = lrows
            .iter()
            .zip(&wrows)
            .map(|(a, b)| {
                cells += 1;
                identical += (a[j].to_bits() == b[j].to_bits()) as usize;
                (a[j] - b[j]).abs()
            })
            .fold(0.0, f64::max);
        if name == "time" {
            assert_eq!(diff, 0.0, "output times differ");
        }
        let of_tolerance = diff / (atol + rtol * scale);
        if of_tolerance >= worst.0 {
            worst = (
                of_tolerance,
                diff / scale.max(f64::MIN_POSITIVE),
                name.clone(),
            );
        }
    }
    eprintln!(
        "fig11 {}: {identical} of {cells} values bit-identical; largest difference in {} = \
         {:.1e} of the column's largest value = {:.1e} of the integrator's tolerance \
         (atol + rtol |x|); wall time native {linux_wall:.2} s, Wine {win_wall:.2} s \
         (ratio {:.1}); the runner's own run time native {:.3} s, Wine {:.3} s (ratio {:.2})",
        if flags.is_empty() { "ME" } else { "CS" },
        worst.2,
        worst.1,
        worst.0,
        win_wall / linux_wall,
        run_time(&lo),
        run_time(&wo),
        run_time(&wo) / run_time(&lo),
    );
    assert!(
        worst.0 < 1e-2,
        "{}: the Windows run differs by {:.1e} of the tolerance",
        worst.2,
        worst.0
    );
    assert!(
        worst.1 < 1e-10,
        "{}: relative difference {:.1e}",
        worst.2,
        worst.1
    );
}

#[test]
#[ignore = "needs MinGW-w64, Wine and the Windows builds: scripts/test runs it"]
fn fig11_model_exchange_under_wine_equals_linux() {
    fig11_agrees("");
}

#[test]
#[ignore = "needs MinGW-w64, Wine and the Windows builds: scripts/test runs it"]
fn fig11_co_simulation_under_wine_equals_linux() {
    fig11_agrees("--cs");
}

/// `fmu-probe` under Wine on each FMU's win64 DLL: every resource URI form a Windows
/// importer sends names the right folder (a non-ASCII one) or is refused with a warning,
/// and every non-ASCII instance name comes back unchanged in the FMU's log.
#[test]
#[ignore = "needs MinGW-w64, Wine and the Windows builds: scripts/test runs it"]
fn windows_resource_uris_and_instance_names_under_wine() {
    let w = wine();
    let probe = windows_exe("fmu-probe");
    for id in fmus() {
        let out = w
            .command()
            .arg(&probe)
            .arg(z_path(&packed(id)))
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{id}: {}", text(&out));
        assert!(stdout.contains("platform: Windows"), "{stdout}");
        assert!(stdout.lines().any(|l| l == "all cases passed"), "{stdout}");
        let ok = stdout.lines().filter(|l| l.starts_with("ok ")).count();
        assert_eq!(ok, 10, "{id}: {stdout}");
        assert!(!stdout.contains("FAIL"), "{stdout}");
        if id == "OrigamiRobot" {
            eprintln!("{stdout}");
        }
    }
}

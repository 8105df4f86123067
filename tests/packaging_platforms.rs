//! Issue 13: `build-fmu` packs a binary per platform it can build for, and without a
//! platform's cross toolchain it still packs the Linux FMU and says so in one line.
//! (`--no-cargo`: the libraries built before; the cross toolchain is made to look missing
//! by naming a linker that does not exist.)
use std::io::Read;
use std::path::Path;
use std::process::Command;

fn entries(fmu: &Path) -> Vec<String> {
    let z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    z.file_names().map(str::to_owned).collect()
}

fn documentation(fmu: &Path) -> String {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut s = String::new();
    z.by_name("documentation/index.html")
        .unwrap()
        .read_to_string(&mut s)
        .unwrap();
    s
}

fn build_fmu(dir: &Path, env: &[(&str, &str)]) -> String {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_build-fmu"));
    cmd.arg("--no-cargo")
        .arg(dir)
        .env_remove("ORIGAMI_FMU_PLATFORMS");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

#[test]
fn without_the_windows_toolchain_the_linux_fmus_are_packed_and_one_line_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = build_fmu(
        dir.path(),
        &[(
            "CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER",
            "no-such-x86_64-w64-mingw32-gcc",
        )],
    );
    let notes: Vec<&str> = stdout.lines().filter(|l| l.contains("without")).collect();
    assert_eq!(notes.len(), 1, "{stdout}");
    assert!(
        notes[0].starts_with("FMUs built without win64 (add it: ")
            && notes[0].contains("apt-get install gcc-mingw-w64-x86-64"),
        "{stdout}"
    );
    assert!(stdout.contains("platforms: linux64\n"), "{stdout}");
    for (_, id) in origami_robot::packaging::FMUS {
        let fmu = dir.path().join(format!("{id}.fmu"));
        let names = entries(&fmu);
        assert!(
            names.contains(&format!("binaries/linux64/{id}.so")),
            "{names:?}"
        );
        assert!(!names.iter().any(|n| n.contains("win64")), "{names:?}");
        assert!(
            documentation(&fmu).contains("binaries for linux64;"),
            "{id}"
        );
    }
}

#[test]
fn restricted_to_linux64_nothing_is_said() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = build_fmu(
        dir.path(),
        &[
            ("ORIGAMI_FMU_PLATFORMS", "linux64"),
            (
                "CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER",
                "no-such-x86_64-w64-mingw32-gcc",
            ),
        ],
    );
    assert!(!stdout.contains("without"), "{stdout}");
    assert!(stdout.contains("platforms: linux64\n"), "{stdout}");
}

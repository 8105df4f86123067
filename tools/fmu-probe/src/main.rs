//! `fmu-probe FMU`: how the FMU's binary for this platform takes the resource locations and
//! instance names that importers on this platform pass (issue 13: drive letters,
//! backslashes, UNC hosts, percent escapes and non-ASCII text on Windows; the POSIX forms
//! elsewhere), checked from what the FMU logs back. Prints one line per case and exits 1
//! if any case fails. `tests/windows_wine.rs` runs it cross-built for Windows under Wine and
//! natively on Linux.
use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;
use std::process::ExitCode;

use origami_robot::fmi2::types::{fmi2CallbackFunctions, fmi2CallbackLogger};
use origami_robot::fmi2::uri::Convention;
use origami_robot::libc;
use origami_robot::master::{file_uri, Api, Fmu, Interface};

/// One message the FMU logged: the instance name it passed, and the text.
struct Record {
    instance: Vec<u8>,
    message: String,
}

type Log = RefCell<Vec<Record>>;

/// # Safety
/// `p` must be NULL or a NUL-terminated string.
unsafe fn bytes(p: *const c_char) -> Vec<u8> {
    if p.is_null() {
        b"<NULL>".to_vec()
    } else {
        CStr::from_ptr(p).to_bytes().to_vec()
    }
}

/// The FMI logger with its format and first variadic argument (x86_64 System V, AAPCS64
/// and Windows x64 pass them as for this plain signature; the FMU always logs with "%s").
unsafe extern "C" fn record(
    env: *mut c_void,
    instance: *const c_char,
    _status: c_int,
    _category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    let Some(log) = (env as *const Log).as_ref() else {
        return;
    };
    let format = bytes(format);
    let text = if format == b"%s" { bytes(arg) } else { format };
    log.borrow_mut().push(Record {
        instance: bytes(instance),
        message: String::from_utf8_lossy(&text).into_owned(),
    });
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    libc::calloc(n, size)
}

unsafe extern "C" fn free(p: *mut c_void) {
    libc::free(p)
}

type Logger6 = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

/// fmi2Instantiate (ME) with `name` and `uri`, then fmi2FreeInstance: what the FMU logged,
/// or why it returned NULL.
fn instantiate(api: &Api, guid: &CStr, name: &str, uri: &str) -> Result<Vec<Record>, String> {
    let log: Log = RefCell::new(vec![]);
    // SAFETY: see `record`.
    let logger: fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<Logger6, unsafe extern "C" fn(_, _, _, _, _, ...)>(record)
    });
    let functions = fmi2CallbackFunctions {
        logger,
        allocateMemory: Some(allocate),
        freeMemory: Some(free),
        stepFinished: None,
        componentEnvironment: &log as *const Log as *mut c_void,
    };
    let name_c = CString::new(name).map_err(|_| "NUL in the name")?;
    let uri_c = CString::new(uri).map_err(|_| "NUL in the URI")?;
    let inst = api.instantiate.ok_or("no fmi2Instantiate")?;
    let free_instance = api.free_instance.ok_or("no fmi2FreeInstance")?;
    // SAFETY: every pointer lives until fmi2FreeInstance returns.
    let c = unsafe {
        inst(
            name_c.as_ptr(),
            0,
            guid.as_ptr(),
            uri_c.as_ptr(),
            &functions,
            0,
            1,
        )
    };
    if c.is_null() {
        let text: Vec<String> = log.borrow().iter().map(|r| r.message.clone()).collect();
        return Err(format!(
            "fmi2Instantiate returned NULL: {}",
            text.join(" | ")
        ));
    }
    // SAFETY: a live instance, freed once.
    unsafe { free_instance(c) };
    Ok(log.into_inner())
}

/// What a case must make the FMU log.
enum Expect {
    /// `(resources: <path>, a folder)`.
    Folder(String),
    /// `(resources: <path>, not found)`.
    NotFound(String),
    /// A warning naming why, and `(resources: none)`.
    Ignored(&'static str),
}

fn cases(folder: &Path) -> Vec<(&'static str, String, Expect)> {
    let text = folder.to_str().expect("a UTF-8 temporary path").to_owned();
    let uri = file_uri(folder);
    let missing = folder.join("missing");
    let missing_text = missing.to_str().unwrap().to_owned();
    let folder_ok = || Expect::Folder(text.clone());
    // Unescaped but for `%` itself (the folder's name holds one): what importers that skip
    // escaping send.
    let raw = text.replace('%', "%25");
    match Convention::HOST {
        Convention::Windows => {
            let slashed = raw.replace('\\', "/");
            let mut lower = slashed.clone();
            lower[..1].make_ascii_lowercase();
            vec![
                ("escaped file:///C:/", uri.clone(), folder_ok()),
                (
                    "file:/C:/",
                    uri.replacen("file:///", "file:/", 1),
                    folder_ok(),
                ),
                (
                    "file://localhost/C:/",
                    uri.replacen("file:///", "file://localhost/", 1),
                    folder_ok(),
                ),
                (
                    "backslashes, raw UTF-8",
                    format!("file:///{raw}"),
                    folder_ok(),
                ),
                (
                    "drive as the host",
                    format!("file://{slashed}"),
                    folder_ok(),
                ),
                // `file:///C|/...`: byte 9 is the drive's colon.
                (
                    "drive letter C|",
                    format!("{}|{}", &uri[..9], &uri[10..]),
                    folder_ok(),
                ),
                (
                    "lower-case drive",
                    format!("file:///{lower}"),
                    Expect::Folder(lower.replace("%25", "%").replace('/', "\\")),
                ),
                (
                    "a missing folder",
                    file_uri(&missing),
                    Expect::NotFound(missing_text),
                ),
                (
                    "a plain path",
                    text.clone(),
                    Expect::Ignored("not a file: URI"),
                ),
                (
                    "a UNC host",
                    "file://origami-probe-host/share/r%20s".into(),
                    Expect::NotFound("\\\\origami-probe-host\\share\\r s".into()),
                ),
            ]
        }
        Convention::Posix => vec![
            ("escaped file:///", uri.clone(), folder_ok()),
            ("file:/", uri.replacen("file:///", "file:/", 1), folder_ok()),
            (
                "file:////",
                uri.replacen("file:///", "file:////", 1),
                folder_ok(),
            ),
            (
                "file://localhost/",
                uri.replacen("file:///", "file://localhost/", 1),
                folder_ok(),
            ),
            ("raw UTF-8", format!("file://{raw}"), folder_ok()),
            (
                "a missing folder",
                file_uri(&missing),
                Expect::NotFound(missing_text),
            ),
            (
                "a plain path",
                text.clone(),
                Expect::Ignored("not a file: URI"),
            ),
            (
                "a remote host",
                "file://origami-probe-host/share/r".into(),
                Expect::Ignored("it names the host"),
            ),
        ],
    }
}

fn check(records: &[Record], name: &str, uri: &str, expect: &Expect) -> Result<String, String> {
    let all: Vec<&str> = records.iter().map(|r| r.message.as_str()).collect();
    let all = all.join(" | ");
    if let Some(r) = records.iter().find(|r| r.instance != name.as_bytes()) {
        return Err(format!(
            "the FMU logged with the instance name {:?}, not {name:?}",
            String::from_utf8_lossy(&r.instance)
        ));
    }
    let wanted = match expect {
        Expect::Folder(p) => vec![format!("(resources: {p}, a folder)")],
        Expect::NotFound(p) => vec![format!("(resources: {p}, not found)")],
        Expect::Ignored(why) => vec![
            format!("ignoring resource location {uri:?} ({why}"),
            "(resources: none)".into(),
        ],
    };
    for w in &wanted {
        if !all.contains(w.as_str()) {
            return Err(format!("expected {w:?} in the log: {all}"));
        }
    }
    let shown = records
        .iter()
        .rev()
        .find(|r| r.message.contains("(resources:"))
        .map_or("", |r| r.message.as_str());
    Ok(shown.to_owned())
}

fn main() -> ExitCode {
    let Some(fmu_path) = std::env::args_os().nth(1) else {
        eprintln!("usage: fmu-probe FMU");
        return ExitCode::FAILURE;
    };
    let run = || -> Result<usize, String> {
        let fmu = Fmu::load(Path::new(&fmu_path))?;
        let api = fmu.api(Interface::ModelExchange)?;
        let guid = CString::new(fmu.md.guid.as_str()).map_err(|_| "NUL in the GUID")?;
        let dir = tempfile::Builder::new()
            .prefix("probe Ünïcødé ロボット 🤖 %20 ")
            .tempdir()
            .map_err(|e| format!("cannot make a temporary folder: {e}"))?;
        let folder = dir.path().join("resources");
        std::fs::create_dir(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
        println!(
            "platform: {:?}, folder: {}",
            Convention::HOST,
            folder.display()
        );
        let mut failed = 0;
        for (i, (label, uri, expect)) in cases(&folder).into_iter().enumerate() {
            // Non-ASCII, a `%` and a printf directive in every instance name.
            let name = format!("robot {i} Ä ロボット 🤖 100%s");
            let result =
                instantiate(api, &guid, &name, &uri).and_then(|r| check(&r, &name, &uri, &expect));
            match result {
                Ok(shown) => println!("ok {label}: {uri} -> {shown}"),
                Err(e) => {
                    failed += 1;
                    println!("FAIL {label}: {uri}: {e}");
                }
            }
        }
        Ok(failed)
    };
    match run() {
        Ok(0) => {
            println!("all cases passed");
            ExitCode::SUCCESS
        }
        Ok(n) => {
            println!("{n} cases failed");
            ExitCode::FAILURE
        }
        Err(e) => {
            println!("FAIL: {e}");
            ExitCode::FAILURE
        }
    }
}

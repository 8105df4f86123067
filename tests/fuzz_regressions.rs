//! Every input the fuzzers of `fuzz/` found (`fuzz/regressions/<target>/`), replayed through
//! the same code as the fuzz target: no call may panic (a panic inside the FMU is caught and
//! returned as fmi2Fatal, which these assert never happens). And the findings themselves.
use std::path::PathBuf;

#[path = "../fuzz/harness/blobs.rs"]
mod blobs;

const FATAL: i32 = 4;

fn inputs(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join("regressions")
        .join(target);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Vec::new();
    };
    entries
        .map(|e| e.unwrap().path())
        .map(|p| (p.display().to_string(), std::fs::read(&p).unwrap()))
        .collect()
}

#[test]
fn every_blob_the_fuzzers_found_is_refused_or_restored_without_a_panic() {
    for (target, run) in [
        ("blob_fmi2", blobs::fmi2 as fn(&[u8]) -> Vec<i32>),
        ("blob_fmi3", blobs::fmi3),
    ] {
        for (name, data) in inputs(target) {
            let statuses = run(&data);
            assert!(!statuses.contains(&FATAL), "{name}: {statuses:?}");
        }
    }
    assert!(
        !inputs("blob_fmi2").is_empty(),
        "the findings are in the repository"
    );
}

/// The first finding: a controller blob whose sample count is beyond any count a run reaches
/// (1e30 samples) was restored, and the next sample overflowed the counter (a panic with
/// overflow checks, a silent wrap without). Such a blob is now refused by name.
#[test]
fn a_controller_blob_with_an_impossible_sample_count_is_refused() {
    let (_, data) = inputs("blob_fmi2")
        .into_iter()
        .find(|(n, _)| n.ends_with("steering-sample-count-overflow.bin"))
        .expect("the finding");
    let statuses = blobs::fmi2(&data);
    // The robot refuses it (another GUID); the controller refuses it (the sample count).
    assert_eq!(statuses, [3, 3], "{statuses:?}");
}

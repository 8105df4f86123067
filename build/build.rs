//! Build script: compiles the GUID of each committed `modelDescription/<id>.xml` into the
//! library (`$OUT_DIR/guid_<id>.rs`). The test `tests/model_description.rs` checks that each
//! committed XML equals a freshly generated one, so library, XML and FMU always agree. The
//! same for the FMI 3.0 `instantiationToken` of `modelDescription/fmi3/<id>.xml`.
use std::{env, fs, path::Path};

#[path = "../src/fmi2/guid.rs"]
#[allow(dead_code)]
mod guid;

/// The FMUs of the project (model identifiers).
const MODELS: &[&str] = &[
    "OrigamiRobot",
    "SmaHeater",
    "Steering",
    "Terrain",
    "CurrentProfile",
];
/// Compiled in when the committed XML is missing: no importer will ever send it.
const NO_GUID: &str = "{00000000-0000-0000-0000-000000000000}";

fn main() {
    println!("cargo:rerun-if-changed=src/fmi2/guid.rs");
    println!("cargo:rerun-if-changed=build/build.rs");
    let manifest = env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR");
    let out_dir = env::var("OUT_DIR").expect("OUT_DIR");
    for id in MODELS {
        let xml_path = format!("modelDescription/{id}.xml");
        println!("cargo:rerun-if-changed={xml_path}");
        let guid = match fs::read_to_string(Path::new(&manifest).join(&xml_path)) {
            Ok(xml) => guid::guid_of_xml(&xml).unwrap_or_else(|| {
                println!("cargo:warning={xml_path} has no guid attribute; regenerate it");
                NO_GUID.to_owned()
            }),
            Err(_) => {
                println!(
                    "cargo:warning={xml_path} is missing; generate it with \
                     UPDATE_MODEL_DESCRIPTION=1 cargo test --release --test model_description"
                );
                NO_GUID.to_owned()
            }
        };
        let xml3_path = format!("modelDescription/fmi3/{id}.xml");
        println!("cargo:rerun-if-changed={xml3_path}");
        let token = match fs::read_to_string(Path::new(&manifest).join(&xml3_path)) {
            Ok(xml) => guid::token_of_xml(&xml).unwrap_or_else(|| {
                println!("cargo:warning={xml3_path} has no instantiationToken; regenerate it");
                NO_GUID.to_owned()
            }),
            Err(_) => {
                println!(
                    "cargo:warning={xml3_path} is missing; generate it with \
                     UPDATE_MODEL_DESCRIPTION=1 cargo test --release --test model_description"
                );
                NO_GUID.to_owned()
            }
        };
        let code = format!(
            "/// GUID of the committed modelDescription/{id}.xml (computed by build/build.rs).\n\
             pub const GUID: &str = {guid:?};\n\
             /// instantiationToken of the committed modelDescription/fmi3/{id}.xml.\n\
             pub const TOKEN: &str = {token:?};\n"
        );
        fs::write(Path::new(&out_dir).join(format!("guid_{id}.rs")), code)
            .expect("cannot write the GUID file");
    }
}

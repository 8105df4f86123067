//! Build script: compiles the GUID of the committed `modelDescription/modelDescription.xml`
//! into the library (`$OUT_DIR/guid.rs`). The test `tests/model_description.rs` checks that the
//! committed XML equals a freshly generated one, so library, XML and FMU always agree.
use std::{env, fs, path::Path};

#[path = "../src/fmi2/guid.rs"]
#[allow(dead_code)]
mod guid;

const XML: &str = "modelDescription/modelDescription.xml";
/// Compiled in when the committed XML is missing: no importer will ever send it.
const NO_GUID: &str = "{00000000-0000-0000-0000-000000000000}";

fn main() {
    println!("cargo:rerun-if-changed={XML}");
    println!("cargo:rerun-if-changed=src/fmi2/guid.rs");
    println!("cargo:rerun-if-changed=build/build.rs");
    let manifest = env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR");
    let guid = match fs::read_to_string(Path::new(&manifest).join(XML)) {
        Ok(xml) => match guid::guid_of_xml(&xml) {
            Some(g) => g,
            None => {
                println!("cargo:warning={XML} has no guid attribute; regenerate it");
                NO_GUID.to_owned()
            }
        },
        Err(_) => {
            println!(
                "cargo:warning={XML} is missing; generate it with \
                 UPDATE_MODEL_DESCRIPTION=1 cargo test --release --test model_description"
            );
            NO_GUID.to_owned()
        }
    };
    let out = Path::new(&env::var("OUT_DIR").expect("OUT_DIR")).join("guid.rs");
    let code = format!(
        "/// GUID of the committed modelDescription.xml (computed by build/build.rs).\n\
         pub const GUID: &str = {guid:?};\n"
    );
    fs::write(out, code).expect("cannot write guid.rs");
}

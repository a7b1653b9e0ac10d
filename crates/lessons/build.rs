//! Compiles the built-in lessons (`lessons/*.json`): reads each file of
//! `schema::BUILTIN_FILES` with serde_json and writes them all, as `(file name, lesson)`
//! pairs, in postcard bytes to `$OUT_DIR/builtin-lessons.postcard`, which
//! `Library::builtin` includes. The site's wasm then decodes bytes instead of parsing
//! JSON (serde_json's code and the JSON text leave it). A file that does not parse
//! fails the build, naming it; the structural checks run when the bytes are decoded.

#[path = "src/schema.rs"]
#[allow(dead_code)]
mod schema;

use std::path::Path;

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../lessons");
    println!("cargo:rerun-if-changed=src/schema.rs");
    let mut lessons = Vec::new();
    for file in schema::BUILTIN_FILES {
        let path = dir.join(file);
        println!("cargo:rerun-if-changed={}", path.display());
        let json = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("lesson file {}: {e}", path.display()));
        let lesson: schema::Lesson =
            serde_json::from_str(&json).unwrap_or_else(|e| panic!("lesson file {file}: {e}"));
        lessons.push((file.to_string(), lesson));
    }
    let bytes = postcard::to_allocvec(&lessons).expect("lessons encode");
    let out =
        Path::new(&std::env::var("OUT_DIR").expect("OUT_DIR")).join("builtin-lessons.postcard");
    std::fs::write(&out, bytes).unwrap_or_else(|e| panic!("{}: {e}", out.display()));
}

//! Embeds every file under presets/ (vehicles, tyres, fis, scenarios) so the CLI and the wasm
//! build resolve presets by name without a filesystem. The files stay plain data.
use std::{env, fs, path::Path};

fn main() {
    let out = Path::new(&env::var("OUT_DIR").unwrap()).join("presets.rs");
    let mut code = String::from("pub static PRESETS: &[(&str, &str, &str)] = &[\n");
    for kind in ["vehicles", "tyres", "fis", "scenarios"] {
        let dir = Path::new("presets").join(kind);
        println!("cargo:rerun-if-changed={}", dir.display());
        let Ok(rd) = fs::read_dir(&dir) else { continue };
        let mut files: Vec<_> = rd.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        files.sort();
        for p in files {
            let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
            if ext != "json" && ext != "fis" {
                continue;
            }
            println!("cargo:rerun-if-changed={}", p.display());
            let name = p.file_stem().unwrap().to_str().unwrap();
            let abs = fs::canonicalize(&p).unwrap();
            code += &format!(
                "    ({kind:?}, {name:?}, include_str!({:?})),\n",
                abs.display().to_string()
            );
        }
    }
    code += "];\n";
    fs::write(out, code).unwrap();
}

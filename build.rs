//! Links the robot program the bench runs (`src/bin/swarm-sdk-robot.rs`) statically and
//! without PIE; every other binary keeps the platform's default (dynamic,
//! position-independent, ASLR).
//!
//! Why static: in a dynamically linked program the global offset tables and the loader's
//! data are written at start-up, so each of a thousand robot processes has its own copy,
//! and every tick its calls into libc and libm (`clock_gettime`, `log`) read those lines
//! cold after the switch to it. A static program has neither: what it reads per tick is in
//! pages all its copies share (docs/bench/runs/2026-12-25-static-programs).
//!
//! How: cargo cannot give one binary `-C target-feature=+crt-static`, so the libraries
//! rustc asks for (`-lc`, `-lm`, `-lgcc_s`, ...) are answered from a directory of this
//! program's own that holds only their static archives (the linker takes a directory's
//! `.a` when it has no `.so`), `libgcc_s` by its static twin `libgcc_eh`, and the C
//! compiler links with `-static -no-pie`. Where a static archive is missing (no
//! `libc6-dev` static libraries) the program is linked dynamically without PIE, with a
//! warning.

use std::path::{Path, PathBuf};

/// The libraries rustc links a std binary of `*-linux-gnu` with, by their static archives.
const ARCHIVES: [(&str, &str); 7] = [
    ("libc.a", "libc.a"),
    ("libm.a", "libm.a"),
    ("libdl.a", "libdl.a"),
    ("libpthread.a", "libpthread.a"),
    ("librt.a", "librt.a"),
    ("libutil.a", "libutil.a"),
    ("libgcc_s.a", "libgcc_eh.a"),
];

const PROGRAM: &str = "swarm-sdk-robot";

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() != Ok("linux") {
        return;
    }
    println!("cargo::rustc-link-arg-bin={PROGRAM}=-no-pie");
    if std::env::var("CARGO_CFG_TARGET_ENV").as_deref() != Ok("gnu") {
        return;
    }
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    match static_archives(&out.join("static-link")) {
        Ok(dir) => {
            println!("cargo::rustc-link-arg-bin={PROGRAM}=-static");
            println!("cargo::rustc-link-arg-bin={PROGRAM}=-L{}", dir.display());
        }
        Err(why) => println!(
            "cargo::warning={PROGRAM} is linked dynamically ({why}); robot programs run \
             slower so (docs/own-robot.md)"
        ),
    }
}

/// Fills `dir` with links to the static archives of [`ARCHIVES`], found by asking the C
/// compiler where each is.
fn static_archives(dir: &Path) -> Result<PathBuf, String> {
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    for (name, archive) in ARCHIVES {
        let found = std::process::Command::new(&cc)
            .arg(format!("-print-file-name={archive}"))
            .output()
            .map_err(|e| format!("{cc}: {e}"))?;
        let path = PathBuf::from(String::from_utf8_lossy(&found.stdout).trim());
        // The compiler prints the bare name back when it does not know the file.
        if !path.is_absolute() || !path.is_file() {
            return Err(format!("no {archive}"));
        }
        std::os::unix::fs::symlink(&path, dir.join(name))
            .map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    Ok(dir.to_path_buf())
}

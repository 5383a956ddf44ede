//! Where a cross toolchain (Windows, aarch64 Linux) is missing, the build says what is missing and
//! how to get it, and writes no archive (it never ships an archive without its win64, x86_64-windows
//! or aarch64-linux binary).

use std::path::Path;
use std::process::Command;
use std::time::SystemTime;

fn archive_times(dist: &Path) -> Vec<(String, SystemTime)> {
    let mut v: Vec<_> = std::fs::read_dir(dist)
        .map(|d| {
            d.filter_map(Result::ok)
                .map(|f| {
                    (
                        f.file_name().to_string_lossy().into_owned(),
                        f.metadata().unwrap().modified().unwrap(),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn build_with(env: &[(&str, &str)]) -> (bool, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_fmu-build"));
    cmd.env_remove("FMU_BUILD_LINUX64_ONLY");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn a_missing_cross_toolchain_stops_the_build_before_anything_is_written() {
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join("dist");
    let before = archive_times(&dist);

    let (ok, err) = build_with(&[("FMU_BUILD_WIN64_LINKER", "no-such-mingw-gcc")]);
    assert!(!ok, "{err}");
    assert!(err.contains("cannot build binaries/win64"), "{err}");
    assert!(
        err.contains("`no-such-mingw-gcc`") && err.contains("gcc-mingw-w64-x86-64"),
        "{err}"
    );
    assert!(
        err.contains("--linux64-only") && err.contains("No archive was written"),
        "{err}"
    );

    // A rustc that cannot tell where the target's standard library is.
    let (ok, err) = build_with(&[("RUSTC", "false")]);
    assert!(!ok, "{err}");
    assert!(err.contains("rustup target add x86_64-pc-windows-gnu"), "{err}");
    assert!(err.contains("rustup target add aarch64-unknown-linux-gnu"), "{err}");

    // The aarch64 linker of the FMI 3.0 archives.
    let (ok, err) = build_with(&[("FMU_BUILD_AARCH64_LINKER", "no-such-aarch64-gcc")]);
    assert!(!ok, "{err}");
    assert!(err.contains("cannot build binaries/aarch64-linux (FMI 3.0)"), "{err}");
    assert!(
        err.contains("`no-such-aarch64-gcc`") && err.contains("gcc-aarch64-linux-gnu libc6-dev-arm64-cross"),
        "{err}"
    );
    assert!(err.contains("No archive was written"), "{err}");

    assert_eq!(archive_times(&dist), before, "the failed builds touched dist/");
}

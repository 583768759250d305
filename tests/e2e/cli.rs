//! End-to-end tests of the `empiq` binary on `data/` meshes and the shared corpus.
//!
//! This file (in tests/e2e/, which the root package does not scan) is compiled
//! as an integration test of the `empiq-cli` package
//! (see crates/cli/Cargo.toml) so that Cargo builds the binary first and hands
//! its path over in `CARGO_BIN_EXE_empiq`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn empiq(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_empiq"))
        .args(args)
        .output()
        .expect("the empiq binary runs")
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn data(name: &str) -> String {
    root().join("data").join(name).display().to_string()
}

/// The shared corpus folder, or `None` (with a notice) when absent outside CI.
fn shared(relative: &str) -> Option<String> {
    let dir = root().join("../shared/data");
    if dir.join("MANIFEST.tsv").exists() {
        return Some(dir.join(relative).display().to_string());
    }
    assert!(
        std::env::var("CI").as_deref() != Ok("true"),
        "the shared corpus is missing at {} and CI=true",
        dir.display()
    );
    eprintln!("notice: skipped: no shared corpus at {}", dir.display());
    None
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("empiq-e2e-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn check_accepts_the_bundled_planet() {
    let out = empiq(&["check", &data("planet-small.obj")]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains("valid closed genus-0 surface"));
}

#[test]
fn info_json_is_one_object_with_the_topology() {
    let out = empiq(&["info", &data("planet-small.obj"), "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["vertices"], 642);
    assert_eq!(v["faces"], 1280);
    assert_eq!(v["euler_characteristic"], 2);
    assert_eq!(v["genus"], 0);
    assert_eq!(v["valid"], true);
}

#[test]
fn a_missing_file_exits_1_and_names_it() {
    let out = empiq(&["check", "/nonexistent/mesh.obj"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("/nonexistent/mesh.obj"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_malformed_file_exits_2_with_its_line() {
    let dir = temp_dir("malformed");
    let path = dir.join("bad.obj");
    std::fs::write(&path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    let out = empiq(&["info", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("line 4"), "{}", stderr(&out));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_genus_one_mesh_is_refused_with_its_genus() {
    let Some(torus) = shared("negative/odedstein-meshes/torus.obj") else {
        return;
    };
    let out = empiq(&["check", &torus]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stdout(&out).contains("genus 1"), "{}", stdout(&out));
}

#[test]
fn an_open_mesh_is_refused_with_its_boundary_loops() {
    let Some(bunny) = shared("negative/common-3d-test-models/stanford-bunny.obj") else {
        return;
    };
    let out = empiq(&["check", &bunny, "--json"]);
    assert_eq!(out.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["boundary_loops"].as_array().unwrap().len(), 5);
    assert!(v["problems"].to_string().contains("5 boundary loops"));
}

#[test]
fn an_stl_soup_needs_welding() {
    let Some(vase) = shared("genus0_after_merge/vtk-data/Vase.stl") else {
        return;
    };
    assert_eq!(empiq(&["check", &vase]).status.code(), Some(2));
    let out = empiq(&["check", &vase, "--weld"]);
    assert_eq!(out.status.code(), Some(0), "{}", stdout(&out));
}

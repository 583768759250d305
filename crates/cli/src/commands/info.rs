//! `empiq info MESH`: what a mesh file holds and whether it is a closed genus-0 surface.

use std::path::PathBuf;

use serde::Serialize;

use super::Context;
use crate::failure::Outcome;
use crate::load::MeshInput;
use crate::output::{print_fields, print_json, say};

/// Describe a mesh (counts, bounding box, components, boundary loops, Euler characteristic,
/// genus, verdict) or an .emq file (mesh, signal, IMF table, options, provenance).
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  empiq info data/planet.obj --json\n  empiq info planet.emq")]
pub struct Args {
    /// The mesh (.obj, .ply, .off, .stl) or decomposition (.emq).
    pub mesh: PathBuf,
    #[command(flatten)]
    pub input: MeshInput,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The `--json` shape of `info` and `check` (documented in docs/CLI.md).
#[derive(Serialize)]
pub struct MeshSummary {
    pub file: String,
    pub format: String,
    pub vertices: usize,
    pub faces: usize,
    pub edges: usize,
    pub referenced_vertices: usize,
    pub bounding_box: Option<[[f64; 3]; 2]>,
    pub components: usize,
    pub boundary_loops: Vec<usize>,
    pub euler_characteristic: i64,
    pub genus: Option<i64>,
    pub welded: Option<WeldSummary>,
    pub vertex_properties: Vec<String>,
    pub valid: bool,
    pub problems: Vec<String>,
    /// Whether `decompose` takes the mesh: any edge-manifold surface, on the
    /// surface domain when it is not closed genus 0.
    pub decomposable_on_surface: bool,
    /// The problems that stop that (a subset of `problems`).
    pub surface_problems: Vec<String>,
    /// Every face is a component of its own: a soup to weld, which
    /// `decompose` refuses.
    pub triangle_soup: bool,
    /// The shape, e.g. "genus 1, closed, 1 component".
    pub shape: String,
    pub warnings: Vec<String>,
}

/// What `--weld` did.
#[derive(Serialize)]
pub struct WeldSummary {
    pub vertices_before: usize,
    pub vertices_after: usize,
    pub collapsed_faces: usize,
}

/// Reads and analyses a mesh file.
pub fn summarise(
    path: &std::path::Path,
    input: &MeshInput,
) -> Result<MeshSummary, crate::failure::Failure> {
    let read = input.read(path)?;
    let report = empiq_mesh::analyze(&read.loaded.soup);
    Ok(MeshSummary {
        file: path.display().to_string(),
        format: read.loaded.format.extension().to_owned(),
        vertices: report.vertices,
        faces: report.faces,
        edges: report.edges,
        referenced_vertices: report.referenced_vertices,
        bounding_box: report
            .bounding_box
            .map(|(lo, hi)| [[lo.x, lo.y, lo.z], [hi.x, hi.y, hi.z]]),
        components: report.components,
        boundary_loops: report.boundary_loops.clone(),
        euler_characteristic: report.euler_characteristic,
        genus: report.genus,
        welded: read.weld.map(|w| WeldSummary {
            vertices_before: w.vertices_before,
            vertices_after: w.vertices_after,
            collapsed_faces: w.collapsed_faces,
        }),
        vertex_properties: read
            .loaded
            .vertex_properties
            .iter()
            .map(|p| p.name.clone())
            .collect(),
        valid: report.is_sphere(),
        problems: report.problems.iter().map(|p| p.to_string()).collect(),
        decomposable_on_surface: report.is_surface() && !report.is_triangle_soup(),
        triangle_soup: report.is_triangle_soup(),
        surface_problems: report.surface_problems().map(|p| p.to_string()).collect(),
        shape: empiq_mesh::SurfaceShape::of(&report).to_string(),
        warnings: report.warnings.iter().map(|w| w.to_string()).collect(),
    })
}

/// Prints a summary as text.
pub fn print_summary(s: &MeshSummary) {
    let bbox = s.bounding_box.map_or("none".to_owned(), |[lo, hi]| {
        format!(
            "[{:.6}, {:.6}, {:.6}] .. [{:.6}, {:.6}, {:.6}]",
            lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]
        )
    });
    let loops = if s.boundary_loops.is_empty() {
        "none (closed)".to_owned()
    } else {
        {
            let shown: Vec<String> = s
                .boundary_loops
                .iter()
                .take(8)
                .map(|l| l.to_string())
                .collect();
            let more = if s.boundary_loops.len() > 8 {
                ", …"
            } else {
                ""
            };
            format!(
                "{} (lengths {}{more})",
                s.boundary_loops.len(),
                shown.join(", ")
            )
        }
    };
    let mut fields = vec![
        ("file", s.file.clone()),
        ("format", s.format.clone()),
        ("vertices", s.vertices.to_string()),
        ("faces", s.faces.to_string()),
        ("edges", s.edges.to_string()),
        ("bounding box", bbox),
        ("components", s.components.to_string()),
        ("boundary loops", loops),
        ("euler characteristic", s.euler_characteristic.to_string()),
        (
            "genus",
            s.genus
                .map_or("undefined (not a manifold surface)".to_owned(), |g| {
                    g.to_string()
                }),
        ),
    ];
    if let Some(w) = &s.welded {
        fields.push((
            "welded",
            format!(
                "{} -> {} vertices, {} collapsed faces removed",
                w.vertices_before, w.vertices_after, w.collapsed_faces
            ),
        ));
    }
    if !s.vertex_properties.is_empty() {
        fields.push(("vertex properties", s.vertex_properties.join(", ")));
    }
    fields.push((
        "verdict",
        if s.valid {
            "valid closed genus-0 surface".to_owned()
        } else {
            format!(
                "not a closed genus-0 surface ({} problems)",
                s.problems.len()
            )
        },
    ));
    fields.push((
        "on the surface",
        match (s.valid, s.decomposable_on_surface) {
            (true, _) => "decomposable (and on the parameter sphere, the default)".to_owned(),
            (false, true) => format!(
                "decomposable: an edge-manifold surface ({}); decompose runs on the surface",
                s.shape
            ),
            (false, false) if s.triangle_soup => "not decomposable: every face is a component \
                of its own, a triangle soup: weld it (--weld)"
                .to_owned(),
            (false, false) => format!(
                "not decomposable: {} of the problems leave no operator defined",
                s.surface_problems.len()
            ),
        },
    ));
    print_fields(&fields);
    for p in &s.problems {
        say!("  problem: {p}");
    }
    for w in &s.warnings {
        say!("  warning: {w}");
    }
}

/// Runs `empiq info`. Under `-q` it prints nothing but `--json` output: the
/// exit code says whether the file could be read.
pub fn run(args: &Args, context: &Context) -> Outcome {
    if crate::emq_view::is_emq(&args.mesh) {
        let file = crate::emq_view::read(&args.mesh)?;
        if args.json {
            print_json(&empiq_emq::summary_json(&file));
        } else if !context.quiet {
            crate::emq_view::print_summary(&file);
        }
        return Ok(0);
    }
    let summary = summarise(&args.mesh, &args.input)?;
    if args.json {
        print_json(&summary);
    } else if !context.quiet {
        print_summary(&summary);
    }
    Ok(0)
}

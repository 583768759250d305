//! Matching a manifest's `reject_reason` against what validation found.
//!
//! The corpus describes each negative mesh in words ("closed manifold, genus 1",
//! "open: 5 boundary loops (223 boundary edges), 1113 unreferenced vertices").
//! A reject verdict only counts when validation refuses the mesh *for that
//! reason*, so the phrase is read into structured [`Expectation`]s and each is
//! checked against the [`TopologyReport`]'s typed problems and counts, not
//! against message wording that another crate may rephrase.
//!
//! Recognised phrases (case-insensitive; other words are ignored):
//! `genus N`; `N boundary loops`; `N boundary edges`; `N non-manifold edges`;
//! `N non-manifold (pinched) vertex`, `N pinched vertices`, `N non-manifold verts`;
//! `N duplicate faces`; `N unreferenced vertices|verts`; `chi=N`;
//! `closed` or `no boundary` (no boundary problem); `open`, `hole` or `holes`
//! (a boundary problem); `closed manifold` (no non-manifold edge or pinched
//! vertex); `edge-manifold`; `handle` or `handles` (a genus other than 0).
//! The same nouns without a count (`non-manifold edges`, `pinched vertices`,
//! `duplicate faces`, `unreferenced vertices`), as a person writes a reason,
//! check the kind of problem only. A reason with no recognised phrase checks
//! the verdict alone (the caller warns).

use empiquency::mesh::{Problem, TopologyReport};

/// One fact a reason states about a rejected mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Expectation {
    /// Closed, manifold, connected, with this genus.
    Genus(i64),
    /// The surface is open with this many boundary loops.
    BoundaryLoops(usize),
    /// In all, this many boundary edges.
    BoundaryEdges(usize),
    /// The surface is open (some boundary).
    Open,
    /// No boundary at all.
    Closed,
    /// This many edges with three or more faces.
    NonManifoldEdges(usize),
    /// No edge has three or more faces.
    EdgeManifold,
    /// This many pinched (non-manifold) vertices.
    PinchedVertices(usize),
    /// No pinched vertex.
    VertexManifold,
    /// This many faces repeating an earlier face.
    DuplicateFaces(usize),
    /// This many vertices in no face.
    UnreferencedVertices(usize),
    /// The Euler characteristic.
    EulerCharacteristic(i64),
    /// Some edges with three or more faces (no count given).
    SomeNonManifoldEdges,
    /// Some pinched vertices (no count given).
    SomePinchedVertices,
    /// Some faces repeating an earlier face (no count given).
    SomeDuplicateFaces,
    /// Some vertices in no face (no count given).
    SomeUnreferencedVertices,
    /// A closed manifold of genus other than 0 (handles).
    Handles,
}

impl std::fmt::Display for Expectation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Genus(g) => write!(f, "genus {g}"),
            Self::BoundaryLoops(n) => write!(f, "{n} boundary loops"),
            Self::BoundaryEdges(n) => write!(f, "{n} boundary edges"),
            Self::Open => write!(f, "open"),
            Self::Closed => write!(f, "closed"),
            Self::NonManifoldEdges(n) => write!(f, "{n} non-manifold edges"),
            Self::EdgeManifold => write!(f, "edge-manifold"),
            Self::PinchedVertices(n) => write!(f, "{n} pinched vertices"),
            Self::VertexManifold => write!(f, "vertex-manifold"),
            Self::DuplicateFaces(n) => write!(f, "{n} duplicate faces"),
            Self::UnreferencedVertices(n) => write!(f, "{n} unreferenced vertices"),
            Self::EulerCharacteristic(c) => write!(f, "Euler characteristic {c}"),
            Self::SomeNonManifoldEdges => write!(f, "non-manifold edges"),
            Self::SomePinchedVertices => write!(f, "pinched vertices"),
            Self::SomeDuplicateFaces => write!(f, "duplicate faces"),
            Self::SomeUnreferencedVertices => write!(f, "unreferenced vertices"),
            Self::Handles => write!(f, "handles"),
        }
    }
}

/// Whether a mesh with these facts is still an edge-manifold surface, which
/// `decompose` takes on the surface domain: the project's rule for the
/// corpus's negative meshes, whose manifest states no such verdict. It is
/// not when the reason names an edge of three or more faces or a duplicate
/// face (the problems that leave no operator defined); boundaries, handles,
/// several components, pinched and unused vertices leave it decomposable.
pub fn decomposable_on_surface(expectations: &[Expectation]) -> bool {
    !expectations.iter().any(|e| {
        matches!(
            e,
            Expectation::SomeNonManifoldEdges | Expectation::SomeDuplicateFaces
        ) || matches!(e, Expectation::NonManifoldEdges(n) | Expectation::DuplicateFaces(n) if *n > 0)
    })
}

/// Reads the facts a reason states. An empty result means the reason says
/// nothing this module understands; the caller then checks the verdict alone,
/// with a warning.
pub fn parse(reason: &str) -> Vec<Expectation> {
    let lower = reason.to_lowercase();
    let words: Vec<&str> = lower
        .split(|c: char| c.is_whitespace() || matches!(c, ',' | ';' | ':' | '(' | ')'))
        .filter(|w| !w.is_empty())
        .collect();
    let number = |i: usize| words.get(i).and_then(|w| w.parse::<usize>().ok());
    let word = |i: usize| words.get(i).copied().unwrap_or("");
    let mut out = Vec::new();
    for i in 0..words.len() {
        let w = word(i);
        if w == "genus" {
            if let Some(g) = number(i + 1) {
                out.push(Expectation::Genus(g as i64));
            }
        } else if let Some(chi) = w.strip_prefix("chi=") {
            if let Ok(c) = chi.parse() {
                out.push(Expectation::EulerCharacteristic(c));
            }
        } else if matches!(w, "open" | "hole" | "holes") {
            out.push(Expectation::Open);
        } else if matches!(w, "handle" | "handles") {
            out.push(Expectation::Handles);
        } else if w == "closed" || (w == "no" && word(i + 1) == "boundary") {
            out.push(Expectation::Closed);
            if w == "closed" && word(i + 1) == "manifold" {
                out.push(Expectation::EdgeManifold);
                out.push(Expectation::VertexManifold);
            }
        } else if w == "edge-manifold" {
            out.push(Expectation::EdgeManifold);
        } else if let Some(n) = number(i) {
            let noun = |k: usize, nouns: &[&str]| nouns.contains(&word(i + k));
            let vertices = ["vertex", "vertices", "verts", "vert"];
            let expectation = match word(i + 1) {
                "boundary" if noun(2, &["loop", "loops"]) => Some(Expectation::BoundaryLoops(n)),
                "boundary" if noun(2, &["edge", "edges"]) => Some(Expectation::BoundaryEdges(n)),
                "non-manifold" if noun(2, &["edge", "edges"]) => {
                    Some(Expectation::NonManifoldEdges(n))
                }
                "non-manifold" if noun(2, &vertices) => Some(Expectation::PinchedVertices(n)),
                "non-manifold" if word(i + 2) == "pinched" && noun(3, &vertices) => {
                    Some(Expectation::PinchedVertices(n))
                }
                "pinched" if noun(2, &vertices) => Some(Expectation::PinchedVertices(n)),
                "duplicate" if noun(2, &["face", "faces"]) => Some(Expectation::DuplicateFaces(n)),
                "unreferenced" if noun(2, &vertices) => Some(Expectation::UnreferencedVertices(n)),
                _ => None,
            };
            out.extend(expectation);
        } else if !(1..=2).any(|k| i >= k && number(i - k).is_some()) {
            // The nouns without a count (none just before, as in "1 non-manifold
            // (pinched) vertex"): the kind of problem only.
            let vertices = ["vertex", "vertices", "verts", "vert"];
            let next = word(i + 1);
            let expectation = match w {
                "non-manifold" if matches!(next, "edge" | "edges") => {
                    Some(Expectation::SomeNonManifoldEdges)
                }
                "non-manifold" | "pinched" if vertices.contains(&next) => {
                    Some(Expectation::SomePinchedVertices)
                }
                "duplicate" | "duplicated" if matches!(next, "face" | "faces") => {
                    Some(Expectation::SomeDuplicateFaces)
                }
                "unreferenced" | "unused" if vertices.contains(&next) => {
                    Some(Expectation::SomeUnreferencedVertices)
                }
                _ => None,
            };
            out.extend(expectation);
        }
    }
    out
}

/// What checking one expectation concluded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Judgement {
    /// Validation found what the reason says.
    Holds,
    /// Validation found something else (what it found).
    Fails(String),
    /// Validation does not judge this on such a mesh (why).
    NotJudged(String),
}

/// Checks one expectation against the report.
///
/// Pinched vertices are only judged on edge-manifold meshes (empiq-mesh's
/// documented rule: a non-manifold edge leaves the fans around its ends
/// undefined), so a pinched-vertex fact about a mesh with non-manifold edges
/// is [`Judgement::NotJudged`].
pub fn judge(expectation: &Expectation, report: &TopologyReport) -> Judgement {
    let has_non_manifold_edges = report
        .problems
        .iter()
        .any(|p| matches!(p, Problem::NonManifoldEdges(_)));
    if has_non_manifold_edges
        && matches!(
            expectation,
            Expectation::PinchedVertices(_)
                | Expectation::VertexManifold
                | Expectation::SomePinchedVertices
        )
    {
        return Judgement::NotJudged(
            "pinched vertices are only judged on edge-manifold meshes".to_owned(),
        );
    }
    match check(expectation, report) {
        Ok(()) => Judgement::Holds,
        Err(found) => Judgement::Fails(found),
    }
}

/// Checks one expectation; `Err` says what validation found instead.
fn check(expectation: &Expectation, report: &TopologyReport) -> Result<(), String> {
    let find = |pick: &dyn Fn(&Problem) -> Option<usize>| report.problems.iter().find_map(pick);
    let boundary = find(&|p| match p {
        Problem::Boundary { loop_lengths, .. } => Some(loop_lengths.len()),
        _ => None,
    });
    let boundary_edges = find(&|p| match p {
        Problem::Boundary { edges, .. } => Some(*edges),
        _ => None,
    });
    let non_manifold = find(&|p| match p {
        Problem::NonManifoldEdges(e) => Some(e.count),
        _ => None,
    });
    let pinched = find(&|p| match p {
        Problem::PinchedVertices(e) => Some(e.count),
        _ => None,
    });
    let duplicates = find(&|p| match p {
        Problem::DuplicateFaces(e) => Some(e.count),
        _ => None,
    });
    let unreferenced = find(&|p| match p {
        Problem::UnreferencedVertices(e) => Some(e.count),
        _ => None,
    });
    let genus = report.problems.iter().find_map(|p| match p {
        Problem::Genus(g) => Some(*g),
        _ => None,
    });
    let count = |what: &str, expected: usize, found: Option<usize>| match found {
        Some(n) if n == expected => Ok(()),
        Some(n) => Err(format!("validation found {n} {what}")),
        None => Err(format!("validation reported no {what}")),
    };
    let some = |what: &str, found: Option<usize>| match found {
        Some(_) => Ok(()),
        None => Err(format!("validation reported no {what}")),
    };
    let none = |what: &str, found: Option<usize>| match found {
        None => Ok(()),
        Some(n) => Err(format!("validation found {n} {what}")),
    };
    match expectation {
        Expectation::Genus(g) => match genus {
            Some(found) if found == *g => Ok(()),
            Some(found) => Err(format!("validation found genus {found}")),
            None => Err(format!(
                "validation reported no genus problem (genus {:?})",
                report.genus
            )),
        },
        Expectation::BoundaryLoops(n) => count("boundary loops", *n, boundary),
        Expectation::BoundaryEdges(n) => count("boundary edges", *n, boundary_edges),
        Expectation::Open => boundary
            .map(|_| ())
            .ok_or_else(|| "validation found no boundary".to_owned()),
        Expectation::Closed => none("boundary loops", boundary),
        Expectation::NonManifoldEdges(n) => count("non-manifold edges", *n, non_manifold),
        Expectation::EdgeManifold => none("non-manifold edges", non_manifold),
        Expectation::PinchedVertices(n) => count("pinched vertices", *n, pinched),
        Expectation::VertexManifold => none("pinched vertices", pinched),
        Expectation::DuplicateFaces(n) => count("duplicate faces", *n, duplicates),
        Expectation::UnreferencedVertices(n) => count("unreferenced vertices", *n, unreferenced),
        Expectation::SomeNonManifoldEdges => some("non-manifold edges", non_manifold),
        Expectation::SomePinchedVertices => some("pinched vertices", pinched),
        Expectation::SomeDuplicateFaces => some("duplicate faces", duplicates),
        Expectation::SomeUnreferencedVertices => some("unreferenced vertices", unreferenced),
        Expectation::Handles => match genus {
            Some(g) if g != 0 => Ok(()),
            _ => Err(format!(
                "validation reported no genus problem (genus {:?})",
                report.genus
            )),
        },
        Expectation::EulerCharacteristic(c) if report.euler_characteristic == *c => Ok(()),
        Expectation::EulerCharacteristic(_) => Err(format!(
            "the Euler characteristic is {}",
            report.euler_characteristic
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::Expectation::*;
    use super::*;
    use empiquency::mesh::{TriangleSoup, Vec3, analyze, shapes};

    #[test]
    fn the_corpus_reasons_read_as_facts() {
        assert_eq!(
            parse("closed manifold, genus 1"),
            [Closed, EdgeManifold, VertexManifold, Genus(1)]
        );
        assert_eq!(
            parse("no boundary, edge-manifold, but 1 non-manifold (pinched) vertex; chi=1"),
            [
                Closed,
                EdgeManifold,
                PinchedVertices(1),
                EulerCharacteristic(1)
            ]
        );
        assert_eq!(
            parse(
                "decimation junk: 803 non-manifold edges, 502 duplicate faces, \
                 7 non-manifold verts, 2 unreferenced verts; gunzipped by helper"
            ),
            [
                NonManifoldEdges(803),
                DuplicateFaces(502),
                PinchedVertices(7),
                UnreferencedVertices(2)
            ]
        );
        assert_eq!(
            parse("open: 5 boundary loops (223 boundary edges), 1113 unreferenced vertices"),
            [
                Open,
                BoundaryLoops(5),
                BoundaryEdges(223),
                UnreferencedVertices(1113)
            ]
        );
        assert!(parse("looks wrong somehow").is_empty());
    }

    /// An octahedron with one face removed: open, one loop of 3 edges.
    fn open_octahedron() -> TriangleSoup {
        let p = |x, y, z| Vec3::new(x, y, z);
        let positions = vec![
            p(1.0, 0.0, 0.0),
            p(-1.0, 0.0, 0.0),
            p(0.0, 1.0, 0.0),
            p(0.0, -1.0, 0.0),
            p(0.0, 0.0, 1.0),
            p(0.0, 0.0, -1.0),
        ];
        let triangles = vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
        ];
        TriangleSoup::new(positions, triangles)
    }

    #[test]
    fn facts_are_checked_against_the_typed_problems() {
        let open = analyze(&open_octahedron());
        assert_eq!(check(&Open, &open), Ok(()));
        assert_eq!(check(&BoundaryLoops(1), &open), Ok(()));
        assert_eq!(check(&BoundaryEdges(3), &open), Ok(()));
        assert!(
            check(&BoundaryLoops(5), &open)
                .unwrap_err()
                .contains("1 boundary loops")
        );
        assert!(check(&Closed, &open).is_err());
        assert!(check(&Genus(1), &open).is_err());

        let sphere = analyze(&shapes::icosphere(1));
        assert!(check(&Open, &sphere).is_err());
        assert_eq!(check(&Closed, &sphere), Ok(()));
        assert_eq!(check(&EulerCharacteristic(2), &sphere), Ok(()));
        assert!(check(&EulerCharacteristic(1), &sphere).is_err());
        assert!(check(&NonManifoldEdges(3), &sphere).is_err());
    }

    #[test]
    fn pinched_vertices_are_not_judged_beside_non_manifold_edges() {
        // Three triangles on the edge (0, 1): non-manifold.
        let p = |x, y, z| Vec3::new(x, y, z);
        let soup = TriangleSoup::new(
            vec![
                p(0.0, 0.0, 0.0),
                p(1.0, 0.0, 0.0),
                p(0.0, 1.0, 0.0),
                p(0.0, -1.0, 0.0),
                p(0.0, 0.0, 1.0),
            ],
            vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]],
        );
        let report = analyze(&soup);
        assert_eq!(judge(&NonManifoldEdges(1), &report), Judgement::Holds);
        assert!(matches!(
            judge(&PinchedVertices(7), &report),
            Judgement::NotJudged(_)
        ));
        assert!(matches!(
            judge(&NonManifoldEdges(2), &report),
            Judgement::Fails(_)
        ));
        let sphere = analyze(&shapes::icosphere(1));
        assert!(matches!(
            judge(&PinchedVertices(1), &sphere),
            Judgement::Fails(_)
        ));
    }

    #[test]
    fn reasons_without_counts_name_the_kind() {
        assert_eq!(parse("has holes"), [Open]);
        assert_eq!(parse("Non-manifold edges"), [SomeNonManifoldEdges]);
        assert_eq!(
            parse("pinched vertices, duplicated faces"),
            [SomePinchedVertices, SomeDuplicateFaces]
        );
        assert_eq!(parse("unused vertices"), [SomeUnreferencedVertices]);
        assert_eq!(parse("two handles"), [Handles]);
        // A count still reads as a count, not also as a kind.
        assert_eq!(parse("3 non-manifold edges"), [NonManifoldEdges(3)]);
        assert!(parse("scanner artefacts").is_empty());
    }
}

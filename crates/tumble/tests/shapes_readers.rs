//! Shape readers: OBJ and DAMIT fixtures with known geometry, broken files with the error and line
//! they must report, and the OBJ round trip.
// Component loops over 3x3 tensors read like the formulas they check.
#![allow(clippy::needless_range_loop)]

use tumble::shapes::{Mesh, ShapeError, Site};

const CUBE_OBJ: &str = include_str!("data/shapes/cube_quads.obj");
const OCTAHEDRON_DAMIT: &str = include_str!("data/shapes/octahedron.damit");
const TETRAHEDRON_DAMIT: &str = include_str!("data/shapes/tetrahedron.damit");

/// Volumes, areas and moments of these small exact shapes involve a few dozen roundings of
/// numbers of order 1: 1e-14 is ~50 eps.
const EXACT_TOL: f64 = 1e-14;

fn close(x: f64, y: f64, tol: f64) -> bool {
    (x - y).abs() <= tol * y.abs().max(1.0)
}

/// Replace the 1-based line `line` of `text`.
fn with_line(text: &str, line: usize, new: &str) -> String {
    text.lines()
        .enumerate()
        .map(|(k, l)| if k + 1 == line { new } else { l })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The 1-based line of `text` that equals `content` (fixtures have unique facet lines).
fn line_of(text: &str, content: &str) -> usize {
    text.lines().position(|l| l.trim() == content).unwrap() + 1
}

#[test]
fn obj_cube_with_quads_vn_vt_and_negative_indices() {
    let mesh = Mesh::from_obj(CUBE_OBJ).unwrap();
    assert_eq!(mesh.vertices_km().len(), 8);
    assert_eq!(mesh.len(), 12, "6 quads fan into 12 triangles");
    assert!(close(mesh.volume_km3(), 1.0, EXACT_TOL));
    assert!(close(mesh.total_area_km2(), 6.0, EXACT_TOL));
    // Every normal is a unit axis, and each of the six appears on exactly two triangles.
    let mut seen = std::collections::HashMap::new();
    for (n, c) in mesh.normals().iter().zip(mesh.centroids_km()) {
        let axis = n.iter().position(|x| x.abs() > 0.5).unwrap();
        assert!(close(n[axis].abs(), 1.0, EXACT_TOL));
        // outward: the centroid is on the face the normal points to
        let expected_side = if n[axis] > 0.0 { 1.0 } else { 0.0 };
        assert!(close(c[axis], expected_side, EXACT_TOL));
        *seen.entry((axis, n[axis] > 0.0)).or_insert(0) += 1;
    }
    assert_eq!(seen.len(), 6);
    assert!(seen.values().all(|&k| k == 2));
    let mp = mesh.mass_properties();
    for d in 0..3 {
        assert!(close(mp.centre_of_mass_km[d], 0.5, EXACT_TOL));
        // unit cube about its centre: I = (1 + 1)/12 per unit mass on every axis
        assert!(close(mp.principal_moments_km2[d], 1.0 / 6.0, EXACT_TOL));
    }
    assert!(mesh.is_convex());
}

#[test]
fn damit_octahedron_mass_properties() {
    // |x|/1 + |y|/2 + |z|/3 <= 1: volume 4/3 abc = 8, <x^2> = a^2/10, so I_x = (b^2 + c^2)/10.
    let mesh = Mesh::from_damit(OCTAHEDRON_DAMIT).unwrap();
    assert_eq!((mesh.vertices_km().len(), mesh.len()), (6, 8));
    assert!(close(mesh.volume_km3(), 8.0, EXACT_TOL));
    let mp = mesh.mass_properties();
    assert!(mp.centre_of_mass_km.iter().all(|x| x.abs() < EXACT_TOL));
    let expected = [0.5, 1.0, 1.3]; // z, y, x
    for (got, want) in mp.principal_moments_km2.iter().zip(expected) {
        assert!(close(*got, want, EXACT_TOL), "{got} vs {want}");
    }
    // l = +-z, i = +-y, s = +-x (columns of principal_axes)
    for (k, axis) in [2, 1, 0].into_iter().enumerate() {
        assert!(close(mp.principal_axes[axis][k].abs(), 1.0, EXACT_TOL));
    }
    // Face area: triangle (1,0,0), (0,2,0), (0,0,3) has |cross| = |(6, 3, 2)| = 7, area 3.5.
    assert!(close(mesh.total_area_km2(), 8.0 * 3.5, EXACT_TOL));
    assert!(mesh.is_convex());
}

#[test]
fn damit_tetrahedron_mass_properties() {
    // Corner simplex: V = 1/6, centroid 1/4; central <x^2> = 3/80, <xy> = -1/80, so
    // I = 5/80 1 + 1/80 J with eigenvalues 1/16 (twice) and 1/10 along (1,1,1)/sqrt 3.
    let mesh = Mesh::from_damit(TETRAHEDRON_DAMIT).unwrap();
    let mp = mesh.mass_properties();
    assert!(close(mp.volume_km3, 1.0 / 6.0, EXACT_TOL));
    assert!(
        mp.centre_of_mass_km
            .iter()
            .all(|&x| close(x, 0.25, EXACT_TOL))
    );
    let i = mp.inertia_per_unit_mass_km2;
    for r in 0..3 {
        for c in 0..3 {
            let want = if r == c { 6.0 / 80.0 } else { 1.0 / 80.0 };
            assert!(close(i[r][c], want, EXACT_TOL), "I[{r}][{c}] = {}", i[r][c]);
        }
    }
    let [l, m, s] = mp.principal_moments_km2;
    assert!(close(l, 1.0 / 16.0, EXACT_TOL) && close(m, 1.0 / 16.0, EXACT_TOL));
    assert!(close(s, 0.1, EXACT_TOL));
    let s_axis = [0, 1, 2].map(|r| mp.principal_axes[r][2]);
    let along = s_axis.iter().sum::<f64>().abs() / 3f64.sqrt();
    assert!(close(along, 1.0, EXACT_TOL));
    assert!(mesh.is_convex());
}

#[test]
fn obj_round_trip_is_bit_identical() {
    for mesh in [
        Mesh::from_obj(CUBE_OBJ).unwrap(),
        Mesh::from_damit(OCTAHEDRON_DAMIT).unwrap(),
        // irrational coordinates exercise the shortest round-trip float formatting
        Mesh::ellipsoid([6.1, 4.9, 3.3], 7).unwrap().transformed(
            [[0.6, -0.8, 0.0], [0.8, 0.6, 0.0], [0.0, 0.0, 1.0]],
            [0.1, 1e-3, -7.7],
        ),
    ] {
        let text = mesh.to_obj();
        let back = Mesh::from_obj(&text).unwrap();
        assert_eq!(back, mesh);
        assert_eq!(back.to_obj(), text);
    }
}

/// Expect a `Parse` error on `line`.
fn assert_parse_error(result: Result<Mesh, ShapeError>, line: usize) {
    match result {
        Err(ShapeError::Parse { line: got, reason }) => {
            assert_eq!(got, line, "reason: {reason}")
        }
        other => panic!("expected a parse error at line {line}, got {other:?}"),
    }
}

#[test]
fn bad_numbers_name_the_line() {
    let v_line = line_of(CUBE_OBJ, "v 1 1 0");
    assert_parse_error(
        Mesh::from_obj(&with_line(CUBE_OBJ, v_line, "v 1 1,0 0")),
        v_line,
    );
    assert_parse_error(
        Mesh::from_obj(&with_line(CUBE_OBJ, v_line, "v 1 1")),
        v_line,
    );
    let f_line = line_of(CUBE_OBJ, "f 4 1 5 8");
    assert_parse_error(
        Mesh::from_obj(&with_line(CUBE_OBJ, f_line, "f 4 1 five 8")),
        f_line,
    );
    assert_parse_error(
        Mesh::from_obj(&with_line(CUBE_OBJ, f_line, "f 4 1")),
        f_line,
    );
    assert_parse_error(
        Mesh::from_obj(&with_line(CUBE_OBJ, f_line, "f 4 1 5 \\")),
        f_line,
    );

    assert_parse_error(
        Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 3, "-1.0 0.O 0.0")),
        3,
    );
    assert_parse_error(
        Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 3, "-1.0 0.0")),
        3,
    );
    assert_parse_error(
        Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 9, "1 3 5.0")),
        9,
    );
    assert_parse_error(Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 1, "6")), 1);
    assert_parse_error(Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 1, "6 -8")), 1);
    // Truncated: the header promises 9 facets, the file has 8 facet lines (15 lines in all).
    assert_parse_error(Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 1, "6 9")), 16);
    // Trailing content after the announced facets.
    assert_parse_error(Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 1, "6 7")), 15);
    assert_parse_error(Mesh::from_damit(""), 1);

    let err = Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 3, "-1.0 0.O 0.0")).unwrap_err();
    let message = err.to_string();
    assert!(
        message.starts_with("line 3:") && message.contains("0.O"),
        "{message}"
    );
}

#[test]
fn non_finite_vertex_names_the_line() {
    let err = Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 4, "0.0 NaN 0.0")).unwrap_err();
    assert!(matches!(
        err,
        ShapeError::NonFiniteVertex {
            at: Site {
                index: 2,
                line: Some(4),
                ..
            },
            ..
        }
    ));
}

#[test]
fn out_of_range_indices_name_the_line() {
    // DAMIT: 1-based, so 0 and nv + 1 are both out of range.
    for bad in ["1 7 5", "0 3 5"] {
        let err = Mesh::from_damit(&with_line(OCTAHEDRON_DAMIT, 8, bad)).unwrap_err();
        match err {
            ShapeError::IndexOutOfRange { at, index, count } => {
                assert_eq!((at.index, at.line, count), (0, Some(8), 6));
                assert!(index == 7 || index == 0);
            }
            other => panic!("{other:?}"),
        }
    }
    // OBJ: positive beyond the file's vertices, negative before the first, and zero.
    let f_line = line_of(CUBE_OBJ, "f 4 1 5 8");
    for (bad, index) in [("f 4 1 5 9", 9), ("f 4 1 5 -9", -9), ("f 0 1 5 8", 0)] {
        let err = Mesh::from_obj(&with_line(CUBE_OBJ, f_line, bad)).unwrap_err();
        match err {
            ShapeError::IndexOutOfRange {
                at,
                index: got,
                count,
            } => {
                assert_eq!((at.line, got, count), (Some(f_line), index, 8));
            }
            other => panic!("{bad}: {other:?}"),
        }
    }
    // Mesh::new: 0-based.
    let err = Mesh::new(
        vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 4]],
    )
    .unwrap_err();
    assert!(matches!(
        err,
        ShapeError::IndexOutOfRange {
            at: Site {
                index: 3,
                line: None,
                ..
            },
            index: 4,
            count: 4
        }
    ));
}

#[test]
fn open_mesh_is_rejected_with_the_line() {
    // Drop the last facet (line 15) and fix the header: the three edges of the hole are unmatched.
    let text: Vec<&str> = OCTAHEDRON_DAMIT.lines().take(14).collect();
    let text = with_line(&text.join("\n"), 1, "6 7");
    match Mesh::from_damit(&text).unwrap_err() {
        ShapeError::NotClosed { at, edge } => {
            // The first facet (in file order) touching the hole {1, 4, 6} (1-based) is "4 1 5".
            assert_eq!(at.line, Some(line_of(&text, "4 1 5")));
            assert_eq!(edge, (3, 0));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn flipped_facet_is_named() {
    let line = line_of(OCTAHEDRON_DAMIT, "2 4 5");
    let text = with_line(OCTAHEDRON_DAMIT, line, "4 2 5");
    match Mesh::from_damit(&text).unwrap_err() {
        ShapeError::InconsistentOrientation { first, second, .. } => {
            assert!(first.line == Some(line) || second.line == Some(line));
        }
        other => panic!("{other:?}"),
    }
    let err = Mesh::from_damit(&text).unwrap_err().to_string();
    assert!(err.contains(&format!("(line {line})")), "{err}");
}

#[test]
fn inward_mesh_is_rejected_not_flipped() {
    let mut lines: Vec<String> = OCTAHEDRON_DAMIT.lines().map(String::from).collect();
    for l in lines.iter_mut().skip(7) {
        let t: Vec<&str> = l.split_whitespace().collect();
        *l = format!("{} {} {}", t[0], t[2], t[1]);
    }
    match Mesh::from_damit(&lines.join("\n")).unwrap_err() {
        ShapeError::InwardOrientation { at, volume_km3 } => {
            assert_eq!(at.line, Some(8));
            assert!(close(volume_km3, -8.0, EXACT_TOL));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn degenerate_facet_is_named() {
    // A facet with a repeated vertex has zero area; it is caught before the closure checks.
    let line = line_of(OCTAHEDRON_DAMIT, "4 1 5");
    let text = with_line(OCTAHEDRON_DAMIT, line, "4 4 5");
    match Mesh::from_damit(&text).unwrap_err() {
        ShapeError::DegenerateFacet { at, area_km2, .. } => {
            assert_eq!((at.index, at.line), (3, Some(line)));
            assert_eq!(area_km2, 0.0);
        }
        other => panic!("{other:?}"),
    }
    // Collinear vertices: a quad (1, 2, 3, 4) fanned from a vertex in the middle of an edge
    // gives a zero-area first triangle.
    let obj = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 1\n\
               f 1 2 3 4\nf 1 4 5\nf 3 5 4\nf 1 5 3\n";
    match Mesh::from_obj(obj).unwrap_err() {
        ShapeError::DegenerateFacet { at, .. } => assert_eq!((at.index, at.line), (0, Some(6))),
        other => panic!("{other:?}"),
    }
}

#[test]
fn topology_errors_from_vertex_lists() {
    let tetra = |o: [f64; 3]| {
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ]
        .map(|v| [v[0] + o[0], v[1] + o[1], v[2] + o[2]])
    };
    let tf = |k: usize| [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]].map(|f| f.map(|i| i + k));
    // Too few.
    assert!(matches!(
        Mesh::new(tetra([0.0; 3])[..3].to_vec(), tf(0).to_vec()),
        Err(ShapeError::TooFewVertices {
            vertices: 3,
            facets: 4
        })
    ));
    // Two tetrahedra, one inward: the inward component is named by its first facet.
    let mut v = tetra([0.0; 3]).to_vec();
    v.extend(tetra([5.0, 0.0, 0.0]));
    let mut f = tf(0).to_vec();
    f.extend(tf(4).map(|[a, b, c]| [a, c, b]));
    assert!(matches!(
        Mesh::new(v.clone(), f),
        Err(ShapeError::InwardOrientation {
            at: Site { index: 4, .. },
            ..
        })
    ));
    // Two outward tetrahedra are a valid (two-component) mesh.
    let mut f = tf(0).to_vec();
    f.extend(tf(4));
    let two = Mesh::new(v, f).unwrap();
    assert!(close(two.volume_km3(), 2.0 / 6.0, EXACT_TOL));
    assert!(!two.is_convex());
    // Two tetrahedra sharing the edge (0, 1): four facets on one edge.
    let mut v = tetra([0.0; 3]).to_vec();
    v.extend([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]);
    let mut f = tf(0).to_vec();
    // the second is the first turned by pi about x (a proper rotation: 2 -> 4, 3 -> 5)
    f.extend([[0, 4, 1], [0, 1, 5], [0, 5, 4], [1, 4, 5]]);
    assert!(matches!(
        Mesh::new(v, f),
        Err(ShapeError::NonManifoldEdge { count: 4, .. })
    ));
    // Two double-sided triangles: closed and consistent, but enclosing nothing.
    let v = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [3.0, 0.0, 0.0],
        [4.0, 0.0, 0.0],
        [3.0, 1.0, 0.0],
    ];
    let f = vec![[0, 1, 2], [0, 2, 1], [3, 4, 5], [3, 5, 4]];
    assert!(matches!(
        Mesh::new(v, f),
        Err(ShapeError::ZeroVolume { .. })
    ));
}

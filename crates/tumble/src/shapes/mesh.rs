//! The validated triangle mesh and its mass properties.

use std::collections::HashMap;

use nalgebra::{Matrix3, SymmetricEigen};
use rayon::prelude::*;

use super::error::{ShapeError, Site};
use super::{CONVEX_REL, DEGENERATE_AREA_REL, ZERO_VOLUME_REL};

use crate::vec3::{V3, add, cross, dot, mat_vec, norm, scale, sub};

/// A closed, consistently outward-oriented triangle mesh, lengths in km.
///
/// Every `Mesh` has passed the checks of [`Mesh::new`]; the per-facet unit normals, areas and
/// centroids are cached because the renderer reads them once per facet per time step.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    vertices_km: Vec<V3>,
    facets: Vec<[u32; 3]>,
    normals: Vec<V3>,
    areas_km2: Vec<f64>,
    centroids_km: Vec<V3>,
    volume_km3: f64,
}

/// Mass properties of a homogeneous polyhedron (uniform density; only the shape matters because
/// the dynamics works per unit mass).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Enclosed volume, km^3.
    pub volume_km3: f64,
    /// Centre of mass (centroid of the solid), km, in the mesh frame.
    pub centre_of_mass_km: V3,
    /// Inertia tensor per unit mass about the centre of mass, km^2, in the mesh frame:
    /// `I = integral (|r|^2 1 - r r^T) dV / V` with `r` from the centre of mass.
    pub inertia_per_unit_mass_km2: [[f64; 3]; 3],
    /// Principal moments per unit mass, ascending: `I_l <= I_i <= I_s`, km^2.
    pub principal_moments_km2: V3,
    /// Principal axes as columns (`principal_axes[row][k]` is component `row` of axis `k`):
    /// unit axes l, i, s in the mesh frame, right-handed (`l x i = s`).
    pub principal_axes: [[f64; 3]; 3],
}

/// The rigid motion [`Mesh::to_principal_frame`] applied: `v' = rotation (v - centre_of_mass_km)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrincipalFrame {
    /// Maps input-frame vectors to the principal frame; its rows are the principal axes l, i, s
    /// (the transpose of [`MassProperties::principal_axes`]). A proper rotation (det = +1).
    pub rotation: [[f64; 3]; 3],
    /// Centre of mass in the input frame, km.
    pub centre_of_mass_km: V3,
    /// Principal moments per unit mass, ascending `I_l, I_i, I_s`, km^2.
    pub moments_km2: V3,
}

/// Per-facet geometry of a triangle: (unit normal, area, centroid).
fn facet_geometry(a: V3, b: V3, c: V3) -> (V3, f64, V3) {
    let n2 = cross(sub(b, a), sub(c, a));
    let len = norm(n2);
    let normal = if len > 0.0 {
        scale(n2, 1.0 / len)
    } else {
        [0.0; 3]
    };
    let centroid = scale(add(add(a, b), c), 1.0 / 3.0);
    (normal, 0.5 * len, centroid)
}

/// Centre of the bounding box and its diagonal (the length scale of the tolerances) of the
/// vertices that facets use.
fn bounding_box(vertices: &[V3], used: impl Iterator<Item = usize>) -> (V3, f64) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for k in used {
        for d in 0..3 {
            lo[d] = lo[d].min(vertices[k][d]);
            hi[d] = hi[d].max(vertices[k][d]);
        }
    }
    let centre = scale(add(lo, hi), 0.5);
    (centre, norm(sub(hi, lo)))
}

/// Use of one undirected edge: how many facets, and the first two (facet, traversed low->high).
#[derive(Clone, Copy)]
struct EdgeUse {
    count: usize,
    first: (usize, bool),
    second: (usize, bool),
}

fn find(parent: &mut [usize], mut x: usize) -> usize {
    while parent[x] != x {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    x
}

impl Mesh {
    /// A mesh from vertices (km) and facets (0-based vertex indices, counter-clockwise seen from
    /// outside), validated: indices in range, finite vertices, no degenerate facet (area below
    /// `DEGENERATE_AREA_REL` = 1e6 * EPS times the squared bounding-box diagonal), closed (every edge in
    /// exactly two facets), consistently oriented (the two facets of an edge traverse it in
    /// opposite directions) and outward (each connected surface encloses a positive volume).
    ///
    /// An inward mesh is an error, not silently flipped: the file is then wrong, and a flipped
    /// model would hide that (the error says how to fix it). Unused vertices are allowed and kept.
    pub fn new(vertices_km: Vec<V3>, facets: Vec<[usize; 3]>) -> Result<Mesh, ShapeError> {
        Mesh::build(vertices_km, facets, None, None)
    }

    /// [`Mesh::new`] with the file lines of vertices and facets, so errors can name them.
    pub(crate) fn build(
        vertices_km: Vec<V3>,
        facets: Vec<[usize; 3]>,
        vertex_lines: Option<&[usize]>,
        facet_lines: Option<&[usize]>,
    ) -> Result<Mesh, ShapeError> {
        let facet_site = |f: usize| Site::facet(f, facet_lines.map(|l| l[f]));
        let nv = vertices_km.len();
        if nv < 4 || facets.len() < 4 {
            return Err(ShapeError::TooFewVertices {
                vertices: nv,
                facets: facets.len(),
            });
        }
        if nv > u32::MAX as usize {
            return Err(ShapeError::TooManyVertices { count: nv });
        }
        for (k, v) in vertices_km.iter().enumerate() {
            if !v.iter().all(|x| x.is_finite()) {
                return Err(ShapeError::NonFiniteVertex {
                    at: Site::vertex(k, vertex_lines.map(|l| l[k])),
                    coordinates_km: *v,
                });
            }
        }
        for (f, facet) in facets.iter().enumerate() {
            if let Some(&index) = facet.iter().find(|&&k| k >= nv) {
                return Err(ShapeError::IndexOutOfRange {
                    at: facet_site(f),
                    index: index as i64,
                    count: nv,
                });
            }
        }
        let facets: Vec<[u32; 3]> = facets.iter().map(|f| f.map(|k| k as u32)).collect();
        let (_, diag_km) = bounding_box(&vertices_km, facets.iter().flatten().map(|&k| k as usize));

        let mesh = Mesh::assemble(vertices_km, facets);
        let threshold_km2 = DEGENERATE_AREA_REL * diag_km * diag_km;
        for (f, &area_km2) in mesh.areas_km2.iter().enumerate() {
            // A NaN area (from finite but overflowing coordinates) counts as degenerate too.
            if area_km2.is_nan() || area_km2 <= threshold_km2 {
                return Err(ShapeError::DegenerateFacet {
                    at: facet_site(f),
                    area_km2,
                    threshold_km2,
                });
            }
        }

        // Edges, keyed low->high; recorded with the direction each facet traverses them.
        let mut edges: HashMap<(u32, u32), EdgeUse> = HashMap::with_capacity(mesh.facets.len() * 2);
        let directed = |facet: &[u32; 3]| [0, 1, 2].map(|e| (facet[e], facet[(e + 1) % 3]));
        for (f, facet) in mesh.facets.iter().enumerate() {
            for (p, q) in directed(facet) {
                let key = (p.min(q), p.max(q));
                let entry = edges.entry(key).or_insert(EdgeUse {
                    count: 0,
                    first: (f, p < q),
                    second: (f, p < q),
                });
                if entry.count == 1 {
                    entry.second = (f, p < q);
                }
                entry.count += 1;
            }
        }
        // Report in facet order so the first error in the file is the one named.
        let mut parent: Vec<usize> = (0..mesh.facets.len()).collect();
        for (f, facet) in mesh.facets.iter().enumerate() {
            for (p, q) in directed(facet) {
                let edge_use = edges[&(p.min(q), p.max(q))];
                let edge = (p as usize, q as usize);
                match edge_use.count {
                    1 => {
                        return Err(ShapeError::NotClosed {
                            at: facet_site(f),
                            edge,
                        });
                    }
                    2 => {
                        let (f1, d1) = edge_use.first;
                        let (f2, d2) = edge_use.second;
                        if d1 == d2 {
                            return Err(ShapeError::InconsistentOrientation {
                                first: facet_site(f1),
                                second: facet_site(f2),
                                edge,
                            });
                        }
                        let (r1, r2) = (find(&mut parent, f1), find(&mut parent, f2));
                        parent[r1.max(r2)] = r1.min(r2);
                    }
                    count => {
                        return Err(ShapeError::NonManifoldEdge {
                            at: facet_site(f),
                            edge,
                            count,
                        });
                    }
                }
            }
        }

        // Each connected surface must enclose a positive volume. Signed tetrahedron volumes from
        // the bounding-box centre (any point gives the same total for a closed surface; a nearby
        // one keeps the cancellation small).
        let (centre, _) = bounding_box(
            &mesh.vertices_km,
            mesh.facets.iter().flatten().map(|&k| k as usize),
        );
        // component root -> (first facet, signed volume, sum of |tetrahedron volumes|)
        let mut components: Vec<(usize, usize, f64, f64)> = Vec::new();
        let mut slot: HashMap<usize, usize> = HashMap::new();
        for f in 0..mesh.facets.len() {
            let root = find(&mut parent, f);
            let v6 = mesh.tetra_volume6(f, centre);
            let k = *slot.entry(root).or_insert_with(|| {
                components.push((root, f, 0.0, 0.0));
                components.len() - 1
            });
            components[k].2 += v6 / 6.0;
            components[k].3 += v6.abs() / 6.0;
        }
        for &(_, first, volume_km3, gross_km3) in &components {
            let threshold_km3 = ZERO_VOLUME_REL * gross_km3;
            if volume_km3 < -threshold_km3 {
                return Err(ShapeError::InwardOrientation {
                    at: facet_site(first),
                    volume_km3,
                });
            }
            if volume_km3 <= threshold_km3 {
                return Err(ShapeError::ZeroVolume {
                    at: facet_site(first),
                    volume_km3,
                    threshold_km3,
                });
            }
        }
        // mesh.volume_km3 stays the one `assemble` summed, so that a validated mesh and the same
        // mesh rebuilt by `transformed` agree bit for bit.
        Ok(mesh)
    }

    /// Caches per-facet geometry and the volume, without validation (callers have validated, or
    /// apply a rigid motion to a validated mesh).
    fn assemble(vertices_km: Vec<V3>, facets: Vec<[u32; 3]>) -> Mesh {
        let n = facets.len();
        let mut mesh = Mesh {
            vertices_km,
            facets,
            normals: Vec::with_capacity(n),
            areas_km2: Vec::with_capacity(n),
            centroids_km: Vec::with_capacity(n),
            volume_km3: 0.0,
        };
        for facet in &mesh.facets {
            let [a, b, c] = facet.map(|k| mesh.vertices_km[k as usize]);
            let (normal, area, centroid) = facet_geometry(a, b, c);
            mesh.normals.push(normal);
            mesh.areas_km2.push(area);
            mesh.centroids_km.push(centroid);
        }
        let (centre, _) = mesh.bbox();
        mesh.volume_km3 = (0..n).map(|f| mesh.tetra_volume6(f, centre)).sum::<f64>() / 6.0;
        mesh
    }

    /// Six times the signed volume of the tetrahedron (origin, facet f), vertices relative to
    /// `origin`.
    #[inline]
    fn tetra_volume6(&self, f: usize, origin: V3) -> f64 {
        let [a, b, c] = self.facets[f].map(|k| sub(self.vertices_km[k as usize], origin));
        dot(a, cross(b, c))
    }

    fn bbox(&self) -> (V3, f64) {
        bounding_box(
            &self.vertices_km,
            self.facets.iter().flatten().map(|&k| k as usize),
        )
    }

    /// Vertices, km.
    pub fn vertices_km(&self) -> &[V3] {
        &self.vertices_km
    }

    /// Facets: 0-based vertex indices, counter-clockwise seen from outside.
    pub fn facets(&self) -> &[[u32; 3]] {
        &self.facets
    }

    /// Unit outward normals, one per facet.
    pub fn normals(&self) -> &[V3] {
        &self.normals
    }

    /// Facet areas, km^2.
    pub fn areas_km2(&self) -> &[f64] {
        &self.areas_km2
    }

    /// Facet centroids (mean of the three vertices), km.
    pub fn centroids_km(&self) -> &[V3] {
        &self.centroids_km
    }

    /// Number of facets.
    pub fn len(&self) -> usize {
        self.facets.len()
    }

    /// Always false: a valid mesh has at least 4 facets.
    pub fn is_empty(&self) -> bool {
        self.facets.is_empty()
    }

    /// Sum of the facet areas, km^2.
    pub fn total_area_km2(&self) -> f64 {
        self.areas_km2.iter().sum()
    }

    /// Enclosed volume, km^3 (positive).
    pub fn volume_km3(&self) -> f64 {
        self.volume_km3
    }

    /// Volume, centre of mass, inertia tensor and principal axes for uniform density.
    ///
    /// Exact for the polyhedron (no quadrature): the solid is the signed sum of tetrahedra
    /// (p0, a, b, c) over the facets, with p0 the bounding-box centre so that the terms stay of
    /// the size of the body. For a tetrahedron with one vertex at the origin and signed volume
    /// `V = a.(b x c)/6`, `integral r dV = V (a+b+c)/4` and
    /// `integral r r^T dV = V/20 (a a^T + b b^T + c c^T + s s^T)`, `s = a+b+c`.
    /// The second moment is shifted to the centre of mass by the parallel-axis theorem and turned
    /// into `I = tr(C) 1 - C`, then diagonalised with nalgebra's `SymmetricEigen`.
    pub fn mass_properties(&self) -> MassProperties {
        let (p0, _) = self.bbox();
        let mut volume = 0.0;
        let mut first = [0.0; 3];
        let mut second = [[0.0; 3]; 3];
        for f in 0..self.facets.len() {
            let [a, b, c] = self.facets[f].map(|k| sub(self.vertices_km[k as usize], p0));
            let v = dot(a, cross(b, c)) / 6.0;
            let s = add(add(a, b), c);
            volume += v;
            for i in 0..3 {
                first[i] += v * s[i] / 4.0;
                for j in i..3 {
                    second[i][j] +=
                        v / 20.0 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + s[i] * s[j]);
                }
            }
        }
        let m = scale(first, 1.0 / volume);
        // Central second moment per unit volume, C = S/V - m m^T; inertia I = tr(C) 1 - C.
        let mut cov = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in i..3 {
                cov[i][j] = second[i][j] / volume - m[i] * m[j];
                cov[j][i] = cov[i][j];
            }
        }
        let trace = cov[0][0] + cov[1][1] + cov[2][2];
        let mut inertia = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                inertia[i][j] = if i == j { trace } else { 0.0 } - cov[i][j];
            }
        }
        let (principal_moments_km2, principal_axes) = principal(inertia);
        MassProperties {
            volume_km3: volume,
            centre_of_mass_km: add(p0, m),
            inertia_per_unit_mass_km2: inertia,
            principal_moments_km2,
            principal_axes,
        }
    }

    /// True if every vertex is on or behind every facet plane, to `CONVEX_REL` = 1e-9 times the
    /// bounding-box diagonal. O(facets x vertices), parallel over facets.
    pub fn is_convex(&self) -> bool {
        let (_, diag_km) = self.bbox();
        let tol_km = CONVEX_REL * diag_km;
        let mut used = vec![false; self.vertices_km.len()];
        for &k in self.facets.iter().flatten() {
            used[k as usize] = true;
        }
        let points: Vec<V3> = self
            .vertices_km
            .iter()
            .zip(&used)
            .filter(|(_, u)| **u)
            .map(|(v, _)| *v)
            .collect();
        self.normals
            .par_iter()
            .zip(self.centroids_km.par_iter())
            .all(|(&n, &p)| points.iter().all(|&v| dot(n, sub(v, p)) <= tol_km))
    }

    /// The mesh moved so that its centre of mass is the origin and its principal axes l, i, s
    /// (ascending moments) are x, y, z, as the dynamics expects; with the motion applied.
    ///
    /// For (nearly) equal moments the axes within the degenerate plane are whatever the
    /// eigensolver returns; any choice is principal.
    pub fn to_principal_frame(&self) -> (Mesh, PrincipalFrame) {
        let mp = self.mass_properties();
        let a = mp.principal_axes;
        let rotation = [0, 1, 2].map(|k| [a[0][k], a[1][k], a[2][k]]);
        let translation = scale(mat_vec(&rotation, mp.centre_of_mass_km), -1.0);
        (
            self.transformed(rotation, translation),
            PrincipalFrame {
                rotation,
                centre_of_mass_km: mp.centre_of_mass_km,
                moments_km2: mp.principal_moments_km2,
            },
        )
    }

    /// The mesh under `v -> rotation v + translation_km`.
    ///
    /// Meant for rigid motions. An improper orthogonal matrix (a reflection) is allowed: the facet
    /// order is then reversed so that the normals stay outward. The caller guarantees `rotation`
    /// is orthogonal; a general matrix would still give a consistent mesh unless singular.
    pub fn transformed(&self, rotation: [[f64; 3]; 3], translation_km: V3) -> Mesh {
        let vertices: Vec<V3> = self
            .vertices_km
            .iter()
            .map(|&v| add(mat_vec(&rotation, v), translation_km))
            .collect();
        let det = dot(rotation[0], cross(rotation[1], rotation[2]));
        let facets = if det < 0.0 {
            self.facets.iter().map(|&[a, b, c]| [a, c, b]).collect()
        } else {
            self.facets.clone()
        };
        Mesh::assemble(vertices, facets)
    }

    /// Wavefront OBJ text: a comment line, `v x y z` lines (shortest round-trip decimal form, so
    /// [`Mesh::from_obj`] restores the vertices bit for bit), then `f i j k` lines, 1-based.
    pub fn to_obj(&self) -> String {
        use std::fmt::Write;
        let mut out = String::with_capacity(40 * self.vertices_km.len() + 24 * self.facets.len());
        let _ = writeln!(
            out,
            "# tumble mesh: {} vertices, {} facets, km",
            self.vertices_km.len(),
            self.facets.len()
        );
        for v in &self.vertices_km {
            let _ = writeln!(out, "v {} {} {}", v[0], v[1], v[2]);
        }
        for f in &self.facets {
            let _ = writeln!(out, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1);
        }
        out
    }
}

/// Ascending principal moments and right-handed unit axes (as columns) of a symmetric tensor.
///
/// Signs are fixed so the result is reproducible: the largest component of l and of i is
/// positive, and s = l x i.
fn principal(inertia: [[f64; 3]; 3]) -> (V3, [[f64; 3]; 3]) {
    let m = Matrix3::from_fn(|i, j| inertia[i][j]);
    let eig = SymmetricEigen::new(m);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&p, &q| eig.eigenvalues[p].total_cmp(&eig.eigenvalues[q]));
    let column = |k: usize| -> V3 {
        let c = eig.eigenvectors.column(k);
        let v = [c[0], c[1], c[2]];
        let n = norm(v);
        let v = scale(v, 1.0 / n);
        let big = (0..3)
            .max_by(|&p, &q| v[p].abs().total_cmp(&v[q].abs()))
            .unwrap_or(0);
        if v[big] < 0.0 { scale(v, -1.0) } else { v }
    };
    let l = column(order[0]);
    let i = column(order[1]);
    let s = cross(l, i);
    let moments = order.map(|k| eig.eigenvalues[k]);
    let axes = [0, 1, 2].map(|r| [l[r], i[r], s[r]]);
    (moments, axes)
}

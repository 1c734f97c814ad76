//! Errors of the shapes module.

use std::fmt;

/// Where a vertex or facet came from: its index in the mesh and, when read from a file, the
/// 1-based line that defined it (an OBJ polygon line defines every facet of its fan).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Site {
    /// `"facet"` or `"vertex"`.
    pub kind: &'static str,
    /// 0-based index in the mesh.
    pub index: usize,
    /// 1-based line in the source file, if there is one.
    pub line: Option<usize>,
}

impl Site {
    pub(crate) fn facet(index: usize, line: Option<usize>) -> Site {
        Site {
            kind: "facet",
            index,
            line,
        }
    }

    pub(crate) fn vertex(index: usize, line: Option<usize>) -> Site {
        Site {
            kind: "vertex",
            index,
            line,
        }
    }
}

impl fmt::Display for Site {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.kind, self.index)?;
        if let Some(line) = self.line {
            write!(f, " (line {line})")?;
        }
        Ok(())
    }
}

/// Everything that can be wrong with a shape: its parameters, its file, or its mesh.
///
/// Vertex indices in mesh errors are 0-based (as in [`crate::shapes::Mesh::facets`]); file lines
/// are 1-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ShapeError {
    /// A line of a shape file could not be read.
    #[error("line {line}: {reason}")]
    Parse { line: usize, reason: String },
    /// A facet refers to a vertex that does not exist (`index` as written: 1-based or negative in
    /// files, 0-based in [`crate::shapes::Mesh::new`]).
    #[error("{at}: vertex index {index} is out of range ({count} vertices)")]
    IndexOutOfRange { at: Site, index: i64, count: usize },
    /// Too few vertices or facets to enclose a volume (a tetrahedron needs 4 of each).
    #[error("a closed mesh needs at least 4 vertices and 4 facets, got {vertices} and {facets}")]
    TooFewVertices { vertices: usize, facets: usize },
    /// More vertices than a `u32` facet index can address.
    #[error("{count} vertices exceed the u32 index range")]
    TooManyVertices { count: usize },
    /// A vertex coordinate is NaN or infinite.
    #[error("{at}: coordinates must be finite, got {coordinates_km:?}")]
    NonFiniteVertex { at: Site, coordinates_km: [f64; 3] },
    /// A facet has (nearly) zero area: repeated or collinear vertices.
    #[error(
        "{at}: degenerate facet, area {area_km2:e} km^2 is below {threshold_km2:e} km^2 \
         (repeated or collinear vertices)"
    )]
    DegenerateFacet {
        at: Site,
        area_km2: f64,
        threshold_km2: f64,
    },
    /// An edge belongs to only one facet: the mesh has a hole.
    #[error("{at}: edge ({}, {}) belongs to no other facet, the mesh is not closed", edge.0, edge.1)]
    NotClosed { at: Site, edge: (usize, usize) },
    /// An edge belongs to more than two facets.
    #[error("{at}: edge ({}, {}) is shared by {count} facets (at most 2 in a closed surface)", edge.0, edge.1)]
    NonManifoldEdge {
        at: Site,
        edge: (usize, usize),
        count: usize,
    },
    /// Two facets traverse their shared edge in the same direction: one of them is flipped.
    #[error(
        "{first} and {second} traverse edge ({}, {}) in the same direction: one of them is \
         flipped (reverse its vertex order)",
        edge.0, edge.1
    )]
    InconsistentOrientation {
        first: Site,
        second: Site,
        edge: (usize, usize),
    },
    /// A consistently oriented surface encloses a negative volume: its facets are ordered
    /// clockwise seen from outside.
    #[error(
        "the surface containing {at} is oriented inward (signed volume {volume_km3:e} km^3): \
         facets must be counter-clockwise seen from outside; reverse the vertex order of every facet"
    )]
    InwardOrientation { at: Site, volume_km3: f64 },
    /// A closed surface encloses (nearly) no volume, e.g. a two-sided flat sheet.
    #[error(
        "the surface containing {at} encloses no volume ({volume_km3:e} km^3, below \
         {threshold_km3:e} km^3)"
    )]
    ZeroVolume {
        at: Site,
        volume_km3: f64,
        threshold_km3: f64,
    },
    /// A semi-axis is zero, negative or not finite.
    #[error("semi-axis {index} must be a positive finite length in km, got {value}")]
    InvalidSemiAxis { index: usize, value: f64 },
    /// The ellipsoid resolution is out of range.
    #[error("ellipsoid resolution must be between 1 and {max}, got {resolution}")]
    InvalidResolution { resolution: usize, max: usize },
}

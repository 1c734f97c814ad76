//! Readers for Wavefront OBJ and the DAMIT shape format.

use super::error::{ShapeError, Site};
use super::mesh::Mesh;

fn parse_f64(token: &str, line: usize, what: &str) -> Result<f64, ShapeError> {
    token.parse::<f64>().map_err(|_| ShapeError::Parse {
        line,
        reason: format!("{what}: {token:?} is not a number"),
    })
}

fn parse_i64(token: &str, line: usize, what: &str) -> Result<i64, ShapeError> {
    token.parse::<i64>().map_err(|_| ShapeError::Parse {
        line,
        reason: format!("{what}: {token:?} is not an integer"),
    })
}

/// Collected geometry with the file line of every vertex and facet.
#[derive(Default)]
struct Collected {
    vertices: Vec<[f64; 3]>,
    vertex_lines: Vec<usize>,
    facets: Vec<[usize; 3]>,
    facet_lines: Vec<usize>,
}

impl Collected {
    fn into_mesh(self) -> Result<Mesh, ShapeError> {
        Mesh::build(
            self.vertices,
            self.facets,
            Some(&self.vertex_lines),
            Some(&self.facet_lines),
        )
    }
}

impl Mesh {
    /// A mesh from Wavefront OBJ text (km).
    ///
    /// Reads `v x y z` (further numbers on the line, a `w` or vertex colours, must be numeric and
    /// are ignored) and `f` records whose entries may be `v`, `v/vt`, `v//vn` or `v/vt/vn`;
    /// positive indices are 1-based over the whole file, negative ones count back from the last
    /// vertex defined before the line. Polygons are fan-triangulated from their first vertex,
    /// which is exact for convex planar polygons (a non-convex polygon gives overlapping
    /// triangles, caught as an orientation error or kept as wrong geometry). Every other record
    /// (`vn`, `vt`, `g`, `o`, `s`, `usemtl`, `l`, ...) and `#` comments are ignored; `\` line
    /// continuations are rejected rather than misread. The result is validated as in
    /// [`Mesh::new`], with errors naming the file line.
    pub fn from_obj(text: &str) -> Result<Mesh, ShapeError> {
        let mut c = Collected::default();
        // Positive indices may point forward, so they are range-checked after the last line.
        let mut pending: Vec<(usize, usize, i64)> = Vec::new(); // (facet, line, raw index)
        for (k, raw) in text.lines().enumerate() {
            let line = k + 1;
            let content = raw.split('#').next().unwrap_or("");
            if content.trim_end().ends_with('\\') {
                return Err(ShapeError::Parse {
                    line,
                    reason: "line continuation ('\\') is not supported".into(),
                });
            }
            let mut tokens = content.split_whitespace();
            match tokens.next() {
                Some("v") => {
                    let numbers = tokens
                        .map(|t| parse_f64(t, line, "vertex coordinate"))
                        .collect::<Result<Vec<f64>, _>>()?;
                    if numbers.len() < 3 {
                        return Err(ShapeError::Parse {
                            line,
                            reason: format!("a vertex needs 3 coordinates, got {}", numbers.len()),
                        });
                    }
                    c.vertices.push([numbers[0], numbers[1], numbers[2]]);
                    c.vertex_lines.push(line);
                }
                Some("f") => {
                    let count = c.vertices.len();
                    let mut polygon = Vec::new();
                    for token in tokens {
                        let first = token.split('/').next().unwrap_or("");
                        let raw_index = parse_i64(first, line, "face vertex index")?;
                        let facet = c.facets.len() + polygon.len().saturating_sub(2);
                        let resolved = match raw_index {
                            i if i > 0 => {
                                pending.push((facet, line, i));
                                (i - 1) as usize
                            }
                            i if i < 0 && i.unsigned_abs() <= count as u64 => {
                                count - i.unsigned_abs() as usize
                            }
                            i => {
                                return Err(ShapeError::IndexOutOfRange {
                                    at: Site::facet(facet, Some(line)),
                                    index: i,
                                    count,
                                });
                            }
                        };
                        polygon.push(resolved);
                    }
                    if polygon.len() < 3 {
                        return Err(ShapeError::Parse {
                            line,
                            reason: format!(
                                "a face needs at least 3 vertices, got {}",
                                polygon.len()
                            ),
                        });
                    }
                    for w in 1..polygon.len() - 1 {
                        c.facets.push([polygon[0], polygon[w], polygon[w + 1]]);
                        c.facet_lines.push(line);
                    }
                }
                _ => {}
            }
        }
        let count = c.vertices.len();
        if let Some(&(facet, line, index)) = pending.iter().find(|p| p.2 as u64 > count as u64) {
            return Err(ShapeError::IndexOutOfRange {
                at: Site::facet(facet, Some(line)),
                index,
                count,
            });
        }
        c.into_mesh()
    }

    /// A mesh from the DAMIT shape format (km): a first line `nv nf`, then `nv` lines `x y z`,
    /// then `nf` lines `i j k` of 1-based vertex indices, counter-clockwise seen from outside.
    ///
    /// Blank lines are skipped; anything else after the last facet is an error, as is a line with
    /// the wrong number of fields. Validated as in [`Mesh::new`], with errors naming the line.
    pub fn from_damit(text: &str) -> Result<Mesh, ShapeError> {
        let total_lines = text.lines().count();
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(k, l)| (k + 1, l.split_whitespace().collect::<Vec<_>>()))
            .filter(|(_, t)| !t.is_empty());
        let end = |expected: &str| ShapeError::Parse {
            line: total_lines + 1,
            reason: format!("unexpected end of file: expected {expected}"),
        };
        let fields = |line: usize, tokens: &[&str], n: usize, what: &str| {
            if tokens.len() == n {
                Ok(())
            } else {
                Err(ShapeError::Parse {
                    line,
                    reason: format!("{what} needs {n} fields, got {}", tokens.len()),
                })
            }
        };
        let (line, header) = lines.next().ok_or_else(|| end("the header \"nv nf\""))?;
        fields(line, &header, 2, "the header \"nv nf\"")?;
        let count = |t: &str, what: &str| {
            t.parse::<usize>().map_err(|_| ShapeError::Parse {
                line,
                reason: format!("{what}: {t:?} is not a non-negative integer"),
            })
        };
        let nv = count(header[0], "vertex count")?;
        let nf = count(header[1], "facet count")?;
        let mut c = Collected::default();
        // A corrupt header must not trigger a huge allocation: cap by the file size.
        c.vertices.reserve(nv.min(total_lines));
        for k in 0..nv {
            let (line, t) = lines
                .next()
                .ok_or_else(|| end(&format!("{nv} vertex lines, found {k}")))?;
            fields(line, &t, 3, "a vertex line")?;
            let mut v = [0.0; 3];
            for d in 0..3 {
                v[d] = parse_f64(t[d], line, "vertex coordinate")?;
            }
            c.vertices.push(v);
            c.vertex_lines.push(line);
        }
        for k in 0..nf {
            let (line, t) = lines
                .next()
                .ok_or_else(|| end(&format!("{nf} facet lines, found {k}")))?;
            fields(line, &t, 3, "a facet line")?;
            let mut f = [0usize; 3];
            for d in 0..3 {
                let i = parse_i64(t[d], line, "facet vertex index")?;
                if i < 1 || i as u64 > nv as u64 {
                    return Err(ShapeError::IndexOutOfRange {
                        at: Site::facet(k, Some(line)),
                        index: i,
                        count: nv,
                    });
                }
                f[d] = (i - 1) as usize;
            }
            c.facets.push(f);
            c.facet_lines.push(line);
        }
        if let Some((line, _)) = lines.next() {
            return Err(ShapeError::Parse {
                line,
                reason: format!("unexpected content after the {nf} facets the header announced"),
            });
        }
        c.into_mesh()
    }
}

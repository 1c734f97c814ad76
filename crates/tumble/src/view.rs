//! What the interactive view of a tumbling body shows, computed here so that the page draws
//! exactly what the library computes: the page interpolates between these frames and does no
//! dynamics of its own.
//!
//! A [`ViewData`] holds, in the inertial frame of the dynamics (Z along the angular momentum
//! `M`, CONVENTIONS §2):
//! - the mesh in the body frame (x, y, z = the l, i, s principal axes), km;
//! - per frame: the observation time, the magnitude of the rendered lightcurve, the attitude
//!   (the body-to-inertial unit quaternion `(w, x, y, z)` at the light's emission time, as
//!   [`Attitude::quaternion`](crate::dynamics::Attitude::quaternion)), the spin vector, the Sun
//!   and observer directions, and the direction of the traced axis: the long axis for a LAM
//!   (it circulates about `M`), the short axis for a SAM;
//! - the mode and the component periods in both conventions.
//!
//! [`page_html`] writes one self-contained HTML page around it: the bundled viewer (three.js
//! and the page's own code, built from `view/` by its committed script, nothing fetched at view
//! time) and the data as JSON.

use serde::Serialize;

use crate::dynamics::{Mode, SpinState};
use crate::geometry::{Geometry, GeometryError};
use crate::rendering::Lightcurve;
use crate::scattering::ScatteringLaw;
use crate::shapes::Mesh;

/// Most frames a view holds: a longer lightcurve is shown at every `ceil(n / MAX_FRAMES)`-th
/// point (the page's JSON stays near 1 MB; at 60 frames per second this is 50 s of play).
pub const MAX_FRAMES: usize = 3000;

/// Version of the data's layout, read by the page.
pub const SCHEMA_VERSION: u32 = 1;

/// Errors of the view.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ViewError {
    /// The lightcurve has no point, or its columns differ in length.
    #[error("the lightcurve to view {0}")]
    Lightcurve(&'static str),
    #[error("geometry: {0}")]
    Geometry(#[from] GeometryError),
}

/// The component periods in both conventions, days (`P_psi` is the same in both).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ViewPeriods {
    pub phi_l_days: f64,
    pub phi_s_days: f64,
    pub psi_days: f64,
    pub theta_l_days: f64,
    pub theta_s_days: f64,
}

/// The shape in the body frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewMesh {
    pub vertices_km: Vec<[f64; 3]>,
    /// Vertex indices of each triangle, counter-clockwise seen from outside.
    pub facets: Vec<[u32; 3]>,
}

/// The frames, one array per quantity (all of one length).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewFrames {
    /// Observation times, days (the lightcurve's time axis).
    pub t_days: Vec<f64>,
    /// Times the light left the body, days (the observation times for a fixed geometry).
    pub emission_days: Vec<f64>,
    /// The rendered lightcurve's relative magnitude.
    pub mag: Vec<f64>,
    /// Body to inertial, `(w, x, y, z)` with `w >= 0`, at the emission time.
    pub quaternion_wxyz: Vec<[f64; 4]>,
    /// Angular velocity in the inertial frame, rad/day.
    pub spin_rad_per_day: Vec<[f64; 3]>,
    /// Unit vector body to Sun, inertial frame.
    pub sun: Vec<[f64; 3]>,
    /// Unit vector body to observer, inertial frame.
    pub observer: Vec<[f64; 3]>,
    /// Unit vector of the traced axis (body x for LAM, z for SAM), inertial frame.
    pub traced_axis: Vec<[f64; 3]>,
}

/// Everything the page shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewData {
    pub schema_version: u32,
    pub title: String,
    /// `LAM` or `SAM`.
    pub mode: String,
    /// `long` (LAM) or `short` (SAM).
    pub traced_axis_name: String,
    pub periods: ViewPeriods,
    /// `lambert`, `lommel-seeliger` or `hapke`: how the page shades the mesh.
    pub law: String,
    /// The angular momentum's direction, inertial frame (Z by construction).
    pub momentum_direction: [f64; 3],
    pub mesh: ViewMesh,
    pub frames: ViewFrames,
}

/// The frames' stride for `n` points: every point up to [`MAX_FRAMES`].
fn stride(n: usize) -> usize {
    n.div_ceil(MAX_FRAMES).max(1)
}

impl ViewData {
    /// The view of `lc`, rendered from `mesh`, `state`, `geometry` and `law`.
    pub fn new(
        title: &str,
        mesh: &Mesh,
        state: &SpinState,
        geometry: &Geometry,
        law: &ScatteringLaw,
        lc: &Lightcurve,
    ) -> Result<ViewData, ViewError> {
        let n = lc.time_days.len();
        if n == 0 {
            return Err(ViewError::Lightcurve("has no point"));
        }
        if lc.mag.len() != n {
            return Err(ViewError::Lightcurve(
                "has as many magnitudes as times only when rendered",
            ));
        }
        let traced = match state.mode() {
            Mode::Lam => [1.0, 0.0, 0.0],
            Mode::Sam => [0.0, 0.0, 1.0],
        };
        let mut frames = ViewFrames {
            t_days: Vec::new(),
            emission_days: Vec::new(),
            mag: Vec::new(),
            quaternion_wxyz: Vec::new(),
            spin_rad_per_day: Vec::new(),
            sun: Vec::new(),
            observer: Vec::new(),
            traced_axis: Vec::new(),
        };
        for k in (0..n).step_by(stride(n)) {
            let t = lc.time_days[k];
            let d = geometry.at(t)?;
            // The body as the light that reaches the observer at t left it (as `render`).
            let te = d.emission_time_days;
            let att = state.attitude(te);
            frames.t_days.push(t);
            frames.emission_days.push(te);
            frames.mag.push(lc.mag[k]);
            frames.quaternion_wxyz.push(att.quaternion());
            frames
                .spin_rad_per_day
                .push(att.body_to_inertial(state.omega_body_rad_per_day(te)));
            frames.sun.push(d.sun);
            frames.observer.push(d.observer);
            frames.traced_axis.push(att.body_to_inertial(traced));
        }
        let p = state.periods();
        Ok(ViewData {
            schema_version: SCHEMA_VERSION,
            title: title.to_string(),
            mode: state.mode().to_string(),
            traced_axis_name: match state.mode() {
                Mode::Lam => "long",
                Mode::Sam => "short",
            }
            .to_string(),
            periods: ViewPeriods {
                phi_l_days: p.phi_l_days,
                phi_s_days: p.phi_s_days,
                psi_days: p.psi_days,
                theta_l_days: p.theta_l_days,
                theta_s_days: p.theta_s_days,
            },
            law: match law {
                ScatteringLaw::Lambert { .. } => "lambert",
                ScatteringLaw::LommelSeeliger { .. } => "lommel-seeliger",
                ScatteringLaw::Hapke(_) => "hapke",
            }
            .to_string(),
            momentum_direction: [0.0, 0.0, 1.0],
            mesh: ViewMesh {
                vertices_km: mesh.vertices_km().to_vec(),
                facets: mesh.facets().to_vec(),
            },
            frames,
        })
    }
}

/// The viewer: three.js and the page's code, bundled by `view/build.sh` (see `view/README.md`).
const VIEWER_JS: &str = include_str!("../assets/viewer.js");
/// The page around it.
const PAGE_TEMPLATE: &str = include_str!("../assets/view.html");

/// One self-contained HTML page showing `data`: nothing is fetched when it is opened.
pub fn page_html(data: &ViewData) -> Result<String, serde_json::Error> {
    // Inside a <script> element only "</" can end it early; JSON allows "<\/" for "</".
    let json = serde_json::to_string(data)?.replace("</", "<\\/");
    let title = html_escape(&data.title);
    let viewer = VIEWER_JS.replace("</script", "<\\/script");
    // The template is cut at its placeholders, so that no text put in is searched again.
    let mut out = String::with_capacity(PAGE_TEMPLATE.len() + json.len() + viewer.len());
    let mut rest = PAGE_TEMPLATE;
    while let Some(at) = rest.find("{{") {
        out.push_str(&rest[..at]);
        let tail = &rest[at..];
        let (name, fill) = [
            ("{{TITLE}}", title.as_str()),
            ("{{DATA_JSON}}", json.as_str()),
            ("{{VIEWER_JS}}", viewer.as_str()),
        ]
        .into_iter()
        .find(|(name, _)| tail.starts_with(name))
        .unwrap_or(("{{", "{{"));
        out.push_str(fill);
        rest = &tail[name.len()..];
    }
    out.push_str(rest);
    Ok(out)
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Body, Convention};
    use crate::progress::NoProgress;
    use crate::rendering::{RenderPath, Scene, render};
    use crate::scattering::ScatteringLaw;

    /// Rounding of the dynamics' attitude and spin (a few ulps each through the elliptic
    /// functions) compared with exact invariants: 1e-12 relative is ~5000 ulp, far above it and
    /// far below any error of the frames (a wrong frame or time moves them by O(1)).
    const INVARIANT_REL_TOL: f64 = 1e-12;

    fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
        // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z): a route independent of the matrix.
        let [w, x, y, z] = q;
        let u = [x, y, z];
        let c = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let t = c(u, v);
        let t2 = c(u, t);
        [0, 1, 2].map(|k| v[k] + 2.0 * w * t[k] + 2.0 * t2[k])
    }

    fn scene(n_times: usize) -> (Mesh, SpinState, Geometry, ScatteringLaw, Lightcurve) {
        let semi = [6.0, 5.0, 3.0];
        let body = Body::from_semi_axes_km(semi).unwrap();
        let state = SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).unwrap();
        let mesh = Mesh::ellipsoid(semi, 8).unwrap();
        let geometry = Geometry::from_angles(1.0, 0.4, 0.3).unwrap();
        let law = ScatteringLaw::LommelSeeliger { w: 0.1 };
        let times: Vec<f64> = (0..n_times).map(|k| k as f64 * 0.01).collect();
        let lc = render(
            &Scene {
                mesh: &mesh,
                state: &state,
                geometry: &geometry,
                law: &law,
            },
            &times,
            RenderPath::Exact,
            &NoProgress,
        )
        .unwrap();
        (mesh, state, geometry, law, lc)
    }

    /// Torque-free invariants, through the quaternion: the body's angular momentum `I w` turned
    /// to inertial is `|M| Z`, and `w . M = 2E` makes the spin's Z component `2E/|M|` at every
    /// frame; the traced axis is the quaternion's image of body x (LAM).
    #[test]
    fn frames_keep_the_torque_free_invariants() {
        let (mesh, state, geometry, law, lc) = scene(300);
        let v = ViewData::new("t", &mesh, &state, &geometry, &law, &lc).unwrap();
        let f = &v.frames;
        assert_eq!(f.t_days.len(), 300);
        let m = state.momentum_km2_per_day();
        let e = state.energy_km2_per_day2();
        let inertia = state.body().moments_km2();
        for k in 0..300 {
            let q = f.quaternion_wxyz[k];
            assert!((q.iter().map(|c| c * c).sum::<f64>() - 1.0).abs() < INVARIANT_REL_TOL);
            let wb = state.omega_body_rad_per_day(f.emission_days[k]);
            let mb = [0, 1, 2].map(|i| inertia[i] * wb[i]);
            let mi = rotate(q, mb);
            assert!(mi[0].abs() < INVARIANT_REL_TOL * m && mi[1].abs() < INVARIANT_REL_TOL * m);
            assert!((mi[2] - m).abs() < INVARIANT_REL_TOL * m, "{mi:?} vs {m}");
            let wz = f.spin_rad_per_day[k][2];
            assert!((wz - 2.0 * e / m).abs() < INVARIANT_REL_TOL * wz.abs());
            let x = rotate(q, [1.0, 0.0, 0.0]);
            for (a, b) in x.iter().zip(f.traced_axis[k]) {
                assert!((a - b).abs() < INVARIANT_REL_TOL);
            }
            assert_eq!(f.mag[k], lc.mag[k]);
        }
        assert_eq!(
            (v.mode.as_str(), v.traced_axis_name.as_str()),
            ("LAM", "long")
        );
        let p = state.periods();
        assert_eq!(v.periods.phi_s_days, p.phi_days(Convention::S));
        assert_eq!(v.mesh.facets.len(), mesh.len());
    }

    #[test]
    fn long_lightcurves_are_strided_and_empty_ones_refused() {
        let (mesh, state, geometry, law, lc) = scene(2 * MAX_FRAMES + 5);
        let v = ViewData::new("t", &mesh, &state, &geometry, &law, &lc).unwrap();
        let n = v.frames.t_days.len();
        assert!(n <= MAX_FRAMES && n > MAX_FRAMES / 2, "{n}");
        assert_eq!(v.frames.t_days[0], lc.time_days[0]);
        assert_eq!(v.frames.t_days[1], lc.time_days[3]);
        let empty = Lightcurve {
            time_days: vec![],
            flux: vec![],
            mag: vec![],
            phase_rad: vec![],
        };
        assert!(matches!(
            ViewData::new("t", &mesh, &state, &geometry, &law, &empty),
            Err(ViewError::Lightcurve(_))
        ));
    }

    /// The page holds the data as JSON that parses back to the same frames, the title escaped,
    /// and nothing that a browser would fetch.
    #[test]
    fn page_is_self_contained() {
        let (mesh, state, geometry, law, lc) = scene(50);
        let title = "a </script> & <b> {{VIEWER_JS}}";
        let v = ViewData::new(title, &mesh, &state, &geometry, &law, &lc).unwrap();
        let html = page_html(&v).unwrap();
        // Escaped, and a placeholder's name in it is not filled in.
        let shown = "a &lt;/script&gt; &amp; &lt;b&gt; {{VIEWER_JS}}";
        assert!(html.contains(&format!("<title>{shown} · tumble view</title>")));
        assert!(html.contains(&format!("<h1>{shown}</h1>")));
        let start = html
            .find(r#"<script type="application/json" id="tumble-data">"#)
            .unwrap();
        let body = &html[start..];
        let json = &body[body.find('>').unwrap() + 1..body.find("</script>").unwrap()];
        let back: serde_json::Value = serde_json::from_str(json).unwrap();
        assert_eq!(back["title"], title);
        assert_eq!(
            back["frames"]["quaternion_wxyz"][7][2].as_f64(),
            Some(v.frames.quaternion_wxyz[7][2])
        );
        for tag in ["<script src", "<link", "<img", "@import", "<iframe"] {
            assert!(!html.contains(tag), "the page refers to a resource: {tag}");
        }
        assert_eq!(html.matches("</script>").count(), 2);
        assert!(html.len() < 3_000_000);
    }
}

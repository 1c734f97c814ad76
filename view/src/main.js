// The page of `tumble view`: draws the frames the library computed (see crates/tumble/src/view.rs),
// interpolating the attitude between neighbouring frames only. Nothing is fetched: three.js is
// bundled into this file by view/build.sh.
import {
  ArrowHelper, BufferGeometry, Color, Float32BufferAttribute, Group, Line, LineBasicMaterial,
  LineSegments, Mesh, MeshBasicMaterial, PerspectiveCamera, Quaternion, Scene, ShaderMaterial,
  SphereGeometry, Vector3, WebGLRenderer, WireframeGeometry,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const LAW_ID = { lambert: 0, 'lommel-seeliger': 1, hapke: 2 };

// Shading by the scenario's law, per pixel, with the Sun and the observer of the frame:
// Lambert mu0, Lommel-Seeliger mu0/(mu0 + mu) (x2, so that 1 is its brightest), and Hapke by its
// Lommel-Seeliger core (the page shows where the light comes from; the lightcurve panel holds the
// library's exact Hapke values). A faint floor keeps the night side visible.
const VERTEX = `
varying vec3 vNormal;
void main() {
  vNormal = normalize(mat3(modelMatrix) * normal);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
const FRAGMENT = `
uniform vec3 uSun;
uniform vec3 uObs;
uniform int uLaw;
varying vec3 vNormal;
void main() {
  vec3 n = normalize(vNormal);
  float mu0 = max(dot(n, uSun), 0.0);
  float mu = max(dot(n, uObs), 0.0);
  float b = mu0;
  if (uLaw != 0) { b = (mu0 > 0.0 && mu > 0.0) ? 2.0 * mu0 / (mu0 + mu) : 0.0; }
  vec3 base = vec3(0.80, 0.74, 0.66);
  gl_FragColor = vec4(base * (0.07 + 0.93 * clamp(b, 0.0, 1.0)), 1.0);
}`;

function v3(a) { return new Vector3(a[0], a[1], a[2]); }

function slerpAt(frames, f) {
  const n = frames.t_days.length;
  const i = Math.max(0, Math.min(n - 1, Math.floor(f)));
  const j = Math.min(n - 1, i + 1);
  const u = Math.max(0, Math.min(1, f - i));
  const q = (k) => { const w = frames.quaternion_wxyz[k]; return new Quaternion(w[1], w[2], w[3], w[0]); };
  const qi = q(i);
  if (u === 0 || i === j) return { q: qi, i, j, u };
  return { q: qi.slerp(q(j), u), i, j, u };
}

function lerp3(a, b, u) { return [0, 1, 2].map((k) => a[k] + (b[k] - a[k]) * u); }

function main() {
  const data = JSON.parse(document.getElementById('tumble-data').textContent);
  const fr = data.frames;
  const n = fr.t_days.length;
  const p = data.periods;
  const fmt = (v) => (Number.isFinite(v) ? v.toPrecision(6) : '—');
  document.getElementById('label').textContent =
    `${data.mode}: P_phi_L ${fmt(p.phi_l_days)} d, P_phi_S ${fmt(p.phi_s_days)} d, ` +
    `P_psi ${fmt(p.psi_days)} d (both conventions), P_theta_L ${fmt(p.theta_l_days)} d, ` +
    `P_theta_S ${fmt(p.theta_s_days)} d; traced: ${data.traced_axis_name} axis`;

  // --- the 3D scene (inertial frame, Z along M up) ---
  const canvas = document.getElementById('scene');
  let renderer;
  try {
    renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    document.getElementById('status').textContent = `WebGL is not available: ${e.message}`;
    window.tumbleView = { ready: false, error: String(e) };
    return;
  }
  renderer.setPixelRatio(1);
  renderer.setClearColor(new Color(0x0d1017));
  const scene = new Scene();
  const verts = data.mesh.vertices_km;
  let radius = 0;
  for (const v of verts) radius = Math.max(radius, Math.hypot(v[0], v[1], v[2]));
  const camera = new PerspectiveCamera(35, 1, radius * 0.05, radius * 100);
  camera.up.set(0, 0, 1);
  camera.position.set(radius * 6.0, -radius * 4.6, radius * 3.4); // the sphere and M in view
  const controls = new OrbitControls(camera, canvas);

  const geom = new BufferGeometry();
  const pos = new Float32Array(data.mesh.facets.length * 9);
  data.mesh.facets.forEach((f, k) => {
    for (let c = 0; c < 3; c++) for (let d = 0; d < 3; d++) pos[9 * k + 3 * c + d] = verts[f[c]][d];
  });
  geom.setAttribute('position', new Float32BufferAttribute(pos, 3));
  geom.computeVertexNormals(); // flat: every facet has its own vertices
  const material = new ShaderMaterial({
    vertexShader: VERTEX, fragmentShader: FRAGMENT,
    uniforms: { uSun: { value: new Vector3(1, 0, 0) }, uObs: { value: new Vector3(1, 0, 0) }, uLaw: { value: LAW_ID[data.law] ?? 1 } },
  });
  const body = new Group();
  body.add(new Mesh(geom, material));
  // Principal axes l, i, s (body x, y, z) through the body.
  const axisColors = [0xff5555, 0x55dd55, 0x5599ff];
  for (let k = 0; k < 3; k++) {
    const d = [0, 0, 0]; d[k] = 1;
    body.add(new ArrowHelper(v3(d), new Vector3(0, 0, 0), radius * 1.5, axisColors[k], radius * 0.12, radius * 0.06));
  }
  scene.add(body);
  const R = radius * 1.9;
  const sphere = new LineSegments(new WireframeGeometry(new SphereGeometry(R, 24, 12)),
    new LineBasicMaterial({ color: 0x2a3140, transparent: true, opacity: 0.5 }));
  sphere.rotation.x = Math.PI / 2; // poles on Z (M)
  scene.add(sphere);
  const momentum = new ArrowHelper(v3(data.momentum_direction), new Vector3(0, 0, 0), R * 1.25, 0xffc640, radius * 0.2, radius * 0.1);
  scene.add(momentum);
  const spin = new ArrowHelper(new Vector3(0, 0, 1), new Vector3(0, 0, 0), R, 0xff66cc, radius * 0.2, radius * 0.1);
  scene.add(spin);
  const sunArrow = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(0, 0, 0), R * 1.3, 0xffee88, radius * 0.2, radius * 0.1);
  const obsArrow = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(0, 0, 0), R * 1.3, 0x66e0ff, radius * 0.2, radius * 0.1);
  scene.add(sunArrow, obsArrow);
  // The traced axis on the sphere: the whole path faint, the path so far bright.
  const tracePos = new Float32Array(n * 3);
  fr.traced_axis.forEach((a, k) => { for (let d = 0; d < 3; d++) tracePos[3 * k + d] = a[d] * R; });
  const traceAll = new BufferGeometry();
  traceAll.setAttribute('position', new Float32BufferAttribute(tracePos, 3));
  scene.add(new Line(traceAll, new LineBasicMaterial({ color: 0x6b5a2a })));
  const traceNow = new BufferGeometry();
  traceNow.setAttribute('position', new Float32BufferAttribute(tracePos.slice(), 3));
  scene.add(new Line(traceNow, new LineBasicMaterial({ color: 0xffd27a })));
  const tip = new Mesh(new SphereGeometry(radius * 0.07, 12, 8), new MeshBasicMaterial({ color: 0xffd27a }));
  scene.add(tip);
  let spinMax = 0;
  for (const w of fr.spin_rad_per_day) spinMax = Math.max(spinMax, Math.hypot(w[0], w[1], w[2]));

  // --- the lightcurve panel ---
  const lc = document.getElementById('lightcurve');
  const ctx = lc.getContext('2d');
  const t0 = fr.t_days[0], t1 = fr.t_days[n - 1];
  let mlo = Infinity, mhi = -Infinity;
  for (const m of fr.mag) { if (Number.isFinite(m)) { mlo = Math.min(mlo, m); mhi = Math.max(mhi, m); } }
  if (!(mhi > mlo)) { mlo -= 0.5; mhi += 0.5; }
  const pad = { l: 56, r: 12, t: 10, b: 28 };
  const xOf = (t) => pad.l + (lc.width - pad.l - pad.r) * (t1 > t0 ? (t - t0) / (t1 - t0) : 0.5);
  // Magnitudes grow downwards: brighter is up.
  const yOf = (m) => pad.t + (lc.height - pad.t - pad.b) * (m - mlo) / (mhi - mlo);

  // --- state ---
  let frame = 0;
  let playing = false;
  let observerView = false;
  const slider = document.getElementById('time');
  slider.max = String(n - 1);
  const speed = document.getElementById('speed');
  const readout = document.getElementById('readout');
  let cursorX = 0;

  function timeAt(f) {
    const i = Math.max(0, Math.min(n - 1, Math.floor(f)));
    const j = Math.min(n - 1, i + 1);
    return fr.t_days[i] + (fr.t_days[j] - fr.t_days[i]) * Math.max(0, Math.min(1, f - i));
  }

  function drawLightcurve() {
    ctx.fillStyle = '#0d1017'; ctx.fillRect(0, 0, lc.width, lc.height);
    ctx.strokeStyle = '#3a4252'; ctx.strokeRect(pad.l, pad.t, lc.width - pad.l - pad.r, lc.height - pad.t - pad.b);
    ctx.fillStyle = '#9aa4b5'; ctx.font = '12px sans-serif';
    ctx.fillText(`${t0.toFixed(3)} d`, pad.l, lc.height - 8);
    const right = `${t1.toFixed(3)} d`;
    ctx.fillText(right, lc.width - pad.r - ctx.measureText(right).width, lc.height - 8);
    ctx.fillText(mlo.toFixed(2), 4, pad.t + 10);
    ctx.fillText(mhi.toFixed(2), 4, lc.height - pad.b);
    ctx.fillText('mag', 4, lc.height / 2);
    ctx.strokeStyle = '#5aa0ff'; ctx.lineWidth = 1.2; ctx.beginPath();
    let pen = false;
    for (let k = 0; k < n; k++) {
      const m = fr.mag[k];
      if (!Number.isFinite(m)) { pen = false; continue; }
      const x = xOf(fr.t_days[k]), y = yOf(m);
      if (pen) ctx.lineTo(x, y); else ctx.moveTo(x, y);
      pen = true;
    }
    ctx.stroke();
    cursorX = xOf(timeAt(frame));
    ctx.strokeStyle = '#ffd27a'; ctx.lineWidth = 2; ctx.beginPath();
    ctx.moveTo(cursorX, pad.t); ctx.lineTo(cursorX, lc.height - pad.b); ctx.stroke();
  }

  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== w || canvas.height !== h) {
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
  }

  function update() {
    const s = slerpAt(fr, frame);
    body.quaternion.copy(s.q);
    const sun = lerp3(fr.sun[s.i], fr.sun[s.j], s.u);
    const obs = lerp3(fr.observer[s.i], fr.observer[s.j], s.u);
    const w = lerp3(fr.spin_rad_per_day[s.i], fr.spin_rad_per_day[s.j], s.u);
    const sunV = v3(sun).normalize(), obsV = v3(obs).normalize();
    material.uniforms.uSun.value.copy(sunV);
    material.uniforms.uObs.value.copy(obsV);
    sunArrow.setDirection(sunV);
    obsArrow.setDirection(obsV);
    const wn = Math.hypot(w[0], w[1], w[2]);
    if (wn > 0) { spin.setDirection(v3(w).normalize()); spin.setLength(R * (0.4 + 0.6 * wn / spinMax), radius * 0.2, radius * 0.1); }
    const axis = v3(lerp3(fr.traced_axis[s.i], fr.traced_axis[s.j], s.u)).normalize();
    tip.position.copy(axis.multiplyScalar(R));
    traceNow.setDrawRange(0, s.i + 1);
    if (observerView) {
      camera.position.copy(obsV.clone().multiplyScalar(radius * 6));
      camera.lookAt(0, 0, 0);
    }
    slider.value = String(Math.round(frame));
    readout.textContent = `t = ${timeAt(frame).toFixed(5)} d, frame ${Math.round(frame) + 1} of ${n}`;
    resize();
    renderer.render(scene, camera);
    drawLightcurve();
  }

  function setFrame(f) { frame = Math.max(0, Math.min(n - 1, f)); update(); }

  slider.addEventListener('input', () => { setFrame(Number(slider.value)); });
  document.getElementById('play').addEventListener('click', (e) => {
    playing = !playing; e.target.textContent = playing ? 'Pause' : 'Play';
  });
  document.getElementById('observer').addEventListener('change', (e) => {
    observerView = e.target.checked; controls.enabled = !observerView; update();
  });
  document.getElementById('png').addEventListener('click', () => {
    update();
    const a = document.createElement('a');
    a.href = canvas.toDataURL('image/png');
    a.download = `tumble-view-frame-${Math.round(frame) + 1}.png`;
    a.click();
  });
  // Scrubbing: drag along the lightcurve.
  let dragging = false;
  const scrub = (ev) => {
    const r = lc.getBoundingClientRect();
    const x = (ev.clientX - r.left) * (lc.width / r.width);
    const t = t0 + (t1 - t0) * (x - pad.l) / (lc.width - pad.l - pad.r);
    let k = 0;
    while (k < n - 1 && fr.t_days[k + 1] <= t) k++;
    const frac = k < n - 1 && fr.t_days[k + 1] > fr.t_days[k] ? (t - fr.t_days[k]) / (fr.t_days[k + 1] - fr.t_days[k]) : 0;
    setFrame(k + Math.max(0, Math.min(1, frac)));
  };
  lc.addEventListener('pointerdown', (ev) => { dragging = true; scrub(ev); });
  window.addEventListener('pointermove', (ev) => { if (dragging) scrub(ev); });
  window.addEventListener('pointerup', () => { dragging = false; });
  controls.addEventListener('change', () => { if (!playing) { resize(); renderer.render(scene, camera); } });
  window.addEventListener('resize', update);

  let last = performance.now();
  function tick(now) {
    const dt = (now - last) / 1000; last = now;
    if (playing) {
      // Speed in frames per second.
      let f = frame + dt * Number(speed.value);
      if (f > n - 1) f = 0;
      setFrame(f);
    }
    requestAnimationFrame(tick);
  }
  update();
  requestAnimationFrame(tick);
  // For tests and scripts: the page's state, read back.
  window.tumbleView = {
    ready: true,
    frameCount: n,
    setFrame,
    state() {
      const q = body.quaternion;
      return { frame, tDays: timeAt(frame), quaternionWxyz: [q.w, q.x, q.y, q.z], cursorX };
    },
    // Angle between the camera's direction from the body and the observer's, rad.
    cameraOnObserverLine() {
      const s = slerpAt(fr, frame);
      const o = v3(lerp3(fr.observer[s.i], fr.observer[s.j], s.u)).normalize();
      return camera.position.clone().normalize().angleTo(o);
    },
  };
}

main();

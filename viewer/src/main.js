//! The `empiq view` page: reads the decomposition embedded in the page (a
//! JSON header and one base64 blob of little-endian arrays, written by the
//! `empiquency::viewer` module), builds a three.js mesh whose morph targets
//! are the IMFs, and wires the controls: one gain slider per IMF (the GPU
//! sums the morph targets), colour by an IMF, the residual, the reconstructed
//! signal or the error against the input, a colour bar with its range, the
//! parameter sphere, reset and screenshot.
//!
//! Why a bundle: the page must work offline from a file:// URL, so three.js
//! and this code are one script inlined into the HTML (`npm run build`).
//! Tests read `window.__viewerReady`, `window.__viewerFirstFrameMs` and
//! `window.__viewerErrors` (installed by the page before this script runs).

import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  HemisphereLight,
  Mesh,
  MeshPhongMaterial,
  PerspectiveCamera,
  Scene,
  SRGBColorSpace,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const BACKGROUND = 0x1d2128;

function readHeader() {
  const text = document.getElementById("empiq-header").textContent;
  return JSON.parse(text);
}

function readBlob() {
  const text = document.getElementById("empiq-data").textContent.trim();
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

/// The typed array a header entry names, viewing the blob (offsets are
/// multiples of 4, so no copy).
function view(buffer, entry) {
  switch (entry.type) {
    case "f32":
      return new Float32Array(buffer, entry.offset, entry.count);
    case "u32":
      return new Uint32Array(buffer, entry.offset, entry.count);
    case "u16":
      return new Uint16Array(buffer, entry.offset, entry.count);
    default:
      throw new Error(`unknown array type ${entry.type}`);
  }
}

/// The colour maps as linear-light lookup tables (the header's are sRGB bytes,
/// sampled from empiq-render's maps), so three.js shows the PNGs' colours.
function linearTable(srgb) {
  const out = new Float32Array(srgb.length * 3);
  const c = new Color();
  srgb.forEach(([r, g, b], i) => {
    c.setRGB(r / 255, g / 255, b / 255, SRGBColorSpace);
    out[3 * i] = c.r;
    out[3 * i + 1] = c.g;
    out[3 * i + 2] = c.b;
  });
  return out;
}

function element(tag, attributes = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function formatNumber(x) {
  if (x === 0) return "0";
  const a = Math.abs(x);
  return a >= 1e4 || a < 1e-3 ? x.toExponential(3) : x.toPrecision(4);
}

function main() {
  const header = readHeader();
  const buffer = readBlob();
  const arrays = {};
  for (const [name, entry] of Object.entries(header.arrays)) arrays[name] = view(buffer, entry);
  const V = header.vertices;
  const channels = header.channels.map((c, i) => ({
    ...c,
    imfs: arrays[`channel${i}.imfs`],
    residual: arrays[`channel${i}.residual`],
  }));
  const K = Math.max(0, ...channels.map((c) => c.imf_count));
  const kind = header.signal.kind;
  const geometric = kind === "radius" || kind === "xyz";
  const input = arrays.positions;
  const tables = { rdbu: linearTable(header.colormaps.rdbu), viridis: linearTable(header.colormaps.viridis) };

  // The displacement of IMF k at vertex i is displacement(k)[3i..3i+3]; the
  // base (every gain 0) is the residual's geometry.
  const base = new Float32Array(3 * V);
  const displacements = [];
  if (kind === "radius") {
    const [cx, cy, cz] = header.signal.centre;
    const u = new Float32Array(3 * V);
    const res = channels[0].residual;
    for (let i = 0; i < V; i++) {
      let dx = input[3 * i] - cx;
      let dy = input[3 * i + 1] - cy;
      let dz = input[3 * i + 2] - cz;
      const r = Math.hypot(dx, dy, dz);
      if (r > 0) {
        dx /= r;
        dy /= r;
        dz /= r;
      } else {
        dx = 0;
        dy = 0;
        dz = 1;
      }
      u[3 * i] = dx;
      u[3 * i + 1] = dy;
      u[3 * i + 2] = dz;
      base[3 * i] = cx + dx * res[i];
      base[3 * i + 1] = cy + dy * res[i];
      base[3 * i + 2] = cz + dz * res[i];
    }
    for (let k = 0; k < K; k++) {
      const imf = channels[0].imfs.subarray(k * V, (k + 1) * V);
      const d = new Float32Array(3 * V);
      for (let i = 0; i < V; i++) {
        d[3 * i] = u[3 * i] * imf[i];
        d[3 * i + 1] = u[3 * i + 1] * imf[i];
        d[3 * i + 2] = u[3 * i + 2] * imf[i];
      }
      displacements.push(d);
    }
  } else if (kind === "xyz") {
    for (let c = 0; c < 3; c++) {
      const res = channels[c].residual;
      for (let i = 0; i < V; i++) base[3 * i + c] = res[i];
    }
    for (let k = 0; k < K; k++) {
      const d = new Float32Array(3 * V);
      for (let c = 0; c < 3; c++) {
        if (k >= channels[c].imf_count) continue;
        const imf = channels[c].imfs.subarray(k * V, (k + 1) * V);
        for (let i = 0; i < V; i++) d[3 * i + c] = imf[i];
      }
      displacements.push(d);
    }
  } else {
    base.set(input);
  }

  // Scene.
  const app = document.getElementById("app");
  const panel = element("div", { id: "panel" });
  const stage = element("div", { id: "stage" });
  app.append(panel, stage);
  const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(BACKGROUND, 1);
  renderer.domElement.id = "view";
  stage.append(renderer.domElement);
  const scene = new Scene();
  const camera = new PerspectiveCamera(30, 1, 0.01, 100);
  scene.add(camera);
  scene.add(new HemisphereLight(0xffffff, 0x333333, 0.7));
  const light = new DirectionalLight(0xffffff, 2.4);
  light.position.set(-0.6, 0.8, 0.7);
  camera.add(light);

  const index = new BufferAttribute(arrays.indices, 1);
  const colours = new BufferAttribute(new Float32Array(3 * V), 3);
  const material = new MeshPhongMaterial({ vertexColors: true, flatShading: true, shininess: 8 });
  const meshGeometry = new BufferGeometry();
  meshGeometry.setIndex(index);
  meshGeometry.setAttribute("position", new BufferAttribute(base, 3));
  meshGeometry.setAttribute("color", colours);
  if (geometric && K > 0) {
    meshGeometry.morphAttributes.position = displacements.map((d) => new BufferAttribute(d, 3));
    meshGeometry.morphTargetsRelative = true;
  }
  const mesh = new Mesh(meshGeometry, material);
  if (geometric && K > 0) {
    mesh.updateMorphTargets();
    mesh.morphTargetInfluences.fill(1);
  }
  // Fit the input mesh into a unit ball at the origin, so the camera and the
  // sphere share one frame.
  let lo = [Infinity, Infinity, Infinity];
  let hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < V; i++) {
    for (let c = 0; c < 3; c++) {
      lo[c] = Math.min(lo[c], input[3 * i + c]);
      hi[c] = Math.max(hi[c], input[3 * i + c]);
    }
  }
  const mid = [0, 1, 2].map((c) => (lo[c] + hi[c]) / 2);
  let radius = 0;
  for (let i = 0; i < V; i++) {
    radius = Math.max(
      radius,
      Math.hypot(input[3 * i] - mid[0], input[3 * i + 1] - mid[1], input[3 * i + 2] - mid[2]),
    );
  }
  radius = radius > 0 ? radius : 1;
  mesh.scale.setScalar(1 / radius);
  mesh.position.set(-mid[0] / radius, -mid[1] / radius, -mid[2] / radius);
  scene.add(mesh);

  let sphereMesh = null;
  if (arrays.sphere) {
    const g = new BufferGeometry();
    g.setIndex(index);
    g.setAttribute("position", new BufferAttribute(arrays.sphere, 3));
    g.setAttribute("color", colours);
    sphereMesh = new Mesh(g, material);
    sphereMesh.visible = false;
    scene.add(sphereMesh);
  }

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  const home = () => {
    camera.position.set(0, 0, 1.15 / Math.sin((camera.fov * Math.PI) / 360));
    camera.up.set(0, 1, 0);
    controls.target.set(0, 0, 0);
    camera.lookAt(0, 0, 0);
    controls.update();
  };
  home();

  // State.
  const gains = new Float64Array(K).fill(1);
  const colourOptions = [];
  channels.forEach((c, ci) => {
    const prefix = channels.length > 1 ? `${c.name} ` : "";
    for (let k = 0; k < c.imf_count; k++) {
      colourOptions.push({ id: `imf:${ci}:${k + 1}`, label: `${prefix}IMF ${k + 1}` });
    }
    colourOptions.push({ id: `residual:${ci}`, label: `${prefix}residual` });
  });
  if (channels.length === 1) colourOptions.push({ id: "signal", label: `reconstructed ${channels[0].name}` });
  colourOptions.push({ id: "error", label: "error against the input" });
  let colourBy = header.default_colour;

  // The current field and its range, for the colour bar.
  function field() {
    if (colourBy.startsWith("imf:")) {
      const [, ci, k] = colourBy.split(":").map(Number);
      const c = channels[ci];
      const limit = c.imf_max_abs[k - 1];
      return { values: c.imfs.subarray((k - 1) * V, k * V), lo: -limit, hi: limit, map: "rdbu" };
    }
    if (colourBy.startsWith("residual:")) {
      const c = channels[Number(colourBy.split(":")[1])];
      return { values: c.residual, lo: c.residual_range[0], hi: c.residual_range[1], map: "viridis" };
    }
    const values = new Float32Array(V);
    if (colourBy === "signal") {
      const c = channels[0];
      for (let i = 0; i < V; i++) {
        let s = c.residual[i];
        for (let k = 0; k < c.imf_count; k++) s += gains[k] * c.imfs[k * V + i];
        values[i] = s;
      }
    } else {
      // The distance from the reconstruction with the current gains to the
      // input: |Σ (g_k − 1) · displacement_k| (values: the scalar difference).
      for (let i = 0; i < V; i++) {
        let ex = 0;
        let ey = 0;
        let ez = 0;
        for (let k = 0; k < K; k++) {
          const w = gains[k] - 1;
          if (w === 0) continue;
          if (geometric) {
            const d = displacements[k];
            ex += w * d[3 * i];
            ey += w * d[3 * i + 1];
            ez += w * d[3 * i + 2];
          } else {
            ex += w * channels[0].imfs[k * V + i];
          }
        }
        values[i] = Math.hypot(ex, ey, ez);
      }
    }
    let lo = Infinity;
    let hi = -Infinity;
    for (let i = 0; i < V; i++) {
      lo = Math.min(lo, values[i]);
      hi = Math.max(hi, values[i]);
    }
    if (colourBy === "error") lo = 0;
    return { values, lo, hi, map: "viridis" };
  }

  let frameRequested = false;
  let firstFrame = true;
  function render() {
    frameRequested = false;
    renderer.render(scene, camera);
    if (firstFrame) {
      firstFrame = false;
      window.__viewerFirstFrameMs = performance.now();
      window.__viewerReady = true;
    }
  }
  function requestRender() {
    if (!frameRequested) {
      frameRequested = true;
      requestAnimationFrame(render);
    }
  }
  controls.addEventListener("change", requestRender);

  // Panel.
  panel.append(element("h1", {}, header.title));
  panel.append(
    element(
      "p",
      { class: "facts" },
      `${V.toLocaleString("en")} vertices, ${header.faces.toLocaleString("en")} faces, ${kind} signal, ${K} IMF${K === 1 ? "" : "s"}`,
    ),
  );
  for (const note of header.notes) panel.append(element("p", { class: "note" }, note));

  const sliders = [];
  if (K > 0) {
    panel.append(element("h2", {}, geometric ? "IMF gains (geometry)" : "IMF gains (reconstructed value)"));
    for (let k = 0; k < K; k++) {
      const row = element("label", { class: "gain" });
      const name = element("span", { class: "name" }, `IMF ${k + 1}`);
      const input = element("input", {
        type: "range",
        id: `gain-${k + 1}`,
        min: "0",
        max: "3",
        step: "0.05",
        value: "1",
        "aria-label": `gain of IMF ${k + 1}`,
      });
      const value = element("span", { class: "value", id: `gain-${k + 1}-value` }, "1.00");
      input.addEventListener("input", () => {
        gains[k] = Number(input.value);
        value.textContent = gains[k].toFixed(2);
        if (geometric) mesh.morphTargetInfluences[k] = gains[k];
        if (colourBy === "signal" || colourBy === "error") recolour();
        requestRender();
      });
      row.append(name, input, value);
      panel.append(row);
      sliders.push({ input, value });
    }
  }

  panel.append(element("h2", {}, "Colour by"));
  const select = element("select", { id: "colour-by" });
  for (const o of colourOptions) select.append(element("option", { value: o.id }, o.label));
  select.value = colourBy;
  select.addEventListener("change", () => {
    colourBy = select.value;
    recolour();
    requestRender();
  });
  panel.append(select);
  const bar = element("canvas", { id: "colour-bar", width: "256", height: "1" });
  const range = element("div", { class: "range" });
  const rangeLo = element("span", { id: "range-min" });
  const rangeHi = element("span", { id: "range-max" });
  range.append(rangeLo, rangeHi);
  panel.append(bar, range);

  function recolour() {
    const f = field();
    const table = tables[f.map];
    const n = table.length / 3;
    const span = f.hi - f.lo;
    const out = colours.array;
    for (let i = 0; i < V; i++) {
      const t = span > 0 ? (f.values[i] - f.lo) / span : f.map === "rdbu" ? 0.5 : 0;
      const j = Math.min(n - 1, Math.max(0, Math.round(t * (n - 1)))) * 3;
      out[3 * i] = table[j];
      out[3 * i + 1] = table[j + 1];
      out[3 * i + 2] = table[j + 2];
    }
    colours.needsUpdate = true;
    const ctx = bar.getContext("2d");
    const image = ctx.createImageData(256, 1);
    const srgb = header.colormaps[f.map];
    for (let x = 0; x < 256; x++) {
      const [r, g, b] = srgb[Math.round((x / 255) * (srgb.length - 1))];
      image.data.set([r, g, b, 255], 4 * x);
    }
    ctx.putImageData(image, 0, 0);
    rangeLo.textContent = formatNumber(f.lo);
    rangeHi.textContent = formatNumber(f.hi);
  }

  panel.append(element("h2", {}, "View"));
  const buttons = element("div", { class: "buttons" });
  let sphereButton = null;
  if (sphereMesh) {
    sphereButton = element("button", { id: "sphere-toggle", type: "button" }, "Show the sphere");
    sphereButton.addEventListener("click", () => {
      setSphere(!sphereMesh.visible);
      requestRender();
    });
    buttons.append(sphereButton);
  }
  const resetButton = element("button", { id: "reset", type: "button" }, "Reset");
  resetButton.addEventListener("click", () => {
    gains.fill(1);
    sliders.forEach((s, k) => {
      s.input.value = "1";
      s.value.textContent = "1.00";
      if (geometric) mesh.morphTargetInfluences[k] = 1;
    });
    colourBy = header.default_colour;
    select.value = colourBy;
    if (sphereMesh) setSphere(false);
    home();
    recolour();
    requestRender();
  });
  const shotButton = element("button", { id: "screenshot", type: "button" }, "Screenshot");
  shotButton.addEventListener("click", () => {
    render();
    const link = element("a", { download: `${header.title}.png`, href: renderer.domElement.toDataURL("image/png") });
    document.body.append(link);
    link.click();
    link.remove();
  });
  buttons.append(resetButton, shotButton);
  panel.append(buttons);
  panel.append(element("p", { class: "help" }, "Drag to orbit, scroll to zoom, right-drag or shift-drag to pan."));
  panel.append(element("p", { class: "precision" }, header.precision));

  function setSphere(on) {
    sphereMesh.visible = on;
    mesh.visible = !on;
    sphereButton.textContent = on ? "Show the mesh" : "Show the sphere";
    sphereButton.setAttribute("aria-pressed", String(on));
  }

  function resize() {
    const w = Math.max(1, stage.clientWidth);
    const h = Math.max(1, stage.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    requestRender();
  }
  window.addEventListener("resize", resize);
  recolour();
  resize();
}

try {
  main();
} catch (e) {
  console.error(e);
  const app = document.getElementById("app");
  if (app) app.textContent = `empiq view: ${e && e.message ? e.message : e}`;
}

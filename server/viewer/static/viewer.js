// GET /viewer/{id}: one video in 3D.  P_i(τ) coloured by frame i, camera frustums and path, and
// 3D tracks of clicked pixels.  Costs: a new source frame is one geometry query (points,
// depth_conf, colors); a new time τ is one motion query (ΔP_i(τ), added to the cached P_i here);
// both are kept per source, so going back to a frame or a time already seen asks nothing.
import { Api } from "./api.js";
import * as G from "./geometry.js";
import { OrbitControls, THREE } from "./vendor/vendor.js";

const api = new Api();
const $ = (id) => document.getElementById(id);
const videoId = decodeURIComponent(location.pathname.split("/").filter(Boolean).pop());
const ACTIVE = new Set(["queued", "encoding"]);
const COLORS = { frustum: 0x6b7480, source: 0xff9f1c, target: 0x3aa0ff, path: 0xcfd4da };

// What the page did, for a person's console and for the tests (counts of API calls by kind).
const state = {
  video: null,
  source: 0,
  target: 0,
  stats: { geometry: 0, motion: 0, tracks: 0, frames: 0 },
  statuses: [], // the video's statuses as the event stream told them
  tracks: [], // {source, pixel: [x, y], targets, positions: [[x, y, z] per target], color}
  pending: 0,
  drawn: { points: 0, total: 0 }, // points drawn, of the source's finite ones
  // where the k-th drawn point (in confidence order) is on the screen, in client pixels
  screenOf: (k) => {
    const p = new THREE.Vector3().fromBufferAttribute(cloud.geometry.attributes.position, k);
    p.applyMatrix4(cloud.matrixWorld).project(camera);
    const rect = canvas.getBoundingClientRect();
    return [rect.left + ((p.x + 1) / 2) * rect.width, rect.top + ((1 - p.y) / 2) * rect.height];
  },
  trackVertices: (k) => Array.from(trackGroup.children[k].geometry.attributes.position.array),
};
window.fourrcViewer = state;

let S = 0;
let H = 0;
let W = 0;
let cams = null; // {extrinsics (S*12), intrinsics (S*9), timestamps}
let scale = 1; // median depth of frame 0: sets the frustum size, the view and the pick radius
const sources = new Map(); // source index -> Promise of its data (see loadSource)

// -- three.js scene: everything in the API's world (OpenCV axes) under one group turned by π
// about x, so that three's y-up, z-towards-the-viewer camera sees it the right way up.
const canvas = $("scene");
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
renderer.setClearColor(0x14161a);
const scene = new THREE.Scene();
const world = new THREE.Group();
world.rotation.x = Math.PI;
scene.add(world);
const camera = new THREE.PerspectiveCamera(50, 1, 0.001, 1000);
const controls = new OrbitControls(camera, canvas);
controls.addEventListener("change", () => render());

const pointsMaterial = new THREE.PointsMaterial({ size: 2.5, vertexColors: true, sizeAttenuation: false });
const cloud = new THREE.Points(new THREE.BufferGeometry(), pointsMaterial);
cloud.frustumCulled = false;
world.add(cloud);
const cameraLines = new THREE.Group(); // every frustum, the highlighted two, the path
world.add(cameraLines);
const trackGroup = new THREE.Group();
world.add(trackGroup);
const markerMaterial = new THREE.PointsMaterial({
  size: 9,
  vertexColors: true,
  sizeAttenuation: false,
  depthTest: false,
});
const markers = new THREE.Points(new THREE.BufferGeometry(), markerMaterial);
markers.renderOrder = 3;
markers.frustumCulled = false;
world.add(markers);

let frameRequested = false;
function render() {
  if (frameRequested) return;
  frameRequested = true;
  requestAnimationFrame(() => {
    frameRequested = false;
    renderer.render(scene, camera);
  });
}

function resize() {
  const stage = $("stage");
  const w = Math.max(1, stage.clientWidth);
  const h = Math.max(1, stage.clientHeight);
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  render();
}
new ResizeObserver(resize).observe($("stage"));

/** A point of the API's world (OpenCV axes) in three's coordinates (the group's π turn). */
function toThree([x, y, z]) {
  return new THREE.Vector3(x, -y, -z);
}

let home = { center: [0, 0, 1], radius: 1 }; // the sphere the start view fits (sceneSphere)

function resetView() {
  // from behind, above and right of frame 0's camera, far enough for the scene to fit the view
  const { center, radius } = home;
  const dir = [0.3, -0.35, -1];
  const norm = Math.hypot(...dir);
  const distance = (0.8 * radius) / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  camera.near = distance / 1000;
  camera.far = distance * 100;
  camera.position.copy(toThree(center.map((c, a) => c + (dir[a] / norm) * distance)));
  controls.target.copy(toThree(center));
  camera.updateProjectionMatrix();
  controls.update();
  render();
}

// -- messages and busy state ------------------------------------------------------------------
function say(text, isError = false) {
  const el = $("message");
  el.textContent = text;
  el.classList.toggle("error", isError);
}

async function busy(promise) {
  state.pending++;
  document.body.dataset.pending = String(state.pending);
  try {
    return await promise;
  } finally {
    state.pending--;
    document.body.dataset.pending = String(state.pending);
  }
}

function fail(err) {
  console.warn(err);
  say(err.message ?? String(err), true);
}

// -- data -------------------------------------------------------------------------------------
/** Source i's geometry (one query, kept): positions ordered by confidence so that hiding the
 * lowest share is a draw range, colours, and the per-τ positions fetched so far. */
function loadSource(i) {
  if (!sources.has(i)) {
    const promise = busy(
      (async () => {
        const answer = await api.query(videoId, i, i, ["points", "depth_conf", "colors"]);
        state.stats.geometry++;
        const f = answer.fields;
        const { order, finite } = G.confidenceOrder(f.points.data, f.depth_conf.data);
        const drawn = order.slice(0, finite);
        const geometry = new THREE.BufferGeometry();
        const base = G.gather(f.points.data, drawn, 3);
        geometry.setAttribute("position", new THREE.BufferAttribute(base, 3));
        geometry.setAttribute("color", new THREE.BufferAttribute(G.gather(f.colors.data, drawn, 3, Uint8Array), 3, true));
        return { index: i, points: f.points.data, order: drawn, base, geometry, atTarget: new Map([[i, base]]) };
      })(),
    );
    promise.catch(() => sources.delete(i)); // a failed load is asked again next time
    sources.set(i, promise);
  }
  return sources.get(i);
}

// The motion answers kept, least recently shown first: going back to a time is free within this
// budget; past it the least recently shown time is dropped (and asked again if shown again).
const MOTION_CACHE_BYTES = 192e6;
const kept = new Map(); // "source:target" -> {src, j, bytes}, in the order they were last shown
let keptBytes = 0;

function touch(src, j, bytes) {
  const key = `${src.index}:${j}`;
  const had = kept.get(key);
  if (had) {
    kept.delete(key);
    keptBytes -= had.bytes;
  }
  kept.set(key, { src, j, bytes });
  keptBytes += bytes;
  while (keptBytes > MOTION_CACHE_BYTES && kept.size > 1) {
    const [oldest, entry] = kept.entries().next().value;
    kept.delete(oldest);
    keptBytes -= entry.bytes;
    entry.src.atTarget.delete(entry.j);
  }
}

/** P_i(τ_j) in the source's draw order: one motion query the first time, then kept. */
function positionsAt(src, j) {
  if (!src.atTarget.has(j)) {
    const promise = busy(
      (async () => {
        const answer = await api.query(videoId, src.index, j, ["motion"]);
        state.stats.motion++;
        const moved = G.gather(G.addMotion(src.points, answer.fields.motion.data), src.order, 3);
        for (let k = 0; k < moved.length; k++) if (!Number.isFinite(moved[k])) moved[k] = src.base[k];
        return moved;
      })(),
    );
    promise.catch(() => src.atTarget.delete(j));
    src.atTarget.set(j, promise);
  }
  const positions = src.atTarget.get(j);
  if (j !== src.index) positions.then((p) => touch(src, j, p.byteLength), () => {});
  return positions;
}

const frameURLs = new Map();
function frameURL(i) {
  if (!frameURLs.has(i)) {
    const promise = busy(api.frameURL(videoId, i)).then((url) => {
      state.stats.frames++;
      return url;
    });
    promise.catch(() => frameURLs.delete(i));
    frameURLs.set(i, promise);
  }
  return frameURLs.get(i);
}

// -- drawing ----------------------------------------------------------------------------------
function applyConfidence() {
  const share = Number($("conf").value) / 100;
  $("conf-label").textContent = `${Math.round(share * 100)}%`;
  const n = cloud.geometry.attributes.position?.count ?? 0;
  state.drawn = { points: G.visibleCount(n, share), total: n };
  cloud.geometry.setDrawRange(0, state.drawn.points);
  render();
}

function lineSegments(positions, color, opacity = 1) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.Float32BufferAttribute(positions, 3));
  const material = new THREE.LineBasicMaterial({ color, transparent: opacity < 1, opacity });
  return new THREE.LineSegments(geometry, material);
}

function drawCameras() {
  cameraLines.clear();
  const depth = 0.12 * scale;
  const frustum = (j, size = depth) => G.frustumSegments(cams.extrinsics.subarray(12 * j, 12 * j + 12), cams.intrinsics.subarray(9 * j, 9 * j + 9), H, W, size);
  const others = [];
  for (let j = 0; j < S; j++) if (j !== state.source && j !== state.target) others.push(...frustum(j));
  if (others.length) cameraLines.add(lineSegments(others, COLORS.frustum, 0.6));
  const target = lineSegments(frustum(state.target), COLORS.target);
  // the source's a little larger: it stays visible where the two cameras (nearly) coincide
  const source = lineSegments(frustum(state.source, 1.25 * depth), COLORS.source);
  target.renderOrder = source.renderOrder = 2;
  cameraLines.add(target, source);
  const path = [];
  for (let j = 0; j < S; j++) path.push(...G.cameraCenter(cams.extrinsics.subarray(12 * j, 12 * j + 12)));
  const pathGeometry = new THREE.BufferGeometry();
  pathGeometry.setAttribute("position", new THREE.Float32BufferAttribute(path, 3));
  cameraLines.add(new THREE.Line(pathGeometry, new THREE.LineBasicMaterial({ color: COLORS.path })));
  render();
}

function drawTracks() {
  trackGroup.clear();
  const markerPositions = [];
  const markerColors = [];
  for (const track of state.tracks) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.Float32BufferAttribute(track.positions.flat(), 3));
    const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: new THREE.Color(...track.color), depthTest: false }));
    line.renderOrder = 3;
    trackGroup.add(line);
    const at = track.targets.indexOf(state.target);
    if (at >= 0) {
      markerPositions.push(...track.positions[at]);
      markerColors.push(...track.color);
    }
  }
  markers.geometry.dispose();
  markers.geometry = new THREE.BufferGeometry();
  markers.geometry.setAttribute("position", new THREE.Float32BufferAttribute(markerPositions, 3));
  markers.geometry.setAttribute("color", new THREE.Float32BufferAttribute(markerColors, 3));
  drawFrameMarks();
  render();
}

/** The tracked pixels of the shown source frame, on the frame image. */
function drawFrameMarks() {
  const overlay = $("frame-overlay");
  overlay.width = W;
  overlay.height = H;
  const ctx = overlay.getContext("2d");
  ctx.clearRect(0, 0, W, H);
  const r = Math.max(1.5, W / 120);
  for (const track of state.tracks) {
    if (track.source !== state.source) continue;
    const [cr, cg, cb] = track.color.map((c) => Math.round(255 * c));
    ctx.fillStyle = `rgb(${cr},${cg},${cb})`;
    ctx.strokeStyle = "black";
    ctx.lineWidth = r / 3;
    ctx.beginPath();
    ctx.arc(track.pixel[0] + 0.5, track.pixel[1] + 0.5, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}

// -- interaction ------------------------------------------------------------------------------
function timeText(j) {
  return `${cams.timestamps[j].toFixed(2)} s (frame ${j})`;
}

async function setSource(i) {
  state.source = i;
  $("source-label").textContent = timeText(i);
  drawCameras();
  frameURL(i)
    .then((url) => {
      if (state.source === i) $("frame-image").src = url;
    })
    .catch(fail);
  const src = await loadSource(i);
  if (state.source !== i) return;
  cloud.geometry = src.geometry;
  applyConfidence();
  drawFrameMarks();
  await setTarget(state.target);
}

async function setTarget(j) {
  state.target = j;
  $("time-label").textContent = timeText(j);
  drawCameras();
  drawTracks();
  const src = await loadSource(state.source);
  const positions = await positionsAt(src, j);
  if (src.index !== state.source || state.target !== j) return; // a later choice won
  src.geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
  src.geometry.boundingSphere = null; // the raycaster recomputes it for the moved points
  applyConfidence();
}

// Play: τ steps through the frames in a loop (the first loop asks each τ once, later loops nothing).
let playing = null;
function togglePlay() {
  const button = $("play-button");
  if (playing) {
    playing = null;
    button.textContent = "▶ Play τ";
    return;
  }
  const token = {};
  playing = token;
  button.textContent = "⏸ Pause";
  (async () => {
    while (playing === token) {
      const j = (state.target + 1) % S;
      $("time").value = String(j);
      await setTarget(j);
      await new Promise((resolve) => setTimeout(resolve, 250));
    }
  })().catch((err) => {
    playing = null;
    button.textContent = "▶ Play τ";
    fail(err);
  });
}

/** Tracks of processed-frame pixels of the shown source frame: one /tracks call. */
async function track(pixels) {
  const source = state.source;
  const answer = await busy(api.tracks(videoId, source, pixels));
  state.stats.tracks++;
  const [T, K] = answer.tracks.shape;
  const data = answer.tracks.data;
  for (let k = 0; k < K; k++) {
    const positions = [];
    for (let t = 0; t < T; t++) positions.push(Array.from(data.subarray(3 * (t * K + k), 3 * (t * K + k) + 3)));
    state.tracks.push({
      source,
      pixel: Array.from(answer.points.data.subarray(2 * k, 2 * k + 2)),
      targets: answer.targets,
      positions,
      color: G.trackColor(state.tracks.length),
    });
  }
  drawTracks();
  say(`${state.tracks.length} track${state.tracks.length === 1 ? "" : "s"} through ${T} frames`);
}

function onFrameClick(ev) {
  const img = ev.currentTarget;
  track([G.clickToPixel(ev.offsetX, ev.offsetY, img.clientWidth, img.clientHeight, W, H)]).catch(fail);
}

// a click (not a drag of the view) on a drawn point tracks that point's pixel
let downAt = null;
function onCanvasDown(ev) {
  downAt = [ev.clientX, ev.clientY];
}
function onCanvasUp(ev) {
  if (!downAt || Math.hypot(ev.clientX - downAt[0], ev.clientY - downAt[1]) > 4) return;
  const rect = canvas.getBoundingClientRect();
  const ndc = new THREE.Vector2(((ev.clientX - rect.left) / rect.width) * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
  const raycaster = new THREE.Raycaster();
  raycaster.params.Points.threshold = 0.01 * scale;
  raycaster.setFromCamera(ndc, camera);
  const hit = raycaster.intersectObject(cloud)[0];
  const src = sources.get(state.source);
  if (!hit || !src) return;
  src.then((s) => {
    const pixel = s.order[hit.index];
    return track([[pixel % W, Math.floor(pixel / W)]]);
  }).catch(fail);
}

// -- start ------------------------------------------------------------------------------------
function showStatus(video) {
  if (state.statuses.at(-1) !== video.status) state.statuses.push(video.status);
  const badge = $("video-status");
  badge.textContent = video.status === "encoding" ? `encoding ${Math.round(100 * video.progress)}%` : video.status;
  badge.className = `badge status-${video.status}`;
  $("encode-progress").value = video.progress ?? 0;
  $("encode-text").textContent = `${video.status}${video.stage ? ` · ${video.stage}` : ""} · ${Math.round(100 * (video.progress ?? 0))}%`;
}

/** Until the video is ready: its progress from the event stream (null when it is deleted). */
async function waitReady(video) {
  while (ACTIVE.has(video.status)) {
    $("progress-section").hidden = false;
    document.body.dataset.state = "encoding";
    showStatus(video);
    const upload = JSON.parse(sessionStorage.getItem("fourrc.lastUpload") ?? "null");
    if (upload?.id === videoId) $("upload-note").textContent = `uploaded ${(upload.sent / 1e6).toFixed(2)} MB`;
    const last = await api.follow(videoId, showStatus);
    if (last === null) return null;
    video = ACTIVE.has(last.status) ? await api.video(videoId) : last; // a dropped stream: ask again
  }
  $("progress-section").hidden = true;
  return video;
}

async function start() {
  $("video-id").textContent = videoId;
  document.title = `fourrc · ${videoId.slice(0, 8)}`;
  let video = await waitReady(await api.video(videoId));
  if (video === null) {
    say("This video was deleted.", true);
    document.body.dataset.state = "error";
    return;
  }
  state.video = video;
  showStatus(video);
  if (video.status !== "ready") {
    say(`This video ${video.status === "failed" ? `failed to encode: ${video.error}` : `is ${video.status}`}.`, true);
    document.body.dataset.state = "error";
    return;
  }
  const cameras = await api.cameras(videoId);
  cams = { extrinsics: cameras.extrinsics.data, intrinsics: cameras.intrinsics.data, timestamps: cameras.timestamps.data };
  [H, W] = cameras.image_size;
  S = cams.timestamps.length;
  for (const id of ["source", "time"]) $(id).max = String(S - 1);
  if (video.model && video.model.motion === false) {
    $("time").disabled = true;
    $("play-button").disabled = true;
    say("This model has no motion head: the time slider is off.");
  }
  $("controls").hidden = false;
  const first = await loadSource(0);
  const depths = [];
  for (let k = 2; k < first.base.length; k += 3 * 7) depths.push(first.base[k]); // every 7th point's z
  scale = G.median(depths) || 1;
  const centres = Array.from({ length: S }, (_, j) => G.cameraCenter(cams.extrinsics.subarray(12 * j, 12 * j + 12)));
  home = G.sceneSphere(first.base, G.visibleCount(first.base.length / 3, Number($("conf").value) / 100), centres);
  resetView();
  await setSource(0);
  $("source").addEventListener("input", (ev) => setSource(Number(ev.target.value)).catch(fail));
  $("time").addEventListener("input", (ev) => setTarget(Number(ev.target.value)).catch(fail));
  $("conf").addEventListener("input", applyConfidence);
  $("size").addEventListener("input", (ev) => {
    pointsMaterial.size = Number(ev.target.value);
    $("size-label").textContent = `${ev.target.value} px`;
    render();
  });
  $("size-label").textContent = `${$("size").value} px`;
  $("frame-image").addEventListener("click", onFrameClick);
  canvas.addEventListener("pointerdown", onCanvasDown);
  canvas.addEventListener("pointerup", onCanvasUp);
  $("play-button").addEventListener("click", togglePlay);
  $("grid-button").addEventListener("click", () => track(G.pixelGrid(6, 8, W, H)).catch(fail));
  $("clear-button").addEventListener("click", () => {
    state.tracks = [];
    drawTracks();
    say("");
  });
  $("view-button").addEventListener("click", resetView);
  say(`${S} frames, ${W}×${H} px.  Drag to orbit, scroll to zoom.`);
  document.body.dataset.state = "ready";
}

start().catch((err) => {
  fail(err);
  document.body.dataset.state = "error";
});

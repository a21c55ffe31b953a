// Geometry of the viewer, free of three.js and of the page: plain typed arrays in, typed arrays out.
// Conventions are the API's: world = frame 0's camera, OpenCV axes (x right, y down, z forward),
// extrinsics world-to-camera [R | t] (3 x 4, row-major), pixel intrinsics K of the processed frame.

/** P_i(τ) = P_i + ΔP_i(τ), element by element (both (H*W*3) Float32Arrays). */
export function addMotion(points, motion) {
  const out = new Float32Array(points.length);
  for (let k = 0; k < points.length; k++) out[k] = points[k] + motion[k];
  return out;
}

/** Point indices ordered by confidence, highest first; points with a non-finite coordinate or
 * confidence come last and are counted out (`finite`).  Drawing the first n of this order hides
 * the lowest-confidence share. */
export function confidenceOrder(points, conf) {
  const n = conf.length;
  const order = new Uint32Array(n);
  let finite = 0;
  const bad = [];
  for (let k = 0; k < n; k++) {
    const ok =
      Number.isFinite(conf[k]) &&
      Number.isFinite(points[3 * k]) &&
      Number.isFinite(points[3 * k + 1]) &&
      Number.isFinite(points[3 * k + 2]);
    if (ok) order[finite++] = k;
    else bad.push(k);
  }
  const good = order.subarray(0, finite);
  good.sort((a, b) => conf[b] - conf[a]);
  order.set(bad, finite);
  return { order, finite };
}

/** Points drawn when the lowest `hideShare` (0..1) of the finite ones are hidden. */
export function visibleCount(finite, hideShare) {
  return Math.max(0, Math.min(finite, Math.round(finite * (1 - hideShare))));
}

/** values (n*c) gathered in `order`: out[j] = values[order[j]] (c components each). */
export function gather(values, order, components, Type = Float32Array) {
  const out = new Type(order.length * components);
  for (let j = 0; j < order.length; j++) {
    const src = order[j] * components;
    for (let c = 0; c < components; c++) out[j * components + c] = values[src + c];
  }
  return out;
}

/** The median of the finite values of an array. */
export function median(values) {
  const finite = Array.from(values).filter(Number.isFinite);
  if (!finite.length) return NaN;
  finite.sort((a, b) => a - b);
  return finite[Math.floor(finite.length / 2)];
}

/** Camera centre of a world-to-camera extrinsic E (12 numbers, row-major): C = -Rᵀ t. */
export function cameraCenter(E) {
  const [r00, r01, r02, t0, r10, r11, r12, t1, r20, r21, r22, t2] = E;
  return [-(r00 * t0 + r10 * t1 + r20 * t2), -(r01 * t0 + r11 * t1 + r21 * t2), -(r02 * t0 + r12 * t1 + r22 * t2)];
}

/** A camera-frame point x_c to the world: Rᵀ (x_c - t). */
export function cameraToWorld(E, xc) {
  const [r00, r01, r02, t0, r10, r11, r12, t1, r20, r21, r22, t2] = E;
  const d = [xc[0] - t0, xc[1] - t1, xc[2] - t2];
  return [r00 * d[0] + r10 * d[1] + r20 * d[2], r01 * d[0] + r11 * d[1] + r21 * d[2], r02 * d[0] + r12 * d[1] + r22 * d[2]];
}

/** The line segments (pairs of world points, flattened) of a camera frustum of depth `depth`:
 * centre to the four image corners, the image rectangle, and a tick on the top edge (image up). */
export function frustumSegments(E, K, height, width, depth) {
  const [fx, , cx, , fy, cy] = K;
  const corner = (u, v) => cameraToWorld(E, [((u - cx) / fx) * depth, ((v - cy) / fy) * depth, depth]);
  const c = cameraCenter(E);
  const tl = corner(-0.5, -0.5);
  const tr = corner(width - 0.5, -0.5);
  const br = corner(width - 0.5, height - 0.5);
  const bl = corner(-0.5, height - 0.5);
  const top = corner((width - 1) / 2, -0.5 - 0.25 * height);
  const segs = [c, tl, c, tr, c, br, c, bl, tl, tr, tr, br, br, bl, bl, tl, tl, top, top, tr];
  return segs.flat();
}

/** A click at (offsetX, offsetY) on an element of (clientW, clientH) showing a W x H frame ->
 * the processed-frame pixel coordinate (pixel centres at integers), clamped inside the frame. */
export function clickToPixel(offsetX, offsetY, clientW, clientH, width, height) {
  const x = (offsetX / clientW) * width - 0.5;
  const y = (offsetY / clientH) * height - 0.5;
  return [Math.min(Math.max(x, 0), width - 1), Math.min(Math.max(y, 0), height - 1)];
}

/** rows x cols pixel centres spread evenly over a W x H frame (the "track a grid" points). */
export function pixelGrid(rows, cols, width, height) {
  const pts = [];
  for (let r = 0; r < rows; r++)
    for (let c = 0; c < cols; c++) pts.push([((c + 0.5) / cols) * width - 0.5, ((r + 0.5) / rows) * height - 0.5]);
  return pts;
}

/** A bright colour per track, well apart in hue (golden-angle steps), as [r, g, b] in 0..1. */
export function trackColor(k) {
  const h = (k * 137.508) % 360;
  const s = 0.9;
  const l = 0.55;
  const f = (n) => {
    const a = s * Math.min(l, 1 - l);
    const q = (n + h / 30) % 12;
    return l - a * Math.max(-1, Math.min(q - 3, 9 - q, 1));
  };
  return [f(0), f(8), f(4)];
}

/** A sphere that holds most of the scene: the centroid of the first `count` points (every
 * `step`-th) and the 90th percentile of their distances to it, grown to hold the camera
 * centres too.  The initial view fits it. */
export function sceneSphere(positions, count, centres, step = 7) {
  const c = [0, 0, 0];
  let n = 0;
  for (let k = 0; k < count; k += step) {
    for (let a = 0; a < 3; a++) c[a] += positions[3 * k + a];
    n++;
  }
  if (!n) return { center: [0, 0, 1], radius: 1 };
  for (let a = 0; a < 3; a++) c[a] /= n;
  const dist = (p) => Math.hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
  const d = [];
  for (let k = 0; k < count; k += step) d.push(dist([positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]]));
  d.sort((x, y) => x - y);
  let radius = d[Math.floor(0.9 * (d.length - 1))];
  for (const p of centres) radius = Math.max(radius, dist(p));
  return { center: c, radius: radius || 1 };
}

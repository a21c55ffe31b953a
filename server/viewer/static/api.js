// The fourrc API as the SDK speaks it: msgpack answers whose arrays are maps
// {dtype: "<f4", shape: [...], data: raw little-endian bytes}, decoded here into typed arrays.
// The tenant's key travels in the Authorization header only; it comes from the address's fragment
// (#key=..., which browsers never send to a server) or from a prompt after a 401, and is kept in
// this tab's sessionStorage.
import { msgpackDecode } from "./vendor/vendor.js";

const KEY_STORAGE = "fourrc.apiKey";
const MSGPACK = "application/msgpack";
// Rate limited or briefly unavailable: tried again after the server's Retry-After.
const RETRY_STATUSES = new Set([429, 503]);
const MAX_RETRIES = 3;
const MAX_RETRY_AFTER_S = 10;

/** An error answer of the API: its HTTP status, error code and message. */
export class ApiError extends Error {
  constructor(status, code, message, requestId) {
    super(`${message} (${code}, HTTP ${status})`);
    this.status = status;
    this.code = code;
    this.requestId = requestId;
  }
}

/** Half-precision floats (dtype <f2) to a Float32Array (Float16Array is not in every browser). */
export function halfToFloat(u16) {
  const out = new Float32Array(u16.length);
  for (let k = 0; k < u16.length; k++) {
    const h = u16[k];
    const sign = h & 0x8000 ? -1 : 1;
    const exp = (h >> 10) & 0x1f;
    const frac = h & 0x3ff;
    if (exp === 0) out[k] = sign * 2 ** -14 * (frac / 1024);
    else if (exp === 31) out[k] = frac ? NaN : sign * Infinity;
    else out[k] = sign * 2 ** (exp - 15) * (1 + frac / 1024);
  }
  return out;
}

const TYPED = {
  f4: Float32Array,
  f8: Float64Array,
  u1: Uint8Array,
  i1: Int8Array,
  u2: Uint16Array,
  i2: Int16Array,
  u4: Uint32Array,
  i4: Int32Array,
  b1: Uint8Array,
};

/** One wire array {dtype, shape, data} -> {dtype, shape, data: TypedArray} (64-bit integers
 * become a Float64Array: the API's integer arrays are small counts and indices). */
export function decodeArray(obj) {
  const dtype = obj.dtype;
  const kind = dtype.slice(1);
  if (dtype[0] === ">") throw new Error(`big-endian array ${dtype}: the API sends little-endian`);
  const bytes = obj.data;
  // copy into an aligned buffer of its own (the msgpack buffer's offsets are arbitrary)
  const buffer = bytes.slice().buffer;
  let data;
  if (kind === "f2") data = halfToFloat(new Uint16Array(buffer));
  else if (kind === "i8") data = Float64Array.from(new BigInt64Array(buffer), Number);
  else if (kind === "u8") data = Float64Array.from(new BigUint64Array(buffer), Number);
  else if (TYPED[kind]) data = new TYPED[kind](buffer);
  else throw new Error(`unsupported dtype ${dtype}`);
  return { dtype, shape: obj.shape, data };
}

function isWireArray(v) {
  if (v === null || typeof v !== "object" || Array.isArray(v) || v instanceof Uint8Array) return false;
  const keys = Object.keys(v);
  return keys.length === 3 && "dtype" in v && "shape" in v && "data" in v && v.data instanceof Uint8Array;
}

/** Every wire array of a decoded msgpack document, decoded (the inverse of the server's encoding). */
export function decodeArrays(v) {
  if (isWireArray(v)) return decodeArray(v);
  if (Array.isArray(v)) return v.map(decodeArrays);
  if (v !== null && typeof v === "object" && !(v instanceof Uint8Array)) {
    const out = {};
    for (const [k, x] of Object.entries(v)) out[k] = decodeArrays(x);
    return out;
  }
  return v;
}

/** The key from `#key=...` (then removed from the address bar and history), else the tab's. */
export function takeKeyFromAddress() {
  const params = new URLSearchParams(location.hash.slice(1));
  const key = params.get("key");
  if (key) {
    sessionStorage.setItem(KEY_STORAGE, key);
    params.delete("key");
    const rest = params.toString();
    history.replaceState(null, "", location.pathname + location.search + (rest ? `#${rest}` : ""));
  }
  return sessionStorage.getItem(KEY_STORAGE);
}

/** A modal form asking for the key (a <dialog id="key-dialog"> in the page); resolves with it. */
function askForKey(message) {
  const dialog = document.getElementById("key-dialog");
  const form = dialog.querySelector("form");
  const input = dialog.querySelector("input");
  dialog.querySelector(".key-message").textContent = message;
  input.value = "";
  return new Promise((resolve) => {
    form.onsubmit = (ev) => {
      ev.preventDefault();
      const key = input.value.trim();
      if (!key) return;
      dialog.close();
      resolve(key);
    };
    dialog.showModal();
    input.focus();
  });
}

async function errorOf(response) {
  let code = "http_error";
  let message = response.statusText || `HTTP ${response.status}`;
  try {
    const body = await response.json();
    code = body.error ?? code;
    message = body.message ?? message;
  } catch {
    /* not a JSON error body (a proxy's page): keep the status text */
  }
  return new ApiError(response.status, code, message, response.headers.get("x-request-id"));
}

export class Api {
  constructor(base = "") {
    this.base = base;
    this.key = takeKeyFromAddress();
    this.keyPrompt = null; // one prompt at a time, shared by concurrent 401s
  }

  headers(extra = {}) {
    return this.key ? { ...extra, Authorization: `Bearer ${this.key}` } : { ...extra };
  }

  /** A new key from the person (after a 401), kept for the tab. */
  async renewKey(message) {
    if (!this.keyPrompt) {
      this.keyPrompt = askForKey(message).then((key) => {
        this.key = key;
        sessionStorage.setItem(KEY_STORAGE, key);
        this.keyPrompt = null;
      });
    }
    await this.keyPrompt;
  }

  /** fetch() with the key; a 401 asks for a key and tries again; a 429 or 503 is tried again
   * after its Retry-After (as the SDK does, a few times, never for a long wait); other errors
   * throw ApiError. */
  async fetch(path, init = {}) {
    for (let retries = 0; ; ) {
      const response = await fetch(this.base + path, { ...init, headers: this.headers(init.headers) });
      if (response.status === 401) {
        const err = await errorOf(response);
        await this.renewKey(this.key ? `This key was refused: ${err.message}` : "This server needs an API key.");
        continue;
      }
      const wait = Number(response.headers.get("retry-after") ?? NaN);
      if (RETRY_STATUSES.has(response.status) && retries < MAX_RETRIES && wait >= 0 && wait <= MAX_RETRY_AFTER_S) {
        retries++;
        await response.body?.cancel();
        await new Promise((resolve) => setTimeout(resolve, 1000 * Math.max(wait, 0.25)));
        continue;
      }
      if (!response.ok) throw await errorOf(response);
      return response;
    }
  }

  async json(path, init = {}) {
    return (await this.fetch(path, { ...init, headers: { Accept: "application/json", ...init.headers } })).json();
  }

  /** A msgpack answer with its arrays decoded into typed arrays. */
  async msgpack(path, init = {}) {
    const response = await this.fetch(path, { ...init, headers: { Accept: MSGPACK, ...init.headers } });
    return decodeArrays(msgpackDecode(new Uint8Array(await response.arrayBuffer())));
  }

  async postMsgpack(path, body) {
    return this.msgpack(path, {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(body),
    });
  }

  /** Every video of the tenant: all pages of GET /videos. */
  async allVideos(pageSize = 100) {
    const videos = [];
    for (let offset = 0; ; offset += pageSize) {
      const page = await this.json(`/videos?limit=${pageSize}&offset=${offset}`);
      videos.push(...page.videos);
      if (page.videos.length === 0 || offset + pageSize >= page.total) return videos;
    }
  }

  video(id) {
    return this.json(`/videos/${id}`);
  }

  cameras(id) {
    return this.msgpack(`/videos/${id}/cameras`);
  }

  /** One (source, target) query of the given fields. */
  query(id, source, target, fields) {
    const q = new URLSearchParams({ source, target, fields: fields.join(",") });
    return this.msgpack(`/videos/${id}/query?${q}`);
  }

  tracks(id, source, points) {
    return this.postMsgpack(`/videos/${id}/tracks`, { source, points });
  }

  /** Frame i as the encoder saw it, as an object URL for an <img> (fetched with the key). */
  async frameURL(id, index) {
    const response = await this.fetch(`/videos/${id}/frames/${index}?format=png`);
    return URL.createObjectURL(await response.blob());
  }

  /** Follow GET /videos/{id}/events (server-sent events, read with fetch so that the key can go
   * in a header: EventSource cannot send one).  onStatus(doc) for each status; resolves with the
   * last status (ready or failed), or null when the video was deleted meanwhile. */
  async follow(id, onStatus, signal) {
    const response = await this.fetch(`/videos/${id}/events`, { headers: { Accept: "text/event-stream" }, signal });
    const reader = response.body.pipeThrough(new TextDecoderStream()).getReader();
    let buffer = "";
    let last = null;
    for (;;) {
      const { value, done } = await reader.read();
      if (done) return last;
      buffer += value.replace(/\r\n/g, "\n");
      let end;
      while ((end = buffer.indexOf("\n\n")) >= 0) {
        const block = buffer.slice(0, end);
        buffer = buffer.slice(end + 2);
        let event = "message";
        const data = [];
        for (const line of block.split("\n")) {
          if (line.startsWith("event:")) event = line.slice(6).trim();
          else if (line.startsWith("data:")) data.push(line.slice(5).replace(/^ /, ""));
        }
        if (event === "status" && data.length) {
          last = JSON.parse(data.join("\n"));
          onStatus(last);
        } else if (event === "deleted") {
          return null;
        }
      }
    }
  }

  /** POST /videos with the file as the body; onProgress(sent, total) follows the bytes sent
   * (XMLHttpRequest: fetch reports no upload progress).  Resolves with the VideoStatus. */
  upload(file, params, onProgress) {
    const q = new URLSearchParams(Object.entries(params).filter(([, v]) => v !== "" && v != null));
    const send = () =>
      new Promise((resolve, reject) => {
        const xhr = new XMLHttpRequest();
        xhr.open("POST", `${this.base}/videos${q.size ? `?${q}` : ""}`);
        for (const [k, v] of Object.entries(this.headers({ "Content-Type": file.type || "application/octet-stream" })))
          xhr.setRequestHeader(k, v);
        xhr.setRequestHeader("Accept", "application/json");
        xhr.upload.onprogress = (ev) => onProgress(ev.loaded, ev.lengthComputable ? ev.total : file.size);
        xhr.onerror = () => reject(new Error("the upload failed: the server could not be reached"));
        xhr.onload = () => {
          let body = {};
          try {
            body = JSON.parse(xhr.responseText);
          } catch {
            /* no JSON body */
          }
          if (xhr.status >= 200 && xhr.status < 300) resolve(body);
          else
            reject(
              new ApiError(
                xhr.status,
                body.error ?? "http_error",
                body.message ?? xhr.statusText,
                xhr.getResponseHeader("x-request-id"),
              ),
            );
        };
        xhr.send(file);
      });
    return (async () => {
      for (;;) {
        try {
          return await send();
        } catch (err) {
          if (!(err instanceof ApiError && err.status === 401)) throw err;
          await this.renewKey(this.key ? `This key was refused: ${err.message}` : "This server needs an API key.");
        }
      }
    })();
  }
}

// GET /viewer: the tenant's videos (every page of GET /videos) and an upload form whose bar
// follows the bytes sent.
import { Api } from "./api.js";

const api = new Api();
const $ = (id) => document.getElementById(id);

function megabytes(n) {
  return `${(n / 1e6).toFixed(n < 1e7 ? 2 : 1)} MB`;
}

function row(video) {
  const tr = document.createElement("tr");
  const link = document.createElement("a");
  link.href = `/viewer/${video.id}`;
  link.textContent = video.id;
  const cells = [
    link,
    video.status === "encoding" ? `encoding ${Math.round(100 * video.progress)}%` : video.status,
    video.frame_count ?? "",
    video.image_size ? `${video.image_size[1]}×${video.image_size[0]}` : "",
    new Date(video.created_at * 1000).toLocaleString(),
  ];
  for (const cell of cells) {
    const td = document.createElement("td");
    if (cell instanceof Node) td.append(cell);
    else td.textContent = String(cell);
    tr.append(td);
  }
  tr.children[1].className = `status-${video.status}`;
  return tr;
}

async function showVideos() {
  const message = $("list-message");
  try {
    const videos = await api.allVideos();
    $("video-count").textContent = `(${videos.length})`;
    $("videos").tBodies[0].replaceChildren(...videos.map(row));
    $("videos").hidden = videos.length === 0;
    message.textContent = videos.length ? "" : "No videos yet: upload one above.";
    document.body.dataset.state = "ready";
  } catch (err) {
    message.textContent = `Could not list the videos: ${err.message}`;
    document.body.dataset.state = "error";
  }
}

$("upload-form").addEventListener("submit", async (ev) => {
  ev.preventDefault();
  const file = $("file").files[0];
  if (!file) return;
  const bar = $("upload-progress");
  const text = $("upload-text");
  bar.hidden = false;
  bar.value = 0;
  $("upload-button").disabled = true;
  try {
    const video = await api.upload(
      file,
      { max_frames: $("max-frames").value, resolution: $("resolution").value },
      (sent, total) => {
        bar.value = total ? sent / total : 0;
        bar.dataset.sent = sent;
        bar.dataset.total = total;
        text.textContent = `${megabytes(sent)} / ${megabytes(total)} sent`;
      },
    );
    text.textContent = `uploaded: ${video.id} (${video.status})`;
    // the video's page says how the upload went (this page is left at once)
    sessionStorage.setItem("fourrc.lastUpload", JSON.stringify({ id: video.id, sent: bar.dataset.sent, total: bar.dataset.total }));
    location.assign(`/viewer/${video.id}`);
  } catch (err) {
    text.textContent = `upload failed: ${err.message}`;
    $("upload-button").disabled = false;
  }
});

showVideos();

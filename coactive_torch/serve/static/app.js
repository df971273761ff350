// The correction page: a top-down view of the scene and the robot's trajectory, edited with
// the mouse. Every edit is one of feedback/edits.py's four; the edited trajectory shown is
// the server's own preview (the same code that will learn from it), never a guess made here.
"use strict";

const state = {
  token: "",
  scene: null,          // the scene's geometry (GET /api/scenes/ID)
  shown: null,          // the interaction as shown (POST /api/interactions)
  edited: null,         // the preview of shown + edits
  edits: [],
  drag: null,           // {kind: "stop"|"waypoint", index, from: [x, y], to: [x, y]}
};
const $ = (id) => document.getElementById(id);
const canvas = $("view");
const ctx = canvas.getContext("2d");
const HIT = 9;          // pixels: how close a click must be to grab a stop or waypoint

// ----------------------------------------------------------------- server
async function api(method, path, body) {
  const headers = { "Content-Type": "application/json" };
  if (method === "POST") headers.Authorization = "Bearer " + state.token;
  const resp = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  const data = await resp.json();
  if (!resp.ok) throw new Error(data.error || resp.statusText);
  return data;
}

function setStatus(text, bad) {
  $("status").textContent = text;
  $("status").style.color = bad ? "#ffb0b0" : "";
}

// ------------------------------------------------------------- geometry
function transform() {
  const [x0, x1, y0, y1] = state.scene.bounds;
  const pad = 20;
  const s = Math.min((canvas.width - 2 * pad) / (x1 - x0), (canvas.height - 2 * pad) / (y1 - y0));
  return {
    s,
    toCanvas: (x, y) => [pad + (x - x0) * s, canvas.height - pad - (y - y0) * s],
    toWorld: (px, py) => [x0 + (px - pad) / s, y0 + (canvas.height - pad - py) / s],
  };
}

function current() { return state.edited || state.shown; }

function hit(px, py) {
  // The stop or inner waypoint under the cursor (stops first), on the trajectory as edited so far.
  const t = current(), T = transform();
  if (!t) return null;
  let best = null;
  const consider = (kind, index, xy) => {
    const [cx, cy] = T.toCanvas(xy[0], xy[1]);
    const d = Math.hypot(cx - px, cy - py);
    if (d <= HIT && (!best || d < best.d)) best = { kind, index, d, xy };
  };
  t.stops.forEach((xy, i) => consider("stop", i, xy));
  if (best) return best;
  const stops = new Set(t.stop_indices);
  t.waypoints.forEach((xy, j) => { if (j > 0 && !stops.has(j)) consider("waypoint", j, xy); });
  return best;
}

// ---------------------------------------------------------------- drawing
function polygon(points, fill, stroke) {
  const T = transform();
  ctx.beginPath();
  points.forEach(([x, y], i) => { const [cx, cy] = T.toCanvas(x, y); i ? ctx.lineTo(cx, cy) : ctx.moveTo(cx, cy); });
  ctx.closePath();
  if (fill) { ctx.fillStyle = fill; ctx.fill(); }
  if (stroke) { ctx.strokeStyle = stroke; ctx.stroke(); }
}

function path(t, colour, dashed) {
  const T = transform();
  // The gripper's path (thin) under the base path, and the robot's footprint at each stop.
  ctx.save();
  ctx.strokeStyle = colour; ctx.globalAlpha = 0.45; ctx.lineWidth = 1;
  ctx.beginPath();
  t.gripper.forEach(([x, y], i) => { const [cx, cy] = T.toCanvas(x, y); i ? ctx.lineTo(cx, cy) : ctx.moveTo(cx, cy); });
  ctx.stroke();
  t.stops.forEach(([x, y], i) => {
    const [cx, cy] = T.toCanvas(x, y), r = t.robot_radius * T.s, yaw = t.stop_yaws[i];
    ctx.beginPath(); ctx.arc(cx, cy, r, 0, 2 * Math.PI); ctx.stroke();
    ctx.beginPath(); ctx.moveTo(cx, cy); ctx.lineTo(cx + r * Math.cos(yaw), cy - r * Math.sin(yaw)); ctx.stroke();
  });
  ctx.restore();
  ctx.save();
  ctx.strokeStyle = colour;
  ctx.lineWidth = 2;
  if (dashed) ctx.setLineDash([6, 4]);
  ctx.beginPath();
  t.waypoints.forEach(([x, y], i) => { const [cx, cy] = T.toCanvas(x, y); i ? ctx.lineTo(cx, cy) : ctx.moveTo(cx, cy); });
  ctx.stroke();
  ctx.restore();
  ctx.fillStyle = colour;
  const stops = new Set(t.stop_indices);
  t.waypoints.forEach(([x, y], j) => {
    if (j === 0 || stops.has(j)) return;
    const [cx, cy] = T.toCanvas(x, y);
    ctx.fillRect(cx - 1.5, cy - 1.5, 3, 3);
  });
  t.stops.forEach(([x, y], i) => {
    const [cx, cy] = T.toCanvas(x, y);
    ctx.beginPath(); ctx.arc(cx, cy, 8, 0, 2 * Math.PI);
    ctx.fillStyle = colour; ctx.fill();
    ctx.fillStyle = "#fff"; ctx.font = "bold 10px sans-serif"; ctx.textAlign = "center"; ctx.textBaseline = "middle";
    ctx.fillText(String(i), cx, cy);
  });
}

function draw() {
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (!state.scene) return;
  const T = transform(), sc = state.scene;
  const [x0, x1, y0, y1] = sc.bounds;
  polygon([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], "#f4f1ea", "#999");
  ctx.lineCap = "butt";
  for (const w of sc.walls) {
    const [ax, ay] = T.toCanvas(...w.start), [bx, by] = T.toCanvas(...w.end);
    ctx.strokeStyle = "#555"; ctx.lineWidth = Math.max(2, w.thickness * T.s);
    ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
  }
  ctx.lineWidth = 1;
  for (const o of sc.objects) {
    polygon(o.footprint, o.collides ? "#d8d2c4" : "#e8e0f0", "#8a8070");
    const cx = o.footprint.reduce((a, p) => a + p[0], 0) / 4, cy = o.footprint.reduce((a, p) => a + p[1], 0) / 4;
    const [px, py] = T.toCanvas(cx, cy);
    ctx.fillStyle = "#444"; ctx.font = "10px sans-serif"; ctx.textAlign = "center"; ctx.textBaseline = "middle";
    ctx.fillText(o.id, px, py);
  }
  for (const p of sc.people) {
    const [cx, cy] = T.toCanvas(...p.xy);
    ctx.beginPath(); ctx.arc(cx, cy, Math.max(5, p.radius * T.s), 0, 2 * Math.PI);
    ctx.fillStyle = "#f0a040"; ctx.fill();
    ctx.strokeStyle = "#a05000"; ctx.beginPath(); ctx.moveTo(cx, cy);
    ctx.lineTo(cx + 18 * Math.cos(p.yaw), cy - 18 * Math.sin(p.yaw)); ctx.stroke();
    ctx.fillStyle = "#a05000"; ctx.fillText(p.activity, cx, cy + 16);
  }
  const [rx, ry] = T.toCanvas(sc.robot_start[0], sc.robot_start[1]);
  ctx.strokeStyle = "#2b4a6f"; ctx.lineWidth = 2; ctx.strokeRect(rx - 7, ry - 7, 14, 14); ctx.lineWidth = 1;
  if (state.shown) path(state.shown, "#d62728", state.edits.length > 0);
  if (state.edited && state.edits.length) path(state.edited, "#2ca02c", false);
  if (state.drag) {
    const [ax, ay] = T.toCanvas(...state.drag.from), [bx, by] = T.toCanvas(...state.drag.to);
    ctx.strokeStyle = "#2ca02c"; ctx.setLineDash([3, 3]);
    ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke(); ctx.setLineDash([]);
    ctx.beginPath(); ctx.arc(bx, by, 6, 0, 2 * Math.PI); ctx.fillStyle = "#2ca02c"; ctx.fill();
  }
}

// ------------------------------------------------------------------ edits
async function preview() {
  if (!state.edits.length) { state.edited = null; refresh(); return; }
  try {
    state.edited = await api("POST", `/api/interactions/${state.shown.id}/preview`, { edits: state.edits });
    setStatus("edited: not sent yet");
  } catch (err) {
    state.edits.pop();              // the server refused this edit: it never happened
    setStatus(err.message, true);
  }
  refresh();
}

function addEdit(edit) { state.edits.push(edit); preview(); }

function refresh() {
  const has = !!state.shown;
  $("undo").disabled = !state.edits.length;
  $("submit").disabled = !has || !state.edits.length;
  $("accept").disabled = !has || state.edits.length > 0;
  $("edit-count").textContent = state.edits.length ? `${state.edits.length} edit(s)` : "";
  canvas.dataset.edits = String(state.edits.length);
  draw();
}

function mouse(ev) {
  const r = canvas.getBoundingClientRect();
  return [ev.clientX - r.left, ev.clientY - r.top];
}

canvas.addEventListener("mousedown", (ev) => {
  if (ev.button !== 0 || !state.shown) return;
  const [px, py] = mouse(ev), h = hit(px, py);
  if (h) state.drag = { kind: h.kind, index: h.index, from: h.xy, to: h.xy };
});
canvas.addEventListener("mousemove", (ev) => {
  if (!state.drag) return;
  state.drag.to = transform().toWorld(...mouse(ev));
  draw();
});
canvas.addEventListener("mouseup", () => {
  const d = state.drag;
  state.drag = null;
  if (!d) return;
  const delta = [d.to[0] - d.from[0], d.to[1] - d.from[1]];
  if (Math.hypot(...delta) < 1e-3) { draw(); return; }
  addEdit(d.kind === "stop" ? { op: "drag_stop", stop: d.index, delta } : { op: "drag_waypoint", index: d.index, delta });
});
canvas.addEventListener("dblclick", (ev) => {
  if (!state.shown) return;
  const [px, py] = mouse(ev), at = transform().toWorld(px, py), t = current();
  // The new stop goes into the segment of the nearest waypoint: after the stop before it.
  let j = 0, best = Infinity;
  t.waypoints.forEach(([x, y], k) => { const d = Math.hypot(x - at[0], y - at[1]); if (d < best) { best = d; j = k; } });
  const seg = t.stop_indices.findIndex((k) => k >= j);
  addEdit({ op: "insert_stop", after: Math.max(seg, 0) - 1, at });
});
canvas.addEventListener("contextmenu", (ev) => {
  ev.preventDefault();
  const h = state.shown && hit(...mouse(ev));
  if (h && h.kind === "stop") addEdit({ op: "remove_stop", stop: h.index });
});

// ------------------------------------------------------------- interactions
function show(interaction) {
  state.shown = interaction;
  state.edited = null;
  state.edits = [];
  $("sequence").textContent = interaction.sequence.length
    ? interaction.sequence.map((a, i) => `${i}: ${a}`).join("   ")
    : "(the robot found nothing to do)";
  canvas.dataset.interaction = interaction.id;
  refresh();
}

function words(label, value) {
  const p = document.createElement("p");
  const b = document.createElement("b");
  b.textContent = label + " ";
  p.append(b, document.createTextNode(value));
  return p;
}

function showResult(out) {
  const box = $("result");
  box.replaceChildren();
  const h = document.createElement("h2");
  h.textContent = `What the robot made of it (θ version ${out.theta_version})`;
  box.append(h);
  for (const [m, w] of Object.entries(out.weights)) {
    const p = words(m === "lang" ? "language module:" : "planner:", ` blame ${w.toFixed(2)} `);
    const bar = document.createElement("span");
    bar.className = "bar"; bar.style.width = `${Math.round(80 * Math.min(w, 1))}px`;
    p.append(bar);
    box.append(p);
  }
  box.append(words("ȳ_lang:", out.lang_target ? out.lang_target.join(", ") : "no change of the action sequence"));
  for (const s of out.summary) box.append(words("•", s));
  box.hidden = false;
  box.dataset.thetaVersion = String(out.theta_version);
}

$("ground").addEventListener("click", async () => {
  $("result").hidden = true;
  try {
    show(await api("POST", "/api/interactions", { scene: $("scene").value, text: $("text").value }));
    setStatus(`shown under θ version ${state.shown.theta_version}`);
  } catch (err) { setStatus(err.message, true); }
});
$("undo").addEventListener("click", () => { state.edits.pop(); preview(); });
$("submit").addEventListener("click", async () => {
  const t0 = performance.now();
  try {
    const out = await api("POST", `/api/interactions/${state.shown.id}/correction`, { edits: state.edits });
    showResult(out);
    show(out.next);
    setStatus(`correction learned in ${Math.round(performance.now() - t0)} ms; the new trajectory is shown`);
  } catch (err) { setStatus(err.message, true); }
});
$("accept").addEventListener("click", async () => {
  try {
    await api("POST", `/api/interactions/${state.shown.id}/accept`);
    setStatus("accepted: thank you");
    state.shown = null; state.edited = null; state.edits = [];
    refresh();
  } catch (err) { setStatus(err.message, true); }
});
$("token").addEventListener("change", () => { state.token = $("token").value.trim(); sessionStorage.setItem("token", state.token); });

async function loadScene(id) {
  state.scene = await api("GET", `/api/scenes/${encodeURIComponent(id)}`);
  state.shown = null; state.edited = null; state.edits = [];
  const list = $("instructions");
  list.replaceChildren(...state.scene.instructions.map((t) => Object.assign(document.createElement("option"), { value: t })));
  if (state.scene.instructions.length) $("text").value = state.scene.instructions[0];
  refresh();
}
$("scene").addEventListener("change", () => loadScene($("scene").value));

async function start() {
  // The token comes in the URL's fragment (never sent to the server in a request line).
  const m = location.hash.match(/token=([A-Za-z0-9_-]+)/);
  state.token = m ? m[1] : sessionStorage.getItem("token") || "";
  if (m) { sessionStorage.setItem("token", state.token); history.replaceState(null, "", location.pathname); }
  $("token-box").hidden = !!state.token;
  try {
    const health = await api("GET", "/api/health");
    const { scenes } = await api("GET", "/api/scenes");
    $("scene").replaceChildren(...scenes.map((s) => Object.assign(document.createElement("option"), { value: s.id, textContent: `${s.id} (${s.room_type})` })));
    await loadScene(scenes[0].id);
    setStatus(`θ version ${health.theta_version}, ${health.corrections} corrections so far`);
  } catch (err) { setStatus(err.message, true); }
}

// For tests and scripts: where a world point is drawn on the canvas.
window.coactive = {
  state,
  toPage: (x, y) => { const r = canvas.getBoundingClientRect(); const [cx, cy] = transform().toCanvas(x, y); return [r.left + cx, r.top + cy]; },
};
start();

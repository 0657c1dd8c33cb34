// aloft-view's page: GET /state once (and again whenever the mission changes), then GET /events
// (Server-Sent Events) for every update; each update redraws the map at the next animation frame.
// No libraries: the vehicle has no internet, so nothing is fetched from anywhere but aloft-view.
"use strict";

const PANEL_PX = 340;   // the fixed panel right of the map (view.css)
const MARGIN_PX = 12;   // around the world's bounds on the map
const COLOURS = {
  ground: "#f4f4ee", bounds: "#909090",
  building: "#808080", noFly: "#e06060", sightOnly: "#b0b0b0",
  road: "#c8b88a", finish: "#3cb043", finishEdge: "#207a2c",
  vehicle: "#1060ff", track: "rgba(16, 96, 255, 0.45)", camera: "rgba(255, 190, 0, 0.28)",
  edge: "rgba(90, 100, 110, 0.45)", node: "#4a5560", chosen: "#00b000",
  danger: "rgba(208, 48, 48, 0.6)", target: "rgba(160, 64, 192, 0.65)",
  classified: "rgba(120, 120, 120, 0.5)", detection: "#000000",
};

const view = { mission: null, missionId: -1, update: null, updates: 0, errors: [], drawPending: false };
const canvas = document.getElementById("map");
const context = canvas.getContext("2d");

// ---- errors the test reads (and the operator sees in the panel's probe) ----
window.addEventListener("error", (event) => view.errors.push(String(event.message)));
window.addEventListener("unhandledrejection", (event) => view.errors.push(String(event.reason)));

// ---- the world → pixel transform (tests/integration/view_browser_test.py repeats it) ----
function transform() {
  const width = Math.max(100, window.innerWidth - PANEL_PX), height = Math.max(100, window.innerHeight);
  if (!view.mission) return { width, height, scale: 1, x0: 0, y0: 0, minX: 0, minY: 0 };
  const [minX, minY] = view.mission.bounds.min, [maxX, maxY] = view.mission.bounds.max;
  const scale = Math.min((width - 2 * MARGIN_PX) / (maxX - minX), (height - 2 * MARGIN_PX) / (maxY - minY));
  const x0 = MARGIN_PX + (width - 2 * MARGIN_PX - (maxX - minX) * scale) / 2;
  const y0 = height - MARGIN_PX - (height - 2 * MARGIN_PX - (maxY - minY) * scale) / 2;
  return { width, height, scale, x0, y0, minX, minY };
}
function px(t, p) { return [t.x0 + (p[0] - t.minX) * t.scale, t.y0 - (p[1] - t.minY) * t.scale]; }

function polyline(t, points) {
  context.beginPath();
  points.forEach((p, i) => { const [x, y] = px(t, p); if (i === 0) context.moveTo(x, y); else context.lineTo(x, y); });
}

// ---- drawing ----
function drawWorld(t) {
  const m = view.mission;
  const [bx, by] = px(t, m.bounds.min), [ex, ey] = px(t, m.bounds.max);
  context.fillStyle = COLOURS.ground;
  context.fillRect(bx, ey, ex - bx, by - ey);
  context.strokeStyle = COLOURS.bounds;
  context.lineWidth = 1;
  context.strokeRect(bx, ey, ex - bx, by - ey);
  context.strokeStyle = COLOURS.road;
  context.lineWidth = Math.max(2, 4 * t.scale);
  context.lineCap = "round";
  for (const [from, to] of m.roads.links) {
    polyline(t, [m.roads.nodes[from], m.roads.nodes[to]]);
    context.stroke();
  }
  for (const area of m.finish_areas) {
    const [ax, ay] = px(t, area.min), [cx, cy] = px(t, area.max);
    context.fillStyle = COLOURS.finish;
    context.fillRect(ax, cy, cx - ax, ay - cy);
    context.strokeStyle = COLOURS.finishEdge;
    context.lineWidth = 1;
    context.strokeRect(ax, cy, cx - ax, ay - cy);
    context.fillStyle = "#ffffff";
    context.font = "11px sans-serif";
    context.fillText(String(area.reward), ax + 3, cy + 12);
  }
  for (const o of m.obstacles) {
    polyline(t, o.polygon);
    context.closePath();
    if (o.no_fly && o.blocks_sight) {
      context.fillStyle = COLOURS.building;
      context.fill();
    } else if (o.no_fly) {
      context.fillStyle = "rgba(224, 96, 96, 0.35)";
      context.fill();
      context.strokeStyle = COLOURS.noFly;
      context.lineWidth = 1.5;
      context.stroke();
    } else {
      context.fillStyle = "rgba(176, 176, 176, 0.6)";
      context.fill();
      context.setLineDash([4, 3]);
      context.strokeStyle = "#707070";
      context.stroke();
      context.setLineDash([]);
    }
  }
}

function drawBelief(t, belief) {
  const radius = 1.6;
  for (const agent of belief.agents) {
    context.fillStyle = agent.classified ? COLOURS.classified
      : agent.kind === "target" ? COLOURS.target : COLOURS.danger;
    for (const [x, y] of agent.samples) {
      const [sx, sy] = px(t, [x, y]);
      context.fillRect(sx - radius, sy - radius, 2 * radius, 2 * radius);
    }
    const [mx, my] = px(t, agent.mean);
    context.fillStyle = "#202020";
    context.font = "10px sans-serif";
    context.fillText(agent.id, mx + 5, my - 5);
  }
}

function drawPlan(t, plan) {
  context.strokeStyle = COLOURS.edge;
  context.lineWidth = 1;
  for (const edge of plan.edges) {
    polyline(t, edge.path);
    context.stroke();
  }
  context.fillStyle = COLOURS.node;
  for (const node of plan.nodes.slice(1)) {
    const [x, y] = px(t, node);
    context.beginPath(); context.arc(x, y, 3, 0, 2 * Math.PI); context.fill();
  }
  const chosen = plan.chosen;
  if (chosen.kind === "fly") {
    const edge = plan.edges.find((e) => e.from === 0 && e.to === chosen.node);
    if (edge) {
      context.strokeStyle = COLOURS.chosen;
      context.lineWidth = 4;
      polyline(t, edge.path); context.stroke();
    }
  }
}

function drawVehicle(t, update) {
  if (update.track.length > 1) {
    context.strokeStyle = COLOURS.track;
    context.lineWidth = 2;
    polyline(t, update.track); context.stroke();
  }
  const camera = update.camera;
  if (camera) {
    const [cx, cy] = px(t, camera.position), r = camera.range_m * t.scale;
    context.fillStyle = COLOURS.camera;
    context.beginPath();
    context.moveTo(cx, cy);
    // Canvas angles run clockwise (y down); headings counter-clockwise from +x.
    context.arc(cx, cy, r, -camera.heading_rad - camera.fov_rad / 2, -camera.heading_rad + camera.fov_rad / 2);
    context.closePath(); context.fill();
    context.strokeStyle = COLOURS.detection;
    context.lineWidth = 1.5;
    for (const d of camera.detections) {
      const [x, y] = px(t, d.position);
      context.beginPath(); context.moveTo(x - 4, y - 4); context.lineTo(x + 4, y + 4);
      context.moveTo(x - 4, y + 4); context.lineTo(x + 4, y - 4); context.stroke();
    }
  }
  const v = update.vehicle;
  if (!v) return;
  const [x, y] = px(t, v.position);
  const speed = Math.hypot(v.velocity[0], v.velocity[1]);
  const heading = speed > 0.1 ? Math.atan2(v.velocity[1], v.velocity[0]) : v.camera_heading_rad;
  context.save();
  context.translate(x, y);
  context.rotate(-heading);
  context.fillStyle = COLOURS.vehicle;
  context.beginPath(); context.moveTo(11, 0); context.lineTo(-7, 7); context.lineTo(-7, -7); context.closePath();
  context.fill();
  context.restore();
}

function draw() {
  view.drawPending = false;
  const t = transform();
  if (canvas.width !== t.width || canvas.height !== t.height) {
    canvas.width = t.width; canvas.height = t.height;
  }
  context.fillStyle = "#ffffff";
  context.fillRect(0, 0, t.width, t.height);
  if (!view.mission) {
    context.fillStyle = "#606060";
    context.font = "16px sans-serif";
    context.fillText("waiting for a mission on the bus…", 20, 30);
  } else {
    drawWorld(t);
    const u = view.update;
    if (u && u.belief) drawBelief(t, u.belief);
    if (u && u.plan) drawPlan(t, u.plan);
    if (u) drawVehicle(t, u);
  }
  writeProbe(t);
}

function requestDraw() {
  if (!view.drawPending) { view.drawPending = true; window.requestAnimationFrame(draw); }
}

// ---- the panel ----
function fixed(value, digits) { return value === null || value === undefined ? "–" : Number(value).toFixed(digits); }
function rows(id, entries) {
  const table = document.getElementById(id);
  table.replaceChildren(...entries.map(([name, value, cls]) => {
    const row = document.createElement("tr");
    const a = document.createElement("td"), b = document.createElement("td");
    a.textContent = name; b.textContent = value; if (cls) b.className = cls;
    row.append(a, b);
    return row;
  }));
}

function updatePanel() {
  const u = view.update || {};
  const m = view.mission;
  rows("mission-table", m ? [
    ["name", m.name], ["bounds", `${m.bounds.max[0] - m.bounds.min[0]} × ${m.bounds.max[1] - m.bounds.min[1]} m`],
    ["agents", String(m.agents.length)], ["duration", `${m.duration_s} s`],
    ["sim time", u.vehicle ? `${fixed(u.vehicle.sim_time_s, 1)} s (${u.vehicle.mode})` : "–"],
    ["classified", (u.classified || []).join(", ") || "none"],
  ] : [["mission", "none yet"]]);
  const s = u.score;
  rows("score-table", s ? [
    ["value", fixed(s.value, 2)], ["classification reward", fixed(s.classification_reward, 2)],
    ["finish reward", fixed(s.finish_reward, 2)], ["time cost", fixed(s.time_cost, 2)],
    ["danger cost", fixed(s.danger_cost, 2)], ["targets classified", String(s.classified_targets)],
    ["finished", s.finished ? "yes" : "no"], ["refused commands", String(s.refused_commands)],
  ] : [["score", "none yet"]]);
  const p = u.plan;
  const h = u.health || { channels: {} };
  rows("plan-table", p ? [
    ["chosen", p.chosen.kind + (p.chosen.kind === "fly" ? ` → node ${p.chosen.node}` : p.chosen.target ? ` ${p.chosen.target}` : "")],
    ["expected value", fixed(p.expected_value, 2)], ["depth", String(p.depth_reached)],
    ["N_obs / N_pfs / points", `${p.n_obs} / ${p.n_search_particles} / ${p.n_points}`],
    ["plan time", `${fixed(p.plan_time_ms, 1)} ms of ${fixed(p.deadline_ms, 0)}`],
    ["kept the flown plan", p.kept ? "yes" : "no"], ["growth stop", p.growth_stop],
    ["plans/s", fixed(h.plans_per_s, 2)], ["plans", String(h.plans)],
  ] : [["plan", "none yet"]]);
  const st = u.status;
  const banner = document.getElementById("failsafe");
  if (st) {
    // status_t's FAILSAFE_NONE (0) and FAILSAFE_FINISHED (4) are no alarm.
    const calm = st.failsafe_code === 0 || st.failsafe_code === 4;
    banner.textContent = st.failsafe_code === 0 ? "flying: no failsafe"
      : st.failsafe_code === 4 ? "mission finished" : `FAILSAFE: ${st.failsafe}`;
    banner.className = "banner " + (calm ? "ok" : "alarm");
    rows("health-table", st.threads.map((th) => [
      th.name, `${fixed(th.rate_hz, 1)} Hz, p99 ${fixed(th.jitter_p99_ms, 2)} ms, ${th.overruns} overruns`,
      th.overruns > 0 ? "stale" : ""]).concat([
      ["uptime", `${fixed(st.uptime_s, 0)} s`], ["inbox drops", String(st.inbox_drops)],
      ["daemon's invalid messages", String(st.invalid_messages)]]));
  } else {
    banner.textContent = "no daemon status yet"; banner.className = "banner";
    rows("health-table", [["aloftd", "not heard"]]);
  }
  rows("bus-table", Object.entries(h.channels).map(([name, c]) => [
    name.replace(/^ALOFT_/, ""),
    `${fixed(c.rate_hz, 1)}/s, ${c.age_s === null ? "never" : fixed(c.age_s, 1) + " s ago"}` +
      (c.invalid > 0 ? `, ${c.invalid} invalid` : ""),
    c.invalid > 0 || (c.age_s !== null && c.age_s > 2) ? "stale" : ""]).concat([
    ["invalid messages", String(h.invalid_messages || 0), h.invalid_messages > 0 ? "stale" : ""]]));
  updateReplay(u.replay);
}

// ---- replay controls ----
let seeking = false;
function updateReplay(replay) {
  const section = document.getElementById("replay");
  section.hidden = !replay;
  if (!replay) return;
  document.getElementById("play").textContent = replay.playing ? "pause" : "play";
  document.getElementById("replay-time").textContent = `${fixed(replay.position_s, 1)} / ${fixed(replay.duration_s, 1)} s`;
  const seek = document.getElementById("seek");
  seek.max = String(replay.duration_s);
  if (!seeking) seek.value = String(replay.position_s);
}
function control(query) {
  fetch("/control?" + query, { method: "POST" })
    .then((r) => r.json()).then((state) => { if (state.error) view.errors.push(state.error); })
    .catch((e) => view.errors.push(String(e)));
}
document.getElementById("play").addEventListener("click", () =>
  control(view.update && view.update.replay && view.update.replay.playing ? "action=pause" : "action=play"));
document.getElementById("speed").addEventListener("change", (e) => control("action=speed&speed=" + e.target.value));
const seekInput = document.getElementById("seek");
seekInput.addEventListener("input", () => { seeking = true; });
seekInput.addEventListener("change", (e) => { seeking = false; control("action=seek&position_s=" + e.target.value); });

// ---- what headless tests read (hidden) ----
function writeProbe(t) {
  document.getElementById("probe").textContent = JSON.stringify({
    updates: view.updates, sequence: view.update ? view.update.sequence : null, mission: view.mission ? view.mission.name : null,
    errors: view.errors, transform: t,
  });
}

// ---- data ----
function takeState(state) {
  view.mission = state.mission;
  view.missionId = state.mission_id;
  view.update = state;
  updatePanel(); requestDraw();
}
function fetchState() {
  return fetch("/state").then((r) => r.json()).then(takeState).catch((e) => view.errors.push("GET /state: " + e));
}
// ?updates=K: stop listening after K updates and keep the last picture. Headless browsers take
// their screenshot once the network is idle, which a live event stream never is.
const updateLimit = Number(new URLSearchParams(window.location.search).get("updates")) || Infinity;

function connect() {
  const status = document.getElementById("connection");
  const events = new EventSource("/events");
  events.onopen = () => { status.textContent = "live"; status.className = "good"; };
  events.onerror = () => { status.textContent = "reconnecting…"; status.className = "bad"; };
  events.onmessage = (event) => {
    const update = JSON.parse(event.data);
    view.updates += 1;
    if (view.updates >= updateLimit) {
      events.close();
      status.textContent = `stopped after ${view.updates} updates`; status.className = "good";
    }
    if (update.mission_id !== view.missionId) { view.missionId = update.mission_id; fetchState(); return; }
    view.update = update;
    updatePanel(); requestDraw();
  };
}
window.addEventListener("resize", requestDraw);
fetchState().then(connect);
requestDraw();

#pragma once
/// \file
/// A flight as one self-contained HTML file: a small 3-D viewer written for this project
/// (canvas 2-D, inline JavaScript, no library, nothing fetched at view time), opened from disk
/// in any browser.
///
///     viz::write_flight_html("flight.html", scenario, flight);
///
/// It shows the boxes coloured by role (as svg.hpp: goal green, obstacle grey, key gold, door
/// brown, region pale blue, bounds dashed), the planned path (blue) and the flown path (red, drawn
/// up to the current time), and the drone — its four arms turned by the flown attitude — moving
/// along the flight. Controls: play/pause (space), speed, a time slider; drag to orbit, wheel to
/// zoom, double-click to reset the view. It shows the time and names the object the drone is in.
/// A replanned flight (sim/replan.hpp) also shows each taken replan's new plan from its sample
/// on (orange, dashed), a marker where each replan was asked (orange disc taken, grey ring
/// dropped, purple cross too late) and, in the bar, the last replan so far and why.
/// `flight.html#t=20` opens it at 20 s, `#t=20&paused` paused there.
///
/// The flight is embedded at 30 frames per second. For tests the page keeps its state on
/// `<body>`: data-time (flight seconds shown), data-frames (frames drawn), data-errors (script
/// errors caught), data-ready, data-replans (the replans drawn).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "../io/redact.hpp"
#include "../sim/simulate.hpp"
#include "flight_svg.hpp"
#include "svg.hpp"

namespace vernacopter::viz {

namespace detail {

/// A JSON string literal that is also safe inside <script> (no "</", no raw control characters).
inline std::string js_string(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == '<' || c == '>' || c == '&') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

/// `v` to `digits` decimals for the page's data (not a number or infinite: 0, which JSON lacks).
inline std::string fixed(double v, int digits) {
  return text::format_decimals(std::isfinite(v) ? v : 0.0, digits);
}

inline const char* viewer_script() {
  return R"JS(
"use strict";
(function () {
  const D = window.FLIGHT;
  const body = document.body;
  let errors = 0;
  window.addEventListener("error", () => { errors++; body.dataset.errors = errors; });
  body.dataset.errors = 0;
  const canvas = document.getElementById("view");
  const ctx = canvas.getContext("2d");
  const slider = document.getElementById("slider");
  const play = document.getElementById("play");
  const speedSel = document.getElementById("speed");
  const clock = document.getElementById("clock");
  const visiting = document.getElementById("visiting");
  const ws = D.workspace;
  const centre = [(ws[0] + ws[1]) / 2, (ws[2] + ws[3]) / 2, (ws[4] + ws[5]) / 2];
  const span = Math.hypot(ws[1] - ws[0], ws[3] - ws[2], ws[5] - ws[4]);
  const home = { yaw: -0.9, pitch: 0.6, dist: 1.0 * span };
  const cam = Object.assign({}, home);
  const colours = {
    goal: [44, 160, 44, 0.35], obstacle: [143, 143, 143, 0.42], key: [230, 184, 0, 0.5],
    door: [160, 82, 45, 0.6], bounds: [51, 51, 51, 0], region: [107, 174, 214, 0.15]
  };
  const frames = D.t.length;
  const duration = D.t[frames - 1];
  let t = 0, playing = true, last = null, drawn = 0;
  // file.html#t=20 starts at 20 s (and #t=20&paused paused there).
  const start = /[#&]t=([0-9.]+)/.exec(location.hash);
  if (start) t = Math.min(Number(start[1]), duration);
  if (/paused/.test(location.hash)) playing = false;
  slider.max = duration;
  slider.step = D.dt;

  function resize() {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(r.width * dpr));
    canvas.height = Math.max(1, Math.round(r.height * dpr));
  }
  // World (z up) to camera: orbit about the workspace centre.
  function project(p) {
    const cy = Math.cos(cam.yaw), sy = Math.sin(cam.yaw), cp = Math.cos(cam.pitch), sp = Math.sin(cam.pitch);
    const x = p[0] - centre[0], y = p[1] - centre[1], z = p[2] - centre[2];
    const xr = cy * x + sy * y, yr = -sy * x + cy * y;   // about z
    const depth = cp * yr - sp * z, up = sp * yr + cp * z; // tilt: the camera looks down
    const d = cam.dist + depth;
    const f = 0.9 * Math.min(canvas.width, canvas.height) / (2 * Math.tan(0.45));
    const s = f / Math.max(d, 0.05);
    return [canvas.width / 2 + xr * s, canvas.height / 2 - up * s, d];
  }
  function rgba(c, a) { return "rgba(" + c[0] + "," + c[1] + "," + c[2] + "," + a + ")"; }
  function corners(b) {
    const out = [];
    for (let i = 0; i < 8; i++) out.push([b[i & 1 ? 1 : 0], b[i & 2 ? 3 : 2], b[i & 4 ? 5 : 4]]);
    return out;
  }
  const faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]];
  const edges = [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]];
  function frameAt(time) {
    const x = Math.min(Math.max(time / D.dt, 0), frames - 1);
    return Math.round(x);
  }
  function inside(b, p) {
    return p[0] >= b[0] && p[0] <= b[1] && p[1] >= b[2] && p[1] <= b[3] && p[2] >= b[4] && p[2] <= b[5];
  }
  function pos(i) { return [D.p[3 * i], D.p[3 * i + 1], D.p[3 * i + 2]]; }
  function rotate(q, v) { // q = [w, x, y, z], body to world
    const [w, x, y, z] = q;
    const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
    return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
  }
  function line(pts, style, width, dash) {
    ctx.beginPath();
    pts.forEach((p, i) => { const s = project(p); if (i) ctx.lineTo(s[0], s[1]); else ctx.moveTo(s[0], s[1]); });
    ctx.strokeStyle = style; ctx.lineWidth = width; ctx.setLineDash(dash || []); ctx.stroke(); ctx.setLineDash([]);
  }
  // Replans (sim/replan.hpp): each taken replan's new plan from its sample on (orange, dashed)
  // and a marker where each replan was asked (orange disc taken, grey ring dropped, purple
  // cross too late); the bar says the last one so far.
  function drawReplans(k, time) {
    const rs = D.replans || [];
    rs.forEach(r => {
      if (r.taken && r.path.length > 1) line(r.path, "rgba(255,127,14,0.85)", 1.8 * k, [3 * k, 3 * k]);
      const s = project(r.at), m = 5 * k;
      ctx.beginPath();
      if (r.late) {
        ctx.moveTo(s[0] - m, s[1] - m); ctx.lineTo(s[0] + m, s[1] + m);
        ctx.moveTo(s[0] - m, s[1] + m); ctx.lineTo(s[0] + m, s[1] - m);
        ctx.strokeStyle = "#7b3fa0"; ctx.lineWidth = 2 * k; ctx.stroke();
        return;
      }
      ctx.arc(s[0], s[1], m, 0, 2 * Math.PI);
      if (r.taken) { ctx.fillStyle = "rgba(255,127,14,0.9)"; ctx.fill(); }
      else { ctx.strokeStyle = "#777"; ctx.lineWidth = 1.5 * k; ctx.stroke(); }
    });
    const so_far = rs.filter(r => r.t <= time), note = document.getElementById("replans");
    if (note) note.textContent = so_far.length === 0 ? (rs.length ? "no replan yet" : "") :
      so_far.length + " replan(s); last at " + so_far[so_far.length - 1].t.toFixed(1) + " s, " +
      (so_far[so_far.length - 1].taken ? "taken" : so_far[so_far.length - 1].late ? "too late" : "dropped") +
      ": " + so_far[so_far.length - 1].why;
    body.dataset.replans = rs.length;
  }
  function draw() {
    const W = canvas.width, H = canvas.height, k = canvas.height / 700;
    ctx.fillStyle = "#f3f4ef"; ctx.fillRect(0, 0, W, H);
    // Floor grid, 1 m.
    ctx.lineWidth = 1;
    for (let x = Math.ceil(ws[0]); x <= ws[1]; x++) line([[x, ws[2], ws[4]], [x, ws[3], ws[4]]], "#d7d9cf", 1);
    for (let y = Math.ceil(ws[2]); y <= ws[3]; y++) line([[ws[0], y, ws[4]], [ws[1], y, ws[4]]], "#d7d9cf", 1);
    // Boxes: faces far to near (painter's order), then their edges.
    const polys = [];
    D.objects.forEach(o => {
      const c = corners(o.box);
      const col = colours[o.role] || [120, 120, 120, 0.4];
      if (o.role === "bounds") { edges.forEach(e => line([c[e[0]], c[e[1]]], "#333", 1.5 * k, [6 * k, 4 * k])); return; }
      faces.forEach(f => {
        const s = f.map(i => project(c[i]));
        polys.push({ s: s, d: s.reduce((a, q) => a + q[2], 0) / 4, col: col });
      });
    });
    polys.sort((a, b) => b.d - a.d);
    polys.forEach(P => {
      ctx.beginPath();
      P.s.forEach((q, i) => i ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1]));
      ctx.closePath();
      ctx.fillStyle = rgba(P.col, P.col[3]); ctx.fill();
      ctx.strokeStyle = rgba(P.col.map((v, i) => i < 3 ? Math.round(v * 0.6) : v), 0.9);
      ctx.lineWidth = 1; ctx.stroke();
    });
    // Paths: the plan, the flight so far, the flight ahead faintly.
    line(D.plan, "#1f5fbf", 2 * k, [5 * k, 4 * k]);
    drawReplans(k, t);
    const i = frameAt(t);
    const flown = [], ahead = [];
    for (let j = 0; j < frames; j++) (j <= i ? flown : ahead).push(pos(j));
    if (ahead.length) ahead.unshift(pos(i));
    if (ahead.length > 1) line(ahead, "rgba(214,39,40,0.18)", 1.5 * k);
    if (flown.length > 1) line(flown, "#d62728", 2.5 * k);
    // The drone: a drop line to the floor, four arms (drawn 6x their size), rotors.
    const p = pos(i), q = [D.q[4 * i], D.q[4 * i + 1], D.q[4 * i + 2], D.q[4 * i + 3]];
    line([p, [p[0], p[1], ws[4]]], "rgba(0,0,0,0.35)", 1, [3, 3]);
    const a = 6 * D.arm / Math.SQRT2;
    [[a, -a], [-a, -a], [-a, a], [a, a]].forEach((r, n) => {
      const e = rotate(q, [r[0], r[1], 0]);
      const tip = [p[0] + e[0], p[1] + e[1], p[2] + e[2]];
      line([p, tip], "#222", 3 * k);
      const s = project(tip);
      ctx.beginPath(); ctx.arc(s[0], s[1], Math.max(3, 0.9 * a * 500 / s[2] * k), 0, 2 * Math.PI);
      ctx.fillStyle = n === 0 || n === 3 ? "rgba(214,39,40,0.55)" : "rgba(40,40,40,0.45)"; ctx.fill();
    });
    // Status.
    clock.textContent = "t = " + t.toFixed(2) + " s / " + duration.toFixed(1) + " s";
    const here = D.objects.filter(o => o.role !== "bounds" && inside(o.box, p)).map(o => o.name + " (" + o.role + ")");
    visiting.textContent = here.length ? "in " + here.join(", ") : "in no object";
    slider.value = t;
    drawn++;
    body.dataset.time = t.toFixed(3);
    body.dataset.frames = drawn;
  }
  function advance(now) {
    if (last !== null && playing) {
      t += Math.max(0, now - last) / 1000 * Number(speedSel.value);
      if (t > duration) t = 0; // loop
    }
    last = now;
    draw();
  }
  function tick(now) { advance(now); requestAnimationFrame(tick); }
  // Browsers pause animation frames in hidden tabs and headless runs ration them: a timer
  // keeps the clock going when no frame came for a while.
  setInterval(() => { const now = performance.now(); if (last === null || now - last > 90) advance(now); }, 100);
  play.textContent = playing ? "pause" : "play";
  play.addEventListener("click", () => { playing = !playing; play.textContent = playing ? "pause" : "play"; });
  window.addEventListener("keydown", e => { if (e.code === "Space") { e.preventDefault(); play.click(); } });
  slider.addEventListener("input", () => { t = Number(slider.value); });
  let drag = null;
  canvas.addEventListener("mousedown", e => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", () => { drag = null; });
  window.addEventListener("mousemove", e => {
    if (!drag) return;
    cam.yaw -= (e.clientX - drag[0]) * 0.008;
    cam.pitch = Math.min(1.5, Math.max(-0.2, cam.pitch + (e.clientY - drag[1]) * 0.008));
    drag = [e.clientX, e.clientY];
  });
  canvas.addEventListener("wheel", e => { e.preventDefault(); cam.dist = Math.min(6 * span, Math.max(0.2 * span, cam.dist * Math.exp(e.deltaY * 0.001))); }, { passive: false });
  canvas.addEventListener("dblclick", () => Object.assign(cam, home));
  window.addEventListener("resize", resize);
  resize();
  draw();
  body.dataset.ready = "1";
  requestAnimationFrame(tick);
})();
)JS";
}

}  // namespace detail

/// The HTML document of a flight (see the file comment).
inline std::string render_flight_html(const plan::scenario& s, const sim::flight& f,
                                      const flight_labels& labels = {}) {
  if (f.samples.empty()) throw std::invalid_argument("render_flight_html: the flight is empty");
  const std::string title = labels.title.empty() ? s.title : labels.title;
  const double fps = 30;
  // Built by appending (g++ 12 warns falsely under -Wrestrict on chains of "literal" + string).
  using detail::emit;
  using detail::fixed;
  std::string data;
  emit(data, "window.FLIGHT={\"title\":", detail::js_string(title), ",\"workspace\":[");
  for (int i = 0; i < 6; ++i)
    emit(data, i ? "," : "", fixed(i % 2 ? s.workspace.max(i / 2) : s.workspace.min(i / 2), 4));
  data += "],\"objects\":[";
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    emit(data, i ? ",{" : "{", "\"name\":", detail::js_string(o.name),
         ",\"role\":", detail::js_string(plan::to_string(o.role)), ",\"box\":[");
    for (int k = 0; k < 6; ++k)
      emit(data, k ? "," : "", fixed(k % 2 ? o.box.max(k / 2) : o.box.min(k / 2), 4));
    data += "]}";
  }
  data += "],\"plan\":[";
  for (std::size_t i = 0; i < f.planned.size(); ++i) {
    const auto& w = f.planned[i].p;
    emit(data, i ? ",[" : "[", fixed(w[0], 3), ",", fixed(w[1], 3), ",", fixed(w[2], 3), "]");
  }
  // Frames at `fps`: the nearest physics sample.
  std::string t = "[", p = "[", q = "[";
  const double h = f.samples.size() > 1 ? f.samples[1].t - f.samples[0].t : 1;
  const auto n = static_cast<std::size_t>(std::floor(f.sim_seconds * fps + 1e-9)) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    const double tk = static_cast<double>(k) / fps;
    const auto i = std::min(f.samples.size() - 1, static_cast<std::size_t>(std::lround(tk / h)));
    const auto& smp = f.samples[i];
    const char* sep = k ? "," : "";
    emit(t, sep, fixed(tk, 4));
    emit(p, sep, fixed(smp.p.x(), 4), ",", fixed(smp.p.y(), 4), ",", fixed(smp.p.z(), 4));
    emit(q, sep, fixed(smp.q.w(), 5), ",", fixed(smp.q.x(), 5), ",", fixed(smp.q.y(), 5), ",",
         fixed(smp.q.z(), 5));
  }
  emit(data, "],\"dt\":", fixed(1 / fps, 6), ",\"t\":", t, "],\"p\":", p, "],\"q\":", q,
       "],\"arm\":", fixed(f.arm, 5), ",\"replans\":[");
  int taken = 0, late = 0;
  for (std::size_t i = 0; i < f.replans.size(); ++i) {
    const auto& e = f.replans[i];
    taken += e.taken;
    late += e.late;
    emit(data, i ? ",{" : "{", "\"t\":", fixed(e.t, 3), ",\"taken\":", e.taken ? "true" : "false",
         ",\"late\":", e.late ? "true" : "false", ",\"why\":", detail::js_string(e.why),
         ",\"at\":[", fixed(e.where[0], 3), ",", fixed(e.where[1], 3), ",", fixed(e.where[2], 3),
         "],\"path\":[");
    for (std::size_t j = 0; j < e.path.size(); ++j)
      emit(data, j ? ",[" : "[", fixed(e.path[j][0], 3), ",", fixed(e.path[j][1], 3), ",",
           fixed(e.path[j][2], 3), "]");
    data += "]}";
  }
  data += "]};\n";

  std::string summary;
  emit(summary, "max tracking error ", fixed(f.error.max * 100, 1), " cm, RMS ",
       fixed(f.error.rms * 100, 1), " cm");
  if (!std::isnan(f.flown_robustness))
    emit(summary, "; flown robustness ", fixed(f.flown_robustness, 3));
  summary += f.flown_tasks.goal_reaching ? "; goal-reaching" : "; NOT goal-reaching";
  summary += f.flown_tasks.collision_free ? ", collision-free" : ", NOT collision-free";
  if (!f.replans.empty())
    emit(summary, "; ", std::to_string(f.replans.size()), " replan(s): ", std::to_string(taken),
         " taken, ", std::to_string(late), " too late");
  if (f.kept_promises())
    summary += "; the flight keeps the plan's promises";
  else
    emit(summary, "; ", std::to_string(f.broken.size()), " broken promise(s)");

  std::string out;
  emit(out, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>",
       detail::xml_escape(title),
       "</title>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       "<style>\nhtml,body{margin:0;height:100%;font:14px 'DejaVu Sans',Helvetica,Arial,sans-"
       "serif;background:#fff;color:#111}\n#wrap{display:flex;flex-direction:column;height:100%}"
       "\nheader{padding:8px 12px}\nh1{font-size:17px;margin:0 0 4px}\n#summary{color:#444}"
       "\n#view{flex:1;width:100%;min-height:300px;display:block;cursor:grab}\n#bar{display:"
       "flex;gap:12px;align-items:center;padding:8px 12px;border-top:1px solid #ddd}\n#slider"
       "{flex:1}\n#clock{font-variant-numeric:tabular-nums;min-width:150px}\n#visiting{min-"
       "width:220px}\n.legend span{display:inline-block;width:18px;height:3px;vertical-align:"
       "middle;margin:0 4px 0 10px}\n</style>\n</head>\n<body>\n<div id=\"wrap\">\n<header><h1>",
       detail::xml_escape(title), "</h1><div id=\"summary\">", detail::xml_escape(summary),
       "</div><div class=\"legend\"><span style=\"background:#1f5fbf\"></span>plan"
       "<span style=\"background:#d62728\"></span>flight<span style=\"background:#2ca02c\">"
       "</span>goal<span style=\"background:#e6b800\"></span>key<span style=\"background:"
       "#a0522d\"></span>door<span style=\"background:#8f8f8f\"></span>obstacle",
       f.replans.empty() ? "" : "<span style=\"background:#ff7f0e\"></span>replanned",
       " — drag to orbit, wheel to zoom, double-click to reset, space to pause</div></header>\n"
       "<canvas id=\"view\"></canvas>\n<div id=\"bar\"><button id=\"play\">pause</button>"
       "<label>speed <select id=\"speed\"><option value=\"0.5\">0.5×</option><option "
       "value=\"1\" selected>1×</option><option value=\"2\">2×</option><option value=\"5\">"
       "5×</option><option value=\"10\">10×</option></select></label><input id=\"slider\" "
       "type=\"range\" min=\"0\" value=\"0\"><span id=\"clock\"></span><span "
       "id=\"visiting\"></span><span id=\"replans\"></span></div>\n</div>\n<script>\n",
       data, "</script>\n<script>", detail::viewer_script(), "</script>\n</body>\n</html>\n");
  return out;
}

/// Writes render_flight_html(...) to `file`; throws std::runtime_error if it cannot.
inline void write_flight_html(const std::filesystem::path& file, const plan::scenario& s,
                              const sim::flight& f, const flight_labels& labels = {}) {
  const std::string doc = render_flight_html(s, f, labels);  // first: a failure leaves no file
  io::output_file out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the HTML file");
  out << doc;
  if (!out.close()) throw std::runtime_error(file.string() + ": error while writing the HTML file");
}

}  // namespace vernacopter::viz

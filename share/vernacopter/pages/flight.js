// The flight viewer of include/vernacopter/viz/flight_html.hpp: reads window.FLIGHT, draws the
// scene, the plan and the flight on a canvas, and keeps its state on <body> for the tests.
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
  let t = 0, played = 0, playing = true, last = null, drawn = 0;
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
      const step = Math.max(0, now - last) / 1000 * Number(speedSel.value);
      t += step;
      played += step; // unlike t, never wraps: a looped flight still shows the clock moved
      body.dataset.played = played.toFixed(3);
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

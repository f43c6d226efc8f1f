#pragma once
// The replay page's HTML/CSS/JS (docs/pictures.md, "Replay page"). writeReplayHtml writes
// kReplayHead, the run's JSON, then kReplayTail. Self-contained by design: no network, no external
// fonts; the Content-Security-Policy forbids any fetch, so a stray reference fails loudly.
// Kept under 64 KiB per literal (the length ISO C++ promises; -Wpedantic checks it).

namespace usvplan::replay {

inline constexpr const char* kReplayHead = R"usvplan(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:">
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" href="data:,">
<title>usvplan replay</title>
<style>
  html, body { margin: 0; height: 100%; font: 14px/1.35 system-ui, "DejaVu Sans", sans-serif; color: #141414; background: #fff; }
  #app { display: flex; height: 100vh; }
  #view { flex: 1; position: relative; min-width: 0; background: #f4f6f9; }
  #map { position: absolute; left: 0; top: 0; }
  #panel { width: 350px; flex: none; overflow-y: auto; padding: 12px 16px; box-sizing: border-box; border-left: 1px solid #ccd; }
  h1 { font-size: 18px; margin: 0 0 2px; }
  h2 { font-size: 14px; margin: 14px 0 4px; border-bottom: 1px solid #dde; }
  #subtitle { color: #444; margin: 0 0 8px; font-size: 13px; }
  .controls { display: flex; gap: 8px; align-items: center; margin: 6px 0; }
  button { font: inherit; padding: 4px 12px; min-width: 82px; cursor: pointer; }
  select { font: inherit; }
  #time { width: 100%; margin: 6px 0 2px; }
  #clock { font-variant-numeric: tabular-nums; font-size: 15px; }
  #live { color: #333; font-size: 13px; font-variant-numeric: tabular-nums; }
  table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; }
  td { padding: 1px 4px; vertical-align: top; }
  td:first-child { color: #444; width: 46%; }
  ul { padding-left: 0; margin: 0; list-style: none; }
  #encounters li { padding: 3px 4px; cursor: pointer; border-radius: 3px; }
  #encounters li:hover { background: #eef; }
  #encounters li.near { background: #ffe9b0; }
  .bad { color: #c00; font-weight: 600; }
  .key li { display: flex; align-items: center; gap: 8px; margin: 3px 0; }
  .sw { width: 34px; height: 0; flex: none; }
  .bar { height: 14px; border: 1px solid #333; margin-top: 3px; }
  .ticks { display: flex; justify-content: space-between; font-size: 12px; }
</style>
</head>
<body>
<div id="app">
  <div id="view"><canvas id="map" aria-label="map of the run"></canvas></div>
  <aside id="panel">
    <h1 id="title">usvplan replay</h1>
    <p id="subtitle"></p>
    <div class="controls">
      <button id="play" type="button">&#9654; Play</button>
      <label>speed
        <select id="speed">
          <option value="0.5">0.5&times;</option><option value="1">1&times;</option><option value="2">2&times;</option>
          <option value="5" selected>5&times;</option><option value="10">10&times;</option><option value="20">20&times;</option>
        </select>
      </label>
    </div>
    <input type="range" id="time" min="0" max="0" step="0.1" value="0" aria-label="time">
    <div id="clock"></div>
    <div id="live"></div>
    <h2>Metrics</h2>
    <table id="metrics"></table>
    <h2>Encounters <small>(click: jump to the CPA)</small></h2>
    <ul id="encounters"></ul>
    <h2>Key</h2>
    <ul class="key" id="key"></ul>
    <div id="bars"></div>
  </aside>
</div>
<script type="application/json" id="replay-data">)usvplan";

inline constexpr const char* kReplayTail = R"usvplan(</script>
<script>
(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('replay-data').textContent);
  const canvas = document.getElementById('map');
  const ctx = canvas.getContext('2d');
  const slider = document.getElementById('time');
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  const clock = document.getElementById('clock');
  const live = document.getElementById('live');
  const duration = D.duration || 0;
  const view = { scale: 1, ox: 0, oy: 0, w: 0, h: 0 };
  let t = 0, playing = false, lastFrame = null;

  // ---- numbers and colours ----
  const fmt = (v, d) => (v === null || v === undefined || !isFinite(v)) ? '\u2013' : Number(v).toFixed(d);
  function hexRgb(h) { return [parseInt(h.substr(1, 2), 16), parseInt(h.substr(3, 2), 16), parseInt(h.substr(5, 2), 16)]; }
  const VIRIDIS = D.palette.viridis.map(hexRgb), PLASMA = D.palette.plasma.map(hexRgb);
  function ramp(stops, x) {
    if (!(x > 0)) x = 0; if (x > 1) x = 1;
    const s = x * (stops.length - 1), i = Math.min(Math.floor(s), stops.length - 2), f = s - i;
    return stops[i].map((c, k) => Math.round(c + (stops[i + 1][k] - c) * f));
  }
  const css = (rgb, a) => 'rgba(' + rgb[0] + ',' + rgb[1] + ',' + rgb[2] + ',' + (a === undefined ? 1 : a) + ')';

  // ---- geometry ----
  const B = D.bounds;
  function px(p) { return [view.ox + (p[0] - B.min[0]) * view.scale, view.oy + (B.max[1] - p[1]) * view.scale]; }
  function lerpAngle(a, b, f) { let d = b - a; while (d > Math.PI) d -= 2 * Math.PI; while (d < -Math.PI) d += 2 * Math.PI; return a + d * f; }
  function ownAt(time, track) {
    const o = track || D.own, n = o.t.length;
    if (n === 0) return null;
    if (time <= o.t[0]) return { x: o.x[0], y: o.y[0], h: o.heading[0], u: o.u[0], i: 0 };
    if (time >= o.t[n - 1]) return { x: o.x[n - 1], y: o.y[n - 1], h: o.heading[n - 1], u: o.u[n - 1], i: n - 1 };
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (o.t[m] <= time) lo = m; else hi = m; }
    const f = o.t[hi] > o.t[lo] ? (time - o.t[lo]) / (o.t[hi] - o.t[lo]) : 0;
    return { x: o.x[lo] + (o.x[hi] - o.x[lo]) * f, y: o.y[lo] + (o.y[hi] - o.y[lo]) * f,
             h: lerpAngle(o.heading[lo], o.heading[hi], f), u: o.u[lo] + (o.u[hi] - o.u[lo]) * f, i: lo };
  }
  function shipAt(s, time) {
    const n = s.x.length;
    if (n === 0) return null;
    const k = Math.max(0, Math.min(n - 1, time / s.dt));
    const i = Math.min(Math.floor(k), n - 2 < 0 ? 0 : n - 2), f = n > 1 ? k - i : 0;
    const j = Math.min(i + 1, n - 1);
    return { x: s.x[i] + (s.x[j] - s.x[i]) * f, y: s.y[i] + (s.y[j] - s.y[i]) * f, h: lerpAngle(s.heading[i], s.heading[j], f), i: i };
  }

  // ---- drawing ----
  function pathTo(points) {
    ctx.beginPath();
    points.forEach((p, k) => { const q = px(p); if (k === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); });
  }
  function hull(x, y, heading, length, fill, edge) {
    const c = px([x, y]), ux = Math.cos(heading), uy = -Math.sin(heading), nx = -uy, ny = ux;
    ctx.beginPath();
    ctx.moveTo(c[0] + ux * 0.6 * length, c[1] + uy * 0.6 * length);
    ctx.lineTo(c[0] - ux * 0.4 * length + nx * 0.33 * length, c[1] - uy * 0.4 * length + ny * 0.33 * length);
    ctx.lineTo(c[0] - ux * 0.25 * length, c[1] - uy * 0.25 * length);
    ctx.lineTo(c[0] - ux * 0.4 * length - nx * 0.33 * length, c[1] - uy * 0.4 * length - ny * 0.33 * length);
    ctx.closePath();
    ctx.fillStyle = fill; ctx.fill();
    ctx.strokeStyle = edge; ctx.lineWidth = 1.5; ctx.stroke();
  }
  function label(text, x, y, colour, bold) {
    ctx.font = (bold ? '600 ' : '') + '13px system-ui, "DejaVu Sans", sans-serif';
    ctx.lineWidth = 3.5; ctx.strokeStyle = 'rgba(255,255,255,0.9)'; ctx.lineJoin = 'round';
    ctx.strokeText(text, x, y);
    ctx.fillStyle = colour || '#141414'; ctx.fillText(text, x, y);
  }

  const snapshotImages = [];
  function snapshotIndex(time) {
    const ts = D.current.times;
    let k = 0;
    while (k + 1 < ts.length && ts[k + 1] <= time + 1e-9) k++;
    return k;
  }
  function snapshotImage(k) {
    if (snapshotImages[k]) return snapshotImages[k];
    const C = D.current, off = document.createElement('canvas');
    off.width = C.nx; off.height = C.ny;
    const g = off.getContext('2d'), img = g.createImageData(C.nx, C.ny);
    for (let j = 0; j < C.ny; j++) for (let i = 0; i < C.nx; i++) {
      const idx = j * C.nx + i, sp = Math.hypot(C.u[k][idx], C.v[k][idx]);
      const rgb = ramp(VIRIDIS, sp / C.vmax), o = ((C.ny - 1 - j) * C.nx + i) * 4;  // image row 0 is north
      img.data[o] = rgb[0]; img.data[o + 1] = rgb[1]; img.data[o + 2] = rgb[2]; img.data[o + 3] = Math.round(255 * D.palette.current_alpha);
    }
    g.putImageData(img, 0, 0);
    snapshotImages[k] = off;
    return off;
  }
  function drawCurrent() {
    if (!D.current) return;
    const C = D.current, k = snapshotIndex(t), tl = px([B.min[0], B.max[1]]), br = px([B.max[0], B.min[1]]);
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(snapshotImage(k), tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]);
    const cell = Math.min(C.dx, C.dy) * view.scale;
    ctx.strokeStyle = ctx.fillStyle = 'rgba(20,20,40,0.7)'; ctx.lineWidth = 1.2;
    for (let j = 0; j < C.ny; j++) for (let i = 0; i < C.nx; i++) {
      const idx = j * C.nx + i, u = C.u[k][idx], v = C.v[k][idx], sp = Math.hypot(u, v);
      const len = sp / C.vmax * 0.9 * cell;
      if (len < 2) continue;
      const c = px([C.x0 + i * C.dx, C.y0 + j * C.dy]), dx = u / sp, dy = -v / sp;
      const head = Math.max(3, Math.min(7, len * 0.35));
      const tx = c[0] + dx * len / 2, ty = c[1] + dy * len / 2;
      ctx.beginPath(); ctx.moveTo(c[0] - dx * len / 2, c[1] - dy * len / 2); ctx.lineTo(tx - dx * head * 0.7, ty - dy * head * 0.7); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(tx, ty);
      ctx.lineTo(tx - dx * head - dy * head * 0.45, ty - dy * head + dx * head * 0.45);
      ctx.lineTo(tx - dx * head + dy * head * 0.45, ty - dy * head - dx * head * 0.45);
      ctx.closePath(); ctx.fill();
    }
  }
  function drawMap() {
    const tl = px([B.min[0], B.max[1]]), br = px([B.max[0], B.min[1]]);
    ctx.fillStyle = '#edf5fc'; ctx.fillRect(tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]);
    ctx.save();
    ctx.beginPath(); ctx.rect(tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]); ctx.clip();
    drawCurrent();
    ctx.setLineDash([7, 5]); ctx.strokeStyle = 'rgba(89,71,41,0.9)'; ctx.lineWidth = 1.3;
    D.inflated.forEach(p => { pathTo(p); ctx.closePath(); ctx.stroke(); });
    ctx.setLineDash([]);
    D.islands.forEach(p => { pathTo(p); ctx.closePath(); ctx.fillStyle = D.palette.island; ctx.fill(); ctx.strokeStyle = '#594729'; ctx.lineWidth = 1.2; ctx.stroke(); });
    (D.fleet || []).forEach(v => {  // a fleet: each vessel's planned voyage in its colour
      ctx.setLineDash([10, 6]); ctx.strokeStyle = v.colour; ctx.globalAlpha = 0.55; ctx.lineWidth = 2.2;
      pathTo(v.path); ctx.stroke(); ctx.globalAlpha = 1;
    });
    ctx.setLineDash([]);
    D.global_paths.forEach((p, k) => {
      ctx.setLineDash([10, 6]); ctx.strokeStyle = k === 0 ? 'rgba(13,38,140,0.55)' : 'rgba(13,38,140,0.25)'; ctx.lineWidth = k === 0 ? 2.2 : 1.4;
      pathTo(p); ctx.stroke();
    });
    ctx.setLineDash([]);
    // goal and start (a fleet: each vessel's, in its colour)
    const goals = D.fleet ? D.fleet.filter(v => v.goal).map(v => [v.goal, v.colour]) : [[D.goal, '#d91a1a']];
    goals.forEach(([goal, colour]) => {
      const g = px(goal.position);
      ctx.beginPath(); ctx.arc(g[0], g[1], Math.max(3, goal.tolerance * view.scale), 0, 2 * Math.PI);
      ctx.globalAlpha = 0.12; ctx.fillStyle = colour; ctx.fill(); ctx.globalAlpha = 1;
      ctx.setLineDash([5, 3]); ctx.strokeStyle = colour; ctx.lineWidth = 1.5; ctx.stroke(); ctx.setLineDash([]);
      ctx.beginPath();
      for (let k = 0; k < 10; k++) { const a = -Math.PI / 2 + k * Math.PI / 5, r = k % 2 === 0 ? 10 : 4; ctx.lineTo(g[0] + r * Math.cos(a), g[1] + r * Math.sin(a)); }
      ctx.closePath(); ctx.fillStyle = colour; ctx.fill(); ctx.strokeStyle = '#fff'; ctx.lineWidth = 1; ctx.stroke();
    });
    (D.targets || []).forEach(t => {  // a mission's targets, numbered in visiting order
      const c = px(t.position), ink = t.colour || '#1a1a73';  // a fleet's: its vessel's colour
      ctx.beginPath(); ctx.arc(c[0], c[1], Math.max(3, t.tolerance * view.scale), 0, 2 * Math.PI);
      ctx.globalAlpha = 0.10; ctx.fillStyle = ink; ctx.fill(); ctx.globalAlpha = 1; ctx.setLineDash([4, 3]); ctx.strokeStyle = ink; ctx.lineWidth = 1.2; ctx.stroke(); ctx.setLineDash([]);
      ctx.beginPath(); ctx.arc(c[0], c[1], 10, 0, 2 * Math.PI); ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = ink; ctx.lineWidth = 1.8; ctx.stroke();
      ctx.fillStyle = ink; ctx.font = 'bold 12px system-ui, "DejaVu Sans", sans-serif'; ctx.textAlign = 'center';
      ctx.fillText(String(t.number || '?'), c[0], c[1] + 4); ctx.textAlign = 'left';
      ctx.font = '12px system-ui, "DejaVu Sans", sans-serif'; ctx.fillText(t.name, c[0] + 13, c[1] - 8);
    });
    if (D.fleet) D.fleet.forEach(v => hull(v.start.position[0], v.start.position[1], v.start.heading, 22, v.colour, '#fff'));
    else hull(D.start.position[0], D.start.position[1], D.start.heading, 22, '#1a9933', '#fff');
    ctx.restore();
    ctx.strokeStyle = '#141414'; ctx.lineWidth = 1; ctx.strokeRect(tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]);
    // scale bar
    const bw = B.max[0] - B.min[0], step = niceStep(bw, 5), len = step * view.scale;
    ctx.fillStyle = 'rgba(255,255,255,0.8)'; ctx.fillRect(tl[0] + 8, br[1] - 44, len + 20, 36);
    ctx.fillStyle = '#141414'; ctx.fillRect(tl[0] + 18, br[1] - 20, len / 2, 5);
    ctx.strokeRect(tl[0] + 18, br[1] - 20, len, 5);
    ctx.font = '13px system-ui, "DejaVu Sans", sans-serif'; ctx.textAlign = 'center';
    ctx.fillText(step + ' m', tl[0] + 18 + len / 2, br[1] - 26); ctx.textAlign = 'left';
    // north arrow
    const nx = br[0] - 26, ny = tl[1] + 44;
    ctx.beginPath(); ctx.moveTo(nx, ny - 24); ctx.lineTo(nx + 8, ny + 4); ctx.lineTo(nx, ny); ctx.lineTo(nx - 8, ny + 4); ctx.closePath();
    ctx.fillStyle = '#141414'; ctx.fill();
    ctx.font = '600 14px system-ui, "DejaVu Sans", sans-serif'; ctx.textAlign = 'center'; ctx.fillText('N', nx, ny + 20); ctx.textAlign = 'left';
  }
  function niceStep(range, target) {
    const raw = range / target, mag = Math.pow(10, Math.floor(Math.log10(raw))), n = raw / mag;
    return (n < 1.5 ? 1 : n < 3.5 ? 2 : n < 7.5 ? 5 : 10) * mag;
  }
  function drawMoving() {
    const tl = px([B.min[0], B.max[1]]), br = px([B.max[0], B.min[1]]);
    ctx.save();
    ctx.beginPath(); ctx.rect(tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]); ctx.clip();
    const own = ownAt(t);
    // collisions first, so the hulls stay on top of their markers
    D.collisions.forEach(c => {
      if (t < c.t || c.position === null) return;
      const p = px(c.position);
      ctx.strokeStyle = '#d90000'; ctx.lineWidth = 3;
      ctx.beginPath(); ctx.arc(p[0], p[1], 11, 0, 2 * Math.PI); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(p[0] - 7, p[1] - 7); ctx.lineTo(p[0] + 7, p[1] + 7); ctx.moveTo(p[0] - 7, p[1] + 7); ctx.lineTo(p[0] + 7, p[1] - 7); ctx.stroke();
      label('collision: ' + c.with + ' @ ' + fmt(c.t, 1) + ' s', p[0] + 14, p[1] + 18, '#d90000', true);
    });
    // ships: wake so far, hull now
    D.ships.forEach(s => {
      const now = shipAt(s, t);
      if (!now) return;
      const pts = [];
      for (let k = 0; k <= now.i; k++) pts.push([s.x[k], s.y[k]]);
      pts.push([now.x, now.y]);
      ctx.strokeStyle = 'rgba(237,161,0,0.75)'; ctx.lineWidth = 2.5; pathTo(pts); ctx.stroke();
      const c = px([now.x, now.y]), r = s.radius * view.scale;
      if (r > 2) { ctx.beginPath(); ctx.arc(c[0], c[1], r, 0, 2 * Math.PI); ctx.strokeStyle = 'rgba(89,56,0,0.6)'; ctx.lineWidth = 1; ctx.stroke(); }
      hull(now.x, now.y, now.h, Math.max(16, 2 * s.radius * view.scale * 1.6), '#eda100', '#593800');
      let text = s.name;
      if (own) text += '  ' + fmt(Math.hypot(now.x - own.x, now.y - own.y), 0) + ' m';
      label(text, c[0] + 12, c[1] - 10, '#593800', true);
    });
    // a fleet: every vessel's track so far and its hull, in its colour
    (D.fleet || []).forEach(v => {
      const now = ownAt(t, v);
      if (!now) return;
      const pts = [];
      for (let k = 0; k <= now.i; k++) pts.push([v.x[k], v.y[k]]);
      pts.push([now.x, now.y]);
      ctx.lineCap = 'round'; ctx.lineJoin = 'round';
      ctx.strokeStyle = 'rgba(255,255,255,0.9)'; ctx.lineWidth = 6; pathTo(pts); ctx.stroke();
      ctx.strokeStyle = v.colour; ctx.lineWidth = 3.2; pathTo(pts); ctx.stroke();
      ctx.lineCap = 'butt';
      const c = px([now.x, now.y]), r = v.radius * view.scale;
      if (r > 2) { ctx.beginPath(); ctx.arc(c[0], c[1], r, 0, 2 * Math.PI); ctx.strokeStyle = 'rgba(0,0,0,0.5)'; ctx.lineWidth = 1; ctx.stroke(); }
      hull(now.x, now.y, now.h, Math.max(18, 2 * v.radius * view.scale * 1.6), v.colour, '#0d0d0d');
      label(v.name, c[0] + 12, c[1] + 18, v.colour, true);
    });
    // own track so far, coloured by speed over ground
    if (own && !D.fleet) {
      const o = D.own, last = own.i;
      ctx.lineCap = 'round'; ctx.lineJoin = 'round';
      const pts = [];
      for (let k = 0; k <= last; k++) pts.push([o.x[k], o.y[k]]);
      pts.push([own.x, own.y]);
      ctx.strokeStyle = 'rgba(13,13,13,0.85)'; ctx.lineWidth = 6; pathTo(pts); ctx.stroke();
      ctx.lineWidth = 3.2;
      for (let k = 1; k < pts.length; k++) {
        const sog = o.sog[Math.min(k - 1, o.sog.length - 1)];
        ctx.strokeStyle = (sog === null || sog === undefined) ? '#888' : css(ramp(PLASMA, sog / D.sog_max));
        const a = px(pts[k - 1]), b = px(pts[k]);
        ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
      }
      ctx.lineCap = 'butt';
      const c = px([own.x, own.y]), r = D.vessel_radius * view.scale;
      if (r > 2) { ctx.beginPath(); ctx.arc(c[0], c[1], r, 0, 2 * Math.PI); ctx.strokeStyle = 'rgba(0,0,0,0.5)'; ctx.lineWidth = 1; ctx.stroke(); }
      hull(own.x, own.y, own.h, Math.max(18, 2 * D.vessel_radius * view.scale * 1.6), css(ramp(PLASMA, 0.5)), '#0d0d0d');
      label('own', c[0] + 12, c[1] + 18, '#0d0d0d', true);
    }
    // closest approaches: a line between the two at t_cpa once it has happened, a live label near it
    D.encounters.forEach(e => {
      if (e.t_cpa === null || e.own === null || e.other === null) return;
      const near = Math.abs(t - e.t_cpa) <= 10;
      if (t < e.t_cpa && !near) return;
      const a = px(e.own), b = px(e.other);
      ctx.setLineDash([4, 3]); ctx.strokeStyle = near ? '#000' : 'rgba(0,0,0,0.55)'; ctx.lineWidth = near ? 2 : 1.3;
      ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke(); ctx.setLineDash([]);
      let text = (e.vessel ? e.vessel + '\u2013' : '') + e.ship + ' CPA ' + fmt(e.cpa, 1) + ' m';
      if (near) text += t < e.t_cpa ? ' in ' + fmt(e.t_cpa - t, 1) + ' s' : ' (' + e.type + ')';
      label(text, (a[0] + b[0]) / 2 + 10, (a[1] + b[1]) / 2 - 8, '#141414', near);
    });
    ctx.restore();
    return own;
  }
  function draw() {
    ctx.clearRect(0, 0, view.w, view.h);
    drawMap();
    const own = drawMoving();
    clock.textContent = 't = ' + fmt(t, 1) + ' s / ' + fmt(duration, 1) + ' s' + (D.current && D.current.times.length > 1 ? '  \u00b7 current of t = ' + fmt(D.current.times[snapshotIndex(t)], 0) + ' s' : '');
    if (D.fleet) live.textContent = D.fleet.map(v => { const o = ownAt(t, v); return o ? v.name + ': u = ' + fmt(o.u, 2) + ' m/s, heading ' + fmt(((90 - o.h * 180 / Math.PI) % 360 + 360) % 360, 0) + '\u00b0' : ''; }).join(' \u00b7 ');
    else live.textContent = own ? 'own: u = ' + fmt(own.u, 2) + ' m/s, speed over ground = ' + fmt(D.own.sog[Math.min(own.i, D.own.sog.length - 1)], 2) + ' m/s, heading ' + fmt(((90 - own.h * 180 / Math.PI) % 360 + 360) % 360, 0) + '\u00b0 (compass)' : '';
    document.querySelectorAll('#encounters li').forEach(li => {
      const tc = parseFloat(li.dataset.t);
      li.classList.toggle('near', isFinite(tc) && Math.abs(t - tc) <= 10);
    });
  }
  function resize() {
    const r = canvas.parentElement.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
    view.w = Math.max(200, r.width); view.h = Math.max(200, r.height);
    canvas.style.width = view.w + 'px'; canvas.style.height = view.h + 'px';
    canvas.width = Math.round(view.w * dpr); canvas.height = Math.round(view.h * dpr);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const bw = B.max[0] - B.min[0], bh = B.max[1] - B.min[1], pad = 22;
    view.scale = Math.min((view.w - 2 * pad) / bw, (view.h - 2 * pad) / bh);
    view.ox = (view.w - bw * view.scale) / 2; view.oy = (view.h - bh * view.scale) / 2;
    draw();
  }

  // ---- playback ----
  function setTime(v) {
    v = Number(v);
    if (!isFinite(v)) return t;
    t = Math.max(0, Math.min(duration, v));
    slider.value = String(t);
    draw();
    return t;
  }
  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) setTime(t + (now - lastFrame) / 1000 * parseFloat(speedSelect.value));
    lastFrame = now;
    if (t >= duration) { pause(); return; }
    requestAnimationFrame(frame);
  }
  function play() {
    if (duration <= 0) return;
    if (t >= duration) setTime(0);
    playing = true; lastFrame = null; playButton.innerHTML = '&#10074;&#10074; Pause';
    requestAnimationFrame(frame);
  }
  function pause() { playing = false; playButton.innerHTML = '&#9654; Play'; }
  playButton.addEventListener('click', () => playing ? pause() : play());
  slider.addEventListener('input', () => { pause(); setTime(parseFloat(slider.value)); });
  document.addEventListener('keydown', e => { if (e.key === ' ' && e.target.tagName !== 'SELECT') { e.preventDefault(); playing ? pause() : play(); } });
  window.addEventListener('resize', resize);

  // ---- panel ----
  function fillPanel() {
    const M = D.metrics;
    document.getElementById('title').textContent = D.name + ' \u2014 replay';
    document.getElementById('subtitle').textContent = 'global ' + M.global_planner + ', local ' + M.local_planner + ', seed ' + M.seed + (D.description ? ' \u00b7 ' + D.description : '');
    slider.max = String(duration);
    const rows = M.rows ? M.rows : [  // [name, value, flagged]; a fleet's page brings its own
      ['goal', M.reached_goal ? 'reached' : 'not reached', !M.reached_goal],
      ['sailing time', fmt(M.sailing_time, 1) + ' s'], ['distance sailed', fmt(M.path_length, 1) + ' m'],
      ['collisions', String(M.collisions), M.collisions > 0],
      ['replans', String(M.replans)],
      ['compute time', fmt(M.compute_time, 2) + ' s (global ' + fmt(M.global_compute_time, 2) + ', local ' + fmt(M.local_compute_time, 2) + ')']];
    if (!M.rows) (M.closest_ship_distance || []).forEach(c => rows.push(['closest to ' + c[0], fmt(c[1], 1) + ' m']));
    if (M.message) rows.push(['note', M.message]);
    const table = document.getElementById('metrics');
    rows.forEach(r => {
      const tr = document.createElement('tr'), a = document.createElement('td'), b = document.createElement('td');
      a.textContent = r[0]; b.textContent = r[1]; if (r[2]) b.className = 'bad';
      tr.append(a, b); table.append(tr);
    });
    const list = document.getElementById('encounters');
    if (D.encounters.length === 0) list.textContent = 'none';
    D.encounters.forEach(e => {
      const li = document.createElement('li');
      li.dataset.t = e.t_cpa === null ? 'NaN' : String(e.t_cpa);
      li.textContent = (e.vessel ? e.vessel + ' / ' : '') + e.ship + ' \u00b7 ' + e.type + ' \u00b7 CPA ' + fmt(e.cpa, 1) + ' m @ ' + fmt(e.t_cpa, 1) + ' s' + (e.side ? ' \u00b7 passed ' + e.side : '');
      if (!e.compliant) { const b = document.createElement('span'); b.className = 'bad'; b.textContent = ' \u2716 ' + (e.reason || 'not compliant'); li.append(b); }
      li.addEventListener('click', () => { pause(); setTime(e.t_cpa); });
      list.append(li);
    });
    const key = document.getElementById('key');
    const item = (style, text) => { const li = document.createElement('li'), s = document.createElement('span'); s.className = 'sw'; s.style.cssText = style; li.append(s, document.createTextNode(text)); key.append(li); };
    if (D.fleet) D.fleet.forEach(v => item('border-top: 5px solid ' + v.colour, v.name + ': track, hull, planned voyage (dashed), targets numbered in its order'));
    else item('border-top: 6px solid ' + css(ramp(PLASMA, 0.6)), 'own track (colour: speed over ground)');
    item('border-top: 3px solid #eda100', 'threat ship (hull triangle, wake)');
    item('border-top: 2px dashed rgba(13,38,140,0.7)', 'global path (fainter: replans)');
    item('border-top: 2px dashed #000', 'closest point of approach');
    item('height: 12px; background: ' + D.palette.island + '; border: 1px solid #594729', 'island');
    item('border-top: 2px dashed #594729', D.inflated_label || 'inflated outline (eq. 2)');
    item('height: 12px; border: 2px dashed #d91a1a; border-radius: 50%; width: 12px; margin: 0 11px', 'goal tolerance');
    const bars = document.getElementById('bars');
    const bar = (title, stops, max, alpha) => {
      const div = document.createElement('div'); div.style.marginTop = '8px';
      const t0 = document.createElement('div'); t0.textContent = title; div.append(t0);
      const g = document.createElement('div'); g.className = 'bar';
      g.style.background = 'linear-gradient(to right,' + stops.map(s => css(s, alpha)).join(',') + '), #fff';
      div.append(g);
      const ticks = document.createElement('div'); ticks.className = 'ticks';
      for (let k = 0; k <= 4; k++) { const s = document.createElement('span'); s.textContent = fmt(max * k / 4, max < 4 ? 2 : 1); ticks.append(s); }
      div.append(ticks); bars.append(div);
    };
    if (!D.fleet) bar('own speed over ground (m/s)', PLASMA, D.sog_max, 1);
    if (D.current) bar('current speed (m/s)', VIRIDIS, D.current.vmax, D.palette.current_alpha);
    else { const p = document.createElement('div'); p.textContent = 'calm water (no current)'; bars.append(p); }
  }

  fillPanel();
  resize();
  window.replay = {
    duration: duration,
    setTime: setTime,
    time: () => t,
    play: play,
    pause: pause,
    playing: () => playing,
    /** Own ship's position in canvas CSS pixels at the time shown, or null without a trajectory. */
    ownPosition: () => { const o = ownAt(t); if (!o) return null; const p = px([o.x, o.y]); return { x: p[0], y: p[1] }; },
    /** World (m) -> canvas CSS pixels. */
    toPixel: (x, y) => { const p = px([x, y]); return { x: p[0], y: p[1] }; },
  };
})();
</script>
</body>
</html>
)usvplan";

}  // namespace usvplan::replay

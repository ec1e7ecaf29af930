// SPDX-License-Identifier: BSD-3-Clause
// The style and script of the HTML viewer (private to src/render). The script reads the JSON in #data (see
// HtmlViewer.cpp for its fields) and mirrors the model's interpolation: PairTrajectory::poseAt (the stick
// centre on a line, the heading along the shorter arc wrapped into [-pi, pi), the centre distance linear) and
// ObstacleMotion::displacementAt (linear; waypoints with loop, pingpong or stop).
#pragma once

namespace twinmcs::detail
{
    inline constexpr const char *kViewerStyle = R"css(
body { font: 14px sans-serif; color: #222; margin: 16px; }
h1 { font-size: 18px; margin: 0 0 8px 0; }
#controls { margin: 8px 0; display: flex; gap: 10px; align-items: center; }
#time { width: 480px; }
canvas { border: 1px solid #ccc; display: block; }
table { border-collapse: collapse; margin-top: 10px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }
th:first-child, td:first-child { text-align: left; }
.swatch { display: inline-block; width: 10px; height: 10px; margin-right: 6px; }
#state { display: none; }
)css";

    inline constexpr const char *kViewerScript = R"js(
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('data').textContent);
  const canvas = document.getElementById('world');
  const ctx = canvas.getContext('2d');
  const slider = document.getElementById('time');
  const clock = document.getElementById('clock');
  const button = document.getElementById('play');
  const speedBox = document.getElementById('speed');
  const stateBox = document.getElementById('state');
  const PI = Math.PI;

  function wrap(a) {
    const n = Math.round(a / (2 * PI));
    a = a - 2 * PI * n;
    if (a < -PI) a += 2 * PI;
    return a >= PI ? a - 2 * PI : a;
  }
  function headingDelta(from, to) {
    from = wrap(from); to = wrap(to);
    let d = to - from;
    if (Math.abs(d) > PI) d = d > 0 ? d - 2 * PI : d + 2 * PI;
    return d;
  }
  function poseOf(w) {
    const dx = w[3] - w[1], dy = w[4] - w[2];
    return { c: [(w[1] + w[3]) / 2, (w[2] + w[4]) / 2], h: Math.atan2(dy, dx), s: Math.hypot(dx, dy) };
  }
  function poseAt(ws, t) {
    if (t <= ws[0][0]) return poseOf(ws[0]);
    if (t >= ws[ws.length - 1][0]) return poseOf(ws[ws.length - 1]);
    let k = 1;
    while (ws[k][0] <= t) k++;
    const a = poseOf(ws[k - 1]), b = poseOf(ws[k]);
    const u = (t - ws[k - 1][0]) / (ws[k][0] - ws[k - 1][0]);
    return { c: [a.c[0] + u * (b.c[0] - a.c[0]), a.c[1] + u * (b.c[1] - a.c[1])],
             h: wrap(a.h + u * headingDelta(a.h, b.h)), s: a.s + u * (b.s - a.s) };
  }
  function robots(p) {
    const ax = Math.cos(p.h), ay = Math.sin(p.h), r = 0.5 * p.s;
    return [[p.c[0] - r * ax, p.c[1] - r * ay], [p.c[0] + r * ax, p.c[1] + r * ay]];
  }
  for (const o of data.obstacles) {
    const m = o.motion;
    if (m.type === 'waypoints') {
      m.cumulative = [0];
      for (let k = 1; k < m.points.length; k++)
        m.cumulative.push(m.cumulative[k - 1] + Math.hypot(m.points[k][0] - m.points[k - 1][0],
                                                            m.points[k][1] - m.points[k - 1][1]));
    }
  }
  function displacement(m, t) {
    t = Math.max(t, 0);
    if (m.type === 'static') return [0, 0];
    if (m.type === 'linear') return [m.velocity[0] * t, m.velocity[1] * t];
    const total = m.cumulative[m.cumulative.length - 1];
    let s = m.speed * t;
    if (m.cycle === 'loop') s = s % total;
    else if (m.cycle === 'pingpong') { s = s % (2 * total); if (s > total) s = 2 * total - s; }
    else s = Math.min(s, total);
    let k = 1;
    while (k < m.cumulative.length - 1 && m.cumulative[k] <= s) k++;
    const length = m.cumulative[k] - m.cumulative[k - 1];
    const u = length > 0 ? (s - m.cumulative[k - 1]) / length : 0;
    const p = m.points, a = p[k - 1], b = p[k];
    return [a[0] + u * (b[0] - a[0]) - p[0][0], a[1] + u * (b[1] - a[1]) - p[0][1]];
  }

  const b = data.bounds, margin = 10;
  const scale = Math.min(900 / (b[2] - b[0]), 640 / (b[3] - b[1]));
  canvas.width = Math.round((b[2] - b[0]) * scale) + 2 * margin;
  canvas.height = Math.round((b[3] - b[1]) * scale) + 2 * margin;
  function toWorld() { ctx.setTransform(scale, 0, 0, -scale, margin - b[0] * scale, margin + b[3] * scale); }

  function obstacle(o, d) {
    ctx.beginPath();
    if (o.type === 'circle') ctx.arc(o.c[0] + d[0], o.c[1] + d[1], o.r, 0, 2 * PI);
    else for (let k = 0; k < o.points.length; k++)
      (k ? ctx.lineTo : ctx.moveTo).call(ctx, o.points[k][0] + d[0], o.points[k][1] + d[1]);
    ctx.closePath();
    ctx.fill();
  }
  // A pair's robots and stick, filled with `fill`; the robots outlined in the pair's colour.
  function pairAt(pair, ij, fill) {
    ctx.strokeStyle = fill; ctx.fillStyle = fill;
    ctx.lineWidth = data.stick.width; ctx.lineCap = 'butt';
    ctx.beginPath(); ctx.moveTo(ij[0][0], ij[0][1]); ctx.lineTo(ij[1][0], ij[1][1]); ctx.stroke();
    ctx.strokeStyle = pair.colour; ctx.lineWidth = 1.5 / scale;
    for (const p of ij) {
      ctx.beginPath(); ctx.arc(p[0], p[1], data.robot.radius, 0, 2 * PI); ctx.fill(); ctx.stroke();
    }
  }

  let t = 0, playing = false, frames = 0, last = 0, stopAt = Infinity;
  function draw() {
    toWorld();
    ctx.fillStyle = '#fff';
    ctx.fillRect(b[0], b[1], b[2] - b[0], b[3] - b[1]);
    ctx.strokeStyle = '#ccc'; ctx.lineWidth = 2 / scale;
    ctx.strokeRect(b[0], b[1], b[2] - b[0], b[3] - b[1]);
    const shifts = [];
    for (const o of data.obstacles) {
      if (o.motion.type === 'waypoints') {
        ctx.strokeStyle = '#aaa'; ctx.lineWidth = 1 / scale; ctx.beginPath();
        o.motion.points.forEach((p, k) => (k ? ctx.lineTo : ctx.moveTo).call(ctx, p[0], p[1]));
        ctx.stroke();
      }
      const d = displacement(o.motion, t);
      shifts.push(d);
      ctx.fillStyle = '#555';
      obstacle(o, d);
    }
    const drawn = [];
    for (const pair of data.pairs) {
      ctx.strokeStyle = pair.colour; ctx.lineWidth = 1.5 / scale; ctx.globalAlpha = 0.7;
      ctx.beginPath();
      pair.waypoints.forEach((w, k) => (k ? ctx.lineTo : ctx.moveTo).call(ctx, (w[1] + w[3]) / 2, (w[2] + w[4]) / 2));
      ctx.stroke();
      ctx.globalAlpha = 1;
      if (pair.start) pairAt(pair, pair.start, '#fff');
      if (pair.goal) pairAt(pair, pair.goal, pair.light);
      const ij = robots(poseAt(pair.waypoints, t));
      pairAt(pair, ij, pair.colour);
      drawn.push({ name: pair.name, i: ij[0], j: ij[1] });
    }
    frames++;
    slider.value = t;
    clock.textContent = t.toFixed(2) + ' s';
    button.textContent = playing ? 'Pause' : 'Play';
    stateBox.textContent = JSON.stringify({ t: t, frames: frames, playing: playing, pairs: drawn, obstacles: shifts });
  }
  function tick() {
    if (!playing) return;
    const now = performance.now();
    t += (now - last) / 1000 * Number(speedBox.value);
    last = now;
    if (t >= stopAt) { t = stopAt; playing = false; }
    if (t >= data.duration) { t = data.duration; playing = false; }
    draw();
  }
  function play(on) {
    playing = on;
    if (on && t >= data.duration) t = 0;
    last = performance.now();
    draw();
  }
  button.addEventListener('click', () => play(!playing));
  slider.addEventListener('input', () => { t = Number(slider.value); draw(); });
  slider.max = data.duration;
  const query = new URLSearchParams(window.location.search);
  if (query.has('t')) t = Math.min(Math.max(Number(query.get('t')) || 0, 0), data.duration);
  if (query.has('speed')) {
    const option = document.createElement('option');
    option.value = option.textContent = String(Number(query.get('speed')) || 1);
    speedBox.appendChild(option);
    speedBox.value = option.value;
  }
  if (query.has('stop')) stopAt = Number(query.get('stop'));
  setInterval(tick, 16);
  play(query.get('play') === '1');
})();
)js";
}  // namespace twinmcs::detail

// The race report: reads the embedded race data and draws the replay (canvas) and the plots (uPlot).
// Everything is offline; the data format is written by src/io/race_report.cc.
(function () {
  "use strict";
  const data = JSON.parse(document.getElementById("race-data").textContent);
  const LANE_COLORS = ["#80868b", "#e8710a", "#188038", "#a142f4", "#1a73e8", "#a142f4", "#a142f4", "#a142f4"];
  const LINE_COLORS = { outer: "#e8710a", center: "#188038", inner: "#1a73e8", optimized: "#8e24aa" };
  const TRACK_COLOR = "#00897b";  // the tracker's cars

  // ---- score ----
  document.getElementById("title").textContent = "slipstream race report: " + data.meta.scenario;
  document.getElementById("subtitle").textContent =
    `${data.meta.strategy} strategy, ${data.meta.controller} controller, ${data.meta.lidar} LiDAR, perception latency ${data.meta.latency}` +
    (data.meta.interrupted ? " (interrupted)" : "");
  const score = document.getElementById("score");
  for (const [label, value] of data.scoreRows) {
    const row = score.insertRow();
    const th = document.createElement("th");
    th.textContent = label;
    row.appendChild(th);
    row.insertCell().textContent = value;
  }

  // ---- geometry helpers ----
  const allX = data.track.left.x.concat(data.track.right.x);
  const allY = data.track.left.y.concat(data.track.right.y);
  const bounds = { minX: Math.min(...allX), maxX: Math.max(...allX), minY: Math.min(...allY), maxY: Math.max(...allY) };
  function view(canvas, cx, cy, halfSpan) {
    const s = canvas.width / (2 * halfSpan);
    return { tx: (x) => (x - cx) * s + canvas.width / 2, ty: (y) => canvas.height / 2 - (y - cy) * s, scale: s };
  }
  function fullView(canvas) {
    const half = 0.52 * Math.max(bounds.maxX - bounds.minX, bounds.maxY - bounds.minY);
    return view(canvas, 0.5 * (bounds.minX + bounds.maxX), 0.5 * (bounds.minY + bounds.maxY), half);
  }
  function polyline(ctx, v, xs, ys, color, width, closed) {
    ctx.beginPath();
    for (let i = 0; i < xs.length; ++i) {
      const px = v.tx(xs[i]), py = v.ty(ys[i]);
      if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    }
    if (closed) ctx.closePath();
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.stroke();
  }
  function speedColor(v, vmax) {
    const u = Math.max(0, Math.min(1, v / vmax));
    return `hsl(${Math.round(240 * (1 - u))}, 85%, 45%)`;  // blue (slow) → red (fast)
  }
  // Index of the last sample at or before t (times ascending).
  function indexAt(times, t) {
    let lo = 0, hi = times.length - 1;
    if (hi < 0 || t < times[0]) return -1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function drawCar(ctx, v, x, y, yaw, length, width, color, outline) {
    ctx.save();
    ctx.translate(v.tx(x), v.ty(y));
    ctx.rotate(-yaw);
    const l = Math.max(length * v.scale, 8), w = Math.max(width * v.scale, 5);
    if (outline) {
      ctx.strokeStyle = color;
      ctx.lineWidth = 2;
      ctx.strokeRect(-l / 2, -w / 2, l, w);
    } else {
      ctx.fillStyle = color;
      ctx.fillRect(-l / 2, -w / 2, l, w);
    }
    ctx.restore();
  }

  // A scan's points: base64 of little-endian int16 triplets (dx, dy in decimetres from the ego, lane mask).
  function unpackPoints(b64) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return new Int16Array(bytes.buffer, 0, bytes.length >> 1);
  }

  const mapCanvas = document.getElementById("map");
  const closeCanvas = document.getElementById("closeup");
  const vmax = Math.max(1, ...data.ego.v);
  document.getElementById("speed-legend").textContent = `blue 0 → red ${vmax.toFixed(1)} m/s`;

  // The static layer of the full map, drawn once.
  const background = document.createElement("canvas");
  background.width = mapCanvas.width;
  background.height = mapCanvas.height;
  function drawTrack(ctx, v) {
    polyline(ctx, v, data.track.left.x, data.track.left.y, "#5f6368", 1.5, true);
    polyline(ctx, v, data.track.right.x, data.track.right.y, "#5f6368", 1.5, true);
    for (const line of data.track.lines) {
      polyline(ctx, v, line.x, line.y, LINE_COLORS[line.name] || "#999", line.name === "optimized" ? 1.5 : 0.6, true);
    }
  }
  {
    const ctx = background.getContext("2d");
    const v = fullView(background);
    drawTrack(ctx, v);
    const ego = data.ego;
    ctx.lineWidth = 3;
    for (let i = 1; i < ego.x.length; ++i) {
      ctx.beginPath();
      ctx.moveTo(v.tx(ego.x[i - 1]), v.ty(ego.y[i - 1]));
      ctx.lineTo(v.tx(ego.x[i]), v.ty(ego.y[i]));
      ctx.strokeStyle = speedColor(ego.v[i], vmax);
      ctx.stroke();
    }
  }

  const carColors = data.cars.names.map((n, i) => (i === 0 ? "#d93025" : "#3c4043"));
  let current = { t: 0, cars: [] };

  function render(t) {
    const cars = data.cars;
    const k = Math.max(0, indexAt(cars.t, t));
    current = { t, cars: cars.names.map((name, i) => ({ name, x: cars.x[i][k], y: cars.y[i][k], yaw: cars.yaw[i][k] })) };
    // Full map.
    const ctx = mapCanvas.getContext("2d");
    ctx.clearRect(0, 0, mapCanvas.width, mapCanvas.height);
    ctx.drawImage(background, 0, 0);
    const v = fullView(mapCanvas);
    current.cars.forEach((c, i) => drawCar(ctx, v, c.x, c.y, c.yaw, cars.length[i], cars.width[i], carColors[i]));
    // Close-up around the ego (or the whole track when not following).
    const c2 = closeCanvas.getContext("2d");
    c2.clearRect(0, 0, closeCanvas.width, closeCanvas.height);
    const ego = current.cars[0];
    const follow = document.getElementById("follow").checked;
    const vc = follow ? view(closeCanvas, ego.x + 30 * Math.cos(ego.yaw), ego.y + 30 * Math.sin(ego.yaw), 45) : fullView(closeCanvas);
    drawTrack(c2, vc);
    const s = indexAt(data.scans.t, t);
    const info = document.getElementById("scan-info");
    if (s >= 0) {
      const scan = data.scans.points[s];
      const p = unpackPoints(scan.p);
      for (let i = 0; i + 2 < p.length; i += 3) {
        c2.fillStyle = LANE_COLORS[p[i + 2]] || "#80868b";
        c2.fillRect(vc.tx(scan.x + p[i] / 10) - 1.5, vc.ty(scan.y + p[i + 1] / 10) - 1.5, 3, 3);
      }
      const sc = data.scans;
      info.textContent = `scan at ${sc.t[s].toFixed(1)} s: points outer ${sc.outer[s]}, center ${sc.center[s]}, inner ${sc.inner[s]}; ` +
        `selected ${data.lanes[sc.selected[s]]} (${sc.reason[s]}), effective ${data.lanes[sc.effective[s]]}`;
    } else {
      info.textContent = "no scan yet";
    }
    // Outlines, so that the points on the cars stay visible.
    current.cars.forEach((c, i) => drawCar(c2, vc, c.x, c.y, c.yaw, cars.length[i], cars.width[i], carColors[i], true));
    // The tracker's cars (lanes.method tracks): box, id and the predicted path.
    current.tracks = [];
    if (data.tracks) {
      const k = indexAt(data.tracks.t, t);
      current.tracks = k >= 0 ? data.tracks.cars[k] : [];
      c2.font = "12px sans-serif";
      for (const tr of current.tracks) {
        drawCar(c2, vc, tr.x, tr.y, tr.yaw, 4.9, 1.9, TRACK_COLOR, true);
        polyline(c2, vc, [tr.x, ...tr.px], [tr.y, ...tr.py], TRACK_COLOR, 1.5, false);
        c2.fillStyle = TRACK_COLOR;
        c2.fillText(`#${tr.id} ${tr.v.toFixed(1)} m/s`, vc.tx(tr.x) + 8, vc.ty(tr.y) - 8);
      }
    }
    document.getElementById("clock").textContent = t.toFixed(1) + " s";
    mapCanvas.dataset.time = t.toFixed(2);
  }

  const scrubber = document.getElementById("scrubber");
  const tEnd = data.cars.t.length ? data.cars.t[data.cars.t.length - 1] : 0;
  scrubber.max = String(tEnd);
  scrubber.addEventListener("input", () => render(parseFloat(scrubber.value)));
  document.getElementById("follow").addEventListener("change", () => render(parseFloat(scrubber.value)));
  let timer = null;
  document.getElementById("play").addEventListener("click", (e) => {
    if (timer) { clearInterval(timer); timer = null; e.target.textContent = "Play"; return; }
    e.target.textContent = "Pause";
    timer = setInterval(() => {
      let t = parseFloat(scrubber.value) + 0.5;
      if (t > tEnd) t = 0;
      scrubber.value = String(t);
      render(t);
    }, 50);
  });
  render(0);

  // ---- plots ----
  const width = () => Math.min(1280, document.getElementById("plots").clientWidth || 1280);
  const plots = [];
  function plot(id, opts, series) {
    const u = new uPlot(Object.assign({ width: width(), height: 240, cursor: { sync: { key: opts.syncKey || "none" } } }, opts), series, document.getElementById(id));
    plots.push(u);
    return u;
  }
  const e = data.ego;
  plot("plot-speed", {
    scales: { x: { time: false } },
    axes: [{ label: "distance along the track from the start, m" }, { label: "speed, m/s" }],
    series: [{ label: "distance" }, { label: "actual", stroke: "#d93025", width: 1.5 }, { label: "planned", stroke: "#1a73e8", width: 1, dash: [4, 3] }],
  }, [e.s, e.v, e.planned]);
  plot("plot-lateral", {
    syncKey: "t",
    scales: { x: { time: false } },
    axes: [{ label: "race time, s" }, { label: "lateral error, m" }],
    series: [{ label: "t" }, { label: "to the trajectory (left +)", stroke: "#8e24aa", width: 1.2 }],
  }, [e.t, e.latErr]);
  const sc = data.scans;
  plot("plot-lanes", {
    syncKey: "t",
    scales: { x: { time: false }, lane: { range: [-0.5, 3.5] } },
    axes: [{ label: "race time, s" }, { label: "points per lane" },
      { scale: "lane", side: 1, size: 80, grid: { show: false }, values: (u, ticks) => ticks.map((v) => (Number.isInteger(v) ? data.lanes[v] || "" : "")), incrs: [1] }],
    series: [{ label: "t" },
      { label: "outer points", stroke: LINE_COLORS.outer, width: 1 },
      { label: "center points", stroke: LINE_COLORS.center, width: 1 },
      { label: "inner points", stroke: LINE_COLORS.inner, width: 1 },
      { label: "selected lane", stroke: "#202124", width: 2, scale: "lane", paths: uPlot.paths.stepped({ align: 1 }) }],
  }, [sc.t, sc.outer, sc.center, sc.inner, sc.selected]);
  const c = data.control;
  plot("plot-latency", {
    syncKey: "t",
    scales: { x: { time: false }, us: {} },
    axes: [{ label: "race time, s" }, { label: "MPC compute, µs", scale: "us" }],
    series: [{ label: "t" }, { label: "controller compute (µs)", stroke: "#e37400", width: 1, scale: "us" }],
  }, [c.t, c.computeUs]);
  plot("plot-latency", {
    syncKey: "t",
    scales: { x: { time: false } },
    axes: [{ label: "race time, s" }, { label: "perception, ms" }],
    series: [{ label: "t" }, { label: "perception compute (ms)", stroke: "#188038", width: 1 }, { label: "delivered after (ms)", stroke: "#5f6368", width: 1, dash: [3, 3] }],
  }, [sc.t, sc.perceptionMs, sc.latencyMs]);
  // Each NPC's true speed against the speed of the track on it (the nearest within 3 m at the
  // same scan), when the race tracked.
  if (data.tracks) {
    document.getElementById("npc-speed-section").hidden = false;
    const cars = data.cars;
    const series = [{ label: "t" }], columns = [cars.t];
    const palette = ["#1a73e8", "#188038", "#e37400", "#8e24aa", "#d01884", "#007b83", "#5f6368"];
    for (let i = 1; i < cars.names.length; ++i) {
      const color = palette[(i - 1) % palette.length];
      const tracked = cars.t.map((tc, j) => {
        const k = indexAt(data.tracks.t, tc);
        if (k < 0 || tc - data.tracks.t[k] > 0.15) return null;
        let best = null, bestD = 3;
        for (const tr of data.tracks.cars[k]) {
          const d = Math.hypot(tr.x - cars.x[i][j], tr.y - cars.y[i][j]);
          if (d < bestD) { bestD = d; best = tr.v; }
        }
        return best;
      });
      series.push({ label: `${cars.names[i]} true`, stroke: color, width: 1.2 });
      series.push({ label: `${cars.names[i]} tracked`, stroke: color, width: 1, dash: [4, 3] });
      columns.push(cars.v[i], tracked);
    }
    plot("plot-npc-speed", {
      syncKey: "t",
      scales: { x: { time: false } },
      axes: [{ label: "race time, s" }, { label: "speed, m/s" }],
      series,
    }, columns);
  }
  window.addEventListener("resize", () => plots.forEach((u) => u.setSize({ width: width(), height: 240 })));

  // For tests and the console: where every car is at the scrubber's time.
  window.slipstreamReport = { render, state: () => current, plots: () => plots.length };
})();

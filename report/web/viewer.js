// The report's viewer (inlined into report.html by `mpcb report`): Table II, the computation-time
// figure and the replay of the embedded drives. Data: <script id="mpcb-data">, in the shape
// report/report.cpp writes ({title, generated, results_dir, summary, drives: [{id, scenario, seed,
// outcome, reason, file, log}]}, log as in docs/results-format.md). No network, no build step.
(function () {
  "use strict";

  const COLORS = { ego: "#d62728", pv: "#1f6fd1", cv: "#8e3fbf", ped: "#1f9d3a", obs: "#f07f0e" };
  const ROAD = "#b9bcbf", GROUND = "#e6ece0", MARK = "#ffffff";
  const CONTROL_PERIOD_MS = 10;

  const data = JSON.parse(document.getElementById("mpcb-data").textContent);
  const summary = data.summary;
  const ORDER = ["AL", "OA", "TI", "SD"];  // the paper's order; other scenarios follow by name
  const rank = (n) => (ORDER.includes(n) ? ORDER.indexOf(n) : ORDER.length);
  const scenarioNames = Object.keys(summary.scenarios).sort((a, b) => rank(a) - rank(b) || a.localeCompare(b));
  const $ = (id) => document.getElementById(id);

  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === "text") e.textContent = v;
      else if (k === "class") e.className = v;
      else if (k.startsWith("data-")) e.setAttribute(k, v);
      else e[k] = v;
    }
    for (const c of children || []) e.appendChild(typeof c === "string" ? document.createTextNode(c) : c);
    return e;
  }
  const fmt = (x, d) => (x === null || x === undefined || !Number.isFinite(x) ? "NaN" : x.toFixed(d));
  const pct = (r) => String(+(100 * r).toFixed(1));
  const ms = (x) => (x >= 1 ? x.toFixed(2) : x >= 0.1 ? x.toFixed(3) : x.toPrecision(2));

  // ------------------------------------------------------------------ header and Table II
  $("title").textContent = data.title;
  $("meta").textContent =
    `Results DIR ${data.results_dir} · machine: ${summary.machine ?? "?"} · build: ${summary.build ?? "?"}` +
    ` · base seed ${summary.base_seed ?? "?"} · configuration ${summary.configuration_hash ?? "not recorded"}` +
    ` · report written ${data.generated}`;
  $("footer").textContent = "mpc-builder · report written by `mpcb report` · plotting by plotly.js (bundled)";

  function buildTable() {
    const rows = [
      ["Drives", "drives", (s) => String(s.drives)],
      ["Successes", "successes", (s) => String(s.successes)],
      ["Success rate [%]", "success_rate", (s) => pct(s.success_rate), (s) => (s.success_rate >= 0.9 ? "ok" : s.success_rate < 0.8 ? "bad" : "")],
      // Computed by `mpcb report` (report::wilson_interval, as mpcb run and mpcb compare print it).
      ["&nbsp;&nbsp;95 % interval (Wilson) [%]", "success_interval", (s, name) => data.success_intervals[name].map(pct).join(" – ")],
      ["No. of used MPC primitives", "primitives_used", (s) => String(s.primitives_used.length)],
      ["&nbsp;&nbsp;which", "primitives_list", (s) => s.primitives_used.join(", "), () => "list"],
      ["No. of sets of generated MPCs", "mpc_sets", (s) => String(s.mpc_sets.length)],
      ["&nbsp;&nbsp;which", "mpc_sets_list", null, () => "list"],
      ["Failures", "failures", (s) => String(s.failures.length), (s) => (s.failures.length ? "bad" : "")],
      ["&nbsp;&nbsp;a safe plan existed (of those checked)", "safe_plan", (s) =>
        s.safe_plan ? `${s.safe_plan.existed} (of ${s.safe_plan.checked})` : "–",
        (s) => (s.safe_plan && s.safe_plan.existed ? "warn" : "")],
      ["Cycles on the fallback (drives / longest stretch)", "fallback", (s) =>
        s.fallback ? `${s.fallback.cycles} (${s.fallback.drives} / ${s.fallback.longest_cycles})` : "–",
        (s) => (s.fallback && s.fallback.cycles ? "warn" : "")],
      ["Build time mean / p99 / max [ms]", "build_ms", (s) => `${ms(s.build_ms.mean)} / ${ms(s.build_ms.p99)} / ${ms(s.build_ms.max)}`],
      ["Solve time mean / p99 / max [ms]", "solve_ms", (s) => `${ms(s.solve_ms.mean)} / ${ms(s.solve_ms.p99)} / ${ms(s.solve_ms.max)}`],
      ["Cycle time mean / p99 / max [ms]", "cycle_ms", (s) => `${ms(s.cycle_ms.mean)} / ${ms(s.cycle_ms.p99)} / ${ms(s.cycle_ms.max)}`,
        (s) => (s.cycle_ms.max > CONTROL_PERIOD_MS ? "bad" : "")],
      ["Solver work per cycle mean / p99 / max [evaluations]", "work_per_cycle", (s) =>
        s.work_per_cycle ? `${s.work_per_cycle.mean.toFixed(2)} / ${s.work_per_cycle.p99} / ${s.work_per_cycle.max}` : "–"],
      ["State dimension range", "nx_range", (s) => {
        const nx = s.by_state_dim.map((b) => b.nx);
        return nx.length ? `${Math.min(...nx)} – ${Math.max(...nx)}` : "–";
      }],
    ];
    const table = el("table", { id: "table-ii-table" });
    const head = el("tr", {}, [el("th", { class: "rowhead", text: "Scenario" })]);
    for (const name of scenarioNames) head.appendChild(el("th", { text: name, "data-sc": name }));
    table.appendChild(head);
    for (const [label, field, value, cls] of rows) {
      const tr = el("tr", {}, [el("td", { class: "rowhead", innerHTML: label })]);
      for (const name of scenarioNames) {
        const s = summary.scenarios[name];
        const td = el("td", { "data-sc": name, "data-field": field, class: cls ? cls(s) : "" });
        if (field === "mpc_sets_list") {
          const det = el("details", {}, [el("summary", { text: `${s.mpc_sets.length} sets` })]);
          for (const set of s.mpc_sets) det.appendChild(el("div", { class: "mono", text: set }));
          td.appendChild(det);
        } else td.textContent = value(s, name);
        tr.appendChild(td);
      }
      table.appendChild(tr);
    }
    $("table-ii").appendChild(table);

    const embedded = new Set(data.drives.map((d) => d.id));
    const failures = [];
    for (const name of scenarioNames)
      for (const f of summary.scenarios[name].failures) failures.push([name, f]);
    if (!failures.length) {
      $("failures").appendChild(el("p", { text: "No failures in this run." }));
      return;
    }
    const ft = el("table", { id: "failures-table" }, [
      el("tr", {}, ["Scenario", "Seed", "Reason", "What happened", "Safe plan", "Replay"].map((h) => el("th", { text: h }))),
    ]);
    for (const [name, f] of failures) {
      const id = `${name}_${f.seed}`;
      const watch = embedded.has(id)
        ? el("button", { class: "watch", type: "button", text: "watch", onclick: () => { selectDrive(id); $("replay").scrollIntoView(); } })
        : el("span", { class: "note", text: "not embedded" });
      ft.appendChild(el("tr", { "data-failure": id }, [
        el("td", { class: "rowhead", text: name }), el("td", { text: String(f.seed), "data-field": "seed" }),
        el("td", { text: f.reason, "data-field": "reason", class: "mono" }),
        el("td", { text: f.explanation || "", "data-field": "explanation" }),
        el("td", { text: !f.safe_plan ? "–" : f.safe_plan.exists ? "existed" : "none found", "data-field": "safe_plan",
                   class: f.safe_plan && f.safe_plan.exists ? "warn" : "" }),
        el("td", {}, [watch]),
      ]));
    }
    $("failures").appendChild(ft);
  }

  // One row per set-up (the baseline's, then the run's), one column per scenario of either: the
  // success rate with successes / drives; below, the configuration keys in which they differ.
  function buildSetups() {
    const rows = [];
    if (data.baseline) rows.push(["baseline", data.baseline.label, data.baseline.summary]);
    rows.push(["ours", data.label ?? "ours", summary]);
    const names = [...new Set(rows.flatMap(([, , s]) => Object.keys(s.scenarios)))]
      .sort((a, b) => rank(a) - rank(b) || a.localeCompare(b));
    const table = el("table", { id: "setups-table" });
    table.appendChild(el("tr", {}, [el("th", { class: "rowhead", text: "Set-up" }),
      ...names.map((n) => el("th", { text: n })), el("th", { text: "Configuration" })]));
    for (const [id, label, s] of rows) {
      const tr = el("tr", { "data-setup": id }, [el("td", { class: "rowhead", text: label, "data-field": "label" })]);
      for (const n of names) {
        const sc = s.scenarios[n];
        tr.appendChild(el("td", { "data-sc": n, "data-field": "success_rate", class: sc ? (sc.success_rate >= 0.9 ? "ok" : sc.success_rate < 0.8 ? "bad" : "") : "",
          text: sc ? `${pct(sc.success_rate)} % (${sc.successes}/${sc.drives})` : "–" }));
      }
      tr.appendChild(el("td", { class: "mono", "data-field": "configuration_hash", text: s.configuration_hash ?? "not recorded" }));
      table.appendChild(tr);
    }
    $("setups").appendChild(table);
    if (!data.baseline) {
      $("setups").appendChild(el("p", { class: "note", text: "One set-up: `mpcb report DIR --baseline OTHER_DIR` adds a row (make run adds the paper's set-up, gap acceptance off)." }));
      return;
    }
    const diff = data.baseline.differences;
    $("setups").appendChild(el("p", { class: "note", id: "setups-differences",
      text: diff.length
        ? `The configurations differ in ${diff.map((d) => `${d.key} (${show(d.baseline)} in "${data.baseline.label}", ${show(d.ours)} in "${data.label ?? "ours"}")`).join(", ")}. ` +
          `Baseline results: ${data.baseline.results_dir}.`
        : `The configurations are the same (or not recorded). Baseline results: ${data.baseline.results_dir}.` }));
    function show(v) { return v === null || v === undefined ? "absent" : JSON.stringify(v); }
  }

  // ------------------------------------------------------------------ computation time figure
  function timingSeries(names) {
    const by = new Map();  // nx → aggregate over the chosen scenarios
    for (const name of names)
      for (const b of summary.scenarios[name].by_state_dim) {
        const a = by.get(b.nx) || { cycles: 0, bsum: 0, bmax: 0, ssum: 0, smax: 0 };
        a.cycles += b.cycles;
        a.bsum += b.build_mean_ms * b.cycles;
        a.ssum += b.solve_mean_ms * b.cycles;
        a.bmax = Math.max(a.bmax, b.build_max_ms);
        a.smax = Math.max(a.smax, b.solve_max_ms);
        by.set(b.nx, a);
      }
    const nx = [...by.keys()].sort((p, q) => p - q);
    const g = (f) => nx.map((n) => f(by.get(n)));
    return {
      nx, cycles: g((a) => a.cycles),
      buildMean: g((a) => (a.cycles ? a.bsum / a.cycles : 0)), buildMax: g((a) => a.bmax),
      solveMean: g((a) => (a.cycles ? a.ssum / a.cycles : 0)), solveMax: g((a) => a.smax),
    };
  }

  function drawTiming() {
    const choice = $("timing-scenario").value;
    const s = timingSeries(choice === "all" ? scenarioNames : [choice]);
    const hover = "nx %{x}<br>%{y:.3f} ms<br>%{customdata} cycles<extra>%{fullData.name}</extra>";
    const tr = (name, y, color, dash, symbol) => ({
      x: s.nx, y, name, type: "scatter", mode: "lines+markers", customdata: s.cycles, hovertemplate: hover,
      line: { color, dash, width: 2 }, marker: { color, symbol, size: 7 },
    });
    const xs = s.nx.length ? [Math.min(...s.nx) - 2, Math.max(...s.nx) + 2] : [0, 1];
    Plotly.react("fig-time", [
      tr("solve, mean", s.solveMean, "#1f6fd1", "solid", "circle"),
      tr("solve, max", s.solveMax, "#1f6fd1", "dot", "circle-open"),
      tr("build, mean", s.buildMean, "#d9730d", "solid", "square"),
      tr("build, max", s.buildMax, "#d9730d", "dot", "square-open"),
      { x: xs, y: [CONTROL_PERIOD_MS, CONTROL_PERIOD_MS], name: "control period", mode: "lines", hoverinfo: "skip",
        line: { color: "#b42318", dash: "dot", width: 1.5 } },
    ], {
      margin: { l: 64, r: 20, t: 10, b: 48 },
      xaxis: { title: { text: "state dimension n_x" }, zeroline: false },
      yaxis: { title: { text: "time per cycle [ms]" }, type: "log", exponentformat: "power" },
      legend: { orientation: "h", y: 1.08 },
    }, { displaylogo: false, responsive: true });
  }

  // ------------------------------------------------------------------ replay: geometry
  function bounds(log) {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const add = (p) => { x0 = Math.min(x0, p[0]); y0 = Math.min(y0, p[1]); x1 = Math.max(x1, p[0]); y1 = Math.max(y1, p[1]); };
    for (const poly of log.map.drivable || []) poly.forEach(add);
    for (const lane of log.map.lanes || []) { lane.left.forEach(add); lane.right.forEach(add); }
    if (!Number.isFinite(x0)) for (const f of log.frames) add([f.ego.x, f.ego.y]);
    return { x0, y0, x1, y1 };
  }

  /// Parallel or crossing: a "kind"/"role" field says so if present; else a vehicle is crossing
  /// when the line it drives along, from where it first appears, cuts the ego's reference path at
  /// more than 30° (a crossing or oncoming-turn conflict), parallel otherwise.
  function classify(log) {
    const ref = log.map.reference_path && log.map.reference_path.length >= 2 ? log.map.reference_path
      : log.frames.map((f) => [f.ego.x, f.ego.y]);
    const first = new Map();
    for (const f of log.frames) for (const a of f.agents) if (!first.has(a.id)) first.set(a.id, a);
    const cls = new Map();
    for (const a of log.agents) {
      let c = a.kind === "pedestrian" ? "ped" : a.kind === "obstacle" ? "obs" : "pv";
      if (a.kind === "crossing_vehicle" || a.role === "crossing") c = "cv";
      else if (a.kind === "vehicle" && a.role !== "parallel" && first.has(a.id)) {
        const s = first.get(a.id);
        const d = [Math.cos(s.yaw), Math.sin(s.yaw)], L = 200;
        for (let i = 0; i + 1 < ref.length && c !== "cv"; ++i) {
          const p = ref[i], q = ref[i + 1], e = [q[0] - p[0], q[1] - p[1]];
          const den = d[0] * e[1] - d[1] * e[0];
          const len = Math.hypot(e[0], e[1]);
          if (Math.abs(den) < 1e-9 || len < 1e-9) continue;
          const w = [p[0] - s.x, p[1] - s.y];
          const tr = (w[0] * e[1] - w[1] * e[0]) / den;  // along the agent's heading
          const ts = (w[0] * d[1] - w[1] * d[0]) / den;  // along the segment
          if (tr >= 0 && tr <= L && ts >= 0 && ts <= 1 && Math.abs(den) / len > 0.5) c = "cv";
        }
      }
      cls.set(String(a.id), c);
    }
    return cls;
  }

  /// Lane boundaries that two lanes share are lane dividers (dashed); the others are road edges.
  function boundaries(log) {
    const key = (line) => {
      const a = line[0], b = line[line.length - 1];
      const r = (v) => Math.round(v * 10) / 10;
      const p = [r(a[0]), r(a[1]), r(b[0]), r(b[1])];
      return p[0] < p[2] || (p[0] === p[2] && p[1] <= p[3]) ? p.join() : [p[2], p[3], p[0], p[1]].join();
    };
    const count = new Map();
    const all = [];
    for (const lane of log.map.lanes || []) for (const line of [lane.left, lane.right]) {
      const k = key(line);
      count.set(k, (count.get(k) || 0) + 1);
      all.push([k, line]);
    }
    const seen = new Set(), out = [];
    for (const [k, line] of all) {
      if (seen.has(k)) continue;
      seen.add(k);
      out.push({ line, shared: count.get(k) > 1 });
    }
    return out;
  }

  // ------------------------------------------------------------------ replay: state
  data.drives.sort((a, b) => rank(a.scenario) - rank(b.scenario) || a.scenario.localeCompare(b.scenario));
  const drives = data.drives.map((d) => ({ ...d, cls: classify(d.log), bounds: bounds(d.log), lines: boundaries(d.log),
    agentInfo: new Map(d.log.agents.map((a) => [String(a.id), a])) }));
  const byId = new Map(drives.map((d) => [d.id, d]));
  const state = { drive: null, frame: 0, t: 0, playing: false, speed: 1, lastWall: 0, follow: true, viewWidth: 80,
    pan: [0, 0], timelineT: -1, timelineWall: 0 };
  const canvas = $("scene");
  const ctx = canvas.getContext("2d");

  function frameAt(frames, t) {
    let lo = 0, hi = frames.length - 1;
    if (t <= frames[0].t) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (frames[mid].t <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  // ------------------------------------------------------------------ replay: drawing
  function draw() {
    const d = state.drive;
    if (!d) return;
    const dpr = window.devicePixelRatio || 1;
    const W = canvas.clientWidth, H = canvas.clientHeight;
    if (canvas.width !== Math.round(W * dpr) || canvas.height !== Math.round(H * dpr)) {
      canvas.width = Math.round(W * dpr);
      canvas.height = Math.round(H * dpr);
    }
    const log = d.log, f = log.frames[state.frame];
    const k = W / state.viewWidth;  // px per metre
    let cx, cy;
    if (state.follow) { cx = f.ego.x; cy = f.ego.y; }
    else { cx = 0.5 * (d.bounds.x0 + d.bounds.x1) + state.pan[0]; cy = 0.5 * (d.bounds.y0 + d.bounds.y1) + state.pan[1]; }
    const X = (x) => W / 2 + (x - cx) * k, Y = (y) => H / 2 - (y - cy) * k;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = GROUND;
    ctx.fillRect(0, 0, W, H);
    const path = (pts, close) => {
      ctx.beginPath();
      pts.forEach((p, i) => (i ? ctx.lineTo(X(p[0]), Y(p[1])) : ctx.moveTo(X(p[0]), Y(p[1]))));
      if (close) ctx.closePath();
    };
    // Road surface, markings.
    ctx.fillStyle = ROAD;
    for (const poly of log.map.drivable || []) { path(poly, true); ctx.fill(); }
    ctx.lineCap = "butt";
    for (const { line, shared } of d.lines) {
      ctx.strokeStyle = MARK;
      ctx.lineWidth = Math.max(1, 0.15 * k);
      ctx.setLineDash(shared ? [3 * k, 5 * k] : []);
      path(line, false);
      ctx.stroke();
    }
    ctx.setLineDash([0.8 * k, 3.2 * k]);  // lane centre lines (the map's, not paint)
    ctx.strokeStyle = "rgba(255,255,255,0.35)";
    ctx.lineWidth = 1;
    for (const lane of log.map.lanes || []) if (lane.centre && lane.centre.length > 1) { path(lane.centre, false); ctx.stroke(); }
    ctx.setLineDash([]);
    for (const cw of log.map.crosswalks || []) drawCrosswalk(cw, X, Y, k);
    ctx.strokeStyle = MARK;
    ctx.lineWidth = Math.max(2, 0.4 * k);
    for (const sl of log.map.stop_lines || []) { path(sl, false); ctx.stroke(); }

    // Predicted trajectories (under the footprints), dashed in the agent's colour.
    ctx.lineWidth = 2;
    ctx.setLineDash([6, 5]);
    for (const [key, traj] of Object.entries(f.predicted || {})) {
      if (!traj.length) continue;
      ctx.strokeStyle = key === "ego" ? COLORS.ego : COLORS[d.cls.get(key) || "pv"];
      path(traj, false);
      ctx.stroke();
    }
    ctx.setLineDash([]);

    // Agents and ego.
    ctx.font = "11px system-ui, sans-serif";
    for (const a of f.agents) {
      const info = d.agentInfo.get(String(a.id)) || { length: 4.5, width: 1.8 };
      const c = d.cls.get(String(a.id)) || "pv";
      if (c === "ped") {
        ctx.beginPath();
        ctx.arc(X(a.x), Y(a.y), Math.max(3, 0.5 * Math.max(info.length, info.width) * k), 0, 2 * Math.PI);
        ctx.fillStyle = COLORS.ped;
        ctx.fill();
        ctx.strokeStyle = "#0d5a1f";
        ctx.lineWidth = 1;
        ctx.stroke();
      } else {
        box(a.x, a.y, a.yaw, info.length, info.width, COLORS[c], c !== "obs", X, Y, k);
      }
      if (k > 3) {
        ctx.fillStyle = "#20262c";
        ctx.fillText(String(a.id), X(a.x) + 0.5 * info.width * k + 4, Y(a.y) - 0.5 * info.width * k - 2);
      }
    }
    box(f.ego.x, f.ego.y, f.ego.yaw, log.ego.length, log.ego.width, COLORS.ego, true, X, Y, k);

    // Overlay: drive, time, set; scale bar; outcome at the end.
    ctx.fillStyle = "rgba(255,255,255,0.85)";
    ctx.fillRect(8, 8, 330, 44);
    ctx.fillStyle = "#1d232a";
    ctx.font = "600 13px system-ui, sans-serif";
    ctx.fillText(`${d.scenario} · seed ${d.seed} · t = ${f.t.toFixed(1)} s`, 16, 26);
    ctx.font = "12px ui-monospace, monospace";
    ctx.fillText(`${f.primitives}  n_x = ${f.nx}`, 16, 44);
    const bar = niceLength(state.viewWidth / 6);
    ctx.fillStyle = "#1d232a";
    ctx.fillRect(16, H - 20, bar * k, 3);
    ctx.font = "11px system-ui, sans-serif";
    ctx.fillText(`${bar} m`, 16 + bar * k + 6, H - 15);
    if (state.frame === log.frames.length - 1) {
      const text = d.outcome === "success" ? "success" : `failure: ${d.reason || d.log.outcome}`;
      ctx.font = "600 14px system-ui, sans-serif";
      const w = ctx.measureText(text).width;
      ctx.fillStyle = d.outcome === "success" ? "rgba(23,122,46,0.9)" : "rgba(180,35,24,0.9)";
      ctx.fillRect(W - w - 28, 8, w + 20, 26);
      ctx.fillStyle = "#fff";
      ctx.fillText(text, W - w - 18, 26);
    }
    canvas.dataset.frame = String(state.frame);
    canvas.dataset.t = f.t.toFixed(3);
    canvas.dataset.drive = d.id;
  }

  function niceLength(x) {
    const p = Math.pow(10, Math.floor(Math.log10(x)));
    for (const m of [1, 2, 5, 10]) if (m * p >= x) return m * p;
    return 10 * p;
  }

  function box(x, y, yaw, L, Wd, color, front, X, Y, k) {
    const c = Math.cos(yaw), s = Math.sin(yaw);
    const corner = (u, v) => [X(x + u * c - v * s), Y(y + u * s + v * c)];
    const pts = [corner(L / 2, Wd / 2), corner(-L / 2, Wd / 2), corner(-L / 2, -Wd / 2), corner(L / 2, -Wd / 2)];
    ctx.beginPath();
    pts.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
    ctx.closePath();
    ctx.fillStyle = color;
    ctx.fill();
    ctx.strokeStyle = "rgba(0,0,0,0.55)";
    ctx.lineWidth = 1;
    ctx.stroke();
    if (front && k > 2) {  // windscreen: shows which way it faces
      const a = corner(L * 0.18, Wd * 0.38), b = corner(L * 0.18, -Wd * 0.38);
      ctx.strokeStyle = "rgba(255,255,255,0.85)";
      ctx.lineWidth = Math.max(1, 0.12 * k);
      ctx.beginPath();
      ctx.moveTo(a[0], a[1]);
      ctx.lineTo(b[0], b[1]);
      ctx.stroke();
    }
  }

  /// Zebra stripes: bands across the crosswalk's longer side, each spanning its shorter side.
  function drawCrosswalk(poly, X, Y, k) {
    if (poly.length < 4) return;
    const [p0, p1, , p3] = poly;
    let a = p0, u = [p1[0] - p0[0], p1[1] - p0[1]], w = [p3[0] - p0[0], p3[1] - p0[1]];
    if (Math.hypot(...w) > Math.hypot(...u)) [u, w] = [w, u];
    const L = Math.hypot(...u), n = Math.max(1, Math.round(L / 0.5));
    ctx.save();
    ctx.beginPath();
    poly.forEach((p, i) => (i ? ctx.lineTo(X(p[0]), Y(p[1])) : ctx.moveTo(X(p[0]), Y(p[1]))));
    ctx.closePath();
    ctx.clip();
    ctx.fillStyle = "rgba(255,255,255,0.92)";
    for (let i = 0; i < n; i += 2) {
      const s0 = i / n, s1 = (i + 1) / n;
      const q = (s, t) => [X(a[0] + s * u[0] + t * w[0]), Y(a[1] + s * u[1] + t * w[1])];
      const pts = [q(s0, 0), q(s1, 0), q(s1, 1), q(s0, 1)];
      ctx.beginPath();
      pts.forEach((p, j) => (j ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
      ctx.closePath();
      ctx.fill();
    }
    ctx.restore();
  }

  // ------------------------------------------------------------------ replay: read-out and timeline
  function readout() {
    const f = state.drive.log.frames[state.frame];
    const deg = (r) => (r * 180) / Math.PI;
    $("ro-set").textContent = f.primitives;
    $("ro-nx").textContent = String(f.nx);
    $("ro-v").textContent = `${f.ego.v.toFixed(2)} m/s (${(f.ego.v * 3.6).toFixed(1)} km/h)`;
    $("ro-v").dataset.value = String(f.ego.v);
    $("ro-delta").textContent = `${fmt(f.ego.delta, 3)} rad (${fmt(deg(f.ego.delta), 1)}°)`;
    $("ro-a").textContent = `${fmt(f.ego.a, 2)} m/s²`;
    $("ro-u").textContent = `${fmt(f.ddelta, 3)} rad/s, ${fmt(f.da, 2)} m/s³`;
    $("ro-residual").textContent = f.residual === null ? "NaN" : f.residual.toExponential(2);
    // The plan, or the minimal-risk manoeuvre the builder applied instead (older replays name none).
    $("ro-applied").textContent = f.fallback ? (f.fallback_kind || "fallback").replaceAll("_", " ") : "the plan";
    $("ro-time").textContent = `${f.build_ms === null ? "NaN" : ms(f.build_ms)} / ${f.solve_ms === null ? "NaN" : ms(f.solve_ms)} ms`;
    $("clock").textContent = `${f.t.toFixed(1)} / ${state.drive.log.frames.at(-1).t.toFixed(1)} s`;
    $("slider").value = String(state.frame);
  }

  const SEG_COLORS = ["rgba(31,111,209,0.10)", "rgba(240,127,14,0.13)", "rgba(31,157,58,0.11)", "rgba(142,63,191,0.11)",
    "rgba(214,39,40,0.09)", "rgba(120,120,120,0.12)"];

  function drawTimeline() {
    const fr = state.drive.log.frames;
    const t = fr.map((f) => f.t);
    const shapes = [];
    // Bands: one per stretch of the same primitive set, a colour per distinct set.
    const setColor = new Map();
    let start = 0;
    for (let i = 1; i <= fr.length; ++i) {
      if (i < fr.length && fr[i].primitives === fr[start].primitives) continue;
      const name = fr[start].primitives;
      if (!setColor.has(name)) setColor.set(name, SEG_COLORS[setColor.size % SEG_COLORS.length]);
      shapes.push({ type: "rect", xref: "x", yref: "y domain", x0: fr[start].t, x1: i < fr.length ? fr[i].t : fr[i - 1].t,
        y0: 0, y1: 1, fillcolor: setColor.get(name), line: { width: 0 }, layer: "below" });
      start = i;
    }
    // Red bands: frames with cycles on the minimal-risk fallback (no trusted plan).
    for (let i = 0; i < fr.length; ++i) {
      if (!fr[i].fallback) continue;
      let j = i;
      while (j + 1 < fr.length && fr[j + 1].fallback) ++j;
      shapes.push({ type: "rect", xref: "x", yref: "paper", x0: fr[i].t, x1: j + 1 < fr.length ? fr[j + 1].t : fr[j].t + 0.1,
        y0: 0, y1: 1, fillcolor: "rgba(214,39,40,0.28)", line: { width: 0 }, layer: "below", name: "fallback" });
      i = j;
    }
    shapes.push({ type: "line", xref: "x", yref: "paper", x0: fr[state.frame].t, x1: fr[state.frame].t, y0: 0, y1: 1,
      line: { color: "#d62728", width: 1.5 } });
    const deg = fr.map((f) => (f.ego.delta * 180) / Math.PI);
    Plotly.react("fig-timeline", [
      { x: t, y: fr.map((f) => f.nx), name: "state dimension n_x", line: { shape: "hv", color: "#1d232a", width: 2 },
        text: fr.map((f) => f.primitives), hovertemplate: "t %{x:.1f} s<br>n_x %{y}<br>%{text}<extra></extra>", yaxis: "y" },
      { x: t, y: fr.map((f) => f.ego.v), name: "speed v [m/s]", line: { color: "#1f6fd1" }, yaxis: "y2",
        hovertemplate: "%{y:.2f} m/s<extra>v</extra>" },
      { x: t, y: deg, name: "steering δ [°]", line: { color: "#f07f0e" }, yaxis: "y4", hovertemplate: "%{y:.1f}°<extra>δ</extra>" },
      { x: t, y: fr.map((f) => (f.residual === null ? null : Math.max(f.residual, 1e-12))), name: "residual ‖F‖",
        line: { color: "#8e3fbf" }, yaxis: "y3", hovertemplate: "%{y:.2e}<extra>‖F‖</extra>" },
    ], {
      margin: { l: 60, r: 50, t: 8, b: 36 }, showlegend: true, legend: { orientation: "h", y: 1.1 },
      xaxis: { anchor: "y3", title: { text: "t [s]" }, range: [t[0], t.at(-1)] },
      yaxis: { domain: [0.68, 1], title: { text: "n_x" }, rangemode: "tozero", anchor: "x" },
      yaxis2: { domain: [0.36, 0.64], title: { text: "v [m/s]", font: { color: "#1f6fd1" } }, anchor: "x", rangemode: "tozero" },
      yaxis4: { overlaying: "y2", side: "right", title: { text: "δ [°]", font: { color: "#f07f0e" } }, anchor: "x", zeroline: false },
      yaxis3: { domain: [0, 0.32], title: { text: "‖F‖" }, type: "log", exponentformat: "power", anchor: "x" },
      shapes, hovermode: "x unified",
    }, { displaylogo: false, responsive: true });
    state.timelineT = fr[state.frame].t;
  }

  function moveCursor(force) {
    const t = state.drive.log.frames[state.frame].t;
    const now = performance.now();
    if (!force && (t === state.timelineT || now - state.timelineWall < 120)) return;
    const gd = $("fig-timeline");
    if (!gd.layout || !gd.layout.shapes) return;
    const i = gd.layout.shapes.length - 1;
    Plotly.relayout(gd, { [`shapes[${i}].x0`]: t, [`shapes[${i}].x1`]: t });
    state.timelineT = t;
    state.timelineWall = now;
  }

  // ------------------------------------------------------------------ replay: control
  function seek(i, fromPlay) {
    const fr = state.drive.log.frames;
    state.frame = Math.max(0, Math.min(fr.length - 1, i | 0));
    if (!fromPlay) state.t = fr[state.frame].t;
    draw();
    readout();
    moveCursor(!fromPlay);
  }

  function setPlaying(on) {
    if (!state.drive) return;
    const fr = state.drive.log.frames;
    if (on && state.frame >= fr.length - 1) seek(0);
    state.playing = on;
    $("play").textContent = on ? "❚❚ pause" : "▶ play";
    $("play").dataset.playing = on ? "1" : "0";
    if (on) { state.lastWall = performance.now(); requestAnimationFrame(tick); }
  }

  function tick(now) {
    if (!state.playing) return;
    const fr = state.drive.log.frames;
    state.t += ((now - state.lastWall) / 1000) * state.speed;
    state.lastWall = now;
    const i = frameAt(fr, state.t);
    if (i !== state.frame) seek(i, true);
    if (state.t >= fr.at(-1).t) { seek(fr.length - 1); setPlaying(false); return; }
    requestAnimationFrame(tick);
  }

  function setZoom(log2width) {
    state.viewWidth = Math.pow(2, log2width);
    $("zoom").value = String(log2width);
    $("zoom-label").textContent = `${Math.round(state.viewWidth)} m`;
    draw();
  }

  function selectDrive(id) {
    const d = byId.get(id);
    if (!d) return;
    setPlaying(false);
    state.drive = d;
    state.frame = 0;
    state.t = d.log.frames[0].t;
    state.pan = [0, 0];
    $("pick-scenario").value = d.scenario;
    fillDrivePicker();
    $("pick-drive").value = id;
    $("slider").max = String(d.log.frames.length - 1);
    const out = $("drive-outcome");
    out.className = `outcome ${d.outcome}`;
    out.textContent = d.outcome === "success" ? "success" : `failure: ${d.reason}`;
    setZoom(Math.log2(d.scenario === "TI" || d.scenario === "SD" ? 55 : 90));
    drawTimeline();
    seek(0);
  }

  function fillDrivePicker() {
    const sc = $("pick-scenario").value, want = $("pick-outcome").value;
    const sel = $("pick-drive");
    sel.innerHTML = "";
    for (const d of drives) {
      if (d.scenario !== sc || (want !== "all" && d.outcome !== want)) continue;
      const label = `seed ${d.seed} — ${d.outcome === "success" ? "success" : "failure: " + d.reason}`;
      sel.appendChild(el("option", { value: d.id, text: label }));
    }
    if (state.drive && [...sel.options].some((o) => o.value === state.drive.id)) sel.value = state.drive.id;
  }

  function setupReplay() {
    if (!drives.length) {
      $("scene-box").replaceWith(el("p", { text: "No drive logs were embedded (the run saved none)." }));
      return;
    }
    for (const name of [...new Set(drives.map((d) => d.scenario))])
      $("pick-scenario").appendChild(el("option", { value: name, text: name }));
    $("pick-scenario").onchange = () => { fillDrivePicker(); if ($("pick-drive").value) selectDrive($("pick-drive").value); };
    $("pick-outcome").onchange = () => { fillDrivePicker(); if ($("pick-drive").value) selectDrive($("pick-drive").value); };
    $("pick-drive").onchange = () => selectDrive($("pick-drive").value);
    $("play").onclick = () => setPlaying(!state.playing);
    $("slider").oninput = () => seek(Number($("slider").value));
    $("speed").onchange = () => { state.speed = Number($("speed").value); };
    $("zoom").oninput = () => setZoom(Number($("zoom").value));
    $("follow").onchange = () => {  // off: the whole map, to drag around; on: back to the ego
      state.follow = $("follow").checked;
      state.pan = [0, 0];
      const b = state.drive.bounds, aspect = canvas.clientWidth / Math.max(1, canvas.clientHeight);
      const fit = 1.05 * Math.max(b.x1 - b.x0, (b.y1 - b.y0) * aspect);
      const w = state.follow ? (state.drive.scenario === "TI" || state.drive.scenario === "SD" ? 55 : 90) : fit;
      setZoom(Math.max(3.3, Math.min(10, Math.log2(w))));
    };
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      setZoom(Math.max(3.3, Math.min(10, Math.log2(state.viewWidth) + (e.deltaY > 0 ? 0.15 : -0.15))));
    }, { passive: false });
    let drag = null;  // pan when not following the ego
    canvas.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; });
    window.addEventListener("mouseup", () => { drag = null; });
    window.addEventListener("mousemove", (e) => {
      if (!drag || state.follow) return;
      const k = canvas.clientWidth / state.viewWidth;
      state.pan[0] -= (e.clientX - drag[0]) / k;
      state.pan[1] += (e.clientY - drag[1]) / k;
      drag = [e.clientX, e.clientY];
      draw();
    });
    document.addEventListener("keydown", (e) => {
      if (e.target.tagName === "INPUT" && e.target.type !== "range") return;
      if (e.code === "Space") { e.preventDefault(); setPlaying(!state.playing); }
      else if (e.code === "ArrowRight") seek(state.frame + 1);
      else if (e.code === "ArrowLeft") seek(state.frame - 1);
    });
    window.addEventListener("resize", () => draw());
    const hash = new URLSearchParams(location.hash.slice(1));
    selectDrive(byId.has(hash.get("drive")) ? hash.get("drive") : drives[0].id);
    $("fig-timeline").on("plotly_click", (ev) => {
      if (ev.points && ev.points.length) seek(frameAt(state.drive.log.frames, ev.points[0].x));
    });
  }

  // ------------------------------------------------------------------ start
  buildSetups();
  buildTable();
  const ts = $("timing-scenario");
  ts.appendChild(el("option", { value: "all", text: "all scenarios" }));
  for (const name of scenarioNames) ts.appendChild(el("option", { value: name, text: name }));
  ts.onchange = drawTiming;
  drawTiming();
  setupReplay();

  /// For scripts (the browser test, the screenshot script): select a drive, seek, play.
  window.mpcbReport = {
    drives: drives.map((d) => ({ id: d.id, scenario: d.scenario, seed: d.seed, outcome: d.outcome, frames: d.log.frames.length })),
    select: selectDrive, seek: (i) => seek(i), play: () => setPlaying(true), pause: () => setPlaying(false),
    zoom: (metres) => setZoom(Math.log2(metres)),
    state: () => ({ drive: state.drive && state.drive.id, frame: state.frame, t: state.drive ? state.drive.log.frames[state.frame].t : 0, playing: state.playing }),
    frameData: (i) => state.drive.log.frames[i],
  };
  document.body.dataset.ready = "1";
})();

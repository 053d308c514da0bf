// The plots of a blocksim run report (framework/io/html_report.h), drawn with uPlot.
// Each run's section (section.run) holds its data in JSON blocks (script.signal-data);
// its signals are drawn one panel per unit, the panels of a run sharing the cursor
// and the time range. Drag: zoom; wheel: zoom about the cursor; shift+wheel or the
// arrow keys: pan; double-click: the whole run. The legend shows the values under
// the cursor. When done, the body's data-report-status is "ok" (or the error), which
// the headless-browser test reads.
(function () {
  "use strict";
  const palette = ["#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#f0e442"];

  function readData(run) {
    let time = null;
    const signals = [];
    run.querySelectorAll("script.signal-data").forEach((block) => {
      const data = JSON.parse(block.textContent);
      if (block.dataset.signal === "time") time = data;
      else signals.push(data);
    });
    return { time, signals };
  }

  // One panel per unit, in order of first appearance (as the CLI's PNG plots).
  function panelsByUnit(signals) {
    const byUnit = new Map();
    signals.forEach((s) => {
      const unit = s.unit || "-";
      if (!byUnit.has(unit)) byUnit.set(unit, []);
      byUnit.get(unit).push(s);
    });
    return [...byUnit.entries()];
  }

  // Keeps the panels of one run on one time range.
  function sharedRange(group) {
    let busy = false;
    return (u, key) => {
      if (key !== "x" || busy) return;
      busy = true;
      const { min, max } = u.scales.x;
      group.forEach((other) => other !== u && other.setScale("x", { min, max }));
      busy = false;
    };
  }

  function shiftRange(u, fraction) {
    const { min, max } = u.scales.x;
    const step = (max - min) * fraction;
    u.setScale("x", { min: min + step, max: max + step });
  }

  function navigation() {
    return {
      hooks: {
        ready: (u) => {
          u.over.tabIndex = 0;
          u.over.addEventListener("wheel", (e) => {
            e.preventDefault();
            if (e.shiftKey) return shiftRange(u, 0.1 * Math.sign(e.deltaY || e.deltaX));
            const { min, max } = u.scales.x;
            const box = u.over.getBoundingClientRect();
            const at = (e.clientX - box.left) / box.width;
            const pivot = min + at * (max - min);
            const range = (max - min) * (e.deltaY < 0 ? 0.8 : 1.25);
            u.setScale("x", { min: pivot - at * range, max: pivot + (1 - at) * range });
          }, { passive: false });
          u.over.addEventListener("keydown", (e) => {
            if (e.key === "ArrowLeft") shiftRange(u, -0.1);
            if (e.key === "ArrowRight") shiftRange(u, 0.1);
          });
        },
      },
    };
  }

  function drawRun(run, index) {
    const { time, signals } = readData(run);
    const box = run.querySelector(".plots");
    if (!time || !box || signals.length === 0) return 0;
    const group = [];
    const onScale = sharedRange(group);
    const sync = uPlot.sync("run-" + index);
    panelsByUnit(signals).forEach(([unit, list]) => {
      const panel = document.createElement("div");
      panel.className = "panel";
      box.appendChild(panel);
      const options = {
        title: list.map((s) => s.name).join(", ") + " [" + unit + "]",
        width: Math.max(480, box.clientWidth || 960),
        height: 260,
        scales: { x: { time: false } },
        cursor: { sync: { key: sync.key }, drag: { x: true, y: false } },
        axes: [{ label: "time [s]" }, { label: unit, size: 70 }],
        series: [{ label: "time [s]" }].concat(list.map((s, k) => ({
          label: s.name, stroke: palette[k % palette.length], width: 1.5, points: { show: false },
        }))),
        hooks: { setScale: [onScale] },
        plugins: [navigation()],
      };
      group.push(new uPlot(options, [time.values].concat(list.map((s) => s.values)), panel));
    });
    run.dataset.panels = String(group.length);
    return group.length;
  }

  function drawAll() {
    try {
      let panels = 0;
      document.querySelectorAll("section.run").forEach((run, k) => { panels += drawRun(run, k); });
      document.body.dataset.reportStatus = "ok";
      document.body.dataset.panels = String(panels);
    } catch (error) {
      document.body.dataset.reportStatus = "error: " + error;
      throw error;
    }
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", drawAll);
  else drawAll();
})();

// 2D plots under the 3D view (uPlot): position error, tank energy, passivity margin, contact
// force; a cursor line at the replay time, event times as dashed lines; a click seeks.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

function definitions(data) {
  const s = data.series;
  const fNorm = s.t.map((_, i) => Math.hypot(s.F_ext[0][i], s.F_ext[1][i], s.F_ext[2][i]));
  const defs = [
    {
      title: 'TCP position error |p - p_d| [mm]',
      series: [['|e_p|', s.e_p_norm.map((v) => v * 1e3)]],
    },
  ];
  if (data.scene.tank.enabled) defs.push({ title: 'tank energy T [J]', series: [['T', s.tank_T]] });
  defs.push({ title: 'passivity margin (39) [J]', series: [['margin', s.passivity_margin]] });
  defs.push({ title: 'external force |F_ext| [N]', series: [['|F|', fNorm]] });
  return defs;
}

const COLORS = ['#d9534f', '#2b7bba', '#3c9d5d', '#8e44ad'];

function eventsPlugin(events) {
  return {
    hooks: {
      draw: (u) => {
        const ctx = u.ctx;
        ctx.save();
        ctx.setLineDash([4, 4]);
        ctx.lineWidth = 1;
        for (const e of events) {
          ctx.strokeStyle = e.fault ? '#c0392b' : '#999'; // faults, supervisor, early stop: red
          const x = Math.round(u.valToPos(e.t, 'x', true));
          ctx.beginPath();
          ctx.moveTo(x, u.bbox.top);
          ctx.lineTo(x, u.bbox.top + u.bbox.height);
          ctx.stroke();
        }
        ctx.restore();
      },
    },
  };
}

export class Plots {
  constructor(container, data, onSeek) {
    this.plots = [];
    this.cursors = [];
    const width = Math.max(280, Math.floor(container.clientWidth / 2) - 16);
    definitions(data).forEach((d, k) => {
      const cell = document.createElement('div');
      cell.className = 'orbitank-plot';
      container.appendChild(cell);
      const opts = {
        title: d.title,
        width,
        height: 150,
        cursor: { drag: { x: false, y: false } },
        legend: { show: false },
        scales: { x: { time: false } },
        axes: [{ label: 't [s]', size: 36 }, { size: 56 }],
        series: [
          {},
          ...d.series.map(([label], i) => ({ label, stroke: COLORS[(k + i) % 4], width: 1.5 })),
        ],
        plugins: [eventsPlugin(data.events)],
      };
      const u = new uPlot(opts, [data.series.t, ...d.series.map(([, v]) => v)], cell);
      u.over.addEventListener('click', (ev) => {
        onSeek(u.posToVal(ev.offsetX, 'x'));
      });
      const line = document.createElement('div');
      line.className = 'orbitank-plot-time';
      u.over.appendChild(line);
      this.plots.push(u);
      this.cursors.push(line);
    });
  }

  /** Moves the time line of every plot to t. */
  setTime(t) {
    this.plots.forEach((u, k) => {
      this.cursors[k].style.transform = `translateX(${u.valToPos(t, 'x')}px)`;
    });
  }
}

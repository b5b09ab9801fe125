// The planned toolpath in three projections: the whole path grey, the part already run green,
// the live position a dot. Points are [mx, my, mz, px, py, pz, line, s_mm] from /api/preview.
const AXES = { xy: [0, 1], xz: [0, 2], yz: [1, 2] };

export class ToolpathViews {
  constructor(canvases) {
    this.canvases = canvases;  // {xy, xz, yz}
    this.points = [];
    this.lengthMm = 0;
  }

  setPath(points, lengthMm) {
    this.points = points || [];
    this.lengthMm = lengthMm || 0;
    this.bounds = null;
    if (!this.points.length) return;
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (const p of this.points) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); }
    this.bounds = { lo, hi };
  }

  // Work offset (machine - program) of a source line, from the planned points.
  offsetAt(line) {
    for (const p of this.points) if (p[6] === line) return [p[0] - p[3], p[1] - p[4], p[2] - p[5]];
    return null;
  }

  draw(position, runMm) {
    for (const [name, canvas] of Object.entries(this.canvases)) this.drawOne(canvas, AXES[name], position, runMm);
  }

  drawOne(canvas, [a, b], position, runMm) {
    const g = canvas.getContext('2d');
    const W = canvas.width, H = canvas.height, pad = 16;
    g.clearRect(0, 0, W, H);
    let lo, hi;
    if (this.bounds) { lo = this.bounds.lo.slice(); hi = this.bounds.hi.slice(); }
    else if (position) { lo = position.map(v => v - 10); hi = position.map(v => v + 10); }
    else return;
    if (position) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], position[k]); hi[k] = Math.max(hi[k], position[k]); }
    const span = Math.max(hi[a] - lo[a], hi[b] - lo[b], 1e-3);
    const scale = Math.min((W - 2 * pad) / Math.max(hi[a] - lo[a], span * 0.05), (H - 2 * pad) / Math.max(hi[b] - lo[b], span * 0.05));
    const cx = (lo[a] + hi[a]) / 2, cy = (lo[b] + hi[b]) / 2;
    const X = v => W / 2 + (v - cx) * scale, Y = v => H / 2 - (v - cy) * scale;  // up is +second axis
    g.lineWidth = 1.5;
    const stroke = (from, to, colour) => {
      if (to - from < 2) return;
      g.strokeStyle = colour;
      g.beginPath();
      g.moveTo(X(this.points[from][a]), Y(this.points[from][b]));
      for (let i = from + 1; i < to; i++) g.lineTo(X(this.points[i][a]), Y(this.points[i][b]));
      g.stroke();
    };
    let split = 0;
    while (split < this.points.length && this.points[split][7] <= runMm) split++;
    stroke(0, Math.min(split + 1, this.points.length), '#3ddc84');
    stroke(Math.max(split - 1, 0), this.points.length, '#7d8590');
    if (position) {
      g.fillStyle = '#ff5252';
      g.beginPath();
      g.arc(X(position[a]), Y(position[b]), 5, 0, 2 * Math.PI);
      g.fill();
    }
    g.fillStyle = '#9aa';
    g.font = '11px sans-serif';
    g.fillText(`${span.toFixed(1)} mm`, 6, H - 6);
  }
}

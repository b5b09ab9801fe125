// Feed over time for the running job: the last `seconds` of samples, redrawn on demand.
export class FeedPlot {
  constructor(canvas, seconds = 60) {
    this.canvas = canvas;
    this.seconds = seconds;
    this.samples = [];  // [t_s, feed_mm_min]
  }

  add(tS, feed) {
    this.samples.push([tS, feed]);
    while (this.samples.length && this.samples[0][0] < tS - this.seconds) this.samples.shift();
  }

  clear() { this.samples = []; }

  draw() {
    const g = this.canvas.getContext('2d');
    const W = this.canvas.width, H = this.canvas.height, padL = 48, padB = 14;
    g.clearRect(0, 0, W, H);
    const top = Math.max(1, ...this.samples.map(s => s[1])) * 1.1;
    g.strokeStyle = '#333a41';
    g.fillStyle = '#9aa';
    g.font = '11px sans-serif';
    for (let k = 0; k <= 4; k++) {
      const y = (H - padB) * (1 - k / 4);
      g.beginPath(); g.moveTo(padL, y); g.lineTo(W, y); g.stroke();
      g.fillText((top * k / 4).toFixed(0), 4, Math.max(10, y));
    }
    if (this.samples.length < 2) return;
    const t1 = this.samples[this.samples.length - 1][0], t0 = t1 - this.seconds;
    g.strokeStyle = '#4fc3f7';
    g.lineWidth = 1.5;
    g.beginPath();
    this.samples.forEach(([t, f], i) => {
      const x = padL + (W - padL) * (t - t0) / this.seconds, y = (H - padB) * (1 - f / top);
      if (i === 0) g.moveTo(x, y); else g.lineTo(x, y);
    });
    g.stroke();
  }
}

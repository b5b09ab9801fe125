// nurbsd pendant: status from /api/events (server-sent events, one per DDS status sample),
// commands to /api/command (relayed to the daemon, answered with the daemon's reply).
import { ToolpathViews } from './toolpath.js';
import { FeedPlot } from './feedplot.js';

const $ = id => document.getElementById(id);
const machines = new Map();  // name -> newest status
let selected = localStorage.getItem('nurbsd.machine') || '';
let shownProgram = null;     // program whose text and toolpath are on the page
let highlighted = null;
let sliderHeldUntil = 0;     // while the operator drags, the daemon's value does not move the slider
let frameQueued = false;
const views = new ToolpathViews({ xy: $('view-xy'), xz: $('view-xz'), yz: $('view-yz') });
const feedPlot = new FeedPlot($('feed-plot'));
// For tests and for the curious: how late status reaches the page, and how often.
const metrics = window.nurbsdMetrics = { events: 0, latencies: [], firstEventAt: 0 };

async function api(path, body) {
  const init = body === undefined ? {} : {
    method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) };
  const res = await fetch(path, init);
  let data = {};
  try { data = await res.json(); } catch { data = { error: `HTTP ${res.status}` }; }
  if (res.status === 401) $('login').hidden = false;
  return { ok: res.ok, status: res.status, data };
}

async function send(verb, argument) {
  if (!selected) { showReply(false, 'pick a machine first'); return; }
  const body = { machine: selected, verb };
  if (argument !== undefined) body.argument = String(argument);
  const { ok, data } = await api('/api/command', body);
  showReply(ok, ok ? `${verb}: ${data.message}` : `${verb} refused: ${data.error || data.message}`);
  return ok;
}

function showReply(ok, text) {
  $('reply').textContent = text;
  $('reply').classList.toggle('refused', !ok);
}

async function loadPrograms() {
  const { ok, data } = await api('/api/programs');
  if (!ok) return;
  const select = $('program-select');
  select.replaceChildren(...data.programs.map(name => new Option(name, name)));
}

async function showProgram(name) {
  shownProgram = name;
  highlighted = null;
  $('program-text').replaceChildren();
  views.setPath([], 0);
  if (!name) { $('preview-info').textContent = 'no program loaded'; return; }
  const [text, path] = await Promise.all([
    api(`/api/program?name=${encodeURIComponent(name)}`),
    api(`/api/preview?name=${encodeURIComponent(name)}&machine=${encodeURIComponent(selected)}`)]);
  if (shownProgram !== name) return;
  if (text.ok) {
    const lines = text.data.text.split('\n');
    if (lines.length > 1 && lines[lines.length - 1] === '') lines.pop();  // the last line's newline
    $('program-text').replaceChildren(...lines.map((line, i) => {
      const span = document.createElement('span');
      span.className = 'ln';
      span.dataset.line = String(i + 1);
      span.textContent = line || ' ';
      return span;
    }));
  } else {
    $('program-text').textContent = text.data.error;
  }
  if (path.ok) {
    views.setPath(path.data.points, path.data.length_mm);
    $('preview-info').textContent =
      `${name}: ${path.data.length_mm.toFixed(1)} mm planned, ${path.data.duration_s.toFixed(1)} s at 100 %`;
  } else {
    $('preview-info').textContent = `no toolpath: ${path.data.error}`;
  }
  queueFrame();
}

function highlight(line) {
  if (line === highlighted) return;
  const lines = $('program-text').children;
  if (highlighted && lines[highlighted - 1]) lines[highlighted - 1].classList.remove('current');
  highlighted = line;
  const el = lines[line - 1];
  if (!el) return;
  el.classList.add('current');
  el.scrollIntoView({ block: 'center' });
}

function fixed(v, digits = 3) { return Number.isFinite(v) ? v.toFixed(digits) : '–'; }

function renderMachines() {
  const select = $('machine-select');
  const names = [...machines.keys()].sort();
  if (!selected && names.length) selected = names[0];
  const options = names.map(name => {
    const o = new Option(`${name} (${machines.get(name).state})`, name);
    o.selected = name === selected;
    return o;
  });
  if (select.options.length !== options.length || [...select.options].some((o, i) => o.text !== options[i].text))
    select.replaceChildren(...options);
}

function render() {
  frameQueued = false;
  const s = machines.get(selected);
  const state = $('state');
  if (!s) { state.textContent = 'no machine'; state.className = 'state'; return; }
  state.textContent = s.state;
  state.className = `state ${s.state.replace(' ', '-')}`;
  // The daemon reports program coordinates; machine ones add the work offset the dry run planned for this line.
  const pos = s.present ? s.position : null;
  const offset = pos ? views.offsetAt(s.line) : null;
  const machinePos = offset ? pos.map((v, k) => v + offset[k]) : null;
  ['x', 'y', 'z'].forEach((axis, k) => {
    $(`pos-p${axis}`).textContent = pos ? fixed(pos[k]) : '–';
    $(`pos-m${axis}`).textContent = machinePos ? fixed(machinePos[k]) : '–';
  });
  $('joints-row').hidden = !(s.joints && s.joints.length);
  $('joints').textContent = (s.joints || []).map(q => fixed(q, 4)).join('  ');
  $('feed').textContent = fixed(s.feed_mm_s * 60, 0);
  $('override-value').textContent = fixed(s.feed_override * 100, 0);
  if (Date.now() > sliderHeldUntil) {
    $('override-slider').value = String(Math.round(s.feed_override * 100));
    $('override-slider-value').textContent = `${Math.round(s.feed_override * 100)} %`;
  }
  $('program').textContent = s.program || '–';
  $('line').textContent = s.line > 0 ? String(s.line) : '–';
  $('progress').value = s.progress;
  $('progress-text').textContent = `${fixed(s.progress * 100, 1)} %`;
  $('cycles').textContent = String(s.cycles);
  $('overruns').textContent = String(s.overruns);
  $('max-cycle').textContent = fixed(s.max_cycle_us, 1);
  $('error').hidden = !s.error;
  $('error').textContent = s.error;
  if (s.program !== shownProgram && s.present) showProgram(s.program);
  if (s.line > 0) highlight(s.line);
  views.draw(machinePos, s.progress * views.lengthMm);
  feedPlot.draw();
}

function queueFrame() {
  if (!frameQueued) { frameQueued = true; requestAnimationFrame(render); }
}

function onStatus(s) {
  const now = Date.now();
  metrics.events++;
  if (!metrics.firstEventAt) metrics.firstEventAt = now;
  metrics.latencies.push(now - s.sent_ms);
  if (metrics.latencies.length > 5000) metrics.latencies.shift();
  const before = machines.get(s.machine);
  machines.set(s.machine, s);
  if (s.machine === selected && s.present) {
    if (before && before.state !== 'running' && s.state === 'running' && before.state !== 'paused') feedPlot.clear();
    if (s.state === 'running' || s.state === 'paused') feedPlot.add(now / 1000, s.feed_mm_s * 60);
  }
  if (!before || before.state !== s.state) renderMachines();
  if (s.machine === selected) queueFrame();
}

function connect() {
  const events = new EventSource('/api/events');
  events.onopen = () => { $('conn').textContent = 'live'; };
  events.onmessage = e => {
    let s;
    try { s = JSON.parse(e.data); } catch { return; }
    if (s.type === 'status') onStatus(s);
  };
  // EventSource reconnects by itself (the server says retry: 1000); the daemon's own absence
  // arrives as a status with state "no daemon".
  events.onerror = () => {
    $('conn').textContent = 'pendant offline: reconnecting…';
    if (events.readyState === EventSource.CLOSED) setTimeout(connect, 1000);
  };
}

$('machine-select').addEventListener('change', e => {
  selected = e.target.value;
  localStorage.setItem('nurbsd.machine', selected);
  shownProgram = null;
  feedPlot.clear();
  queueFrame();
});
$('btn-load').addEventListener('click', () => send('load', $('program-select').value));
for (const verb of ['start', 'pause', 'resume', 'abort', 'reset'])
  $(`btn-${verb}`).addEventListener('click', () => send(verb));
// nurbsd has no E-stop verb yet: this button aborts the job along the path, as its label says.
$('btn-estop').addEventListener('click', () => send('abort'));
const slider = $('override-slider');
// One override command in flight at a time, then the newest value: they reach the daemon in order.
let overrideSending = false, overrideWanted = null;
async function sendOverride() {
  if (overrideSending || overrideWanted === null) return;
  overrideSending = true;
  const factor = overrideWanted;
  overrideWanted = null;
  await send('override', factor);
  overrideSending = false;
  sendOverride();
}
slider.addEventListener('input', () => {
  sliderHeldUntil = Date.now() + 1500;
  $('override-slider-value').textContent = `${slider.value} %`;
  overrideWanted = (slider.value / 100).toFixed(2);
  sendOverride();
});
$('login').addEventListener('submit', async e => {
  e.preventDefault();
  const { ok } = await api('/api/login', { token: $('login-token').value });
  if (ok) { $('login').hidden = true; loadPrograms(); connect(); }
});

loadPrograms();
connect();

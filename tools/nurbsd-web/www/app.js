// nurbsd pendant: status from /api/events (server-sent events, one per DDS status sample),
// commands to /api/command (relayed to the daemon, answered with the daemon's reply), a held
// jog's dead-man to /api/jog (nurbsd-web keeps the daemon's keep-alive going while it is held).
import { ToolpathViews } from './toolpath.js';
import { FeedPlot } from './feedplot.js';

const $ = id => document.getElementById(id);
const machines = new Map();  // name -> newest status
let selected = localStorage.getItem('nurbsd.machine') || '';
let shownProgram = null;     // program whose text and toolpath are on the page
let highlighted = null;
let sliderHeldUntil = 0;     // while the operator drags, the daemon's value does not move the slider
let spindleHeldUntil = 0;    // the same for the spindle override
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
  if (!selected) { showReply(false, 'pick a machine first'); return false; }
  const body = { machine: selected, verb };
  if (argument !== undefined) body.argument = String(argument);
  const { ok, data } = await api('/api/command', body);
  const shown = String(argument ?? '').trim().split('\n').join(' | ');
  const what = shown === '' ? verb : `${verb} ${shown}`;
  showReply(ok, ok ? `${what}: ${data.message}` : `${what} refused: ${data.error || data.message}`);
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

// The machine this pendant plans with (/api/machine): its kind and joints, for the jog buttons.
let machineInfo = null;
let jogAxesFor = '';
async function loadMachineInfo() {
  const { ok, data } = await api('/api/machine');
  if (ok) { machineInfo = data; queueFrame(); }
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
  // No plan to ask (nothing loaded, or a jog or MDI, whose line numbers are their own): the machine
  // file's G54, in which a jog is written (an MDI that selects another offset is not followed).
  const g54 = machineInfo && machineInfo.name === s.machine ? machineInfo.g54 : null;
  const ownLines = s.state === 'jogging' || s.state === 'mdi';
  const offset = pos ? ((!ownLines && views.offsetAt(s.line)) || g54) : null;
  const machinePos = offset ? pos.map((v, k) => v + offset[k]) : null;
  ['x', 'y', 'z'].forEach((axis, k) => {
    $(`pos-p${axis}`).textContent = pos ? fixed(pos[k]) : '–';
    $(`pos-m${axis}`).textContent = machinePos ? fixed(machinePos[k]) : '–';
  });
  $('joints-row').hidden = !(s.joints && s.joints.length);
  // Named as the machine file names them (a robot's A1..A6 in degrees, a gantry's drives in mm).
  const named = machineInfo && machineInfo.name === s.machine && machineInfo.joints.length === (s.joints || []).length;
  $('joints').textContent = (s.joints || []).map((q, i) =>
    named ? `${machineInfo.joints[i].name} ${fixed(q, 3)} ${machineInfo.joints[i].unit}` : fixed(q, 4)).join('   ');
  $('feed').textContent = fixed(s.feed_mm_s * 60, 0);
  $('override-value').textContent = fixed(s.feed_override * 100, 0);
  if (Date.now() > sliderHeldUntil) {
    $('override-slider').value = String(Math.round(s.feed_override * 100));
    $('override-slider-value').textContent = `${Math.round(s.feed_override * 100)} %`;
  }
  $('program').textContent = s.program || '–';
  // A jog's or an MDI's own lines are not the program's.
  const manual = { jogging: 'jog', mdi: 'MDI line ' }[s.state];
  $('line').textContent = manual === 'jog' ? 'jog' : s.line > 0 ? `${manual || ''}${s.line}` : '–';
  $('progress').value = s.progress;
  $('progress-text').textContent = `${fixed(s.progress * 100, 1)} %`;
  $('cycles').textContent = String(s.cycles);
  $('overruns').textContent = String(s.overruns);
  $('max-cycle').textContent = fixed(s.max_cycle_us, 1);
  $('homed').textContent = s.not_homed ? `not ${s.not_homed}` : s.homed ? `${s.homed}` : 'not needed';
  $('tool').textContent = s.tool ? `T${s.tool}` : '–';
  if (Date.now() > optionalHeldUntil) $('optional-stop').checked = !!s.optional_stop;
  if (Date.now() > spindleHeldUntil) {
    $('spindle-slider').value = String(Math.round(s.spindle_override * 100));
    $('spindle-slider-value').textContent = `${Math.round(s.spindle_override * 100)} %`;
  }
  $('error').hidden = !s.error;
  $('error').textContent = s.error;
  if (s.program !== shownProgram && s.present) showProgram(s.program);
  // A jog's or an MDI's line numbers are not the program's.
  if (s.line > 0 && s.state !== 'jogging' && s.state !== 'mdi') highlight(s.line);
  renderJogAxes(s);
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
for (const verb of ['start', 'pause', 'resume', 'abort', 'reset', 'enable', 'disable'])
  $(`btn-${verb}`).addEventListener('click', () => send(verb));
$('btn-home').addEventListener('click', () => { releaseJog(); send('home'); });
// The switch shows the daemon's state; a click asks for the other one (put back if refused).
let optionalHeldUntil = 0;
$('optional-stop').addEventListener('change', async e => {
  optionalHeldUntil = Date.now() + 1500;
  const on = e.target.checked;
  if (!await send('optional-stop', on ? 'on' : 'off')) e.target.checked = !on;
});
// E-stop on the press, not the release; a keyboard's Enter or Space comes as a click without a press.
const estop = () => {
  releaseJog();
  const pressed = performance.now();
  // From the press to the daemon's reply (its quick stop is already under way then), for tests and the curious.
  send('estop').then(() => { metrics.estopReplyMs = performance.now() - pressed; });
};
$('btn-estop').addEventListener('pointerdown', e => { if (e.button === 0) estop(); });
$('btn-estop').addEventListener('click', e => { if (e.detail === 0) estop(); });
$('btn-start-line').addEventListener('click', () => send('start', $('start-line').value.trim()));
$('btn-start-check').addEventListener('click', () => send('start', `${$('start-line').value.trim()} check`));
// A click on a program line picks it for "start at line".
$('program-text').addEventListener('click', e => {
  const line = e.target.closest('.ln');
  if (line) $('start-line').value = line.dataset.line;
});
$('btn-mdi').addEventListener('click', () => send('mdi', $('mdi-text').value));
$('mdi-text').addEventListener('keydown', e => {
  if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) { e.preventDefault(); send('mdi', $('mdi-text').value); }
});

// -- jogging ----------------------------------------------------------------------------------
// Step: one `jog AXIS SPEED DISTANCE` command. Hold: pressed, nurbsd-web keeps the daemon's
// dead-man alive while this page renews its hold every 80 ms (its lease is 400 ms): let go,
// close the page or lose the connection and the jog stops on its ramp.
function jogAxes() {
  // Another machine than the pendant's machine file: a robot has six joints (a gantry X, Y1, Y2, Z).
  const robot = machineInfo && machineInfo.name === selected ? machineInfo.kind !== 'gantry_xyz'
    : (machines.get(selected)?.joints?.length ?? 0) === 6;
  const axes = ['X', 'Y', 'Z'].map(a => ({ axis: a, label: a, cartesian: true }));
  if (!robot) return { robot, axes };
  const joints = machineInfo && machineInfo.name === selected ? machineInfo.joints.map(j => j.name)
    : machines.get(selected).joints.map((_, i) => `A${i + 1}`);
  joints.forEach((name, i) => axes.push({ axis: `A${i + 1}`, label: `A${i + 1}`, title: name, cartesian: false }));
  return { robot, axes };
}

function renderJogAxes(s) {
  const key = `${s.machine}/${machineInfo ? machineInfo.name : ''}/${(s.joints || []).length}`;
  if (key === jogAxesFor) return;
  jogAxesFor = key;
  const { robot, axes } = jogAxes();
  $('jog-frame-label').hidden = !robot;
  $('jog-speed-unit').textContent = robot ? 'mm/s, joints deg/s' : 'mm/s';
  $('jog-axes').replaceChildren(...axes.map(a => {
    const row = document.createElement('div');
    row.className = 'jog-axis';
    const label = document.createElement('span');
    label.textContent = a.label;
    if (a.title) label.title = a.title;
    const button = (dir) => {
      const b = document.createElement('button');
      b.id = `jog-${a.axis}-${dir > 0 ? 'plus' : 'minus'}`;
      b.textContent = dir > 0 ? '+' : '−';
      b.dataset.axis = a.axis;
      b.dataset.dir = String(dir);
      b.dataset.cartesian = a.cartesian ? '1' : '';
      return b;
    };
    row.append(button(-1), label, button(1));
    return row;
  }));
}

function jogArgument(button, withDistance) {
  const speed = Number($('jog-speed').value);
  const dir = Number(button.dataset.dir);
  const frame = button.dataset.cartesian && !$('jog-frame-label').hidden ? `${$('jog-frame').value} ` : '';
  if (withDistance) return `${frame}${button.dataset.axis} ${speed} ${dir * Number($('jog-step').value)}`;
  return `${frame}${button.dataset.axis} ${dir * speed}`;
}

let held = null;  // {machine, argument, button, timer}
async function pressJog(button) {
  releaseJog();
  const argument = jogArgument(button, false);
  const hold = held = { machine: selected, argument, button, timer: null };
  button.classList.add('held');
  const { ok, data } = await api('/api/jog', { machine: selected, argument, hold: 'press' });
  if (held !== hold) return;  // let go while the daemon answered: the release is on its way
  showReply(ok, ok ? `jog ${argument}: ${data.message} (held)` : `jog ${argument} refused: ${data.error || data.message}`);
  if (!ok) { releaseJog(); return; }
  let renewed = performance.now();
  hold.timer = setInterval(async () => {
    const r = await api('/api/jog', { machine: hold.machine, argument, hold: 'renew' });
    // How long the lease went without a renewal reaching the pendant (for tests and the curious).
    const now = performance.now();
    metrics.renewGapMaxMs = Math.max(metrics.renewGapMaxMs || 0, now - renewed);
    renewed = now;
    if (!r.ok && held === hold) {
      showReply(false, `jog ${argument} stopped: ${r.data.error || r.data.message}`);
      releaseJog();
    }
  }, 80);
}

function releaseJog() {
  if (!held) return;
  const hold = held;
  held = null;
  clearInterval(hold.timer);
  hold.button.classList.remove('held');
  api('/api/jog', { machine: hold.machine, hold: 'release' });
}

$('jog-axes').addEventListener('pointerdown', e => {
  const button = e.target.closest('button');
  if (!button || e.button !== 0) return;
  if ($('jog-mode-hold').checked) {
    button.setPointerCapture(e.pointerId);  // the release comes here even off the button
    pressJog(button);
  } else {
    send('jog', jogArgument(button, true));
  }
});
// Enter or Space on a focused jog button: a step (a hold needs a pointer held down).
$('jog-axes').addEventListener('click', e => {
  const button = e.target.closest('button');
  if (button && e.detail === 0 && !$('jog-mode-hold').checked) send('jog', jogArgument(button, true));
});
for (const ev of ['pointerup', 'pointercancel', 'lostpointercapture']) $('jog-axes').addEventListener(ev, releaseJog);
window.addEventListener('blur', releaseJog);
document.addEventListener('visibilitychange', () => { if (document.hidden) releaseJog(); });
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
// The spindle override as the feed's: one command in flight, then the newest percentage.
const spindle = $('spindle-slider');
let spindleSending = false, spindleWanted = null;
async function sendSpindle() {
  if (spindleSending || spindleWanted === null) return;
  spindleSending = true;
  const percent = spindleWanted;
  spindleWanted = null;
  await send('spindle-override', percent);
  spindleSending = false;
  sendSpindle();
}
spindle.addEventListener('input', () => {
  spindleHeldUntil = Date.now() + 1500;
  $('spindle-slider-value').textContent = `${spindle.value} %`;
  spindleWanted = spindle.value;
  sendSpindle();
});
$('login').addEventListener('submit', async e => {
  e.preventDefault();
  const { ok } = await api('/api/login', { token: $('login-token').value });
  if (ok) { $('login').hidden = true; loadPrograms(); loadMachineInfo(); connect(); }
});

loadPrograms();
loadMachineInfo();
connect();

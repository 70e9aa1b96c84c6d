// SPDX-License-Identifier: GPL-3.0-or-later
// The glovearm web app. Two WebSockets to /ws, each speaking the TCP protocol's lines
// (docs/protocol.md): an observer that receives every source's stream and polls the status
// table, and, when a controller token is set, a controller that sends the control commands.
// Both reconnect on their own and say so.
'use strict';

const PROTOCOL_VERSION = 1;
const RECONNECT_MIN_MS = 500;
const RECONNECT_MAX_MS = 5000;
const STATUS_PERIOD_MS = 2000;
const SEND_PERIOD_MS = 50;          // slider commands: at most 20 per second, latest value wins
const SLIDER_IDLE_MS = 1500;        // after this long untouched, the sliders follow the arm again
const TRACE_WINDOW_MS = 10000;
const NAME_RE = /^[A-Za-z0-9_-][A-Za-z0-9._-]{0,47}$/;
// A command is the paper's (x,y,z) or the five-servo (x,y,z,w,g): docs/protocol.md.
const ANGLES = '\\((\\d{1,3}),(\\d{1,3}),(\\d{1,3})(?:,(\\d{1,3}),(\\d{1,3}))?\\)';
const CMD_RE = new RegExp('^cmd ([A-Za-z0-9._-]+) ' + ANGLES + '$');
// What the server queued for an arm (any origin), and an arm's stop state: docs/protocol.md.
const ARM_CMD_RE = new RegExp('^arm ([A-Za-z0-9._-]+) ([A-Za-z0-9._-]+) ' + ANGLES + '$');
const ARM_STATE_RE = /^arm ([A-Za-z0-9._-]+) (stopped|running)$/;
// Refusals that a retry cannot cure: version, token, name taken (or replaced by a newer tab).
const FATAL_ERRORS = new Set([10, 12, 13]);

const $ = (id) => document.getElementById(id);

// ---- settings: a link's fragment fills them in once, then they live in this browser ----

function loadSettings() {
  const fragment = new URLSearchParams(location.hash.slice(1));
  for (const key of ['observer', 'controller', 'name']) {
    if (fragment.has(key)) {
      localStorage.setItem('glovearm.' + key, fragment.get(key));
    }
  }
  if (location.hash) {
    history.replaceState(null, '', location.pathname);   // keep tokens off the screen
  }
  const saved = localStorage.getItem('glovearm.name') || '';
  return {
    name: NAME_RE.test(saved) && saved.length <= 44 ? saved : 'web-' + Math.random().toString(16).slice(2, 8),
    observerToken: localStorage.getItem('glovearm.observer') || '',
    controllerToken: localStorage.getItem('glovearm.controller') || '',
  };
}

// ---- one reconnecting WebSocket for one role ----

class Link {
  constructor(role, name, token, handlers) {
    this.role = role;
    this.name = name;
    this.token = token;
    this.handlers = handlers;
    this.ws = null;
    this.retryMs = RECONNECT_MIN_MS;
    this.retryTimer = null;
    this.fatal = null;
    this.welcome = null;
    this.stopped = false;
  }

  start() {
    const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws';
    const ws = new WebSocket(url);
    this.ws = ws;
    this.welcome = null;
    ws.onopen = () => {
      let hello = `hello v=${PROTOCOL_VERSION} role=${this.role} name=${this.name}`;
      if (this.token) {
        hello += ` token=${this.token}`;
      }
      ws.send(hello);
    };
    ws.onmessage = (event) => this.receive(String(event.data));
    ws.onclose = (event) => this.closed(ws, event);
  }

  receive(text) {
    const lines = text.split('\n');
    const first = lines[0];
    if (!this.welcome && first.startsWith('welcome ')) {
      this.welcome = parseKeyValues(first);
      this.retryMs = RECONNECT_MIN_MS;
      this.handlers.onWelcome(this.welcome);
      return;
    }
    const error = /^error:(\d+) ?(.*)$/.exec(first);
    if (error && FATAL_ERRORS.has(Number(error[1]))) {
      this.fatal = `${this.role}: ${first}`;
    }
    this.handlers.onMessage(lines);
  }

  closed(ws, event) {
    if (ws !== this.ws || this.stopped) {
      return;
    }
    this.ws = null;
    this.welcome = null;
    if (this.fatal) {
      this.handlers.onDown(this.fatal, null);
      return;
    }
    const retryMs = this.retryMs;
    this.retryMs = Math.min(RECONNECT_MAX_MS, this.retryMs * 2);
    this.handlers.onDown(`${this.role} link lost (code ${event.code})`, retryMs);
    this.retryTimer = setTimeout(() => this.start(), retryMs);
  }

  send(line) {
    if (this.ws && this.ws.readyState === WebSocket.OPEN && this.welcome) {
      this.ws.send(line);
      return true;
    }
    return false;
  }

  up() {
    return this.welcome !== null;
  }

  stop() {
    this.stopped = true;
    clearTimeout(this.retryTimer);
    if (this.ws) {
      this.ws.close(1000, 'settings changed');
    }
  }
}

function parseKeyValues(line) {
  const out = {};
  for (const field of line.split(' ').slice(1)) {
    const eq = field.indexOf('=');
    if (eq > 0) {
      out[field.slice(0, eq)] = field.slice(eq + 1);
    }
  }
  return out;
}

// The angles matched from index `at` on: x, y, z, and w (wrist), g (claw) for a five-angle line.
function cmdOf(m, at) {
  const cmd = { x: Number(m[at]), y: Number(m[at + 1]), z: Number(m[at + 2]) };
  if (m[at + 3] !== undefined) {
    cmd.w = Number(m[at + 3]);
    cmd.g = Number(m[at + 4]);
  }
  return cmd;
}

function formatCmd(c) {
  return c.w === undefined ? `(${c.x},${c.y},${c.z})` : `(${c.x},${c.y},${c.z},${c.w},${c.g})`;
}

// ---- what the page knows ----

const model = {
  sources: new Map(),   // name -> { cmd, atMs }
  arms: new Map(),      // name -> { follow, told: { cmd, from } | null, stopped, replay: { name, untilMs } | null }
  traces: new Map(),    // source -> [{ x, y, atMs }]
  recordings: [],
};

function noteCommand(source, cmd) {
  const now = performance.now();
  model.sources.set(source, { cmd, atMs: now });
  const trace = model.traces.get(source) || [];
  trace.push({ x: cmd.x, y: cmd.y, atMs: now });
  while (trace.length && now - trace[0].atMs > TRACE_WINDOW_MS) {
    trace.shift();
  }
  model.traces.set(source, trace);
}

// An arm the page learns of from a stream line before the next status poll lists it.
function armEntry(name) {
  let arm = model.arms.get(name);
  if (!arm) {
    arm = { follow: null, told: null, stopped: false, replay: null };
    model.arms.set(name, arm);
  }
  return arm;
}

// What the server last queued for the arm, from whatever origin (its `arm NAME FROM (x,y,z)` line).
function noteArmCommand(name, from, cmd) {
  armEntry(name).told = { cmd, from };
}

function noteArmState(name, stopped) {
  const arm = armEntry(name);
  arm.stopped = stopped;
  if (stopped) {
    arm.replay = null;    // the server cancelled it
  }
}

function armCommand(name) {
  return model.arms.get(name)?.told?.cmd || null;
}

function applyStatus(lines) {
  const seenSources = new Set();
  const seenArms = new Set();
  for (const line of lines) {
    if (!line.startsWith('client ')) {
      continue;
    }
    const row = parseKeyValues(line);
    if (row.role === 'source') {
      seenSources.add(row.name);
      if (!model.sources.has(row.name)) {
        model.sources.set(row.name, { cmd: null, atMs: 0 });
      }
    } else if (row.role === 'arm') {
      seenArms.add(row.name);
      const arm = armEntry(row.name);
      arm.follow = row.follow === '-' ? null : row.follow;
      arm.stopped = row.stopped === '1';
      model.arms.set(row.name, arm);
    }
  }
  for (const name of [...model.sources.keys()]) {
    if (!seenSources.has(name)) {
      model.sources.delete(name);
      model.traces.delete(name);
    }
  }
  for (const name of [...model.arms.keys()]) {
    if (!seenArms.has(name)) {
      model.arms.delete(name);
    }
  }
}

function applyRecordings(lines) {
  model.recordings = lines.filter((l) => l.startsWith('recording ')).map(parseKeyValues);
}

// ---- rendering, at most once per frame ----

let renderQueued = false;
let focusChosen = false;
function render() {
  if (!renderQueued) {
    renderQueued = true;
    requestAnimationFrame(() => {
      renderQueued = false;
      renderNow();
    });
  }
}

function renderNow() {
  renderClients();
  syncSelect($('focus'), focusOptions());
  if (!focusChosen && $('focus').options.length) {
    $('focus').selectedIndex = 0;     // arms first: until the user picks, draw the first arm
  }
  syncSelect($('target-arm'), [...model.arms.keys()].map((n) => [n, n]));
  syncSelect($('record-source'), [...model.sources.keys()].map((n) => [n, n]));
  syncSelect($('recording'), model.recordings.map((r) => [r.name, `${r.name} (${r.lines} lines, ${(r.duration_ms / 1000).toFixed(1)} s${r.damaged ? `, ${r.damaged} damaged: ${r.problem} at line ${r.first_bad}` : ''})`]));
  const focus = $('focus').value;
  let cmd = null;
  let traceSource = null;
  if (focus.startsWith('arm:')) {
    const name = focus.slice(4);
    cmd = armCommand(name);
    traceSource = model.arms.get(name)?.follow;
  } else if (focus.startsWith('source:')) {
    traceSource = focus.slice(7);
    cmd = model.sources.get(traceSource)?.cmd || null;
  }
  $('focus-angles').textContent = cmd ? formatCmd(cmd) : '–';
  ArmView.drawSide($('side-view'), cmd);
  ArmView.drawTop($('top-view'), cmd);
  ArmView.drawTrace($('trace'), (traceSource && model.traces.get(traceSource)) || []);
  followArmWithSliders();
}

function focusOptions() {
  return [...[...model.arms.keys()].map((n) => ['arm:' + n, 'arm ' + n]),
    ...[...model.sources.keys()].map((n) => ['source:' + n, 'source ' + n])];
}

function renderClients() {
  const now = performance.now();
  fillList($('sources'), [...model.sources.entries()].map(([name, s]) =>
    clientItem(name, '', s.cmd)));
  fillList($('arms'), [...model.arms.entries()].map(([name, arm]) => {
    const replaying = arm.replay && arm.replay.untilMs > now ? `, replaying ${arm.replay.name}` : '';
    const stopped = arm.stopped ? ', stopped' : '';
    const item = clientItem(name, (arm.follow ? `follows ${arm.follow}` : 'follows nobody') + replaying + stopped,
      armCommand(name));
    item.classList.toggle('stopped', arm.stopped);
    return item;
  }));
  const target = model.arms.get($('target-arm').value);
  $('target-state').textContent = target ? (target.stopped ? 'stopped' : 'running') : '';
  $('target-state').className = target ? 'state ' + (target.stopped ? 'down' : 'up') : '';
}

function clientItem(name, meta, cmd) {
  const li = document.createElement('li');
  li.dataset.name = name;
  const who = document.createElement('span');
  who.className = 'name';
  who.textContent = name + ' ';
  if (meta) {
    const m = document.createElement('span');
    m.className = 'meta';
    m.textContent = meta;
    who.append(m);
  }
  const angles = document.createElement('span');
  angles.className = 'angles';
  angles.textContent = cmd ? formatCmd(cmd) : 'no command yet';
  li.append(who, angles);
  return li;
}

function fillList(ul, items) {
  if (items.length === 0) {
    const li = document.createElement('li');
    li.className = 'empty';
    li.textContent = 'none';
    items = [li];
  }
  ul.replaceChildren(...items);
}

// Keeps a <select>'s options equal to `options` ([value, text]) and its choice where possible.
function syncSelect(select, options) {
  const want = options.map(([v, t]) => v + '\u0000' + t).join('\u0001');
  if (select.dataset.options === want) {
    return;
  }
  const chosen = select.value;
  select.replaceChildren(...options.map(([v, t]) => new Option(t, v)));
  select.dataset.options = want;
  if (options.some(([v]) => v === chosen)) {
    select.value = chosen;
  }
}

// ---- connection state shown to the user ----

const linkState = { observer: null, controller: null };

function showLinks() {
  const problems = Object.values(linkState).filter((s) => s && !s.up);
  const banner = $('banner');
  if (problems.length) {
    banner.textContent = problems.map((p) => p.text).join(' · ');
    banner.hidden = false;
  } else {
    banner.hidden = true;
    banner.textContent = '';
  }
  const observerUp = linkState.observer && linkState.observer.up;
  $('link-state').textContent = observerUp ? 'live' : 'offline';
  $('link-state').className = 'state ' + (observerUp ? 'up' : 'down');
  document.querySelector('main').classList.toggle('stale', !observerUp);   // last known values only
}

function downHandler(role) {
  return (text, retryMs) => {
    const more = retryMs === null ? ' — not retrying; check the token under Connection'
      : ` — reconnecting in ${(retryMs / 1000).toFixed(1)} s`;
    linkState[role] = { up: false, text: text + more };
    showLinks();
    if (role === 'controller') {
      setControls(false, 'Control unavailable: ' + text + '.');
    }
  };
}

// ---- the observer link: live view ----

let statusTimer = null;

function startObserver(settings) {
  const link = new Link('observer', settings.name, settings.observerToken, {
    onWelcome: () => {
      linkState.observer = { up: true };
      showLinks();
      link.send('status');
      link.send('recordings');
      clearInterval(statusTimer);
      statusTimer = setInterval(() => {
        link.send('status');
      }, STATUS_PERIOD_MS);
    },
    onMessage: (lines) => {
      const first = lines[0];
      const m = CMD_RE.exec(first);
      const a = m ? null : ARM_CMD_RE.exec(first);
      const st = m || a ? null : ARM_STATE_RE.exec(first);
      if (m) {
        noteCommand(m[1], cmdOf(m, 2));
      } else if (a) {
        noteArmCommand(a[1], a[2], cmdOf(a, 3));
      } else if (st) {
        noteArmState(st[1], st[2] === 'stopped');
      } else if (first.startsWith('begin status ')) {
        applyStatus(lines);
      } else if (first.startsWith('begin recordings ')) {
        applyRecordings(lines);
      } else if (first.startsWith('error:')) {
        showReply(first, true);
      }
      render();
    },
    onDown: downHandler('observer'),
  });
  link.start();
  return link;
}

// ---- the controller link: sliders, stop, re-centre, record, replay ----

let controller = null;
let pendingCmd = null;
let sendTimer = null;
let lastTouchMs = -Infinity;

function startController(settings) {
  if (!settings.controllerToken) {
    setControls(false, 'Read-only: add a controller token under Connection to drive an arm.');
    return null;
  }
  const link = new Link('controller', settings.name + '-ctl', settings.controllerToken, {
    onWelcome: (welcome) => {
      linkState.controller = { up: true };
      showLinks();
      if (welcome.role === 'controller') {
        setControls(true, `Controlling as ${welcome.name}.`);
        link.send('recordings');
        keepAlive(link, Number(welcome.idle_ms));
      } else {
        setControls(false, `Controller token refused: admitted as ${welcome.role}, read-only.`);
      }
    },
    onMessage: (lines) => {
      const first = lines[0];
      if (first.startsWith('begin recordings ')) {
        applyRecordings(lines);
        render();
        return;
      }
      if (first.startsWith('ok record-stop ')) {
        link.send('recordings');
      }
      const halt = /^ok (stop|resume) (\S+)$/.exec(first);
      if (halt) {
        noteArmState(halt[2], halt[1] === 'stop');   // the observer's line says so too; this is sooner
        render();
      }
      const replay = /^ok replay (\S+) (\S+) lines=\d+ duration_ms=(\d+)(?: damaged=\d+ first_bad=\d+ problem=\S+)?$/.exec(first);
      if (replay && model.arms.has(replay[2])) {
        model.arms.get(replay[2]).replay = { name: replay[1], untilMs: performance.now() + Number(replay[3]) };
        render();
      }
      if (first !== 'pong') {
        showReply(first, first.startsWith('error:'));
      }
    },
    onDown: downHandler('controller'),
  });
  link.start();
  return link;
}

let keepAliveTimer = null;

function keepAlive(link, idleMs) {
  clearInterval(keepAliveTimer);
  const periodMs = Math.max(1000, Math.min(15000, idleMs / 3));
  keepAliveTimer = setInterval(() => link.send('ping'), periodMs);
}

function setControls(enabled, text) {
  $('controls').disabled = !enabled;
  $('control-state').textContent = text;
}

function showReply(text, isError) {
  $('reply').textContent = text;
  $('reply').className = 'reply' + (isError ? ' error' : '');
}

// The sliders send the paper's (x,y,z) unless "Wrist and claw" is on: then (x,y,z,w,g).
function fiveServos() {
  return $('five-servo').checked;
}

function sliderCmd() {
  const cmd = { x: Number($('slider-x').value), y: Number($('slider-y').value), z: Number($('slider-z').value) };
  if (fiveServos()) {
    cmd.w = Number($('slider-w').value);
    cmd.g = Number($('slider-g').value);
  }
  return cmd;
}

// Sets the sliders a command gives (wrist and claw only from a five-angle one).
function setSliders(cmd) {
  for (const axis of ['x', 'y', 'z', 'w', 'g']) {
    if (cmd[axis] !== undefined) {
      $('slider-' + axis).value = cmd[axis];
      $('out-' + axis).textContent = cmd[axis] + '°';
    }
  }
}

function showFiveServos() {
  for (const axis of ['w', 'g']) {
    $('slider-' + axis).disabled = !fiveServos();
  }
}

function sendToArm(cmd) {
  const arm = $('target-arm').value;
  if (!arm || !controller) {
    showReply('no arm connected', true);
    return;
  }
  if (controller.send(`send ${arm} ${formatCmd(cmd)}`)) {
    const known = model.arms.get(arm);
    if (known) {
      known.replay = null;
    }
    render();
  }
}

// Stop and Resume are the server's verbs: it detaches the arm from every stream and the arm
// client halts its board at once (docs/protocol.md, "Stop and resume").
function haltArm(verb) {
  pendingCmd = null;
  lastTouchMs = performance.now();
  const arm = $('target-arm').value;
  if (!arm || !controller) {
    showReply('no arm connected', true);
    return;
  }
  controller.send(`${verb} ${arm}`);
}

// Slider moves are coalesced: one command per SEND_PERIOD_MS carrying the newest position.
function onSliderInput() {
  lastTouchMs = performance.now();
  pendingCmd = sliderCmd();
  setSliders(pendingCmd);
  if (!sendTimer) {
    sendTimer = setTimeout(flushSlider, 0);
  }
}

function flushSlider() {
  sendTimer = null;
  if (pendingCmd) {
    const cmd = pendingCmd;
    pendingCmd = null;
    sendToArm(cmd);
    sendTimer = setTimeout(flushSlider, SEND_PERIOD_MS);
  }
}

function followArmWithSliders() {
  if (performance.now() - lastTouchMs < SLIDER_IDLE_MS || pendingCmd) {
    return;
  }
  const cmd = armCommand($('target-arm').value);
  if (cmd) {
    setSliders(cmd);
  }
}

function wireControls() {
  for (const axis of ['x', 'y', 'z', 'w', 'g']) {
    $('slider-' + axis).addEventListener('input', onSliderInput);
  }
  $('five-servo').addEventListener('change', showFiveServos);   // the next slider move sends the new line
  // Stop: drop what the sliders still had to send; the server stops the arm where it is.
  $('stop').addEventListener('click', () => haltArm('stop'));
  $('resume').addEventListener('click', () => haltArm('resume'));
  $('recentre').addEventListener('click', () => {
    pendingCmd = null;
    lastTouchMs = performance.now();
    const centre = fiveServos() ? { x: 90, y: 90, z: 90, w: 90, g: 90 } : { x: 90, y: 90, z: 90 };
    setSliders(centre);
    sendToArm(centre);
  });
  $('target-arm').addEventListener('change', () => {
    lastTouchMs = -Infinity;
    render();
  });
  $('focus').addEventListener('change', () => {
    focusChosen = true;
    render();
  });
  $('record-start').addEventListener('click', () => {
    const source = $('record-source').value;
    if (source) {
      controller?.send(`record start ${source}`);
    }
  });
  $('record-stop').addEventListener('click', () => {
    const source = $('record-source').value;
    if (source) {
      controller?.send(`record stop ${source}`);
    }
  });
  $('replay').addEventListener('click', () => {
    const recording = $('recording').value;
    const arm = $('target-arm').value;
    if (recording && arm) {
      controller?.send(`replay ${recording} ${arm}`);
    }
  });
}

// ---- start ----

let observer = null;

function connect(settings) {
  observer?.stop();
  controller?.stop();
  linkState.observer = null;
  linkState.controller = null;
  observer = startObserver(settings);
  controller = startController(settings);
}

function showSettings(settings) {
  $('set-name').value = settings.name;
  $('set-observer').value = settings.observerToken;
  $('set-controller').value = settings.controllerToken;
}

function wireSettings() {
  $('settings-form').addEventListener('submit', (event) => {
    event.preventDefault();
    const name = $('set-name').value.trim();
    if (name && !NAME_RE.test(name)) {
      showReply('a name is 1..44 characters of A-Z a-z 0-9 . _ - (not starting with .)', true);
      return;
    }
    localStorage.setItem('glovearm.name', name);
    localStorage.setItem('glovearm.observer', $('set-observer').value.trim());
    localStorage.setItem('glovearm.controller', $('set-controller').value.trim());
    const settings = loadSettings();
    showSettings(settings);
    connect(settings);
  });
}

const initial = loadSettings();
wireControls();
showFiveServos();
wireSettings();
showSettings(initial);
connect(initial);
render();
// A new link opened in the same tab changes only the fragment, which reloads nothing.
window.addEventListener('hashchange', () => {
  if (location.hash) {
    const settings = loadSettings();
    showSettings(settings);
    connect(settings);
  }
});

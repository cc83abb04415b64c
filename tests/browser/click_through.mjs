// Clicks through a shadecheck report in headless Chromium as a person would, over the
// DevTools protocol (node's own WebSocket and fetch: no package to install), and saves a
// screenshot after each step for people to look at. Run by tests/test_report_browser.cpp:
//   node --experimental-websocket click_through.mjs CHROMIUM PAGE.html OUTDIR [WIDTHxHEIGHT]
// Steps: the first view (the case the page opens on), a region clicked in the list, Swap,
// Flicker, zoom in, the orbit played. Prints one JSON line (load time, checks, failures)
// and exits 1 when a check failed, the page logged to its console or threw.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [chromiumPath, pagePath, outDir, size = '1920x1080'] = process.argv.slice(2);
const [width, height] = size.split('x').map(Number);
const profile = mkdtempSync(join(tmpdir(), 'shadecheck-cdp-'));
const browser = spawn(chromiumPath, ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
  '--disable-extensions', '--disable-dev-shm-usage', '--remote-debugging-port=0', '--user-data-dir=' + profile,
  '--window-size=' + width + ',' + height, 'about:blank'], { stdio: ['ignore', 'ignore', 'pipe'] });

const failures = [], checks = [];
const check = (ok, what) => { checks.push(what); if (!ok) failures.push(what); };
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Chromium prints "DevTools listening on ws://127.0.0.1:PORT/devtools/browser/ID".
const port = await new Promise((resolve, reject) => {
  let text = '';
  browser.stderr.on('data', (chunk) => {
    text += chunk;
    const found = /DevTools listening on ws:\/\/[^:]+:(\d+)\//.exec(text);
    if (found) resolve(found[1]);
  });
  browser.on('exit', (code) => reject(new Error('chromium exited (' + code + '): ' + text)));
  setTimeout(() => reject(new Error('chromium did not start: ' + text)), 20000);
});
const targets = await (await fetch('http://127.0.0.1:' + port + '/json/list')).json();
const socket = new WebSocket(targets.find((t) => t.type === 'page').webSocketDebuggerUrl);
await new Promise((resolve) => socket.addEventListener('open', resolve, { once: true }));

let nextId = 1;
const pending = new Map(), listeners = [];
socket.addEventListener('message', (event) => {
  const message = JSON.parse(event.data);
  if (message.id && pending.has(message.id)) {
    const { resolve, reject } = pending.get(message.id);
    pending.delete(message.id);
    if (message.error) reject(new Error(JSON.stringify(message.error))); else resolve(message.result);
  } else if (message.method) {
    for (const listener of listeners) listener(message);
  }
});
function send(method, params = {}) {
  const id = nextId++;
  socket.send(JSON.stringify({ id, method, params }));
  return new Promise((resolve, reject) => pending.set(id, { resolve, reject }));
}
async function evaluate(expression) {
  const result = await send('Runtime.evaluate', { expression, awaitPromise: true, returnByValue: true });
  if (result.exceptionDetails) throw new Error(expression + ': ' + JSON.stringify(result.exceptionDetails));
  return result.result.value;
}
async function waitFor(expression, ms = 10000) {
  const start = Date.now();
  while (Date.now() - start < ms) {
    // While the page loads its document may not exist yet: try again.
    if (await evaluate(expression).catch(() => false)) return true;
    await sleep(25);
  }
  return false;
}
async function screenshot(name) {
  const { data } = await send('Page.captureScreenshot', { format: 'png' });
  writeFileSync(join(outDir, name), Buffer.from(data, 'base64'));
}
// A real click: the mouse pressed and released at the element's middle, scrolled into view.
async function click(selector) {
  const box = await evaluate(`(() => { const e = document.querySelector(${JSON.stringify(selector)});
    if (!e) return null; e.scrollIntoView({ block: 'center' }); const r = e.getBoundingClientRect();
    return [r.left + r.width / 2, r.top + r.height / 2]; })()`);
  if (!box) throw new Error('no element ' + selector);
  for (const type of ['mouseMoved', 'mousePressed', 'mouseReleased']) {
    await send('Input.dispatchMouseEvent', { type, x: box[0], y: box[1], button: 'left', clickCount: 1 });
  }
}

const logged = [];
listeners.push((m) => {
  if (m.method === 'Runtime.consoleAPICalled') logged.push('console: ' + m.params.args.map((a) => a.value).join(' '));
  if (m.method === 'Runtime.exceptionThrown') logged.push('exception: ' + m.params.exceptionDetails.text);
});
let loadMs = null;
try {
  await send('Runtime.enable');
  await send('Page.enable');
  await send('Emulation.setDeviceMetricsOverride', { width, height, deviceScaleFactor: 1, mobile: false });
  const started = Date.now();
  await send('Page.navigate', { url: 'file://' + pagePath });
  // Loaded: the opening case's frames decoded and drawn (report.js sets data-ready).
  check(await waitFor('document.documentElement.dataset.ready === "true"', 30000), 'the page gets ready');
  loadMs = Date.now() - started;
  const inPage = Number(await evaluate('document.documentElement.dataset.readyMs'));

  // 1. The first view: the case that teaches most, its regions outlined and labelled.
  const first = await evaluate(`(() => { const d = JSON.parse(document.getElementById('report-data').textContent);
    const c = d.cases[d.firstCase]; return { index: d.firstCase, suite: c.suite, name: c.name,
    current: document.querySelector('.case-button.current').dataset.case,
    regions: c.frames ? c.frames.regions.length : 0,
    labels: [...document.querySelectorAll('#panel-a .region text')].filter((t) => t.getAttribute('visibility') === 'visible').length,
    panelWidth: document.querySelector('#panel-a .viewport').clientWidth }; })()`);
  check(first.current === String(first.index), 'the first view is the case the page opens on');
  check(first.regions === 0 || first.labels > 0, 'the first view labels its largest regions');
  await screenshot('1-first-view.png');

  // 2. A region: clicking its entry zooms every panel to it.
  if (first.regions) {
    const before = await evaluate("document.getElementById('zoom-level').textContent");
    await click('#regions button');
    await sleep(100);
    check(await evaluate("document.getElementById('zoom-level').textContent") !== before, 'clicking a region zooms to it');
    check(await evaluate("document.querySelector('#panel-a .selected').getAttribute('visibility') === 'visible'"),
          'the chosen region is marked');
    await screenshot('2-region.png');
  }

  // 3. Swap: panel A shows the reference.
  await click('#swap');
  await sleep(50);
  check(await evaluate("document.querySelector('#panel-a .frame-name').classList.contains('reference')"), 'Swap puts the reference in A');
  await screenshot('3-swap.png');
  await click('#swap');

  // 4. Flicker: A alternates between the frames twice a second, until clicked again.
  await click('#flicker');
  const seen = new Set();
  for (let i = 0; i < 12; i++) {
    seen.add(await evaluate("document.querySelector('#panel-a .frame-name').className"));
    await sleep(100);
  }
  check(seen.size === 2, 'Flicker alternates panel A');
  await click('#flicker');
  check(await evaluate("document.getElementById('flicker').getAttribute('aria-pressed') === 'false'"), 'Flicker stops');

  // 5. Zoom: labels keep their screen size (16 px), outlines their stroke: crisp.
  await click('#fit');
  await click('#zoom-in');
  await click('#zoom-in');
  await sleep(100);
  const zoomed = await evaluate(`(() => { const t = [...document.querySelectorAll('#panel-a .region text')]
    .find((e) => e.getAttribute('visibility') === 'visible'); if (!t) return null;
    return t.getBoundingClientRect().height; })()`);
  check(zoomed === null || (zoomed > 10 && zoomed < 30), 'labels keep their size when zoomed in (' + zoomed + ' px)');
  await screenshot('4-zoom.png');
  await click('#fit');

  // 6. The orbit: Play steps the frames.
  if (await evaluate("!!document.querySelector('.animation')")) {
    const frame = "document.querySelector('.animation .frame-label').textContent";
    const before = await evaluate(frame);
    await click('.animation .play');
    await sleep(800);
    check(await evaluate(frame) !== before, 'Play steps the orbit');
    await click('.animation .play');
    await evaluate("document.querySelector('.animation').scrollIntoView()");
    await screenshot('5-orbit.png');
  }
  for (const line of logged) failures.push(line);
  console.log(JSON.stringify({ loadMs, readyInPageMs: inPage, first, checks: checks.length, failures }));
} catch (error) {
  failures.push(String(error && error.stack ? error.stack : error));
  console.log(JSON.stringify({ loadMs, checks: checks.length, failures }));
} finally {
  socket.close();
  browser.kill();
  await new Promise((resolve) => browser.on('exit', resolve));
  // Chromium's helper processes may still be writing into the profile a moment after the
  // browser itself exits (seen on a loaded machine: ENOTEMPTY): retry, and a profile left
  // in the temporary folder is said, not counted as a failed check.
  try {
    rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 });
  } catch (error) {
    console.error('note: could not remove the browser profile ' + profile + ': ' + error.message);
  }
}
process.exit(failures.length ? 1 : 0);

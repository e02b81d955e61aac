// Browser test of `graspfn serve`: Debian's Chromium, headless, driven by playwright-core.
//
// Starts the server built by `cargo test --release --workspace` (target/release/graspfn,
// or $GRASPFN_BIN) on a free port of 127.0.0.1, loads the page, uploads
// examples/flint.json, checks the plans' angles (against the API's own answer) and the
// pictures, draws a triangle by clicks and checks its plan, draws a bow tie and checks
// that the reader's error is shown, and saves screenshots in web-tests/screenshots/
// (ignored by git). Ends by itself within TIME_LIMIT_MS, kills the server, and prints
// one pass/fail line.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { createServer as createHttpServer } from 'node:http';
import { mkdirSync, existsSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..');
const bin = process.env.GRASPFN_BIN || join(root, 'target', 'release', 'graspfn');
const chromePath = process.env.CHROMIUM || '/usr/bin/chromium';
const shots = join(here, 'screenshots');
const TIME_LIMIT_MS = 180_000;

let server = null;
let browser = null;
let passed = 0;
let failed = 0;
const failures = [];

function check(name, ok, detail = '') {
  if (ok) {
    passed++;
    console.log('  ok   ' + name);
  } else {
    failed++;
    failures.push(name + (detail ? ': ' + detail : ''));
    console.log('  FAIL ' + name + (detail ? ': ' + detail : ''));
  }
}

async function cleanup() {
  if (browser) { try { await browser.close(); } catch (e) { /* gone */ } browser = null; }
  if (server && server.exitCode === null) { server.kill('SIGTERM'); }
}

function finish(code) {
  console.log(`browser test: ${passed} passed, ${failed} failed`);
  console.log(code === 0 && failed === 0 ? 'browser test: PASS' : 'browser test: FAIL' + (failures.length ? ' (' + failures.join('; ') + ')' : ''));
  process.exit(code === 0 && failed === 0 ? 0 : 1);
}

const watchdog = setTimeout(async () => {
  failed++;
  failures.push(`did not finish within ${TIME_LIMIT_MS / 1000} s`);
  await cleanup();
  finish(1);
}, TIME_LIMIT_MS);

function freePort() {
  return new Promise((res, rej) => {
    const s = createServer();
    s.once('error', rej);
    s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => res(p)); });
  });
}

function startServer(port) {
  return new Promise((res, rej) => {
    server = spawn(bin, ['serve', '--port', String(port), '--host', '127.0.0.1'], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const t = setTimeout(() => rej(new Error('the server did not say it was listening within 20 s: ' + out)), 20_000);
    server.stdout.on('data', (d) => { out += d; if (out.includes('listening on')) { clearTimeout(t); res(); } });
    server.stderr.on('data', (d) => { process.stderr.write('[server] ' + d); });
    server.on('exit', (c) => { clearTimeout(t); rej(new Error('the server exited with ' + c + ': ' + out)); });
    server.on('error', (e) => { clearTimeout(t); rej(e); });
  });
}

const fmt2 = (x) => { const s = Number(x).toFixed(2); return s === '-0.00' ? '0.00' : s; };

async function apiPlan(base, body, pushGrasp) {
  const r = await fetch(base + '/api/plan' + (pushGrasp ? '?push_grasp=true' : ''), {
    method: 'POST', body, headers: { 'Content-Type': 'application/octet-stream' },
  });
  if (r.status !== 200) throw new Error('/api/plan answered ' + r.status + ': ' + await r.text());
  return r.json();
}

// What a positive case must show: no error, the plans' angles, every picture.
async function checkShown(page, what, base, body) {
  const err = await page.$eval('#error', (e) => (e.hidden ? '' : e.textContent));
  check(`${what}: no error shown`, err === '', err);
  for (const [id, pg] of [['plan-squeeze', false], ['plan-push-grasp', true]]) {
    const plan = await apiPlan(base, body, pg);
    const text = await page.$eval(`#${id} .actions`, (e) => e.textContent).catch(() => '');
    const want = plan.actions_deg.map((a) => fmt2(a) + '°');
    check(`${what}: ${id} shows the actions ${want.join(', ')}`, want.every((w) => text.includes(w)) && text.startsWith(plan.actions_deg.length + ':'), text);
    const fin = await page.$eval(`#${id} .final`, (e) => e.textContent).catch(() => '');
    check(`${what}: ${id} shows the final angle ${fmt2(plan.final_deg)}°`, fin.includes(fmt2(plan.final_deg) + '°'), fin);
  }
  const pics = await page.$$eval('figure.pic', (fs) => fs.map((f) => {
    const svg = f.querySelector('svg');
    const b = svg ? svg.getBoundingClientRect() : null;
    return { name: f.dataset.picture, nodes: svg ? svg.querySelectorAll('*').length : 0, w: b ? b.width : 0, h: b ? b.height : 0, inTraces: !!f.closest('details') };
  }));
  check(`${what}: 8 pictures`, pics.length === 8, String(pics.length));
  for (const p of pics) {
    check(`${what}: picture ${p.name} is drawn`, p.nodes > 20 && (p.inTraces || (p.w > 200 && p.h > 100)), JSON.stringify(p));
  }
  const rows = await page.$$eval('#table-diameter tbody tr', (r) => r.length);
  check(`${what}: the extrema table has rows`, rows > 0, String(rows));
  const stages = await page.$$eval('#plan-squeeze table.stages tbody tr', (r) => r.length);
  check(`${what}: the plan table has its stages`, stages > 0, String(stages));
  // The animations: both canvases painted, and the time moving on.
  const ink = await page.$$eval('.anim canvas', (cs) => cs.map((c) => {
    const ctx = c.getContext('2d');
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200)) n++;
    return n;
  }));
  check(`${what}: both animations are painted`, ink.length === 2 && ink.every((n) => n > 2000), JSON.stringify(ink));
  const t0 = await page.$eval('#anim-squeeze .scrub', (e) => Number(e.value));
  await page.waitForTimeout(700);
  const t1 = await page.$eval('#anim-squeeze .scrub', (e) => Number(e.value));
  check(`${what}: the squeeze animation runs`, t1 !== t0, `${t0} → ${t1}`);
}

async function main() {
  if (!existsSync(bin)) throw new Error(`no ${bin}: build it first (cargo build --release -p graspfn-cli)`);
  if (!existsSync(chromePath)) throw new Error(`no ${chromePath}: apt-get install chromium`);
  mkdirSync(shots, { recursive: true });
  const port = await freePort();
  await startServer(port);
  const base = `http://127.0.0.1:${port}`;
  console.log('browser test: server at ' + base);

  browser = await chromium.launch({
    executablePath: chromePath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const pageErrors = [];
  const foreign = [];
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push('console: ' + m.text()); });
  await page.route('**/*', (route) => {
    const u = new URL(route.request().url());
    if (u.origin !== base) { foreign.push(u.href); return route.abort(); }
    return route.continue();
  });

  await page.goto(base + '/', { waitUntil: 'load', timeout: 20_000 });
  check('the page loads with its drawing board', await page.isVisible('#board'));
  const flint = join(root, 'examples', 'flint.json');

  // 0. It opens with the flint stone already analysed: a newcomer sees pictures at once.
  await page.waitForSelector('body[data-shown="flint stone"]', { timeout: 30_000 });
  await page.waitForTimeout(900);
  await checkShown(page, 'opening example', base, readFileSync(flint));

  // 1. The flint stone, uploaded.
  await page.evaluate(() => { delete document.body.dataset.shown; });
  await page.setInputFiles('#file', flint);
  await page.waitForSelector('body[data-shown="flint stone"]', { timeout: 30_000 });
  await page.waitForTimeout(900); // let the animation reach its first turns
  await checkShown(page, 'flint', base, readFileSync(flint));
  await page.screenshot({ path: join(shots, 'flint.png'), fullPage: true });
  await page.locator('#anim-push-grasp').screenshot({ path: join(shots, 'flint-push-grasp-animation.png') });

  // 1b. The tolerance sliders plan again: a gripper angle error makes a plan made for it.
  await page.evaluate(() => { delete document.body.dataset.shown; });
  await page.locator('#tol-angle').fill('2');
  await page.waitForSelector('body[data-shown="flint stone"]', { timeout: 30_000 });
  const made = await page.textContent('#plan-summary');
  check('the angle-error slider re-plans for ±2°', made.includes('made for gripper errors of ±2.00°'), made);
  const robust = await (await fetch(base + '/api/plan?push_grasp=true&angle_error=2', {
    method: 'POST', body: readFileSync(flint), headers: { 'Content-Type': 'application/json' },
  })).json();
  const pgText = await page.$eval('#plan-push-grasp .actions', (e) => e.textContent).catch(() => '');
  check('the page shows the API\'s plan for ±2°', robust.actions_deg.every((x) => pgText.includes(fmt2(x) + '°')), pgText);
  await page.locator('#tol-angle').fill('0');
  await page.waitForTimeout(600);

  // 2. A triangle drawn by clicks, closed on its first vertex.
  check('Clear is off on an empty board', await page.isDisabled('#clear'));
  // Mouse positions are in the viewport: bring the board into it first.
  const boardAt = async () => {
    await page.locator('#board').scrollIntoViewIfNeeded();
    const box = await page.locator('#board').boundingBox();
    return (u, v) => [box.x + u * 24, box.y + 360 - v * 24];
  };
  let at = await boardAt();
  const tri = [[4, 3], [14, 3], [7, 11]];
  for (const [u, v] of [...tri, tri[0]]) {
    const [x, y] = at(u, v);
    await page.mouse.move(x + 2, y - 3); // off the grid point: snapping puts it back
    await page.mouse.click(x + 2, y - 3);
  }
  await page.waitForSelector('body[data-shown="drawn polygon"]', { timeout: 30_000 });
  await page.waitForTimeout(900);
  const triBody = JSON.stringify({ name: 'drawn polygon', polygon: tri });
  await checkShown(page, 'drawn triangle', base, triBody);
  const status = await page.textContent('#draw-status');
  check('the board says the polygon is closed', status.startsWith('Closed: 3 vertices'), status);
  await page.screenshot({ path: join(shots, 'drawn-triangle.png'), fullPage: true });
  await page.locator('#input').screenshot({ path: join(shots, 'drawn-triangle-board.png') });

  // 2b. The shape-tolerance slider plans again for every triangle whose vertices are
  // within 0.3% of its width of the drawn ones, and says how well they are oriented.
  await page.evaluate(() => { delete document.body.dataset.shown; });
  await page.locator('#tol-shape').fill('0.3');
  await page.waitForSelector('body[data-shown="drawn polygon"]', { timeout: 30_000 });
  const shaped = await page.textContent('#plan-summary');
  check('the shape slider re-plans for a shape tolerance', /Squeeze plan: \d+ actions?.*every vertex within .* of its place \(ending within ±/.test(shaped), shaped);
  await page.evaluate(() => { delete document.body.dataset.shown; });
  await page.locator('#tol-shape').fill('0');
  await page.waitForSelector('body[data-shown="drawn polygon"]', { timeout: 30_000 });

  check('no script or console errors on the page', pageErrors.length === 0, pageErrors.join(' | '));
  // From here on the server's 400 is expected (the browser logs it to the console).
  pageErrors.length = 0;

  // 3. A bow tie is refused with the reader's message, shown clearly.
  await page.click('#clear');
  at = await boardAt();
  for (const [u, v] of [[3, 3], [12, 10], [12, 3], [3, 10], [3, 3]]) {
    const [x, y] = at(u, v);
    await page.mouse.click(x, y);
  }
  await page.waitForSelector('#error:not([hidden])', { timeout: 30_000 });
  const err = await page.textContent('#error');
  check('a self-crossing polygon shows the reader\'s error', /Bad input:.*intersects itself/.test(err), err);
  await page.screenshot({ path: join(shots, 'error.png') });

  const scriptErrors = pageErrors.filter((e) => !/status of 400/.test(e));
  check('no script errors on the page after the bad input', scriptErrors.length === 0, scriptErrors.join(' | '));
  check('nothing requested from other hosts', foreign.length === 0, foreign.join(' '));

  // 4. A page on another port posts a part to the API with a text/plain form (no CORS
  // preflight): refused with 403 before anything is read or computed.
  const evil = createHttpServer((req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html' });
    res.end(`<!doctype html><form id="f" method="POST" enctype="text/plain" action="${base}/api/report">
      <input name='{"polygon":[[0,0],[1,0],[0,1]],"units":"<script>document.title=1</script>","x":"' value='"}'></form>
      <script>document.getElementById('f').submit()</script>`);
  });
  await new Promise((r) => evil.listen(0, '127.0.0.1', r));
  const other = await browser.newContext();
  const attack = await other.newPage();
  const answer = attack.waitForResponse((r) => r.url().startsWith(base + '/api/'), { timeout: 20_000 });
  await attack.goto(`http://127.0.0.1:${evil.address().port}/`);
  const r = await answer;
  const text = await r.text();
  check('a cross-origin form post is refused with 403', r.status() === 403 && /"kind": "forbidden"/.test(text), r.status() + ' ' + text);
  await other.close();
  evil.close();
}

main()
  .then(async () => { clearTimeout(watchdog); await cleanup(); finish(0); })
  .catch(async (e) => {
    clearTimeout(watchdog);
    failed++;
    failures.push(String(e && e.message ? e.message : e));
    console.log('  FAIL ' + (e && e.stack ? e.stack : e));
    await cleanup();
    finish(1);
  });

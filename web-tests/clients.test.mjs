// Clients of `graspfn serve` as they are: Node's fetch and http.request, and Python's
// urllib, each sending an oversized body whole before reading, must see the JSON 413
// (they saw EPIPE: the server closed the connection after about 64 KB); and a soak test:
// 2 000 requests from 20 concurrent clients, good, bad, oversized and slow mixed, each
// answered as it should be, and the server's resident memory at the end within 20% of
// what it was after the first 100.
//
// Starts target/release/graspfn (or $GRASPFN_BIN) on a free port; prints one pass/fail
// line.
import { spawn, spawnSync } from 'node:child_process';
import { createServer } from 'node:net';
import { connect } from 'node:net';
import http from 'node:http';
import { readFileSync, existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..');
const bin = process.env.GRASPFN_BIN || join(root, 'target', 'release', 'graspfn');
const MiB = 1024 * 1024;
const SOAK = Number(process.env.SOAK || 2000);
let passed = 0;
let failed = 0;
const failures = [];
function check(name, ok, detail = '') {
  if (ok) { passed++; console.log('  ok   ' + name); } else {
    failed++; failures.push(name + (detail ? ': ' + detail : '')); console.log('  FAIL ' + name + (detail ? ': ' + detail : ''));
  }
}

function freePort() {
  return new Promise((res, rej) => {
    const s = createServer();
    s.once('error', rej);
    s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => res(p)); });
  });
}

let server = null;
function startServer(port, extra) {
  return new Promise((res, rej) => {
    server = spawn(bin, ['serve', '--port', String(port), ...extra], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const t = setTimeout(() => rej(new Error('no "listening" within 20 s: ' + out)), 20_000);
    server.stdout.on('data', (d) => { out += d; if (out.includes('listening on')) { clearTimeout(t); res(); } });
    server.stderr.on('data', (d) => process.stderr.write('[server] ' + d));
  });
}

function rssKiB(pid) {
  const s = readFileSync(`/proc/${pid}/status`, 'utf8');
  return Number(/VmRSS:\s+(\d+)/.exec(s)[1]);
}

const isJson413 = (status, text) => {
  try { return status === 413 && JSON.parse(text).kind === 'too-large'; } catch (e) { return false; }
};

function httpRequest(base, path, body, headers = {}) {
  return new Promise((res) => {
    const u = new URL(base + path);
    const req = http.request({ host: u.hostname, port: u.port, path: u.pathname + u.search, method: 'POST',
      headers: { 'Content-Type': 'application/json', 'Content-Length': body.length, ...headers } }, (r) => {
      let text = '';
      r.setEncoding('utf8');
      r.on('data', (d) => { text += d; });
      r.on('end', () => res({ status: r.statusCode, text }));
    });
    req.on('error', (e) => res({ status: 0, text: String(e) }));
    req.end(body);
  });
}

// A request whose headers and body trickle in: the server must answer (408) or close,
// not hold a worker or a queue place.
function slowRequest(port) {
  return new Promise((res) => {
    const s = connect(port, '127.0.0.1');
    let out = '';
    s.on('data', (d) => { out += d; });
    s.on('error', () => {});
    s.on('close', () => res(out));
    s.write(`POST /api/analyze HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{"poly`);
  });
}

async function main() {
  if (!existsSync(bin)) throw new Error(`no ${bin}: build it first`);
  const port = await freePort();
  await startServer(port, ['--host', '127.0.0.1', '--body-timeout', '2']);
  const base = `http://127.0.0.1:${port}`;
  const flint = readFileSync(join(root, 'examples', 'flint.json'));

  // 1. Oversized bodies, sent whole.
  for (const size of [17 * MiB, 60 * MiB]) {
    const body = Buffer.alloc(size, 32);
    const what = (size / MiB) + ' MiB';
    try {
      const r = await fetch(base + '/api/analyze', { method: 'POST', body, headers: { 'Content-Type': 'application/json' } });
      const text = await r.text();
      check(`Node fetch, ${what}: the JSON 413`, isJson413(r.status, text), r.status + ' ' + text.slice(0, 200));
    } catch (e) {
      check(`Node fetch, ${what}: the JSON 413`, false, String(e.cause || e));
    }
    const r = await httpRequest(base, '/api/analyze', body);
    check(`Node http.request, ${what}: the JSON 413`, isJson413(r.status, r.text), r.status + ' ' + r.text.slice(0, 200));
    const py = spawnSync('python3', ['-c', `
import sys, urllib.request, urllib.error
req = urllib.request.Request(sys.argv[1], data=b" " * int(sys.argv[2]), headers={"Content-Type": "application/json"})
try:
    urllib.request.urlopen(req)
    print("200")
except urllib.error.HTTPError as e:
    print(e.code, e.read().decode())
except Exception as e:
    print("0", repr(e))
`, base + '/api/analyze', String(size)], { encoding: 'utf8', maxBuffer: 1 << 20 });
    if (py.error) {
      check(`Python urllib, ${what}: the JSON 413`, false, 'no python3: ' + py.error.message);
    } else {
      const out = (py.stdout || '').trim();
      const sp = out.indexOf(' ');
      check(`Python urllib, ${what}: the JSON 413`, isJson413(Number(out.slice(0, sp)), out.slice(sp + 1)), out.slice(0, 200) + py.stderr);
    }
  }

  // 2. The soak: 2 000 requests, 20 at a time.
  const good = flint;
  const bad = Buffer.from('{"polygon": [[0,0],[1,1],[1,0],[0,1]]}');
  const big = Buffer.alloc(17 * MiB, 32);
  let rss100 = 0;
  let wrong = [];
  let done = 0;
  const one = async (i) => {
    const k = i % 20;
    if (k === 7) {
      const out = await slowRequest(port);
      const ok = out === '' || /^HTTP\/1\.1 408/.test(out);
      if (!ok) wrong.push(`#${i} slow: ${out.slice(0, 80)}`);
    } else if (k === 13) {
      const r = await httpRequest(base, '/api/analyze', big);
      if (!isJson413(r.status, r.text)) wrong.push(`#${i} oversized: ${r.status}`);
    } else if (k % 3 === 0) {
      const r = await httpRequest(base, '/api/plan', bad);
      if (r.status !== 400 || JSON.parse(r.text).kind !== 'bad-input') wrong.push(`#${i} bad: ${r.status}`);
    } else {
      const route = ['/api/analyze', '/api/plan', '/api/plan?push_grasp=true', '/api/view'][k % 4];
      const r = await httpRequest(base, route, good);
      if (r.status !== 200) wrong.push(`#${i} ${route}: ${r.status} ${r.text.slice(0, 80)}`);
    }
    done++;
  };
  // Memory is read with nothing in flight: after the first 100 (all answered), and at
  // the end.
  const t0 = Date.now();
  const run = async (from, to) => {
    let next = from;
    await Promise.all(Array.from({ length: 20 }, async () => {
      while (next < to) { const i = next++; await one(i); }
    }));
    // The server gives freed pages back once a second.
    await new Promise((r) => setTimeout(r, 1500));
  };
  await run(0, 100);
  rss100 = rssKiB(server.pid);
  if (process.env.SOAK_TRACE) {
    for (let k = 100; k < SOAK; k += 1000) {
      await run(k, Math.min(SOAK, k + 1000));
      console.log(`  rss after ${Math.min(SOAK, k + 1000)}, quiet: ${rssKiB(server.pid)} KiB`);
    }
  } else {
    await run(100, SOAK);
  }
  const rssEnd = rssKiB(server.pid);
  check('soak: 2000 requests, each answered as it should be', wrong.length === 0, wrong.slice(0, 5).join('; ') + ` (${wrong.length} wrong)`);
  // Within 20%, or 4 MiB where 20% is less: at a baseline of about 11 MB, which requests
  // happen to be in flight when a malloc arena grows moves the quiet figure by a few MB
  // (measured 9.8 to 14.5 MB at the end over runs); a leak of the kind this guards
  // against grew by 1.4 GB.
  const allowed = Math.max(1.2 * rss100, rss100 + 4096);
  check(`soak: resident memory ${rssEnd} KiB at the end, within 20% (or 4 MiB) of ${rss100} KiB after the first 100`,
    rssEnd <= allowed, `${rssEnd} vs ${rss100}`);
  console.log(`clients test: soak took ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

main()
  .catch((e) => { failed++; failures.push(String(e && e.message ? e.message : e)); console.log('  FAIL ' + (e && e.stack ? e.stack : e)); })
  .finally(() => {
    if (server) server.kill('SIGTERM');
    console.log(`clients test: ${passed} passed, ${failed} failed`);
    console.log(failed === 0 ? 'clients test: PASS' : 'clients test: FAIL (' + failures.join('; ') + ')');
    process.exit(failed === 0 ? 0 : 1);
  });

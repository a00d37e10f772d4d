// node json_equal.mjs GOLDEN.json ACTUAL.json: exit 0 when the two race summaries are equal in
// every key but the wall-clock ones, numbers compared exactly (JSON.parse of the same shortest
// decimal gives the same double, so equal here is equal bit for bit); else print what differs.
import { readFileSync } from 'node:fs';

const CLOCK = new Set(['wallTime', 'racelineSolveTime', 'files']);
const CLOCK_LATENCY = new Set(['mean', 'p99', 'max']);

function strip(value, path) {
  if (Array.isArray(value)) return value.map((v, i) => strip(v, `${path}[${i}]`));
  if (value === null || typeof value !== 'object') return value;
  const out = {};
  for (const [k, v] of Object.entries(value)) {
    if (CLOCK.has(k)) continue;
    // control.latency is the controller's compute time; perception.latency is the configured
    // delay when latencyMode is "fixed" (repeatable), the compute time when "measured".
    if (path === '.control.latency' && CLOCK_LATENCY.has(k)) continue;
    out[k] = strip(v, `${path}.${k}`);
  }
  return out;
}

function diff(a, b, path, out) {
  if (typeof a !== typeof b || Array.isArray(a) !== Array.isArray(b) || (a === null) !== (b === null)) {
    out.push(`${path}: ${JSON.stringify(a)} != ${JSON.stringify(b)}`);
  } else if (a !== null && typeof a === 'object') {
    for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
      if (!(k in a)) out.push(`${path}.${k}: missing in the golden file`);
      else if (!(k in b)) out.push(`${path}.${k}: missing`);
      else diff(a[k], b[k], `${path}.${k}`, out);
    }
  } else if (a !== b) {
    out.push(`${path}: golden ${JSON.stringify(a)}, got ${JSON.stringify(b)}`);
  }
  return out;
}

const [golden, actual] = process.argv.slice(2).map((f) => strip(JSON.parse(readFileSync(f, 'utf8')), ''));
const differences = diff(golden, actual, '', []);
for (const d of differences) console.log(d);
process.exit(differences.length === 0 ? 0 : 1);

// `npm run bench`: cobweb against assimp, side by side, on the same generated UV sphere.
//
//   node scripts/bench.mjs [--runs N] [--segments 700] [--rings 700] [--build-wasm] [--no-wasm] [--no-assimpjs]
//   (--build-wasm rebuilds web/src/wasm/pkg first; without it an existing build is used)
//
// Native: `cobweb convert x.cob x.glb` against `assimp export x.cob x.glb -fglb2`.
// Node:   the WASM build (web/src/wasm/pkg, the code the browser runs) against assimpjs 0.0.10.
// Both flavours of the sphere, made by the project's own writer (`cobweb synth-sphere`). Every
// run is its own process, measured by /usr/bin/time (peak RSS); tools alternate, the disk is
// synced before each run, the first round is a warm-up, the median of the rest is reported.
// Node tools are timed inside the child from reading the input to writing the GLB (Node start
// and module instantiation excluded, and recorded apart), so that both sides of each pair are
// timed on the same work.
// Results: bench-results.json at the top, a markdown table on stdout, in README.md and docs/benchmarks.md,
// raw runs in bench-out/.
import { spawnSync } from 'node:child_process';
import { closeSync, copyFileSync, existsSync, fstatSync, mkdirSync, openSync, readFileSync, readSync, rmSync, statSync, writeFileSync, writeSync } from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { main, root, run, step } from './lib.mjs';

const outDir = join(root, 'bench-out');
const nodePrefix = join(outDir, 'node');
const pkgDir = join(root, 'web', 'src', 'wasm', 'pkg');
const built = join(root, 'rust', 'target', 'release', 'cobweb');
// A private copy: the shared target dir may be rebuilt by someone else while we measure.
const cobweb = join(outDir, 'cobweb');
const ASSIMPJS = 'assimpjs@0.0.10';

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 && process.argv[i + 1] ? Number(process.argv[i + 1]) : fallback;
}

const flag = (name) => process.argv.includes(`--${name}`);

// ---------------------------------------------------------------------------------------------
// Child mode: one Node conversion, reporting its own timings as JSON on stdout.

async function child(tool, input, output) {
  const started = performance.now();
  let convert;
  // A Buffer is a Uint8Array already: assimpjs takes it as it is read, without a copy.
  let readInput = (path) => readFileSync(path);
  if (tool === 'cobweb-wasm') {
    const pkg = await import(pathToFileURL(join(pkgDir, 'cobweb_wasm.js')).href);
    pkg.initSync({ module: readFileSync(join(pkgDir, 'cobweb_wasm_bg.wasm')) });
    // As the viewer's worker does: the file read straight into the codec's memory (Incoming),
    // not into a buffer of its own that is then copied in.
    readInput = (path) => {
      const fd = openSync(path, 'r');
      try {
        const size = fstatSync(fd).size;
        const incoming = new pkg.Incoming('sphere.cob', size);
        const view = incoming.view();
        for (let at = 0; at < size;) {
          const n = readSync(fd, view, at, size - at, at);
          if (n <= 0) throw new Error(`${path}: the file ended at byte ${at} of ${size}`);
          at += n;
        }
        return incoming;
      } finally {
        closeSync(fd);
      }
    };
    // The GLB's pieces go to the file straight from the codec's memory (`write_glb`), as a Node
    // caller converting files does; the viewer's worker takes them in one JS array (`glb()`),
    // which costs a 23.5 MB array and its copy more here.
    convert = (name, incoming, output) => {
      const doc = pkg.Document.open_incoming(name, incoming, () => {});
      try {
        const fd = openSync(output, 'w');
        try {
          doc.write_glb((piece) => {
            for (let at = 0; at < piece.length;) at += writeSync(fd, piece, at);
          });
        } finally {
          closeSync(fd);
        }
      } finally {
        doc.free();
      }
    };
  } else if (tool === 'assimpjs') {
    const require = createRequire(join(nodePrefix, 'package.json'));
    const ajs = await require('assimpjs')();
    convert = (name, bytes, output) => {
      const list = new ajs.FileList();
      list.AddFile(name, bytes);
      const result = ajs.ConvertFileList(list, 'glb2');
      if (!result.IsSuccess() || result.FileCount() === 0) throw new Error(`assimpjs: ${result.GetErrorCode()}`);
      writeFileSync(output, result.GetFile(0).GetContent());
    };
  } else {
    throw new Error(`unknown tool ${tool}`);
  }
  const ready = performance.now();
  const cpu0 = process.cpuUsage();
  convert('sphere.cob', readInput(input), output);
  const cpu = process.cpuUsage(cpu0);
  const done = performance.now();
  process.stdout.write(JSON.stringify({
    init_s: (ready - started) / 1000,
    convert_s: (done - ready) / 1000,
    cpu_s: (cpu.user + cpu.system) / 1e6,
  }));
}

// ---------------------------------------------------------------------------------------------
// Measuring.

/** Runs argv under /usr/bin/time; returns wall and CPU seconds, peak MB and the child's stdout. */
function measure(argv) {
  const timeFile = join(outDir, 'time.txt');
  rmSync(timeFile, { force: true });
  const t0 = process.hrtime.bigint();
  const r = spawnSync('/usr/bin/time', ['-f', '%M %U %S', '-o', timeFile, ...argv], {
    cwd: root,
    encoding: 'utf8',
    maxBuffer: 64 << 20,
    timeout: 20 * 60 * 1000,
  });
  const wall = Number(process.hrtime.bigint() - t0) / 1e9;
  if (r.error) throw new Error(`${argv[0]}: ${r.error.message}`);
  const [peakKb, user, sys] = readFileSync(timeFile, 'utf8').trim().split('\n').pop().split(' ').map(Number);
  return { status: r.status, wall, cpu: user + sys, peakMb: peakKb / 1024, stdout: r.stdout, stderr: r.stderr };
}

function isGlb(path) {
  if (!existsSync(path) || statSync(path).size < 20) return false;
  return readFileSync(path).subarray(0, 4).toString('latin1') === 'glTF';
}

const tools = {
  'cobweb-cli': (input, output) => {
    const m = measure([cobweb, '--quiet', 'convert', input, output]);
    return { ...m, seconds: m.wall };
  },
  assimp: (input, output) => {
    const m = measure(['assimp', 'export', input, output, '-fglb2']);
    return { ...m, seconds: m.wall };
  },
  'cobweb-wasm': (input, output) => nodeTool('cobweb-wasm', input, output),
  assimpjs: (input, output) => nodeTool('assimpjs', input, output),
};

function nodeTool(tool, input, output) {
  const m = measure([process.execPath, '--max-old-space-size=8192', join(root, 'scripts', 'bench.mjs'), '--child', tool, input, output]);
  if (m.status !== 0) return { ...m, seconds: null };
  const inner = JSON.parse(m.stdout);
  return { ...m, seconds: inner.convert_s, cpu: inner.cpu_s, init_s: inner.init_s };
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

// ---------------------------------------------------------------------------------------------
// Preparing.

function ensureAssimp() {
  if (spawnSync('assimp', ['version']).status === 0) return true;
  step('Installing assimp-utils (Debian)');
  spawnSync('apt-get', ['update'], { stdio: 'inherit' });
  const r = spawnSync('apt-get', ['install', '-y', 'assimp-utils'], { stdio: 'inherit' });
  return r.status === 0 && spawnSync('assimp', ['version']).status === 0;
}

function ensureAssimpjs() {
  if (existsSync(join(nodePrefix, 'node_modules', 'assimpjs', 'dist', 'assimpjs.js'))) return true;
  step(`Installing ${ASSIMPJS} into bench-out/node`);
  mkdirSync(nodePrefix, { recursive: true });
  if (!existsSync(join(nodePrefix, 'package.json'))) {
    writeFileSync(join(nodePrefix, 'package.json'), JSON.stringify({ name: 'cobweb-bench', private: true }) + '\n');
  }
  const r = spawnSync('npm', ['install', '--no-save', '--prefix', nodePrefix, ASSIMPJS], { stdio: 'inherit' });
  return r.status === 0;
}

function ensureWasm() {
  if (existsSync(join(pkgDir, 'cobweb_wasm.js')) && !flag('build-wasm')) return true;
  step('Building the WASM package (npm run build:wasm)');
  const r = spawnSync('npm', ['run', 'build:wasm'], { cwd: root, stdio: 'inherit' });
  return r.status === 0 && existsSync(join(pkgDir, 'cobweb_wasm.js'));
}

/** The CPU's model name, with its family and model where Linux says them: these virtual machines
 *  name Zen 1, Zen 3 and Zen 4 EPYCs alike ("AMD EPYC"), and they differ twofold in speed. */
function cpuName() {
  const name = os.cpus()[0]?.model ?? 'unknown CPU';
  let info = '';
  try {
    info = readFileSync('/proc/cpuinfo', 'utf8');
  } catch {
    return name;
  }
  const field = (key) => info.match(new RegExp(`^${key}\\s*: (\\d+)$`, 'm'))?.[1];
  const family = field('cpu family');
  const model = field('model');
  return family && model ? `${name}, family ${family} model ${model}` : name;
}

function machine() {
  const cpus = os.cpus();
  const dpkg = spawnSync('dpkg-query', ['-W', '-f', '${Version}', 'assimp-utils'], { encoding: 'utf8' });
  const assimp = spawnSync('assimp', ['version'], { encoding: 'utf8' });
  const version = dpkg.status === 0 ? [null, `${dpkg.stdout.trim()} (Debian assimp-utils)`] : (assimp.stdout || '').match(/Version\s+([0-9.]+[0-9])/i);
  return {
    cpu: `${cpuName()} (${cpus.length} threads)`,
    memory: `${Math.round(os.totalmem() / 2 ** 30)} GiB`,
    os: `${os.type()} ${os.release()}`,
    node: process.version,
    assimp: version ? version[1] : 'unknown',
  };
}

// ---------------------------------------------------------------------------------------------
// The run.

async function bench() {
  const loadAtStart = os.loadavg()[0].toFixed(1);
  const runs = option('runs', Number(process.env.BENCH_RUNS ?? 5));
  const segments = option('segments', 700);
  const rings = option('rings', 700);
  mkdirSync(join(outDir, 'out'), { recursive: true });

  step('Building cobweb (release)');
  run('cargo', ['build', '--release', '--manifest-path', 'rust/Cargo.toml', '-p', 'cobweb-cli']);
  copyFileSync(built, cobweb);

  step(`Writing the ${segments}×${rings} UV sphere with cobweb's own writer`);
  const inputs = {};
  for (const flavour of ['ascii', 'binary']) {
    const path = join(outDir, `sphere-${segments}x${rings}-${flavour}.cob`);
    run(cobweb, ['synth-sphere', '--segments', String(segments), '--rings', String(rings), '--flavour', flavour, path]);
    inputs[`${flavour}-to-glb`] = path;
    console.log(`  ${path}: ${(statSync(path).size / 1e6).toFixed(1)} MB`);
  }

  const pairs = [];
  if (ensureAssimp()) pairs.push(['cobweb-cli', 'assimp']);
  else {
    console.warn('! assimp is not available: the native column has cobweb only');
    pairs.push(['cobweb-cli']);
  }
  const wasm = !flag('no-wasm') && ensureWasm();
  const ajs = !flag('no-assimpjs') && ensureAssimpjs();
  if (!wasm) console.warn('! the WASM package is not built: no cobweb-wasm column');
  const nodePair = [wasm && 'cobweb-wasm', ajs && 'assimpjs'].filter(Boolean);
  if (nodePair.length) pairs.push(nodePair);

  const samples = {}; // `${job}|${tool}` -> [{seconds, peakMb, ...}]
  const failures = {};
  const rounds = runs + 1;
  step(`Timing: ${rounds} rounds (the first is a warm-up), tools alternating`);
  for (let round = 0; round < rounds; round++) {
    for (const [job, input] of Object.entries(inputs)) {
      for (const pair of pairs) {
        // Alternate who goes first, so neither always runs on a cache warmed by the other.
        const order = round % 2 ? [...pair].reverse() : pair;
        for (const tool of order) {
          const key = `${job}|${tool}`;
          if (failures[key]) continue;
          const output = join(outDir, 'out', `${tool}-${job}.glb`);
          rmSync(output, { force: true });
          // The outputs of the runs before are still being written to disk: flushed here, out of
          // the measured time, so that no tool pays for another's (or its own last) writeback.
          spawnSync('sync');
          const m = tools[tool](input, output);
          const ok = m.status === 0 && m.seconds !== null && isGlb(output);
          const label = round === 0 ? 'warm-up' : `run ${round}/${runs}`;
          if (!ok) {
            failures[key] = (m.stderr || '').trim().split('\n').slice(-3).join(' / ') || `exit ${m.status}`;
            console.log(`  ${job.padEnd(14)} ${tool.padEnd(12)} ${label}: FAILED ${failures[key]}`);
            continue;
          }
          console.log(`  ${job.padEnd(14)} ${tool.padEnd(12)} ${label}: ${m.seconds.toFixed(3)} s (CPU ${m.cpu.toFixed(3)} s), ${m.peakMb.toFixed(0)} MB`);
          if (round > 0) {
            (samples[key] ??= []).push({ seconds: m.seconds, cpu_s: m.cpu, peak_mb: m.peakMb, process_wall_s: m.wall, init_s: m.init_s });
          }
        }
      }
    }
  }

  const info = machine();
  const load = { start: Number(loadAtStart), end: Number(os.loadavg()[0].toFixed(1)) };
  const results = [];
  for (const job of Object.keys(inputs)) {
    for (const tool of pairs.flat()) {
      const s = samples[`${job}|${tool}`];
      if (!s) continue;
      results.push({
        job,
        tool,
        median_s: Number(median(s.map((x) => x.seconds)).toFixed(4)),
        peak_mb: Number(median(s.map((x) => x.peak_mb)).toFixed(1)),
        runs: s.length,
        cpu: info.cpu,
        load,
      });
    }
  }
  writeFileSync(join(root, 'bench-results.json'), JSON.stringify(results, null, 2) + '\n');
  writeFileSync(join(outDir, 'bench-raw.json'), JSON.stringify({ machine: info, segments, rings, samples, failures }, null, 2) + '\n');

  const cpu = Object.fromEntries(Object.entries(samples).map(([k, v]) => [k, median(v.map((x) => x.cpu_s))]));
  info.load = `load average ${loadAtStart} at the start, ${os.loadavg()[0].toFixed(1)} at the end`;
  const table = markdown(results, cpu, info, failures, { segments, rings, sizes: Object.fromEntries(Object.entries(inputs).map(([j, p]) => [j, statSync(p).size])) });
  console.log('\n' + table);
  writeFileSync(join(outDir, 'bench-table.md'), table + '\n');
  writeDiaryTable(table, process.argv.slice(2).join(' '));
}

/** Puts the run's table into README.md and docs/benchmarks.md between their markers, with the
 *  command, the date, and the CPU it ran on. */
function writeDiaryTable(table, args) {
  const when = new Date().toISOString().slice(0, 16).replace('T', ' ');
  const body = `The last run (\`node scripts/bench.mjs${args ? ` ${args}` : ''}\`, ${when} UTC, ${cpuName()}):\n\n${table}\n`;
  for (const file of ['README.md', join('docs', 'benchmarks.md')]) {
    const path = join(root, file);
    if (!existsSync(path)) continue;
    const text = readFileSync(path, 'utf8');
    const start = '<!-- bench:start -->';
    const end = '<!-- bench:end -->';
    const a = text.indexOf(start);
    const b = text.indexOf(end);
    if (a < 0 || b < a) continue;
    writeFileSync(path, `${text.slice(0, a)}${start}\n${body}${text.slice(b)}`);
  }
}

const PEERS = { 'cobweb-cli': 'assimp', 'cobweb-wasm': 'assimpjs' };
// Issue #14's goals, on whichever CPU the run has.
const TARGET = { 'cobweb-cli': { speed: 12, memory: 0.2 }, 'cobweb-wasm': { speed: 40 } };

function markdown(results, cpu, info, failures, { segments, rings, sizes }) {
  const find = (job, tool) => results.find((r) => r.job === job && r.tool === tool);
  const lines = [
    `| job | tool | median time | CPU time | peak memory | vs peer: speed | vs peer: CPU | vs peer: memory | target |`,
    `|---|---|---:|---:|---:|---:|---:|---:|---|`,
  ];
  for (const r of results) {
    let speed = '';
    let cpuRatio = '';
    let memory = '';
    const own = cpu[`${r.job}|${r.tool}`];
    let target = '';
    const peer = PEERS[r.tool] && find(r.job, PEERS[r.tool]);
    if (peer) {
      const s = peer.median_s / r.median_s;
      const m = r.peak_mb / peer.peak_mb;
      speed = `${s.toFixed(1)}× faster`;
      // /usr/bin/time counts CPU in 10 ms steps: too coarse for a ratio on tiny inputs.
      cpuRatio = own >= 0.05 ? `${(cpu[`${peer.job}|${peer.tool}`] / own).toFixed(1)}×` : '–';
      memory = `${m.toFixed(2)}×`;
      const t = TARGET[r.tool];
      const met = s >= t.speed && (t.memory === undefined || m <= t.memory);
      target = `${met ? 'met' : 'missed'} (≥ ${t.speed}×${t.memory ? `, ≤ ${t.memory.toFixed(2)}× memory` : ''})`;
    }
    lines.push(`| ${r.job} | ${r.tool} | ${r.median_s.toFixed(3)} s | ${own.toFixed(3)} s | ${r.peak_mb.toFixed(0)} MB | ${speed} | ${cpuRatio} | ${memory} | ${target} |`);
  }
  for (const [key, why] of Object.entries(failures)) {
    const [job, tool] = key.split('|');
    lines.push(`| ${job} | ${tool} | failed | | | | | | ${why.replaceAll('|', '/')} |`);
  }
  const mb = (j) => (sizes[j] / 1e6).toFixed(1);
  lines.push(
    '',
    `Input: the ${segments}×${rings} UV sphere written by cobweb (ASCII ${mb('ascii-to-glb')} MB, binary ${mb('binary-to-glb')} MB), ` +
      `converted to GLB. Median of ${results[0]?.runs ?? 0} runs after a warm-up, tools alternating; peak memory is the process's maximum RSS. ` +
      `Node tools are timed inside the process from reading the file to writing the GLB (Node start and WASM instantiation excluded; cobweb-wasm writes the GLB's pieces from its memory with \`write_glb\`, assimpjs its one array). ` +
      `Speed and target compare wall time; CPU time (user + system) is less disturbed by other work on the machine.`,
    `Machine: ${info.cpu}, ${info.memory}, ${info.os}, Node ${info.node}, assimp ${info.assimp}; ${info.load}.`,
  );
  return lines.join('\n');
}

if (process.argv[2] === '--child') {
  child(process.argv[3], process.argv[4], process.argv[5]).catch((e) => {
    console.error(e?.stack ?? String(e));
    process.exit(1);
  });
} else {
  main(bench);
}

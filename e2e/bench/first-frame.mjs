// Benchmark (not a test): how long a file takes from the pick/drop to the first frame of it in
// the viewer, and the longest main-thread task meanwhile (goal: <= 1.5 s and <= 100 ms for the
// 67 MB ASCII sphere). Runs the built site (web/dist) in the tests' browser (scripts/browser.mjs).
//
//   node e2e/bench/first-frame.mjs <file.cob> [runs]
//
// Prints one JSON line: {"file", "bytes", "runs", "firstFrameMs": [...], "gpuDoneMs": [...],
// "longestTaskMs": [...], "fromChangeEvent": {"firstFrameMs", "gpuDoneMs"}}: first frame = its
// draw calls issued (the `cobweb:first-frame` mark), GPU done = the GPU has finished drawing it
// (a fence after it signalled); from the `setInputFiles` call, and from the input's change event
// (when the page has the file, as with a drop). Longest task: from the call to the first frame.
import { statSync } from 'node:fs';
import { launchBrowser, serveSite } from './site.mjs';

const [file, runsArg] = process.argv.slice(2);
if (!file) {
  console.error('usage: node e2e/bench/first-frame.mjs <file.cob> [runs]');
  process.exit(2);
}
const runs = Number(runsArg ?? 3);

const url = await serveSite();
const browser = await launchBrowser();
const result = {
  file, bytes: statSync(file).size, runs, firstFrameMs: [], gpuDoneMs: [], longestTaskMs: [], fromChangeEvent: { firstFrameMs: [], gpuDoneMs: [] },
};
try {
  for (let run = 0; run < runs; run++) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.addInitScript(() => {
      window.__longTasks = [];
      // The page's own view of the pick: the input's change event (Playwright needs 100+ ms to
      // hand a 67 MB file over before the page sees it).
      document.addEventListener('change', (event) => {
        if (window.__measuring && event.target instanceof HTMLInputElement && event.target.type === 'file') window.__picked = event.timeStamp;
      }, true);
      new PerformanceObserver((list) => {
        for (const entry of list.getEntries()) window.__longTasks.push({ start: entry.startTime, duration: entry.duration });
      }).observe({ type: 'longtask', buffered: true });
      // When the GPU has finished the first frame's commands (the mark itself is when the main
      // thread has issued them): a fence after the frame, polled without blocking.
      const mark = performance.mark.bind(performance);
      performance.mark = (name, options) => {
        const entry = mark(name, options);
        const gl = name === 'cobweb:first-frame' && window.__measuring ? document.querySelector('canvas')?.getContext('webgl2') : null;
        if (gl) {
          const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
          gl.flush();
          const poll = () => {
            if (gl.getSyncParameter(fence, gl.SYNC_STATUS) === gl.SIGNALED) {
              gl.deleteSync(fence);
              mark('cobweb:gpu-done');
            } else setTimeout(poll, 1);
          };
          setTimeout(poll, 1);
        }
        return entry;
      };
    });
    await page.goto(url);
    await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 120_000 });
    await page.evaluate(() => {
      performance.clearMarks();
      window.__measuring = true;
    });
    const start = await page.evaluate(() => performance.now());
    await page.setInputFiles('input[type=file]', file);
    await page.waitForFunction(() => performance.getEntriesByName('cobweb:gpu-done').length > 0
      || document.body.dataset.state === 'error', null, { timeout: 600_000 });
    const measured = await page.evaluate((t0) => {
      const frame = performance.getEntriesByName('cobweb:first-frame')[0];
      const drawn = performance.getEntriesByName('cobweb:gpu-done')[0];
      const tasks = window.__longTasks.filter((t) => t.start + t.duration >= t0);
      return {
        error: document.body.dataset.state === 'error' ? document.querySelector('[data-testid=error]')?.textContent : null,
        firstFrame: frame ? frame.startTime - t0 : null,
        gpuDone: drawn ? drawn.startTime - t0 : null,
        picked: window.__picked - t0,
        longest: tasks.reduce((m, t) => Math.max(m, t.duration), 0),
        tasks: tasks.map((t) => [Math.round(t.start - t0), Math.round(t.duration)]),
        marks: performance.getEntriesByType('mark').map((m) => [m.name, Math.round(m.startTime - t0)]),
        parse: document.querySelector('[data-stat="parse time"]')?.textContent ?? null,
      };
    }, start);
    if (measured.error) throw new Error(measured.error);
    result.firstFrameMs.push(Math.round(measured.firstFrame));
    result.gpuDoneMs.push(Math.round(measured.gpuDone));
    result.fromChangeEvent.firstFrameMs.push(Math.round(measured.firstFrame - measured.picked));
    result.fromChangeEvent.gpuDoneMs.push(Math.round(measured.gpuDone - measured.picked));
    result.longestTaskMs.push(Math.round(measured.longest));
    if (process.env.BENCH_DETAIL) console.error(JSON.stringify({ tasks: measured.tasks, marks: measured.marks, parse: measured.parse }));
    await page.close();
  }
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));

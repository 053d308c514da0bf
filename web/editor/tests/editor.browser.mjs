// The editor end to end in Debian's headless Chromium, driven by playwright-core
// (no browser download): open the cascade diagram, open a subsystem, run, change ML
// and see the plot redrawn with other numbers, add a Gain from the palette, see the
// loader's message at it, wire it to the plant, save, and check that `blocksim run`
// on the saved file writes the CSV of the original with --set ML=5. Then edit inside
// the cascade controller, group two blocks into a new subsystem, undo and redo, and
// change t_end and the logged signals, each saved and run against the command line.
//
//   node tests/editor.browser.mjs   (env: BLOCKSIM_COMMAND, BLOCKSIM_SOURCE_DIR,
//                                    BLOCKSIM_ARTIFACTS: where the screenshots go)
// Exit 0 passed, 1 failed, 77 skipped (no chromium: ctest's SKIP_RETURN_CODE).
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';

const CHROMIUM = process.env.BLOCKSIM_CHROMIUM || '/usr/bin/chromium';
const source = process.env.BLOCKSIM_SOURCE_DIR || path.resolve(path.dirname(new URL(import.meta.url).pathname), '../../..');
const blocksim = process.env.BLOCKSIM_COMMAND || path.join(source, 'build/bin/blocksim');
const artifacts = process.env.BLOCKSIM_ARTIFACTS || fs.mkdtempSync(path.join(os.tmpdir(), 'blocksim-editor-shots-'));

if (!fs.existsSync(CHROMIUM)) {
  console.log(`SKIP: ${CHROMIUM} is not installed (apt-get install chromium); the browser tests need it`);
  process.exit(77);
}

function startServer(folder) {
  return new Promise((resolve, reject) => {
    const child = spawn(blocksim, ['serve', folder], { stdio: ['ignore', 'pipe', 'inherit'] });
    let seen = '';
    child.stdout.on('data', (chunk) => {
      seen += chunk;
      const m = seen.match(/http:\/\/127\.0\.0\.1:\d+\/\?token=[0-9a-f]{64}/);
      if (m) resolve({ child, url: m[0] });
    });
    child.on('exit', (code) => reject(new Error(`blocksim serve exited with ${code}: ${seen}`)));
  });
}

function csvOf(args, out) {
  execFileSync(blocksim, ['run', ...args, '--out', out, '--quiet']);
  return fs.readFileSync(out, 'utf8');
}

// The message line once it says `text` (a save's answer).
const savedMessage = (page, text) => page.waitForFunction((t) => document.querySelector('[data-testid="message"]').textContent === t,
                                                          text, { timeout: 60000 });
const csvIn = (dir, name, args = []) => csvOf([path.join(dir, name), ...args], path.join(dir, name + '.csv'));

// Into the cascade controller (a double-click), its velocity gain doubled: saved into
// lib/controllers.xml, the run equals that of the original with the library edited by
// hand (and ML = 5, set above).
async function insideASubsystem(page, T, verdict) {
  await page.locator('[data-testid="node-ctrl"] .block-name').dblclick();
  await T('node-velocity').waitFor();
  assert.match(await T('crumb-1').textContent(), /ctrl.*CascadeController/);
  assert.match(await T('type-warning').textContent(), /CascadeController.*lib\/controllers\.xml.*every instance.*1 instance in this diagram/s);
  await T('node-@in:ref').waitFor();
  await page.locator('[data-testid="node-velocity"] .block-name').click();
  await T('block-param-Kp').fill('2*Kv');
  await verdict('loads');
  await page.screenshot({ path: path.join(artifacts, 'editor-subsystem.png') });
  await T('save-as').fill('inside.xml');
  await T('save').click();
  await savedMessage(page, 'saved inside.xml and lib/controllers.xml');
  assert.match(fs.readFileSync(path.join(folder, 'lib/controllers.xml'), 'utf8'), /<block type="P" name="velocity" Kp="2\*Kv"\/>/);
  const hand = path.join(scratch, 'hand');
  fs.cpSync(path.join(source, 'diagrams'), hand, { recursive: true });
  const lib = path.join(hand, 'lib/controllers.xml');
  fs.writeFileSync(lib, fs.readFileSync(lib, 'utf8').replace('name="velocity" Kp="Kv"', 'name="velocity" Kp="2*Kv"'));
  const inside = csvIn(folder, 'inside.xml');
  assert.ok(inside === csvIn(hand, 'closed_loop_cascade.xml', ['--set', 'ML=5']),
            'the edit inside the subsystem differs from the same edit by hand');
  await T('crumb-0').click();
  await T('node-plant').waitFor();
  return inside;
}

// ref and dref grouped into a new subsystem: the same run, byte for byte; undo and
// redo the grouping; a block deleted with the Delete key comes back with Ctrl+Z.
async function groupAndUndo(page, T, verdict, before) {
  await page.locator('[data-testid="node-ref"] .block-name').click();
  await page.locator('[data-testid="node-dref"] .block-name').click({ modifiers: ['Control'] });
  await T('group').click();
  await T('node-subsystem1').waitFor();
  assert.equal(await page.locator('[data-testid="node-ref"]').count(), 0);
  await verdict('loads');
  await T('undo').click();
  await T('node-ref').waitFor();
  await page.keyboard.press('Control+Shift+Z');
  await T('node-subsystem1').waitFor();
  await verdict('loads');
  await page.screenshot({ path: path.join(artifacts, 'editor-grouped.png') });
  await T('save-as').fill('grouped.xml');
  await T('save').click();
  await savedMessage(page, 'saved grouped.xml');
  assert.match(fs.readFileSync(path.join(folder, 'grouped.xml'), 'utf8'), /<define name="Subsystem1">/);
  assert.ok(csvIn(folder, 'grouped.xml') === before, 'grouping changed the run');

  await page.locator('[data-testid="node-gain1"] .block-name').click();
  await page.keyboard.press('Delete');
  await page.waitForFunction(() => !document.querySelector('[data-testid="node-gain1"]'));
  await page.locator('[data-testid="canvas"] .react-flow__pane').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Control+z');
  await T('node-gain1').waitFor();
}

// t_end 2 s and the PA column replaced by a new one: the CSV has 2001 rows and the
// new columns.
async function simulationPanel(page, T, verdict) {
  await T('sim-t_end').fill('2');
  const columns = await page.locator('[data-testid^="log-as-"]').evaluateAll((els) => els.map((e) => e.value));
  await T(`log-remove-${columns.indexOf('PA')}`).click();
  await T('log-add').click();
  const last = columns.length - 1;
  await T(`log-signal-${last}`).selectOption('plant.v');
  await T(`log-as-${last}`).fill('v_again');
  await verdict('loads');
  await page.screenshot({ path: path.join(artifacts, 'editor-simulation.png') });
  await T('save-as').fill('short.xml');
  await T('save').click();
  await savedMessage(page, 'saved short.xml');
  const lines = csvIn(folder, 'short.xml').trimEnd().split('\n');
  const want = ['time', ...columns.filter((c) => c !== 'PA'), 'v_again'];
  assert.deepEqual(lines[0].split(','), want);
  assert.equal(lines.length, 1 + 2001);
}

const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'blocksim-editor-'));
const folder = path.join(scratch, 'diagrams');
fs.cpSync(path.join(source, 'diagrams'), folder, { recursive: true });
fs.mkdirSync(artifacts, { recursive: true });
const { child, url } = await startServer(folder);
const profile = fs.mkdtempSync(path.join(scratch, 'profile-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: CHROMIUM,
  headless: true,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  viewport: { width: 1400, height: 1000 },
});
let failed = false;
let verdict;
const t0 = Date.now();
try {
  const page = context.pages()[0] || (await context.newPage());
  page.on('pageerror', (e) => console.error('page error:', e.message));
  page.setDefaultTimeout(90000);  // a loaded two-core CI machine starts chromium slowly
  await page.goto(url + '&diagram=closed_loop_cascade.xml', { waitUntil: 'domcontentloaded', timeout: 120000 });
  const T = (id) => page.getByTestId(id);
  await T('node-plant').waitFor();
  await T('node-ctrl').waitFor();
  assert.equal(await T('verdict').textContent(), 'loads');

  // A subsystem opens in place, its inside drawn in its frame.
  await T('expand-plant').click();
  await page.locator('[data-testid^="node-plant/"]').first().waitFor();
  await page.screenshot({ path: path.join(artifacts, 'editor-expanded.png') });
  await T('expand-plant').click();

  // Run as the file is, then with ML = 5: the plot is redrawn with other numbers.
  await T('run').click();
  await page.waitForFunction(() => document.querySelector('[data-testid="run-status"]').textContent === 'ok', null,
                             { timeout: 120000 });
  assert.equal(await T('plot').getAttribute('data-rows'), '10001');
  const before = await T('summary').textContent();
  await T('param-ML').fill('5');
  await T('param-ML').press('Enter');
  await page.waitForFunction((old) => {
    const s = document.querySelector('[data-testid="summary"]');
    return document.querySelector('[data-testid="run-status"]').textContent === 'ok' && s && s.textContent !== old;
  }, before, { timeout: 120000 });
  assert.equal(await T('plot').getAttribute('data-rows'), '10001');
  const after = await T('summary').textContent();
  assert.match(after, /closed_loop_cascade: \d+ blocks, \d+ states, t = 0 \.\. 10 s, 10001 rows/);
  assert.notEqual(after.match(/metrics.*$/m)[0], before.match(/metrics.*$/m)[0]);

  // A Gain from the palette, wired from plant.x by dragging from handle to handle.
  await T('palette-filter').fill('Gain');
  await T('palette-Gain').click();
  await T('node-gain1').waitFor();
  // The new node is laid out and the view fitted a moment after it appears: a drag
  // started before that lands beside the moving handle and makes no wire.
  const settled = async (locator) => {
    let previous = null;
    for (let i = 0; i < 50; i++) {
      const box = await locator.boundingBox();
      if (previous && box && box.x === previous.x && box.y === previous.y) return;
      previous = box;
      await page.waitForTimeout(150);
    }
  };
  await settled(T('handle-gain1-in-u'));
  await settled(T('handle-plant-out-x'));
  await T('handle-plant-out-x').dragTo(T('handle-gain1-in-u'));
  verdict = async (text) => {
    try {
      await page.waitForFunction((t) => document.querySelector('[data-testid="verdict"]').textContent === t,
                                 text, { timeout: 60000 });
    } catch (e) {
      // Say what the page shows instead, for the log.
      const shown = await page.evaluate(() => ({
        verdict: document.querySelector('[data-testid="verdict"]').textContent,
        message: document.querySelector('[data-testid="message"]').textContent,
        errors: [...document.querySelectorAll('[data-testid^="error-"]')].map((n) => n.textContent),
        K: (document.querySelector('[data-testid="block-param-K"]') || {}).value,
      }));
      throw new Error(`verdict '${text}' not shown: ${JSON.stringify(shown)} (${e.message})`);
    }
  };
  await verdict('loads');
  // A bad gain: the loader's message, at the block.
  await page.locator('[data-testid="node-gain1"] .block-name').click();
  await T('block-param-K').fill('2*nosuch');
  await page.waitForFunction(() => {
    const e = document.querySelector('[data-testid="error-gain1"]');
    return e && e.textContent.includes('nosuch');
  }, null, { timeout: 60000 });
  assert.match(await T('error-gain1').textContent(),
               /closed_loop_cascade\.xml:\d+: error: block 'gain1' \(Gain\): parameter 'K'.*unknown name 'nosuch'/);
  await page.screenshot({ path: path.join(artifacts, 'editor-error.png') });
  await T('block-param-K').fill('2');
  await verdict('loads');
  assert.equal(await page.locator('[data-testid="error-gain1"]').count(), 0);

  await T('save-as').fill('edited.xml');
  await T('save').click();
  await page.waitForFunction(() => document.querySelector('[data-testid="message"]').textContent.startsWith('saved'));
  assert.equal(await T('message').textContent(), 'saved edited.xml');
  await page.screenshot({ path: path.join(artifacts, 'editor.png') });

  const saved = fs.readFileSync(path.join(folder, 'edited.xml'), 'utf8');
  assert.match(saved, /<param name="ML" value="5" unit="kg"/);
  assert.match(saved, /<block type="Gain" name="gain1" K="2" x="-?\d+" y="-?\d+"\/>/);
  assert.match(saved, /<connect from="plant.x" to="gain1.u"\/>/);
  assert.match(saved, /<!-- jacobian="fd": the paper tables/);
  const expected = csvOf([path.join(folder, 'closed_loop_cascade.xml'), '--set', 'ML=5'], path.join(scratch, 'expected.csv'));
  const got = csvOf([path.join(folder, 'edited.xml')], path.join(scratch, 'edited.csv'));
  assert.ok(got === expected, 'blocksim run on the saved file differs from the original with --set ML=5');

  const lap = (what) => console.log(`${what}: ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  lap('top level');
  const inside = await insideASubsystem(page, T, verdict);
  lap('inside a subsystem');
  await groupAndUndo(page, T, verdict, inside);
  lap('grouped');
  await simulationPanel(page, T, verdict);
  lap('simulation panel');
  console.log(`editor browser test passed; screenshots in ${artifacts}`);
} catch (e) {
  failed = true;
  console.error(e);
  const page = context.pages()[0];
  if (page) await page.screenshot({ path: path.join(artifacts, 'editor-failure.png') }).catch(() => {});
} finally {
  await context.close();
  child.kill('SIGTERM');
  fs.rmSync(scratch, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);

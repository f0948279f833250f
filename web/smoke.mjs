// Headless Chromium test of the web editor (playwright-core, Debian's chromium).
// Usage: node smoke.mjs URL [OUT_DIR]
// Checks: the page loads without console errors, the canvas is not blank,
// a drag on a control point changes the document and the picture, Save,
// reload and Open work. Then it logs the CPU time of a frame while dragging
// a point of a 1,000-point B-spline, and drags a point of a 32 × 32 NURBS
// surface in the 3D view: the document and the picture change, and the
// frame time is logged. Screenshots go to OUT_DIR.
import { chromium } from 'playwright-core';
import { writeFileSync } from 'node:fs';

const url = process.argv[2] ?? 'http://127.0.0.1:8765/';
const out = process.argv[3] ?? '.';
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-quic',
         '--no-first-run', '--disable-background-networking', '--disable-component-update',
         '--disable-sync'],
});
const fail = async (msg) => { console.error('FAIL: ' + msg); await browser.close(); process.exit(1); };
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
const errors = [];
page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
page.on('pageerror', (e) => errors.push(String(e)));

await page.goto(url);
try {
  await page.waitForFunction(() => window.casteljauReady === true, null, { timeout: 90000 });
  // a frame has been drawn once the handles are known
  await page.waitForFunction(() => window.casteljau.handle_screen_pos(0, 1) !== undefined, null, { timeout: 30000 });
} catch (e) {
  await fail('the editor did not start: ' + e + '\n' + errors.join('\n'));
}
// the page's clock starts at navigation: the first frame was drawn by now
const firstFrame = await page.evaluate(() => performance.now());
console.log(`first frame ${(firstFrame / 1000).toFixed(2)} s after navigation (bundle fetched, compiled, started, drawn)`);
await page.waitForTimeout(500);

// Pixel statistics of a screenshot, decoded by the page itself.
const stats = (png, other) => page.evaluate(async ([a, b]) => {
  const load = async (b64) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + b64;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    return g.getImageData(0, 0, c.width, c.height).data;
  };
  const p = await load(a);
  const colors = new Set();
  for (let i = 0; i < p.length; i += 4 * 7) colors.add((p[i] << 16) | (p[i + 1] << 8) | p[i + 2]);
  let changed = 0;
  if (b) {
    const q = await load(b);
    for (let i = 0; i < p.length; i += 4) {
      if (Math.abs(p[i] - q[i]) + Math.abs(p[i + 1] - q[i + 1]) + Math.abs(p[i + 2] - q[i + 2]) > 30) changed++;
    }
  }
  return { colors: colors.size, changed };
}, [png.toString('base64'), other ? other.toString('base64') : null]);

// The flat-array API over the core, as page scripts call it.
const api = await page.evaluate(() => {
  const line = Array.from(window.casteljau.flattenBezier2d(new Float64Array([0, 0, 1, 2, 2, 0]), 1e-3));
  let refused = '';
  try { window.casteljau.flattenBezier2d(new Float64Array([0, 0, 1]), 1e-3); } catch (e) { refused = String(e.message); }
  return { line, refused };
});
console.log(`flattenBezier2d: ${api.line.length / 2} points; odd input refused: ${api.refused}`);
if (api.line.length < 8 || api.line[0] !== 0 || api.line[api.line.length - 2] !== 2) await fail('flattenBezier2d gave ' + api.line);
if (!api.refused.includes('flat 2-D coordinates')) await fail('flattenBezier2d accepted an odd coordinate count');

const before = await page.screenshot();
writeFileSync(`${out}/web-gallery.png`, before);
const s0 = await stats(before);
console.log(`distinct colours in the first picture: ${s0.colors}`);
if (s0.colors < 50) await fail(`the canvas looks blank (${s0.colors} colours)`);

// Drag control point 1 of the gallery's cubic.
const scene0 = await page.evaluate(() => window.casteljau.scene_json());
const [x, y] = await page.evaluate(() => Array.from(window.casteljau.handle_screen_pos(0, 1)));
await page.mouse.move(x, y);
await page.mouse.down();
for (let k = 1; k <= 10; k++) {
  await page.mouse.move(x + 6 * k, y + 4 * k);
  await page.waitForTimeout(30);
}
await page.mouse.up();
await page.waitForTimeout(300);
const scene1 = await page.evaluate(() => window.casteljau.scene_json());
if (scene1 === scene0) await fail('the drag did not change the document');
const [x1, y1] = await page.evaluate(() => Array.from(window.casteljau.handle_screen_pos(0, 1)));
console.log(`control point moved on screen from (${x.toFixed(1)}, ${y.toFixed(1)}) to (${x1.toFixed(1)}, ${y1.toFixed(1)})`);
if (Math.hypot(x1 - (x + 60), y1 - (y + 40)) > 3) await fail('the point did not follow the pointer');
const after = await page.screenshot();
writeFileSync(`${out}/web-after-drag.png`, after);
const s1 = await stats(after, before);
console.log(`pixels changed by the drag: ${s1.changed}`);
if (s1.changed < 200) await fail('the drag did not change the picture');

// Menus are clicked through by their labels (the app reports where it drew them).
const clickLabel = async (label) => {
  await page.waitForFunction((l) => window.casteljau.menu_item_pos(l) !== undefined, label, { timeout: 5000 })
    .catch(() => fail(`no menu entry "${label}"`));
  const [mx, my] = await page.evaluate((l) => Array.from(window.casteljau.menu_item_pos(l)), label);
  await page.mouse.click(mx, my);
  await page.waitForTimeout(150);
};

// File > Save downloads the scene as JSON.
const downloadEvent = page.waitForEvent('download', { timeout: 10000 });
await clickLabel('File');
await clickLabel('Save');
const download = await downloadEvent.catch(() => undefined);
if (!download) await fail('no download after File > Save; status bar: ' + await page.evaluate(() => window.casteljau.status()));
const saved = JSON.parse(await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString()));
if (saved.format !== 'casteljau-scene' || saved.scene.objects.length !== 4) await fail('the download is not the scene');
console.log(`Save downloaded ${download.suggestedFilename()} with ${saved.scene.objects.length} objects`);

// The scene survives a reload (local storage).
const kept = await page.evaluate(() => window.casteljau.scene_json());
await page.reload();
await page.waitForFunction(() => window.casteljauReady === true, null, { timeout: 90000 });
await page.waitForFunction(() => window.casteljau.handle_screen_pos(0, 1) !== undefined, null, { timeout: 30000 });
if (await page.evaluate(() => window.casteljau.scene_json()) !== kept) await fail('the scene was not restored after a reload');
console.log('the scene was restored from local storage after a reload');

// File > Open asks for a file (a click: browsers open pickers only on a
// user's gesture, and Ctrl+O is the browser's own): a foreign file is
// refused, a scene file replaces the scene.
const upload = async (name, text) => {
  const chooserEvent = page.waitForEvent('filechooser', { timeout: 10000 });
  await clickLabel('File');
  await clickLabel('Open…');
  let chooser;
  try {
    chooser = await chooserEvent;
  } catch (e) {
    await fail('no file chooser after Ctrl+O; status bar: ' + await page.evaluate(() => window.casteljau.status()));
  }
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
  await page.waitForTimeout(500);
  await page.mouse.move(10, 10);
  await page.waitForTimeout(200);
  return page.evaluate(() => window.casteljau.scene_json());
};
if (await upload('foreign.json', '{"format": "something else"}') !== kept) await fail('a foreign file replaced the scene');
saved.scene.objects = saved.scene.objects.slice(0, 2);
const opened = JSON.parse(await upload('two.json', JSON.stringify(saved)));
if (opened.scene.objects.length !== 2) await fail('the uploaded scene was not opened');
console.log('Open refused a foreign file and opened a scene file');

// Frame time while dragging a point of a 1,000-control-point B-spline.
await page.evaluate(() => window.casteljau.open_benchmark_scene(1000));
await page.waitForTimeout(500);
const [bx, by] = await page.evaluate(() => Array.from(window.casteljau.handle_screen_pos(0, 500)));
await page.mouse.move(bx, by);
await page.mouse.down();
const samples = [];
for (let k = 1; k <= 60; k++) {
  await page.mouse.move(bx + (k % 20), by + (k % 15));
  await page.waitForTimeout(16);
  samples.push(await page.evaluate(() => window.casteljau.frame_ms()));
}
await page.mouse.up();
samples.sort((a, b) => a - b);
console.log(`browser frame CPU time while dragging a point of a 1,000-point B-spline: median ${samples[30].toFixed(2)} ms (smoothed), max ${samples[59].toFixed(2)} ms`);

// A surface: drag a point of a 32 × 32 bicubic NURBS surface in the 3D
// view (its tessellation rebuilt every frame); the picture must change,
// and the frame time is logged.
await page.evaluate(() => window.casteljau.open_surface_benchmark_scene(32));
await page.waitForTimeout(800);
// a second frame frames the view at its place in the centre
await page.mouse.move(20, 700);
await page.waitForTimeout(300);
const middle = 16 * 32 + 16;
const sp = await page.evaluate((k) => window.casteljau.handle_screen_pos(0, k), middle);
if (!sp) await fail('the surface point is not in view');
const [sx, sy] = Array.from(sp);
const surfaceBefore = await page.screenshot();
const surfaceScene = await page.evaluate(() => window.casteljau.scene_json());
await page.mouse.move(sx, sy);
await page.mouse.down();
const surfaceSamples = [];
for (let k = 1; k <= 60; k++) {
  await page.mouse.move(sx + (k % 20), sy - (k % 30));
  await page.waitForTimeout(16);
  surfaceSamples.push(await page.evaluate(() => window.casteljau.frame_ms()));
}
await page.mouse.up();
await page.waitForTimeout(300);
const surfaceAfter = await page.screenshot();
writeFileSync(`${out}/web-surface-after-drag.png`, surfaceAfter);
const s2 = await stats(surfaceAfter, surfaceBefore);
console.log(`pixels changed by the surface drag: ${s2.changed}`);
if (s2.changed < 200) await fail('the surface drag did not change the picture');
const movedText = await page.evaluate(() => window.casteljau.scene_json());
const moved = JSON.parse(movedText);
if (!moved.scene.objects[0] || moved.scene.objects[0].kind !== 'surface') await fail('the surface is not in the scene');
if (movedText === surfaceScene) await fail('the surface drag did not change the document');
surfaceSamples.sort((a, b) => a - b);
console.log(`browser frame CPU time while dragging a point of a 32 × 32 NURBS surface: median ${surfaceSamples[30].toFixed(2)} ms (smoothed), max ${surfaceSamples[59].toFixed(2)} ms`);

if (errors.length) await fail('console errors:\n' + errors.join('\n'));
console.log('web test passed');
await browser.close();

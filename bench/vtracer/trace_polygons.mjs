// VTracer baseline driver (Node >= 18, no dependencies beyond the npm package it
// installs on demand): traces every PNG of a folder with vtracer-wasm 0.1.0 in binary
// colour mode, polygon mode, and writes one SVG per frame.
//
//   node trace_polygons.mjs --cache DIR --in FRAMES_DIR --out SVG_DIR
//
// Input: 8-bit PNGs (grey, grey+alpha, RGB or RGBA, non-interlaced), foreground black
// on white (VTracer's binary mode keeps the dark pixels). The package is installed into
// --cache (outside the source tree) with `npm install --no-save vtracer-wasm@0.1.0`.
// Prints one JSON line on stdout: package version, options, frames, to_svg time.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { inflateSync } from 'node:zlib';

const PACKAGE = 'vtracer-wasm';
const VERSION = '0.1.0';
// Every field is required by the package (a missing one panics inside the wasm).
// filterSpeckle is an area in px here (the vtracer CLI squares its argument: 16 = CLI 4);
// the curve-fitting thresholds only matter in spline mode; the rest are vtracer's defaults.
const CONFIG = {
  binary: true, mode: 'polygon', hierarchical: 'stacked', filterSpeckle: 16,
  colorPrecision: 6, layerDifference: 16, cornerThreshold: 60, lengthThreshold: 4,
  maxIterations: 10, spliceThreshold: 45, pathPrecision: 8,
};

function args() {
  const out = {};
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) {
    if (!argv[i].startsWith('--') || i + 1 >= argv.length) usage();
    out[argv[i].slice(2)] = argv[i + 1];
  }
  if (!out.cache || !out.in || !out.out) usage();
  return out;
}

function usage() {
  process.stderr.write('usage: node trace_polygons.mjs --cache DIR --in FRAMES_DIR --out SVG_DIR\n');
  process.exit(2);
}

// Installs the pinned package into `cache` unless that exact version is already there.
function ensurePackage(cache) {
  const manifest = join(cache, 'node_modules', PACKAGE, 'package.json');
  if (existsSync(manifest) && JSON.parse(readFileSync(manifest, 'utf8')).version === VERSION) return;
  mkdirSync(cache, { recursive: true });
  // A package.json of its own makes `cache` npm's project root (npm would otherwise
  // climb to an enclosing project).
  const own = join(cache, 'package.json');
  if (!existsSync(own)) writeFileSync(own, '{"name": "tutrace-vtracer-cache", "private": true}\n');
  process.stderr.write(`vtracer: installing ${PACKAGE}@${VERSION} into ${cache}\n`);
  execFileSync('npm', ['install', '--no-save', '--no-audit', '--no-fund', `${PACKAGE}@${VERSION}`],
               { cwd: cache, stdio: ['ignore', 'inherit', 'inherit'] });
}

function paeth(a, b, c) {
  const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// Minimal PNG reader for what the bench writes (8-bit, non-interlaced): returns RGBA.
function decodePng(bytes, name) {
  const sig = [137, 80, 78, 71, 13, 10, 26, 10];
  if (!sig.every((v, i) => bytes[i] === v)) throw new Error(`${name}: not a PNG`);
  let pos = 8, width = 0, height = 0, depth = 0, type = 0, interlace = 0;
  const idat = [];
  while (pos + 8 <= bytes.length) {
    const len = bytes.readUInt32BE(pos), tag = bytes.toString('latin1', pos + 4, pos + 8);
    const data = bytes.subarray(pos + 8, pos + 8 + len);
    if (tag === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4);
      depth = data[8]; type = data[9]; interlace = data[12];
    } else if (tag === 'IDAT') idat.push(data);
    else if (tag === 'IEND') break;
    pos += 12 + len;
  }
  const channels = { 0: 1, 2: 3, 4: 2, 6: 4 }[type];
  if (depth !== 8 || !channels || interlace !== 0)
    throw new Error(`${name}: only 8-bit non-interlaced grey/RGB(A) PNGs are supported`);
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = Buffer.alloc(stride * height);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)], src = y * (stride + 1) + 1, dst = y * stride;
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? pixels[dst + x - channels] : 0;
      const b = y > 0 ? pixels[dst - stride + x] : 0;
      const c = x >= channels && y > 0 ? pixels[dst - stride + x - channels] : 0;
      const v = raw[src + x];
      pixels[dst + x] = (filter === 0 ? v : filter === 1 ? v + a : filter === 2 ? v + b
                         : filter === 3 ? v + ((a + b) >> 1) : v + paeth(a, b, c)) & 255;
    }
  }
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; ++i) {
    const p = pixels.subarray(i * channels, i * channels + channels);
    const grey = channels < 3;
    rgba[4 * i] = p[0];
    rgba[4 * i + 1] = grey ? p[0] : p[1];
    rgba[4 * i + 2] = grey ? p[0] : p[2];
    rgba[4 * i + 3] = channels === 2 ? p[1] : channels === 4 ? p[3] : 255;
  }
  return { width, height, rgba };
}

const opts = args();
const cache = resolve(opts.cache);
ensurePackage(cache);
const dir = join(cache, 'node_modules', PACKAGE);
const vtracer = await import(pathToFileURL(join(dir, 'vtracer.js')).href);
vtracer.initSync({ module: readFileSync(join(dir, 'vtracer.wasm')) });

mkdirSync(opts.out, { recursive: true });
const frames = readdirSync(opts.in).filter((f) => f.endsWith('.png')).sort();
let traceMs = 0;
for (const file of frames) {
  const image = decodePng(readFileSync(join(opts.in, file)), file);
  const start = performance.now();
  const svg = vtracer.to_svg(image.rgba, image.width, image.height, CONFIG);
  traceMs += performance.now() - start;
  writeFileSync(join(opts.out, file.replace(/\.png$/, '.svg')), svg);
}
const version = JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8')).version;
process.stdout.write(JSON.stringify({ package: PACKAGE, version, node: process.version, config: CONFIG,
                                      frames: frames.length, to_svg_ms: traceMs }) + '\n');

// Bundles the page's JavaScript (src/main.js with three.js and uPlot from node_modules) into one
// minified report.js, and its CSS (uPlot's and src/report.css) into report.css, for the C++ side
// to inline into every report. Usage: node build.mjs NODE_MODULES_DIR OUT_DIR
import { createRequire } from 'node:module';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const [nodeModules, outDir] = process.argv.slice(2);
if (!nodeModules || !outDir) {
  console.error('usage: node build.mjs NODE_MODULES_DIR OUT_DIR');
  process.exit(2);
}
const here = dirname(fileURLToPath(import.meta.url));
const esbuild = createRequire(join(nodeModules, 'noop.js'))('esbuild');
mkdirSync(outDir, { recursive: true });
await esbuild.build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  format: 'iife',
  minify: true,
  target: 'es2020',
  nodePaths: [nodeModules],
  legalComments: 'eof',
  outfile: join(outDir, 'report.js'),
  logLevel: 'warning',
});
const css = [
  readFileSync(join(nodeModules, 'uplot', 'dist', 'uPlot.min.css'), 'utf8'),
  readFileSync(join(here, 'src', 'report.css'), 'utf8'),
].join('\n');
writeFileSync(join(outDir, 'report.css'), css);

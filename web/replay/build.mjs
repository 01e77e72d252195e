// Bundles the replay viewer (src/replay.js with three.js) into the page
// template: node build.mjs OUT.html. Offline: everything comes from
// node_modules (npm ci). The output keeps the template's data marker
// <!--AUTOGRASP_TRIAL_DATA--> for autograsp to fill in.
import {build} from 'esbuild';
import {readFileSync, writeFileSync, renameSync} from 'node:fs';
import {dirname, join} from 'node:path';
import {fileURLToPath} from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT.html');
  process.exit(2);
}
const result = await build({
  entryPoints: [join(here, 'src', 'replay.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  write: false,
  legalComments: 'eof',
  logLevel: 'error',
});
// Inside a <script> element the text must not close it.
const viewer = result.outputFiles[0].text.replace(/<\/script/gi, '<\\/script');
const template = readFileSync(join(here, 'src', 'replay.html'), 'utf8');
const marker = '/*AUTOGRASP_VIEWER*/';
if (!template.includes(marker) || !template.includes('<!--AUTOGRASP_TRIAL_DATA-->')) {
  console.error('src/replay.html lacks its markers');
  process.exit(1);
}
const page = template.split(marker).join(viewer);
writeFileSync(out + '.tmp', page);
renameSync(out + '.tmp', out);
console.log(`replay page: ${out} (${page.length} bytes)`);

// Bundles the client into the studio jar's resources (or the folder given with --out).
import * as esbuild from 'esbuild';
import { copyFileSync, mkdirSync } from 'fs';

const outIndex = process.argv.indexOf('--out');
const out = outIndex > 0 ? process.argv[outIndex + 1] : '../target/classes/studio-web';
const started = Date.now();
mkdirSync(out, { recursive: true });
copyFileSync('static/index.html', `${out}/index.html`);
await esbuild.build({
    entryPoints: { bundle: 'src/index.ts' },
    bundle: true,
    outdir: out,
    format: 'iife',
    platform: 'browser',
    target: 'es2020',
    minify: true,
    sourcemap: false,
    jsxFactory: 'svg',
    loader: { '.ttf': 'file', '.woff': 'file', '.woff2': 'file', '.svg': 'file', '.png': 'file' },
    define: { 'process.env.NODE_ENV': '"production"' },
    logLevel: 'warning'
});
console.log(`studio client bundled into ${out} in ${Date.now() - started} ms`);

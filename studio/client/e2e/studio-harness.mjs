// What the studio's browser tests and benchmark share: start `robolanes studio` on a folder, open a
// diagram in Debian's Chromium, and find the parts of the visible diagram.
import { spawn, spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
export const repository = resolve(here, '../../..');
export const jar = process.env.ROBOLANES_JAR ?? join(repository, 'cli/target/robolanes.jar');
// The JDK the project's scripts choose (21 or newer), its options with the start-up cache (made first
// if needed) and the studio's own, as ./robolanes would run the jar.
const [jdk, options, studioOptions] = spawnSync('bash', ['-c', '. releng/jdk.sh >/dev/null && . releng/aot.sh && robolanes_aot_options "$0" examples >&2;'
    + ' robolanes_command_options studio; printf "%s\\n%s\\n%s" "$JAVA_HOME" "$robolanes_aot_opts $ROBOLANES_JAVA_OPTS" "$robolanes_command_opts"', jar],
    { cwd: repository, encoding: 'utf8' }).stdout.split('\n');
export const java = join(jdk || process.env.JAVA_HOME || '/usr', 'bin', 'java');
const words = line => (line ?? '').split(' ').filter(Boolean);
const javaOptions = words(options);

/** A fresh copy of the shipped examples, so that tests may edit and save them. */
export function copyOfExamples() {
    const folder = mkdtempSync(join(tmpdir(), 'robolanes-studio-'));
    cpSync(join(repository, 'examples'), folder, { recursive: true });
    return folder;
}

/** Starts `robolanes studio --port 0 PATH` and resolves with its URL once it printed it. */
export function startStudio(path) {
    const server = spawn(java, [...words(studioOptions), ...javaOptions, '-jar', jar, 'studio', '--port', '0', path], { stdio: ['ignore', 'pipe', 'pipe'] });
    let printed = '';
    return new Promise((resolveUrl, reject) => {
        const timer = setTimeout(() => reject(new Error(`robolanes studio printed no URL in 60 s:\n${printed}`)), 60000);
        const read = chunk => {
            printed += chunk;
            const match = /Open: (\S+)/.exec(printed);
            if (match) {
                clearTimeout(timer);
                resolveUrl({ url: match[1], output: () => printed, stop: () => server.kill('SIGTERM') });
            }
        };
        server.stdout.on('data', read);
        server.stderr.on('data', read);
        server.on('exit', code => reject(new Error(`robolanes studio ended (${code}) before printing its URL:\n${printed}`)));
    });
}

/** `robolanes validate FILE`: its exit code and what it printed. */
export function validate(file) {
    const run = spawnSync(java, [...javaOptions, '-jar', jar, 'validate', file], { encoding: 'utf8' });
    return { status: run.status, output: run.stdout + run.stderr };
}

export function launchBrowser() {
    return chromium.launch({
        executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
        args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking']
    });
}

/** Opens one sequence of the studio and waits until its diagram is drawn. */
export async function openDiagram(page, studioUrl, file) {
    await page.goto(`${studioUrl}&file=${encodeURIComponent(file)}`);
    await page.waitForFunction(() => window.studio?.loaded !== undefined, undefined, { timeout: 30000 });
    await page.locator('#sprotty g[data-svg-metadata-type="node:lane"]').first().waitFor();
}

// The visible diagram only: GLSP also renders a hidden copy (#sprotty_hidden) with the same ids.
export const visible = selector => `#sprotty ${selector}`;
export const byId = id => visible(`[id="sprotty_${id}"]`);
export const actions = visible('g[data-svg-metadata-type="node:action"]');
export const lanes = visible('g[data-svg-metadata-type="node:lane"]');
export const dependencies = visible('g[data-svg-metadata-type="edge:dependency"]');

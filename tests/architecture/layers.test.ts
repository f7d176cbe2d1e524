// The layers are guarded: the model — src/liquid, src/chem, src/experiment, src/lab —
// imports nothing from the view, input or app layers, never three.js or IWER, and touches no
// DOM; nothing outside src/lab and src/liquid writes into the LiquidWorld; and no code anywhere
// in src replaces a model method on a live instance (the recorder and reset are the model's API).
// Above the model, no layer imports from src/app (the app hands the view and the input what they
// need, preferences included), and src/app's own files import one another without a circle,
// `import type` counted: its parts meet through narrow interfaces, not through one another.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const SRC = join(import.meta.dirname, '..', '..', 'src');

function files(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? files(join(dir, e.name)) : /\.ts$/.test(e.name) ? [join(dir, e.name)] : []));
}

/** The file's code without its comments (so a header may name what it must not import). */
function code(file: string): string {
  return readFileSync(file, 'utf8')
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .replace(/(^|[^:'"`])\/\/.*$/gm, '$1');
}

/** The module specifiers a source text imports or re-exports: static, `import type`, and import('…'). */
function importsIn(text: string): string[] {
  return [...text.matchAll(/(?:import|export)\s[^'"`;]*?from\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g)].map((m) => m[1] ?? m[2]);
}

function importsOf(file: string): string[] {
  return importsIn(code(file));
}

const MODEL = ['liquid', 'chem', 'experiment', 'lab'];
const ABOVE = ['app', 'view', 'input', 'ui', 'lms', 'i18n', 'lesson', 'cli'];
const DOM = /\b(document|window|navigator|localStorage|sessionStorage|indexedDB|requestAnimationFrame|HTMLElement|HTMLCanvasElement|XRSession|WebGL\w*)\b/;

describe('the model layers', () => {
  for (const layer of MODEL) {
    it(`src/${layer} imports no view, input, UI, app, three.js or IWER, and no DOM`, () => {
      const bad: string[] = [];
      for (const f of files(join(SRC, layer))) {
        const rel = relative(SRC, f);
        for (const spec of importsOf(f)) {
          if (/^(three|iwer)(\/|$)/.test(spec)) bad.push(`${rel} imports ${spec}`);
          if (spec.startsWith('.')) {
            const target = relative(SRC, join(f, '..', spec)).split(/[\\/]/)[0];
            if (ABOVE.includes(target)) bad.push(`${rel} imports src/${target} (${spec})`);
          }
        }
        const dom = code(f).match(DOM);
        if (dom) bad.push(`${rel} uses the DOM (${dom[0]})`);
      }
      expect(bad).toEqual([]);
    });
  }

  it('the guard itself sees a forbidden import and a DOM global', () => {
    expect(importsOf(join(SRC, 'app', 'lab.ts')).some((s) => s.includes('view/'))).toBe(true);
    expect(DOM.test(code(join(SRC, 'app', 'main.ts')))).toBe(true);
  });
});

/** A write into the world: its input methods, or an assignment to a container's or the world's state. */
const WORLD_WRITE = /\bworld\s*\.\s*(setPose|emit|setFaucet|setFaucetState|step|addContainer|addRod|addFaucet|addSink)\s*\(|\bworld\s*\.\s*container\([^)]*\)\s*\.\s*\w+\s*=[^=]|\bworld\s*\.\s*\w+\s*=[^=]/;
/** A model method replaced by a function on an instance (not a plain property such as an input element's `step`). */
const PATCH = /\.\s*(step|reset|advance|setPose|emit|setFaucet|drop|setSqueezing|setTap|release|restore|snapshot|record)\s*=\s*(\(|function\b|async\b|[A-Za-z_$][\w$]*\s*=>|[\w$.]+\.bind\()/;

describe('one writer', () => {
  it('nothing outside src/lab and src/liquid writes into the world', () => {
    const bad: string[] = [];
    for (const f of files(SRC)) {
      const rel = relative(SRC, f);
      if (/^(lab|liquid)[\\/]/.test(rel)) continue;
      code(f)
        .split('\n')
        .forEach((line, i) => {
          if (WORLD_WRITE.test(line)) bad.push(`${rel}:${i + 1}: ${line.trim()}`);
        });
    }
    expect(bad).toEqual([]);
  });

  it('no model method is replaced on a live instance anywhere in src', () => {
    const bad: string[] = [];
    for (const f of files(SRC)) {
      code(f)
        .split('\n')
        .forEach((line, i) => {
          if (PATCH.test(line)) bad.push(`${relative(SRC, f)}:${i + 1}: ${line.trim()}`);
        });
    }
    expect(bad).toEqual([]);
  });

  it('the guards see a write and a patch', () => {
    expect(WORLD_WRITE.test("this.world.setFaucet('faucet', true);")).toBe(true);
    expect(WORLD_WRITE.test('lab.world.container(id).volume = 0;')).toBe(true);
    expect(PATCH.test('w.step = () => {')).toBe(true);
    expect(PATCH.test('(lab as { reset(): void }).reset = () => {')).toBe(true);
    expect(PATCH.test('w.emit = emit.bind(w);')).toBe(true);
    expect(PATCH.test('if (a.step === b) x();')).toBe(false);
    expect(PATCH.test('input.step = String(step);')).toBe(false);
  });
});

/** the layers under src/app: none of them may import from it */
const BELOW_APP = ['view', 'input', 'ui', 'lesson', 'lms', 'i18n', 'storage', 'cli', ...MODEL];

/** The top-level folder of src a relative import from `file` lands in. */
function layerOf(file: string, spec: string): string {
  return relative(SRC, join(dirname(file), spec)).split(/[\\/]/)[0];
}

describe('nothing imports the app', () => {
  for (const layer of BELOW_APP) {
    it(`src/${layer} imports nothing from src/app`, () => {
      const bad: string[] = [];
      for (const f of files(join(SRC, layer))) {
        for (const spec of importsOf(f)) if (spec.startsWith('.') && layerOf(f, spec) === 'app') bad.push(`${relative(SRC, f)} imports ${spec}`);
      }
      expect(bad).toEqual([]);
    });
  }

  it('the guard sees an import of src/app from below', () => {
    const from = join(SRC, 'view', 'lab-view.ts');
    expect(importsIn("import { preferences } from '../app/preferences';").map((s) => layerOf(from, s))).toEqual(['app']);
    expect(importsIn("import type { Preferences } from '../app/preferences';").map((s) => layerOf(from, s))).toEqual(['app']);
    expect(importsIn("import { Quat } from '../liquid/math/quat';").map((s) => layerOf(from, s))).toEqual(['liquid']);
  });
});

/** A relative import resolved to a source file (`x` → x.ts or x/index.ts), or null (a stylesheet, a JSON). */
function resolve(file: string, spec: string): string | null {
  const base = join(dirname(file), spec);
  for (const f of [base, `${base}.ts`, join(base, 'index.ts')]) if (existsSync(f) && statSync(f).isFile() && f.endsWith('.ts')) return f;
  return null;
}

/** Every circle in a directed graph, each once, as the nodes along it (depth-first: a back edge to a
 * node on the current path closes one). Enough for a guard: it finds at least one circle in every
 * strongly connected part that has any. */
function findCircles(graph: ReadonlyMap<string, readonly string[]>): string[][] {
  const state = new Map<string, 'open' | 'done'>();
  const path: string[] = [];
  const circles: string[][] = [];
  const visit = (n: string): void => {
    state.set(n, 'open');
    path.push(n);
    for (const m of graph.get(n) ?? []) {
      const s = state.get(m);
      if (s === 'open') circles.push(path.slice(path.indexOf(m)));
      else if (s === undefined) visit(m);
    }
    path.pop();
    state.set(n, 'done');
  };
  for (const n of [...graph.keys()].sort()) if (!state.has(n)) visit(n);
  return circles;
}

describe('src/app has no import circle', () => {
  it('no file of src/app reaches itself through imports, type-only ones included', () => {
    const app = join(SRC, 'app');
    const graph = new Map<string, string[]>();
    for (const f of files(app)) {
      const to = importsOf(f)
        .filter((s) => s.startsWith('.'))
        .map((s) => resolve(f, s))
        .filter((t): t is string => t !== null && !relative(app, t).startsWith('..'))
        .map((t) => relative(SRC, t));
      graph.set(relative(SRC, f), to);
    }
    // the graph is the real one: the entry reaches the composition root
    expect(graph.get(join('app', 'main.ts'))).toContain(join('app', 'lab-app.ts'));
    expect(findCircles(graph).map((c) => c.join(' → '))).toEqual([]);
  });

  it('the cycle finder sees a circle, a type-only one and a self-import, and none in a chain', () => {
    const g = (edges: Record<string, string[]>) => new Map(Object.entries(edges));
    expect(findCircles(g({ a: ['b'], b: ['c'], c: ['a'], d: ['a'] }))).toEqual([['a', 'b', 'c']]);
    expect(findCircles(g({ a: ['a'] }))).toEqual([['a']]);
    expect(findCircles(g({ a: ['b', 'c'], b: ['c'], c: [], d: ['a', 'c'] }))).toEqual([]);
    // the import reader keeps type-only imports and re-exports, which close circles as well
    expect(importsIn("import type { Lab } from './Lab';\nexport type { X } from './x';\nconst m = import('./testHook');")).toEqual(['./Lab', './x', './testHook']);
  });
});

/** The modules a source text loads with the page: static imports and re-exports that survive
 * compilation (not `import type`/`export type`, not import('…')), side-effect imports included. */
function loadedWith(text: string): string[] {
  return [...text.matchAll(/(?:^|[;\n])\s*(import|export)\s+(?!type\s)(?:[^'"`;]*?from\s*)?['"]([^'"]+)['"]/g)].map((m) => m[2]);
}

/** Every file of src the entry loads before any import() runs. */
function firstLoad(entry: string): Set<string> {
  const seen = new Set<string>();
  const visit = (f: string): void => {
    if (seen.has(f)) return;
    seen.add(f);
    for (const s of loadedWith(code(f))) {
      const t = s.startsWith('.') ? resolve(f, s) : null;
      if (t) visit(t);
    }
  };
  visit(entry);
  return new Set([...seen].map((f) => relative(SRC, f)));
}

describe('test-only code is not in the first load', () => {
  const TEST_ONLY = [join('app', 'test-hook.ts'), join('app', 'access-hook.ts'), ...files(join(SRC, 'app', 'fuzz')).map((f) => relative(SRC, f))];

  it('the lab page loads the test hooks and the fuzzers only through import()', () => {
    const main = join(SRC, 'app', 'main.ts');
    const loaded = firstLoad(main);
    // the closure is the real one: it reaches the composition root, the lab and the view
    for (const f of [join('app', 'lab-app.ts'), join('app', 'lab.ts'), join('view', 'lab-view.ts')]) expect(loaded).toContain(f);
    expect(TEST_ONLY.filter((f) => loaded.has(f))).toEqual([]);
    // and they are still loaded when asked
    const lazy = importsIn(code(main)).filter((s) => !loadedWith(code(main)).includes(s));
    expect(lazy).toEqual(expect.arrayContaining(['./test-hook', './fuzz/index', './fuzz/listener-count']));
  });

  it('the first-load reader follows static and side-effect imports, not type-only ones or import()', () => {
    const text = "import './style.css';\nimport { a } from './a';\nimport type { B } from './b';\nexport { c } from './c';\nexport type { D } from './d';\nconst e = import('./e');\nimport {\n  f,\n} from './f';";
    expect(loadedWith(text)).toEqual(['./style.css', './a', './c', './f']);
  });
});

import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

const WORKER = fileURLToPath(new URL('./src/app/model-host/model-worker.ts', import.meta.url));

/**
 * The model's module worker as one more entry of the app's own build (not Vite's separate worker
 * build), so it shares the model's chunks with the page: the model's code is downloaded once,
 * not once for the page's replica and again for the worker. `virtual:model-worker-url` is the
 * worker entry's URL (hashed, relative to the importing chunk); in the dev server, the source.
 */
function modelWorker(): Plugin {
  let ref = '';
  let build = false;
  return {
    name: 'meniscus-model-worker',
    configResolved(c) {
      build = c.command === 'build';
    },
    buildStart() {
      if (build) ref = this.emitFile({ type: 'chunk', id: WORKER, name: 'model-worker' });
    },
    resolveId(id) {
      return id === 'virtual:model-worker-url' ? '\0model-worker-url' : null;
    },
    load(id) {
      if (id !== '\0model-worker-url') return null;
      return build ? `export default import.meta.ROLLUP_FILE_URL_${ref};` : `export default new URL('/@fs${WORKER}', location.href).href;`;
    },
  };
}

// Relative base so dist/ works from any path (and from file-based packaging later).
// three.js is split into its own chunk; the lab's own code stays small. The three chunk is
// ~600 kB unminified-equivalent (≈150 kB gzipped), so the warning limit is raised on purpose.
// Two pages: the lab (index.html) and the teacher's results view (results.html, issue 14).
export default defineConfig({
  base: './',
  plugins: [modelWorker()],
  build: {
    outDir: 'dist',
    target: 'es2022',
    chunkSizeWarningLimit: 800,
    rollupOptions: {
      input: { index: 'index.html', results: 'results.html' },
      output: {
        manualChunks(id: string) {
          // three's add-ons loaded only in VR or after the first frame (controller and hand
          // models, the glTF loader, RoomEnvironment) stay in their own lazy chunks (issue 12)
          if (/node_modules\/three\/examples\/jsm\/(webxr|loaders|environments|libs)\//.test(id)) return undefined;
          if (id.includes('node_modules/three')) return 'three';
          if (id.includes('node_modules/iwer') || id.includes('node_modules/gl-matrix') || id.includes('webxr-layers-polyfill')) return 'iwer';
          return undefined;
        },
      },
    },
  },
});

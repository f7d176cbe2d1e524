/// <reference types="vite/client" />

/** the model worker's entry (vite.config.ts's modelWorker plugin) */
declare module 'virtual:model-worker-url' {
  const url: string;
  export default url;
}

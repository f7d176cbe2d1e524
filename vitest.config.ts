import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    testTimeout: 60_000,
    // one test file per core: vitest's default leaves one core free, which on a 2-core
    // machine runs the files one at a time (249 s here; 167 s on both cores)
    maxWorkers: availableParallelism(),
  },
});

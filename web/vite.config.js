// The replay page is served by `bimanip view` from any prefix: relative asset paths, and the
// MuJoCo WebAssembly file emitted as an asset beside the bundle (never inlined, never fetched
// from elsewhere).
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: {
    target: 'es2022', // top-level await (the WebAssembly module loads before the page starts)
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 2000,
  },
});

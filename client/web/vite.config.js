// The page is plain ES modules bundled by Vite into dist/ (served by server.mjs).
import { defineConfig } from "vite";

export default defineConfig({
  root: ".",
  base: "./",
  build: { outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 1024, reportCompressedSize: true },
  server: { host: "127.0.0.1" },
});

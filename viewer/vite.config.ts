import { defineConfig } from "vite";
import { viteSingleFile } from "vite-plugin-singlefile";

// One self-contained dist/index.html (scripts and styles inlined), so that view.html opens from
// disk with no server and no network.
export default defineConfig({
  base: "./",
  plugins: [viteSingleFile()],
  build: { target: "es2022", chunkSizeWarningLimit: 2000 },
});

import { defineConfig } from "vite";

// Relative asset paths: `pfnav serve --assets web/dist` serves the build at /.
export default defineConfig({ base: "./", build: { outDir: "dist", emptyOutDir: true } });

// Builds everything and serves the demo site (dist/site/) on http://localhost:5173.
//   npm start               build, then serve
//   npm start -- --no-build serve the existing dist/site/
import { createReadStream, existsSync, statSync } from "node:fs";
import { createServer } from "node:http";
import { extname, join, normalize } from "node:path";
import { root, run, step } from "./toolchain.mjs";

if (!process.argv.includes("--no-build")) run("node", ["scripts/build.mjs"]);

const site = join(root, "dist", "site");
const port = Number(process.env.PORT) || 5173;
const types = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".wasm": "application/wasm",
  ".json": "application/json",
  ".svg": "image/svg+xml",
  ".png": "image/png",
};

createServer((req, res) => {
  const path = decodeURIComponent(new URL(req.url ?? "/", "http://x").pathname);
  let file = normalize(join(site, path));
  if (!file.startsWith(site)) return res.writeHead(403).end();
  if (existsSync(file) && statSync(file).isDirectory()) file = join(file, "index.html");
  if (!existsSync(file))
    return res.writeHead(404, { "content-type": "text/plain" }).end("not found");
  res.writeHead(200, { "content-type": types[extname(file)] ?? "application/octet-stream" });
  createReadStream(file).pipe(res);
}).listen(port, () => {
  step(
    `Serving the demo: http://localhost:${port}/  (course page: /examples/course.html, Ctrl+C stops)`,
  );
});

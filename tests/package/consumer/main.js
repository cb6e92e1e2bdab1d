// A Vite app with no configuration at all that uses the installed package.
import { BSplineCurve, init } from "bspline-lab";

const out = document.getElementById("result");
try {
  await init();
  const curve = new BSplineCurve([
    [0, 0],
    [1, 2],
    [3, 2],
    [4, 0],
  ]);
  out.textContent = JSON.stringify(curve.pointAt(0.5));
} catch (error) {
  out.textContent = `error: ${error}`;
}

// sampleInto in an animation loop: one control point circles, and every frame the curve is
// re-sampled into the same Float64Array and drawn on a canvas. Nothing is allocated per frame:
// the output array, the options object and the canvas state are all made once, up front.
import { BSplineCurve, init, type SampleOptions, type Vec2 } from "bspline-lab";

const SAMPLES_PER_SEGMENT = 32;
const MOVING = 2; // the index of the control point that moves
const RADIUS = 60;

const canvas = document.querySelector<HTMLCanvasElement>("#curve");
const status = document.querySelector<HTMLOutputElement>("#status");
const context = canvas?.getContext("2d");
if (!canvas || !status || !context) throw new Error("the page needs #curve and #status");

await init(); // fetches the .wasm that the bundler emitted next to this module

const points: Vec2[] = [
  [80, 300],
  [120, 70],
  [300, 60],
  [380, 290],
  [560, 300],
  [590, 90],
];
const curve = new BSplineCurve(points, { closed: true });
const [cx, cy] = points[MOVING];

// Made once: 2 × (segmentCount × samplesPerSegment + 1) numbers, the points interleaved.
const out = new Float64Array(2 * (curve.segmentCount * SAMPLES_PER_SEGMENT + 1));
const options: SampleOptions = { method: "forward-differences" };

// Crisp lines on high-density screens: draw in CSS pixels on a backing store scaled by the ratio.
const ratio = window.devicePixelRatio || 1;
canvas.width = 640 * ratio;
canvas.height = 360 * ratio;
context.scale(ratio, ratio);
context.lineJoin = "round";

let frames = 0;

function frame(now: number): void {
  if (!context || !status) return;
  const angle = now / 500;
  const x = cx + RADIUS * Math.cos(angle);
  const y = cy + RADIUS * Math.sin(angle);
  curve.setPoint(MOVING, x, y); // recomputes only the (at most 4) segments P2 affects
  curve.sampleInto(out, SAMPLES_PER_SEGMENT, options); // writes into `out`, returns it

  context.clearRect(0, 0, 640, 360);
  context.strokeStyle = "#8c959f";
  context.lineWidth = 1;
  context.beginPath();
  for (let i = 0; i < points.length; i++) {
    const px = i === MOVING ? x : points[i][0];
    const py = i === MOVING ? y : points[i][1];
    if (i === 0) context.moveTo(px, py);
    else context.lineTo(px, py);
  }
  context.closePath();
  context.stroke();

  context.strokeStyle = "#0072b2";
  context.lineWidth = 3;
  context.beginPath();
  context.moveTo(out[0], out[1]);
  for (let i = 2; i < out.length; i += 2) context.lineTo(out[i], out[i + 1]);
  context.stroke();

  context.fillStyle = "#d55e00";
  context.beginPath();
  context.arc(x, y, 6, 0, 2 * Math.PI);
  context.fill();

  frames++;
  if (frames % 30 === 0) {
    // Twice a second, not per frame: the text is the only thing this loop allocates.
    status.textContent = `frame ${frames}: P${MOVING} = (${x.toFixed(3)}, ${y.toFixed(3)}), Q(0) = (${out[0].toFixed(3)}, ${out[1].toFixed(3)})`;
  }
  requestAnimationFrame(frame);
}

requestAnimationFrame(frame);
